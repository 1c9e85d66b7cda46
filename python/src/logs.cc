// Time histories: the History class (a simulated or measured run, SI inside), the log readers
// and the analysis of a history as `mmgkit analyze` does it.
#include <pybind11/stl.h>

#include <filesystem>
#include <sstream>

#include "common.h"
#include "mmgkit/app/validation.h"
#include "mmgkit/database/trial_log.h"
#include "mmgkit/simulate/analysis.h"

namespace fs = std::filesystem;

namespace mmgkit::python {
namespace {

// The JSON of `mmgkit analyze --json` (apps/cli.cc WriteRunOutputs of a measured run).
py::dict RunIndices(const app::Run& run, double L) {
  nlohmann::json j = app::RunJson(run, L);
  j["mmgkit_version"] = MMGKIT_VERSION;
  j["imo_conditions"] = app::ImoConditionsJson(app::MeasuredRunConditions());
  return ToPython(j).cast<py::dict>();
}

// apps/main.cc Analyze after its option parsing: turn or zig-zag by the rudder trace (or as
// `type` says), with the caveat of a run that is no standard manoeuvre, under the conditions of
// a measured run.
py::dict Analyze(const TimeHistory& given, double L, const std::string& type,
                 std::optional<double> check_deg, const std::string& name) {
  if (!(L > 0)) throw UsageError("ship_length must be positive [m]");
  if (type != "auto" && type != "turn" && type != "zigzag")
    throw UsageError("type must be 'turn', 'zigzag' or 'auto', got '" + type + "'");
  app::Run run;
  {
    py::gil_scoped_release release;
    TimeHistory th = given;
    const bool looks_zigzag = LooksLikeZigZag(th);
    const bool zigzag = type == "auto" ? looks_zigzag : type == "zigzag";
    if (type == "zigzag" && !looks_zigzag)
      throw UsageError(name + ": the rudder never reverses in this log: not a zig-zag (analyse " +
                       "it with type='turn' or 'auto')");
    if (type == "turn" && looks_zigzag)
      throw UsageError(name + ": the rudder reverses in this log: a zig-zag, not a turn " +
                       "(analyse it with type='zigzag' or 'auto')");
    const double check = check_deg ? *check_deg * kDeg : 0;
    std::string caveat = app::NotStandardManoeuvre(th, zigzag);
    const std::string file = fs::path(name).filename().string();
    run =
        app::AnalyzeRun(fs::path(name).stem().string(), file + (zigzag ? " (zig-zag)" : " (turn)"),
                        std::move(th), zigzag, check, L, 35 * kDeg, app::MeasuredRunConditions());
    if (!caveat.empty())
      run.notes.push_back(caveat + "; its indices are not those of the standard manoeuvre");
  }
  return RunIndices(run, L);
}

}  // namespace

void RegisterLogs(py::module_& m) {
  py::class_<TimeHistory>(m, "History", "A time history (SI units and radians inside).")
      .def_readonly("name", &TimeHistory::name)
      .def_readonly("warnings", &TimeHistory::warnings, "what a reader changed or doubts")
      .def("__len__", [](const TimeHistory& th) { return th.samples.size(); })
      .def("to_dict", &HistoryToDict,
           "The columns of the command line's CSV (t_s, x_m, y_m, psi_deg, ...) as 1-D float64 "
           "arrays (copies).")
      .def_property_readonly("has_measured_wind",
                             [](const TimeHistory& th) { return !th.wind_time.empty(); });

  m.def(
      "read_log",
      [](const std::string& path) {
        py::gil_scoped_release release;
        return ReadTrialLog(path);
      },
      py::arg("path"), "A MARIN .dat, mmgkit CSV, NMEA or pond log, by its content.");
  m.def(
      "history_from_dict",
      [](const py::dict& d, const std::string& name) {
        TimeHistory th = HistoryFromDict(d);
        th.name = name;
        return th;
      },
      py::arg("columns"), py::arg("name") = "history");
  m.def("analyze", &Analyze, py::arg("history"), py::arg("ship_length"), py::arg("type"),
        py::arg("check_deg") = py::none(), py::arg("name"));
  m.def(
      "write_csv",
      [](const TimeHistory& th) {
        std::ostringstream os;
        WriteTimeHistoryCsv(os, th);
        return os.str();
      },
      py::arg("history"), "The history as the command line's CSV text.");
}

}  // namespace mmgkit::python
