// Conversions shared by the binding files.
#include "common.h"

#include <pybind11/numpy.h>

#include <cmath>
#include <filesystem>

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
// Sample: the field and the factor from SI to the column's unit (1 or 1 / kDeg).
struct Column {
  const char* name;
  double Sample::*field;
  double factor;
  // The column's unit back to SI as the CSV reader converts (degrees * kDeg): in[i] / factor
  // is not always the same double.
  double ToSi(double v) const { return factor == 1 ? v : v * kDeg; }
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
        s.*c.field = c.ToSi(in[i]);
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
  if (!fs::exists(name))
    for (const std::string& dir : dirs) {
      const fs::path p = fs::path(dir) / "ships" / (name + ".yaml");
      if (fs::exists(p)) return p.string();
    }
  return app::cli::ResolveShip(name);
}

}  // namespace mmgkit::python
