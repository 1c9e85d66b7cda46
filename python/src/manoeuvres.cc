// The commands of the command line, run in process: every manoeuvre and `run` go through
// apps/commands.h Dispatch under a Capture (apps/cli.h), so that Python gets each command's
// options, checks, JSON and time history as the command line has them. The pull-out alone is
// simulated here (its command builds its JSON without a capture, below). Without the GIL.
#include <pybind11/stl.h>

#include <cmath>

#include "cli.h"
#include "commands.h"
#include "common.h"
#include "mmgkit/simulate/manoeuvre_analysis.h"

namespace mmgkit::python {
namespace {

namespace cli = app::cli;
namespace po = boost::program_options;

// Runs `command args` as `mmgkit command args --json -` would, printing nothing; `ship`, when
// given, is used instead of reading the SHIP argument. Returns (the JSON as a dict or None, the
// run's History or None, the warnings, the exit status).
py::tuple Dispatch(const std::string& command, const std::vector<std::string>& args,
                   std::optional<ShipFile> ship, bool keep_history) {
  nlohmann::json summary;
  std::optional<TimeHistory> history;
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
    warnings = std::move(capture.warnings);
  }
  return py::make_tuple(ToPython(summary), history ? py::cast(std::move(*history)) : py::none(),
                        warnings, status);
}

// apps/manoeuvre_commands.cc PullOutCommand after its option parsing, keeping the two
// histories: that command writes its JSON itself, neither through WriteRunOutputs nor
// CommitWithSummary, so a capture gets neither the JSON nor the histories. The options are the
// command's (SimulationOptions, --rudder, --duration); the set-up is the command line's Prepare.
py::tuple PullOut(const std::vector<std::string>& args, ShipFile ship) {
  nlohmann::json j;
  TimeHistory th[2];
  std::vector<std::string> warnings;
  {
    py::gil_scoped_release release;
    po::options_description o;
    o.add_options()("ship", po::value<std::string>(), "")(
        "rudder", po::value<double>()->default_value(35), "")("duration", po::value<double>(),
                                                              "");
    o.add(cli::SimulationOptions());
    const po::variables_map vm = cli::Parse(args, o, "ship");
    cli::Capture capture;
    capture.ship = &ship;
    cli::Setup s = cli::Prepare(vm);
    const double L = s.context.L;
    TurningCircle turn;
    turn.rudder = cli::RudderOrder(vm, "rudder", "", s.context.max_rudder);
    turn.heading_change = 2 * kPi;
    turn.pull_out = true;
    turn.pull_out_duration =
        vm.count("duration") ? vm["duration"].as<double>() : 40 * L / s.context.approach_speed;
    if (!(turn.pull_out_duration > 0)) throw cli::UsageError("--duration must be positive");
    PullOutIndices side[2];
    for (int i = 0; i < 2; ++i) {
      turn.side = i == 0 ? +1 : -1;
      th[i] = SimulateTurningCircle(*s.model, s.approach, turn, s.integration);
      side[i] = AnalyzePullOut(th[i], L);
      j[i == 0 ? "starboard" : "port"] = {
          {"residual_r_prime", side[i].residual_r_prime.value_or(NAN)},
          {"stable", side[i].stable},
          {"half_life_s",
           side[i].half_life ? nlohmann::json(*side[i].half_life) : nlohmann::json(nullptr)}};
    }
    const PullOutPair pair = ComparePullOuts(side[0], side[1]);
    j["manoeuvre"] = "pull_out";
    j["conditions"] = app::ContextJson(s.context);
    j["stable"] = pair.stable;
    j["residual_difference"] =
        pair.residual_difference ? nlohmann::json(*pair.residual_difference) : nlohmann::json();
    warnings = std::move(capture.warnings);
  }
  return py::make_tuple(ToPython(j), py::cast(std::move(th[0])), py::cast(std::move(th[1])),
                        warnings);
}

}  // namespace

void RegisterManoeuvres(py::module_& m) {
  m.def("dispatch", &Dispatch, py::arg("command"), py::arg("args"), py::arg("ship") = py::none(),
        py::arg("keep_history") = true,
        "Runs a command of the command line in process (apps/commands.h Dispatch under a "
        "Capture): (JSON dict or None, History or None, warnings, exit status).");
  m.def("pull_out", &PullOut, py::arg("args"), py::arg("ship"),
        "`mmgkit pullout SHIP ARGS`: (JSON dict, starboard History, port History, warnings).");
}

}  // namespace mmgkit::python
