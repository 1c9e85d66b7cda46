// Conversions and the set-up of a run shared by the binding files.
#include "common.h"

#include <pybind11/numpy.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "mmgkit/database/input_error.h"
#include "mmgkit/estimators/shallow_water.h"
#include "mmgkit/simulate/engine.h"
#include "mmgkit/simulate/imo.h"

namespace fs = std::filesystem;

namespace mmgkit::python {

py::object ToPython(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: {
      // As the command line's JSON text: a value that is not finite is null.
      const double v = j.get<double>();
      return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
    }
    case nlohmann::json::value_t::string:
      return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const nlohmann::json& e : j) l.append(ToPython(e));
      return std::move(l);
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = ToPython(it.value());
      return std::move(d);
    }
    default:  // binary, discarded: never in the reports' JSON
      return py::none();
  }
}

namespace {

// The CSV columns (database/src/trial_log.cc kTimeHistoryCsvHeader) and how each maps to a
// Sample: the field and the factor from SI to the column's unit.
struct Column {
  const char* name;
  double Sample::*field;
  double factor;
};
constexpr Column kColumns[] = {
    {"t_s", &Sample::t, 1},
    {"x_m", &Sample::x, 1},
    {"y_m", &Sample::y, 1},
    {"psi_deg", &Sample::psi, 1 / kDeg},
    {"u_m_s", &Sample::u, 1},
    {"v_m_s", &Sample::v, 1},
    {"r_deg_s", &Sample::r, 1 / kDeg},
    {"delta_deg", &Sample::delta, 1 / kDeg},
    {"rudder_command_deg", &Sample::rudder_command, 1 / kDeg},
    {"n_rps", &Sample::n, 1},
    {"track_m", &Sample::track, 1},
    {"event", nullptr, 1},  // a bool
    {"phi_deg", &Sample::phi, 1 / kDeg},
    {"p_deg_s", &Sample::p, 1 / kDeg},
};

}  // namespace

py::dict HistoryToDict(const TimeHistory& th) {
  py::dict d;
  const py::ssize_t n = static_cast<py::ssize_t>(th.samples.size());
  for (const Column& c : kColumns) {
    py::array_t<double> a(n);
    double* out = a.mutable_data();
    for (py::ssize_t i = 0; i < n; ++i) {
      const Sample& s = th.samples[i];
      out[i] = c.field ? s.*c.field * c.factor : (s.event ? 1.0 : 0.0);
    }
    d[c.name] = a;
  }
  return d;
}

TimeHistory HistoryFromDict(const py::dict& d) {
  TimeHistory th;
  std::size_t n = 0;
  bool first = true;
  bool has_command = false;
  for (const Column& c : kColumns) {
    const std::string name = c.name;
    const bool required = name == "t_s" || name == "x_m" || name == "y_m" || name == "psi_deg" ||
                          name == "u_m_s" || name == "v_m_s" || name == "r_deg_s" ||
                          name == "delta_deg";
    if (!d.contains(c.name)) {
      if (required)
        throw UsageError(std::string("a time history needs the column '") + c.name +
                         "' (the command line's CSV columns: t_s, x_m, y_m, psi_deg, u_m_s, "
                         "v_m_s, r_deg_s, delta_deg; optional rudder_command_deg, n_rps, "
                         "track_m, event, phi_deg, p_deg_s)");
      continue;
    }
    const auto a =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(d[c.name]);
    if (!a || a.ndim() != 1)
      throw UsageError(std::string("column '") + c.name + "' must be a 1-D array of numbers");
    const std::size_t size = static_cast<std::size_t>(a.shape(0));
    if (first) {
      n = size;
      th.samples.resize(n);
      first = false;
    } else if (size != n) {
      throw UsageError(std::string("column '") + c.name + "' has " + std::to_string(size) +
                       " values, t_s has " + std::to_string(n));
    }
    const double* in = a.data();
    for (std::size_t i = 0; i < n; ++i) {
      Sample& s = th.samples[i];
      if (c.field)
        s.*c.field = in[i] / c.factor;
      else
        s.event = in[i] != 0;
    }
    has_command |= name == "rudder_command_deg";
  }
  // As the readers do: the ordered rudder is the actual one where not recorded.
  if (!has_command)
    for (Sample& s : th.samples) s.rudder_command = s.delta;
  return th;
}

std::string ResolveShip(const std::string& name, const std::vector<std::string>& dirs) {
  if (fs::exists(name)) return name;
  std::vector<fs::path> all(dirs.begin(), dirs.end());
  all.push_back(MMGKIT_SOURCE_DATA_DIR);
  all.push_back(MMGKIT_INSTALL_DATA_DIR);
  for (const fs::path& dir : all) {
    const fs::path p = dir / "ships" / (name + ".yaml");
    if (fs::exists(p)) return p.string();
  }
  // The command line's message (apps/cli.cc ResolveBundled).
  throw InputError(name, 0, 0, "", "no such ship file, and no bundled ship of that name");
}

int Side(const std::string& s, const char* argument) {
  if (s == "starboard" || s == "stbd" || s == "s") return +1;
  if (s == "port" || s == "p") return -1;
  throw UsageError(std::string(argument) + " must be 'port' or 'starboard', got '" + s + "'");
}

double RudderOrder(double deg, const char* argument, double max_rudder) {
  if (!(deg > 0))
    throw UsageError(std::string(argument) + " must be a positive angle [deg] (got " +
                     std::to_string(deg) + "); choose the side with its own argument");
  if (deg * kDeg > max_rudder * (1 + 1e-9)) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "%s %g deg exceeds the steering gear's limit of %g deg (particulars.rudder_max)",
                  argument, deg, max_rudder / kDeg);
    throw UsageError(buf);
  }
  return deg * kDeg;
}

