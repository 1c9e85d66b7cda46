#include "poster_command.h"

#include "cli.h"

namespace mmgkit::app::cli {

// Placeholder while the command is being built (issue 11).
int PosterCommand(const std::vector<std::string>&) { throw UsageError("poster: not built yet"); }

}  // namespace mmgkit::app::cli
