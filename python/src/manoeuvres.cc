// The commands of the command line, run in process: every manoeuvre and `run` go through
// apps/commands.h Dispatch under a Capture (apps/cli.h), so that Python gets each command's
// options, checks, JSON and time histories as the command line has them. Without the GIL.
#include <pybind11/stl.h>

#include <cmath>

#include "cli.h"
#include "commands.h"
#include "common.h"

namespace mmgkit::python {
namespace {

namespace cli = app::cli;

// Runs `command args` as `mmgkit command args --json -` would, printing nothing; `ship`, when
// given, is used instead of reading the SHIP argument. Returns (the JSON as a dict or None, the
// run's History, a list of them for a command of several runs, or None, the warnings, the exit
// status).
py::tuple Dispatch(const std::string& command, const std::vector<std::string>& args,
                   std::optional<ShipFile> ship, bool keep_history) {
  nlohmann::json summary;
  std::optional<TimeHistory> history;
  std::vector<TimeHistory> histories;
  std::vector<std::string> warnings;
  int status = 0;
  {
    py::gil_scoped_release release;
    cli::Capture capture;
    if (ship) capture.ship = &*ship;
    capture.keep_history = keep_history;
    status = cli::Dispatch(command, args);
    summary = std::move(capture.summary);
    history = std::move(capture.history);
    histories = std::move(capture.histories);
    warnings = std::move(capture.warnings);
  }
  // A command of several runs (pullout) gives all their histories instead of one.
  py::object runs = history ? py::cast(std::move(*history)) : py::none();
  if (!histories.empty()) runs = py::cast(std::move(histories));
  return py::make_tuple(ToPython(summary), runs, warnings, status);
}

}  // namespace

void RegisterManoeuvres(py::module_& m) {
  m.def("dispatch", &Dispatch, py::arg("command"), py::arg("args"), py::arg("ship") = py::none(),
        py::arg("keep_history") = true,
        "Runs a command of the command line in process (apps/commands.h Dispatch under a "
        "Capture): (JSON dict or None, History or None, warnings, exit status).");
}

}  // namespace mmgkit::python
