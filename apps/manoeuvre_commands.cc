// The standard manoeuvres beyond turning and zig-zag: spiral, reverse spiral, pull-out, crash
// stop, stop engine (coasting), speed change and course change. Each parses its options, runs
// the simulator, analyses the run and writes the outputs (cli.h).
#include "manoeuvre_commands.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "mmgkit/simulate/manoeuvre_analysis.h"

namespace mmgkit::app::cli {
namespace {

// Revolutions of a telegraph order: the table's fraction of the engine's rated revolutions;
// without an engine, of the rated revolutions the ship file's service point implies (it at
// 85 % MCR on the propeller curve, as EngineForApproach sizes an engine), so that --speed does
// not move the telegraph.
double TelegraphRevolutions(const RunContext& c, const Ship<double>& ship, Telegraph t) {
  const double rated = c.telegraph_n > 0 ? c.telegraph_n : c.n / std::cbrt(0.85);
  return ship.telegraph.Order(t, rated);
}

Telegraph TelegraphOption(const po::variables_map& vm, const char* option) {
  const std::string name = vm[option].as<std::string>();
  const std::optional<Telegraph> t = ParseTelegraph(name);
  if (!t)
    throw UsageError(std::string("--") + option +
                     " must be a telegraph order (full_ahead, half_ahead, slow_ahead, "
                     "dead_slow_ahead, stop, dead_slow_astern, slow_astern, half_astern, "
                     "full_astern), got '" +
                     name + "'");
  return *t;
}

po::options_description Common(const char* usage) {
  po::options_description o(usage, HelpWidth(), HelpWidth() / 2);
  o.add_options()("help,h", "show this help")("ship", po::value<std::string>(),
                                              "ship file or bundled ship");
  return o;
}

Run MakeRun(const char* id, const std::string& title, TimeHistory th) {
  Run run;
  run.id = id;
  run.title = title;
  run.history = std::move(th);
  return run;
}

}  // namespace

int SpiralCommand(const std::vector<std::string>& args) {
  po::options_description o = Common(
      "mmgkit spiral SHIP [options]\nDieudonne spiral: rudder stepped from starboard to port "
      "and back, each held until steady; the hysteresis loop of a course-unstable ship");
  o.add_options()("max-rudder", po::value<double>()->default_value(25, "25"),
                  "largest rudder angle of the sequence [deg]")(
      "hold", po::value<double>(), "time at each rudder angle [s] (default 40 L/U)");
  o.add(SimulationOptions()).add(OutputOptions());
  const auto parsed = ParseOrHelp(args, o, "ship");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  Setup s = Prepare(vm);
  Spiral spiral;
  spiral.rudders = DefaultSpiralRudders(RudderOrder(vm, "max-rudder", "", s.context.max_rudder));
  if (vm.count("hold")) {
    spiral.hold = vm["hold"].as<double>();
    if (!(spiral.hold > 0)) throw UsageError("--hold must be positive");
  }
  Run run =
      MakeRun("spiral", "spiral", SimulateSpiral(*s.model, s.approach, spiral, s.integration));
  run.spiral = AnalyzeSpiral(run.history, s.context.L);
  WriteRunOutputs(vm, run, s.context.L, &s.context);
  return 0;
}

int ReverseSpiralCommand(const std::vector<std::string>& args) {
  po::options_description o = Common(
      "mmgkit reverse-spiral SHIP [options]\nBech reverse spiral: an autopilot holds each "
      "ordered r' = r L/U; the mean rudder it needs, S-shaped for a course-unstable ship");
  o.add_options()("max-r", po::value<double>()->default_value(0.5, "0.5"),
                  "largest ordered r' (the sequence runs from +max-r to -max-r)")(
      "step", po::value<double>()->default_value(0.05, "0.05"), "step of r'")(
      "hold", po::value<double>(), "time at each order [s] (default 40 L/U)");
  o.add(SimulationOptions()).add(OutputOptions());
  const auto parsed = ParseOrHelp(args, o, "ship");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  Setup s = Prepare(vm);
  const double max_r = vm["max-r"].as<double>(), step = vm["step"].as<double>();
  if (!(max_r > 0) || !(step > 0) || step > max_r)
    throw UsageError("--max-r and --step must be positive, --step at most --max-r");
  ReverseSpiral spiral;
  for (double r = max_r; r >= -max_r - 1e-9; r -= step) spiral.yaw_rates.push_back(r);
  if (vm.count("hold")) spiral.hold = vm["hold"].as<double>();
  Run run = MakeRun("reverse_spiral", "reverse spiral",
                    SimulateReverseSpiral(*s.model, s.approach, spiral, s.integration));
  // The autopilot's rudder moves: average over the last 10 L/U of each hold.
  run.reverse_spiral =
      AnalyzeReverseSpiral(run.history, s.context.L, 10 * s.context.L / s.context.approach_speed);
  WriteRunOutputs(vm, run, s.context.L, &s.context);
  return 0;
}

int PullOutCommand(const std::vector<std::string>& args) {
  po::options_description o = Common(
      "mmgkit pullout SHIP [options]\npull-out: a steady turn each way, then rudder "
      "amidships; the residual rates of turn (their difference is the spiral loop's height)");
  o.add_options()("rudder", po::value<double>()->default_value(35, "35"), "rudder angle [deg]")(
      "duration", po::value<double>(), "time after midships [s] (default 40 L/U)");
  o.add(SimulationOptions());
  o.add_options()("json", po::value<std::string>(), "write the indices as JSON ('-' = stdout)");
  const auto parsed = ParseOrHelp(args, o, "ship");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  Setup s = Prepare(vm);
  const double L = s.context.L;
  TurningCircle turn;
  turn.rudder = RudderOrder(vm, "rudder", "", s.context.max_rudder);
  turn.heading_change = 2 * kPi;
  turn.pull_out = true;
  turn.pull_out_duration =
      vm.count("duration") ? vm["duration"].as<double>() : 40 * L / s.context.approach_speed;
  if (!(turn.pull_out_duration > 0)) throw UsageError("--duration must be positive");
  nlohmann::json j;
  std::ostringstream text;
  text << ConditionsText(s.context);
  PullOutIndices side[2];
  for (int i = 0; i < 2; ++i) {
    turn.side = i == 0 ? +1 : -1;
    const TimeHistory th = SimulateTurningCircle(*s.model, s.approach, turn, s.integration);
    side[i] = AnalyzePullOut(th, L);
    if (Capture* c = CurrentCapture(); c && c->keep_history) c->histories.push_back(th);
    const char* name = i == 0 ? "starboard" : "port";
    j[name] = {{"residual_r_prime", side[i].residual_r_prime.value_or(NAN)},
               {"stable", side[i].stable},
               {"half_life_s",
                side[i].half_life ? nlohmann::json(*side[i].half_life) : nlohmann::json(nullptr)}};
    char buf[160];
    std::snprintf(buf, sizeof buf, "  from %-9s residual r' %+.4f, half-life %s s\n", name,
                  side[i].residual_r_prime.value_or(NAN),
                  side[i].half_life ? std::to_string(*side[i].half_life).c_str() : "-");
    text << buf;
  }
  const PullOutPair pair = ComparePullOuts(side[0], side[1]);
  j["manoeuvre"] = "pull_out";
  j["conditions"] = ContextJson(s.context);
  j["stable"] = pair.stable;
  j["residual_difference"] =
      pair.residual_difference ? nlohmann::json(*pair.residual_difference) : nlohmann::json();
  text << "  "
       << (pair.stable ? "course-stable: both rates decay"
                       : "course-unstable: residual rates remain")
       << "\n";
  OutputSet out;
  CommitWithSummary(vm, out, j, text.str());
  return 0;
}

// Stopping, coasting and speed change: an engine order at t = 0, rudder amidships.
int EngineOrderCommand(const std::vector<std::string>& args, EngineOrder::End end) {
  const char* usage =
      end == EngineOrder::End::kDeadInWater
          ? "mmgkit stop SHIP [options]\ncrash stop: the engine ordered astern from the "
            "approach, rudder amidships, until the ship is dead in water (IMO MSC.137(76) "
            "5.3.4 track reach)"
      : end == EngineOrder::End::kSpeedFraction
          ? "mmgkit coast SHIP [options]\nstop engine: the ship coasts to a fraction of its "
            "approach speed"
          : "mmgkit speed-change SHIP [options]\nacceleration or deceleration by a telegraph "
            "order";
  po::options_description o = Common(usage);
  const char* default_order = end == EngineOrder::End::kDeadInWater     ? "full_astern"
                              : end == EngineOrder::End::kSpeedFraction ? "stop"
                                                                        : "half_ahead";
  o.add_options()("order", po::value<std::string>()->default_value(default_order),
                  "telegraph order (revolutions from the ship's telegraph table)")(
      "order-rps", po::value<double>(), "ordered revolutions [1/s] instead of --order");
  if (end == EngineOrder::End::kSpeedFraction)
    o.add_options()("to", po::value<double>()->default_value(0.25, "0.25"),
                    "end when the speed has fallen to this fraction of the approach speed");
  if (end == EngineOrder::End::kDuration)
    o.add_options()("duration", po::value<double>(), "length of the run [s] (default 100 L/U)");
  o.add(SimulationOptions()).add(OutputOptions());
  const auto parsed = ParseOrHelp(args, o, "ship");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  Setup s = Prepare(vm);
  EngineOrder e;
  e.end = end;
  const Telegraph telegraph = TelegraphOption(vm, "order");
  e.n = vm.count("order-rps") ? vm["order-rps"].as<double>()
                              : TelegraphRevolutions(s.context, s.file.ship, telegraph);
  if (end == EngineOrder::End::kSpeedFraction) e.speed_fraction = vm["to"].as<double>();
  if (end == EngineOrder::End::kDuration)
    e.duration = vm.count("duration") ? vm["duration"].as<double>()
                                      : 100 * s.context.L / s.context.approach_speed;
  char title[128];
  const std::string order_name =
      vm.count("order-rps") ? std::to_string(e.n) + " rps" : std::string(TelegraphName(telegraph));
  std::snprintf(title, sizeof title, "%s, %s (%.3g rps)",
                end == EngineOrder::End::kDeadInWater     ? "stopping"
                : end == EngineOrder::End::kSpeedFraction ? "coasting"
                                                          : "speed change",
                order_name.c_str(), e.n);
  Run run = MakeRun(end == EngineOrder::End::kDeadInWater     ? "stop"
                    : end == EngineOrder::End::kSpeedFraction ? "coast"
                                                              : "speed_change",
                    title, SimulateEngineOrder(*s.model, s.approach, e, s.integration));
  if (end == EngineOrder::End::kDeadInWater) {
    run.stopping = AnalyzeStopping(run.history, StoppingOptions{0});
    const bool full_astern = !vm.count("order-rps") && telegraph == Telegraph::kFullAstern;
    run.imo = ImoStopping(*run.stopping, s.context.L, full_astern);
    ApplyConditions(s.context.imo, run.imo);
  } else if (end == EngineOrder::End::kSpeedFraction) {
    run.coasting = AnalyzeCoasting(run.history, {0.5, e.speed_fraction}, {}, 0);
  } else {
    SpeedChangeOptions sc;
    sc.order_time = 0;
    run.speed_change = AnalyzeSpeedChange(run.history, sc);
  }
  if (!s.model->engine_driven()) run.notes.push_back(kInstantRevolutions);
  WriteRunOutputs(vm, run, s.context.L, &s.context);
  return 0;
}

int CourseChangeCommand(const std::vector<std::string>& args) {
  po::options_description o = Common(
      "mmgkit course-change SHIP [options]\ncourse change (initial turning): rudder until the "
      "new course, counter-rudder until the swing stops, then midships");
  o.add_options()("rudder", po::value<double>()->default_value(10, "10"), "rudder angle [deg]")(
      "change", po::value<double>()->default_value(20, "20"), "course change [deg]")(
      "counter", po::value<double>(), "counter-rudder [deg] (default: --rudder)")(
      "side", po::value<std::string>()->default_value("starboard"), "port or starboard");
  o.add(SimulationOptions()).add(OutputOptions());
  const auto parsed = ParseOrHelp(args, o, "ship");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  Setup s = Prepare(vm);
  CourseChange c;
  c.rudder = RudderOrder(vm, "rudder", "--side", s.context.max_rudder);
  c.counter_rudder =
      vm.count("counter") ? RudderOrder(vm, "counter", "", s.context.max_rudder) : c.rudder;
  c.course_change = vm["change"].as<double>() * kDeg;
  if (!(c.course_change > 0) || c.course_change > kPi)
    throw UsageError("--change must be in (0, 180] deg");
  c.side = Side(vm["side"].as<std::string>(), "side");
  char title[128];
  std::snprintf(title, sizeof title, "%g deg course change to %s with %g deg rudder",
                c.course_change / kDeg, c.side > 0 ? "starboard" : "port", c.rudder / kDeg);
  Run run =
      MakeRun("course_change", title, SimulateCourseChange(*s.model, s.approach, c, s.integration));
  std::vector<double> changes = {10 * kDeg};
  if (c.course_change > 10 * kDeg + 1e-9) changes.push_back(c.course_change);
  run.course_change = AnalyzeCourseChange(run.history, changes, c.course_change);
  WriteRunOutputs(vm, run, s.context.L, &s.context);
  return 0;
}

}  // namespace mmgkit::app::cli