// apps/cli.cc Prepare without the scale, current, wind and waves: the same library calls in
// the same order, so that a run gives the command line's numbers.
Setup Prepare(const ShipFile& file, const RunOptions& o) {
  Setup s;
  s.file = file;
  const Particulars& p = s.file.ship.particulars;
  if (o.depth) {
    const double h = *o.depth;
    if (!(h > 0) || !std::isfinite(h)) throw UsageError("depth must be a positive number of m");
    s.environment.depth_factors = ShallowWaterTable(p);
    if (!(p.d / h <= s.environment.depth_factors.max_d_over_h())) {
      std::ostringstream os;
      os << "depth " << h << " m is less than 1.01 times the draught " << p.d
         << " m: the ship would be aground (the shallow-water factors end at h/d = 1.0101)";
      throw UsageError(os.str());
    }
    s.environment.depth = h;
  }
  s.model.emplace(s.file.ship, s.environment);

  app::RunContext& c = s.context;
  c.ship = s.file.name;
  c.ship_path = s.file.path;
  c.warnings = s.file.warnings;
  c.L = p.L_pp;
  c.B = p.B;
  c.d = p.d;
  c.displacement = p.displacement;
  c.scale = s.file.scale;
  c.max_rudder = p.rudder_max;
  c.approach_speed = s.file.approach_speed;
  if (o.speed) {
    c.approach_speed = *o.speed;
    if (!(c.approach_speed > 0) || !std::isfinite(c.approach_speed))
      throw UsageError("speed must be positive [m/s]");
  }
  if (o.rps && !(*o.rps >= 0 && std::isfinite(*o.rps)))
    throw UsageError("propeller revolutions must be >= 0");
  const app::Revolutions n = app::ApproachRevolutions(s.file, *s.model, c.approach_speed, o.rps);
  c.n = n.n;
  c.n_source = n.source;
  int estimated = 0;
  for (const auto& [key, source] : s.file.sources) estimated += source.rfind("estimated", 0) == 0;
  c.imo = SimulationConditions(c.approach_speed, s.file.approach_speed,
                               "the ship file's approach speed, taken as the test speed",
                               s.file.loading_condition, estimated > 0);
  c.imo.froude_scale = s.file.scale;
  c.depth = s.environment.depth;
  if (std::isfinite(c.depth)) {
    // IMO MSC/Circ.1053: deep water is at least four times the mean draught.
    const double h_d = c.depth / p.d;
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "water depth %.4g m, h/d = %.3g (deep water: h/d >= 4, "
                  "MSC/Circ.1053)",
                  c.depth, h_d);
    c.imo.items[0] = {"deep unrestricted water", true, h_d >= 4, buf};
    ShallowWaterInput in{p.L_pp, p.B, p.d, p.displacement / (p.L_pp * p.B * p.d), c.depth};
    for (const std::string& w : ShallowWaterCorrections(in).warnings)
      c.warnings.push_back("shallow water: " + w);
  }
  c.dt = o.dt ? *o.dt : DefaultTimeStep(*s.model, c.approach_speed);
  if (!(c.dt > 0) || !std::isfinite(c.dt)) throw UsageError("dt must be positive [s]");
  // The shaft: the ship file's engine, none, or one sized from the approach (85 % MCR).
  Ship<double>& ship = s.file.ship;
  if (o.engine == "fixed") {
    ship.engine.reset();
  } else if (!o.engine.empty()) {
    const std::optional<EngineType> type = ParseEngineType(o.engine);
    if (!type)
      throw UsageError(
          "engine must be 'fixed', 'slow_speed_diesel', 'medium_speed_diesel', "
          "'steam_turbine' or 'electric', got '" +
          o.engine + "'");
    if (!ship.torque_given)
      throw UsageError(
          "an engine needs the propeller's torque: the ship file has no propeller_torque "
          "section (K_Q)");
    State<double> x = State<double>::Zero();
    x[kU] = c.approach_speed;
    const double torque = s.model->PropellerLoad(x, Controls{0, c.n}).torque;
    ship.engine = EngineForApproach(*type, 2 * kPi * c.n * torque, c.n);
    for (const char* key : {"engine.rated_power", "engine.rated_revolutions", "engine.gear_ratio",
                            "engine.shaft_inertia"})
      s.file.sources[key] =
          "assumed: sized from the approach (85 % MCR, EngineForApproach, docs/engines.md)";
  }
  s.model.emplace(ship, s.environment);
  if (s.model->engine_driven()) {
    const EngineParameters& e = *ship.engine;
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s, %.4g MW at %.4g rpm%s", EngineTypeName(e.type),
                  e.rated_power / 1e6, e.rated_n * 60,
                  o.engine.empty() ? " (the ship file's)" : " (sized from the approach: 85 % MCR)");
    c.shaft = buf;
    c.rated_n = e.rated_n;
  } else if (ship.engine) {
    c.shaft = "revolutions held at the order (the ship file's engine needs propeller_torque)";
  }
  s.approach = {c.approach_speed, c.n, 0};
  s.integration.dt = c.dt;
  return s;
}

py::dict RunIndices(const app::Run& run, double L, const app::RunContext* context) {
  nlohmann::json j = app::RunJson(run, L);
  j["mmgkit_version"] = MMGKIT_VERSION;
  if (context) j["conditions"] = app::ContextJson(*context);
  j["imo_conditions"] =
      app::ImoConditionsJson(context ? context->imo : app::MeasuredRunConditions());
  return ToPython(j).cast<py::dict>();
}

}  // namespace mmgkit::python
