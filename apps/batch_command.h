// `mmgkit batch STUDY -o DIR` (apps/ internal; docs/batch.md).
#pragma once

#include <string>
#include <vector>

namespace mmgkit::app::cli {

int BatchCommand(const std::vector<std::string>& args);

}  // namespace mmgkit::app::cli
