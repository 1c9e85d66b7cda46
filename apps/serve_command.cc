#include "serve_command.h"

#include "cli.h"

namespace mmgkit::app::cli {

// Placeholder while the command is being built (issue 11).
int ServeCommand(const std::vector<std::string>&) { throw UsageError("serve: not built yet"); }

}  // namespace mmgkit::app::cli
