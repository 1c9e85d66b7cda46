// `mmgkit poster SHIP -o poster.pdf|poster.svg`: the wheelhouse poster and pilot card after
// IMO A.601(15) (apps/ internal; docs/poster.md).
#pragma once

#include <string>
#include <vector>

namespace mmgkit::app::cli {

int PosterCommand(const std::vector<std::string>& args);

}  // namespace mmgkit::app::cli
