// `mmgkit serve SCENARIO [--port N]`: the interactive simulator in a browser (apps/ internal;
// docs/serve.md).
#pragma once

#include <string>
#include <vector>

namespace mmgkit::app::cli {

int ServeCommand(const std::vector<std::string>& args);

}  // namespace mmgkit::app::cli
