// mmgkit: the command line (apps/commands.cc).
#include "commands.h"

int main(int argc, char** argv) { return mmgkit::app::cli::Main(argc, argv); }
