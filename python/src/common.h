// What the binding files share: the Register functions of module.cc, the conversions between
// library types and Python objects, and the set-up of a run (the command line's Prepare, from
// keyword arguments instead of options).
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mmgkit/app/report.h"
#include "mmgkit/database/ship_file.h"
#include "mmgkit/simulate/environment.h"
#include "mmgkit/simulate/model.h"
#include "mmgkit/simulate/simulation.h"
#include "mmgkit/simulate/time_history.h"

namespace mmgkit::python {

namespace py = pybind11;

inline constexpr double kDeg = kPi / 180;

// One per file; module.cc calls them in order.
void RegisterErrors(py::module_& m);
void RegisterShip(py::module_& m);
void RegisterManoeuvres(py::module_& m);
void RegisterLogs(py::module_& m);
void RegisterIdentify(py::module_& m);

// A call the arguments make impossible (a side that is neither port nor starboard, a rudder
// beyond the gear's limit): mmgkit.UsageError, a ValueError.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// nlohmann::json to dict / list / float / int / str / bool / None.
py::object ToPython(const nlohmann::json& j);

// A time history as a dict of 1-D float64 arrays, keyed by the command line's CSV columns
// (kTimeHistoryCsvHeader: t_s, x_m, ..., angles in degrees), each a copy.
py::dict HistoryToDict(const TimeHistory& th);
// The reverse, for histories given as dicts (read_log's, a Result's): t_s, x_m, y_m, psi_deg,
// u_m_s, v_m_s, r_deg_s and delta_deg required, the other columns optional.
TimeHistory HistoryFromDict(const py::dict& d);

// A ship file or a bundled ship name (ships/NAME.yaml in `dirs`, then the source tree's data
// folder, then the configured install prefix's), as apps/cli.cc ResolveShip.
std::string ResolveShip(const std::string& name, const std::vector<std::string>& dirs);

// "starboard" / "port" (and the command line's abbreviations) as +1 / -1.
int Side(const std::string& s, const char* argument);

// The conditions of a run, as keyword arguments give them (SI units).
struct RunOptions {
  std::optional<double> speed;  // approach speed [m/s]; none: the ship file's
  std::optional<double> rps;    // propeller revolutions [1/s]; none: ApproachRevolutions
  std::optional<double> depth;  // uniform water depth [m]; none: deep water
  std::optional<double> dt;     // RK4 step [s]; none: DefaultTimeStep
  std::string engine;           // "" the ship file's, "fixed", or an EngineType name
};

// The ship, its model and the approach: the part of apps/cli.cc Prepare the Python API offers
// (no scale, current, wind or waves).
struct Setup {
  ShipFile file;
  Environment environment;
  std::optional<MmgModel<double>> model;
  app::RunContext context;
  Approach approach;
  Integration integration;
};
Setup Prepare(const ShipFile& file, const RunOptions& options);

// A rudder angle [deg] as an order [rad]: positive and within the gear's limit (UsageError).
double RudderOrder(double deg, const char* argument, double max_rudder);

// The JSON the command line writes for a run (--json), as a dict: RunJson with the version,
// the conditions and the IMO conditions; with `context` null, a measured run's.
py::dict RunIndices(const app::Run& run, double L, const app::RunContext* context);

}  // namespace mmgkit::python
