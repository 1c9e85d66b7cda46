// `mmgkit compare` and `mmgkit validate`: measured logs replayed through a ship's model, the
// indices and time histories side by side, and the HTML validation report over many runs.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "mmgkit/simulate/ship.h"
#include "mmgkit/simulate/time_history.h"

namespace mmgkit::app::cli {

int CompareCommand(const std::vector<std::string>& args);
int ValidateCommand(const std::vector<std::string>& args);

// Cross-validation after a fit (identify trials --validate): each held-out log (path, history)
// compared with the start model and with the fitted one; a table of the indices (measured,
// start, fitted) and the replay errors, and how many indices the fit predicts better.
std::string HeldOutTable(const Ship<double>& start, const Ship<double>& fitted,
                         const std::string& ship_name,
                         const std::vector<std::pair<std::string, TimeHistory>>& logs);

}  // namespace mmgkit::app::cli
