// What the binding files share: the Register functions of module.cc and the conversions between
// library types and Python objects.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli.h"
#include "mmgkit/simulate/time_history.h"

namespace mmgkit::python {

namespace py = pybind11;

inline constexpr double kDeg = kPi / 180;

// One per file; module.cc calls them in order.
void RegisterErrors(py::module_& m);
void RegisterShip(py::module_& m);
void RegisterManoeuvres(py::module_& m);
void RegisterBatch(py::module_& m);
void RegisterLogs(py::module_& m);
void RegisterIdentify(py::module_& m);

// A call the arguments make impossible: the command line's usage error, mmgkit.UsageError (a
// ValueError) in Python, as are boost::program_options' errors (an unknown option, ...).
using app::cli::UsageError;

// nlohmann::json to dict / list / float / int / str / bool / None.
py::object ToPython(const nlohmann::json& j);

// A time history as a dict of 1-D float64 arrays, keyed by the command line's CSV columns
// (kTimeHistoryCsvHeader: t_s, x_m, ..., angles in degrees), each a copy.
py::dict HistoryToDict(const TimeHistory& th);
// The reverse, for histories given as dicts (read_log's, a Result's): t_s, x_m, y_m, psi_deg,
// u_m_s, v_m_s, r_deg_s and delta_deg required, the other columns optional.
TimeHistory HistoryFromDict(const py::dict& d);

// A ship file or a bundled ship name: ships/NAME.yaml in `dirs` (mmgkit.data_dirs()), then as
// the command line looks it up (apps/cli.h ResolveShip).
std::string ResolveShip(const std::string& name, const std::vector<std::string>& dirs);

}  // namespace mmgkit::python
