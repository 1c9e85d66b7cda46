// The standard manoeuvres, each set up, simulated and analysed as its command of the command
// line (apps/main.cc Turn, ZigZagCommand; apps/manoeuvre_commands.cc), returning the time
// history and the command's JSON as a dict. The simulations run without the GIL.
#include <pybind11/stl.h>

#include <cmath>
#include <cstdio>

#include "common.h"
#include "mmgkit/simulate/engine.h"
#include "mmgkit/simulate/imo.h"
#include "mmgkit/simulate/manoeuvre_analysis.h"

namespace mmgkit::python {
namespace {

// The history as a Python object (mmgkit._mmgkit.History) and the indices.
py::tuple Finish(const Setup& s, app::Run run) {
  app::AddEnvironmentToRun(run, s.context);  // the shallow-water note, as the command line
  py::dict indices = RunIndices(run, s.context.L, &s.context);
  return py::make_tuple(py::cast(std::move(run.history)), indices);
}

app::Run MakeRun(const char* id, const std::string& title, TimeHistory th) {
  app::Run run;
  run.id = id;
  run.title = title;
  run.history = std::move(th);
  return run;
}

// apps/manoeuvre_commands.cc TelegraphRevolutions: the table's fraction of the engine's rated
// revolutions; without an engine, of those the approach implies (it at 85 % MCR on the
// propeller curve, as EngineForApproach sizes an engine).
double TelegraphRevolutions(const app::RunContext& c, const Ship<double>& ship, Telegraph t) {
  const double rated = c.rated_n > 0 ? c.rated_n : c.n / std::cbrt(0.85);
  return ship.telegraph.Order(t, rated);
}

py::tuple Turning(const ShipFile& ship, const RunOptions& o, double rudder_deg,
                  const std::string& side, double heading_change_deg,
                  std::optional<double> duration, bool pull_out,
                  std::optional<double> pull_out_duration) {
  py::gil_scoped_release release;
  Setup s = Prepare(ship, o);
  TurningCircle turn;
  turn.rudder = RudderOrder(rudder_deg, "rudder_deg", s.context.max_rudder);
  turn.side = Side(side, "side");
  if (!(heading_change_deg > 0)) throw UsageError("heading_change_deg must be positive");
  turn.heading_change = heading_change_deg * kDeg;
  if (duration) turn.duration = *duration;
  turn.pull_out = pull_out;
  if (pull_out_duration) turn.pull_out_duration = *pull_out_duration;
  TimeHistory th = SimulateTurningCircle(*s.model, s.approach, turn, s.integration);
  char title[96];
  std::snprintf(title, sizeof title, "%g deg turning circle to %s", turn.rudder / kDeg,
                turn.side > 0 ? "starboard" : "port");
  app::Run run = app::AnalyzeRun("turn", title, std::move(th), false, 0, s.context.L,
                                 s.context.max_rudder, s.context.imo);
  py::gil_scoped_acquire acquire;
  return Finish(s, std::move(run));
}

py::tuple ZigZagRun(const ShipFile& ship, const RunOptions& o, double rudder_deg,
                    std::optional<double> check_deg, const std::string& first, int reversals) {
  py::gil_scoped_release release;
  Setup s = Prepare(ship, o);
  ZigZag z;
  z.rudder = RudderOrder(rudder_deg, "rudder_deg", s.context.max_rudder);
  z.check = check_deg ? *check_deg * kDeg : z.rudder;
  if (!(z.check > 0)) throw UsageError("check_deg must be > 0");
  z.first_side = Side(first, "first");
  z.reversals = reversals;
  if (z.reversals < 1) throw UsageError("reversals must be at least 1");
  TimeHistory th = SimulateZigZag(*s.model, s.approach, z, s.integration);
  char title[96];
  std::snprintf(title, sizeof title, "%g/%g zig-zag, %s first", z.rudder / kDeg, z.check / kDeg,
                z.first_side > 0 ? "starboard" : "port");
  app::Run run = app::AnalyzeRun("zigzag", title, std::move(th), true, z.check, s.context.L,
                                 s.context.max_rudder, s.context.imo);
  py::gil_scoped_acquire acquire;
  return Finish(s, std::move(run));
}

py::tuple SpiralRun(const ShipFile& ship, const RunOptions& o, double max_rudder_deg,
                    std::optional<double> hold) {
  py::gil_scoped_release release;
  Setup s = Prepare(ship, o);
  Spiral spiral;
  spiral.rudders =
      DefaultSpiralRudders(RudderOrder(max_rudder_deg, "max_rudder_deg", s.context.max_rudder));
  if (hold) {
    if (!(*hold > 0)) throw UsageError("hold must be positive [s]");
    spiral.hold = *hold;
  }
  app::Run run =
      MakeRun("spiral", "spiral", SimulateSpiral(*s.model, s.approach, spiral, s.integration));
  run.spiral = AnalyzeSpiral(run.history, s.context.L);
  py::gil_scoped_acquire acquire;
  return Finish(s, std::move(run));
}

py::tuple ReverseSpiralRun(const ShipFile& ship, const RunOptions& o, double max_r, double step,
                           std::optional<double> hold) {
  py::gil_scoped_release release;
  Setup s = Prepare(ship, o);
  if (!(max_r > 0) || !(step > 0) || step > max_r)
    throw UsageError("max_r_prime and step must be positive, step at most max_r_prime");
  ReverseSpiral spiral;
  for (double r = max_r; r >= -max_r - 1e-9; r -= step) spiral.yaw_rates.push_back(r);
  if (hold) spiral.hold = *hold;
  app::Run run = MakeRun("reverse_spiral", "reverse spiral",
                         SimulateReverseSpiral(*s.model, s.approach, spiral, s.integration));
  // The autopilot's rudder moves: average over the last 10 L/U of each hold (as the CLI).
  run.reverse_spiral =
      AnalyzeReverseSpiral(run.history, s.context.L, 10 * s.context.L / s.context.approach_speed);
  py::gil_scoped_acquire acquire;
  return Finish(s, std::move(run));
}

// Stopping ("dead_in_water"), coasting ("speed_fraction") or a speed change ("duration"): an
// engine order at t = 0, rudder amidships (apps/manoeuvre_commands.cc EngineOrderCommand).
py::tuple EngineOrderRun(const ShipFile& ship, const RunOptions& o, const std::string& end_name,
                         const std::string& order, std::optional<double> order_rps,
                         double speed_fraction, std::optional<double> duration) {
  py::gil_scoped_release release;
  Setup s = Prepare(ship, o);
  EngineOrder e;
  if (end_name == "dead_in_water")
    e.end = EngineOrder::End::kDeadInWater;
  else if (end_name == "speed_fraction")
    e.end = EngineOrder::End::kSpeedFraction;
  else if (end_name == "duration")
    e.end = EngineOrder::End::kDuration;
  else
    throw UsageError("unknown end of an engine order '" + end_name + "'");
  const std::optional<Telegraph> telegraph = ParseTelegraph(order);
  if (!telegraph)
    throw UsageError(
        "order must be a telegraph order (full_ahead, half_ahead, slow_ahead, "
        "dead_slow_ahead, stop, dead_slow_astern, slow_astern, half_astern, full_astern), got '" +
        order + "'");
  e.n = order_rps ? *order_rps : TelegraphRevolutions(s.context, s.file.ship, *telegraph);
  if (e.end == EngineOrder::End::kSpeedFraction) {
    if (!(speed_fraction > 0 && speed_fraction < 1))
      throw UsageError("to_fraction must be in (0, 1)");
    e.speed_fraction = speed_fraction;
  }
  if (e.end == EngineOrder::End::kDuration)
    e.duration = duration ? *duration : 100 * s.context.L / s.context.approach_speed;
  const std::string order_name =
      order_rps ? std::to_string(e.n) + " rps" : std::string(TelegraphName(*telegraph));
  char title[128];
  std::snprintf(title, sizeof title, "%s, %s (%.3g rps)",
                e.end == EngineOrder::End::kDeadInWater     ? "stopping"
                : e.end == EngineOrder::End::kSpeedFraction ? "coasting"
                                                            : "speed change",
                order_name.c_str(), e.n);
  app::Run run = MakeRun(e.end == EngineOrder::End::kDeadInWater     ? "stop"
                         : e.end == EngineOrder::End::kSpeedFraction ? "coast"
                                                                     : "speed_change",
                         title, SimulateEngineOrder(*s.model, s.approach, e, s.integration));
  if (e.end == EngineOrder::End::kDeadInWater) {
    run.stopping = AnalyzeStopping(run.history, StoppingOptions{0});
    const bool full_astern = !order_rps && *telegraph == Telegraph::kFullAstern;
    run.imo = ImoStopping(*run.stopping, s.context.L, full_astern);
    ApplyConditions(s.context.imo, run.imo);
  } else if (e.end == EngineOrder::End::kSpeedFraction) {
    run.coasting = AnalyzeCoasting(run.history, {0.5, e.speed_fraction}, {}, 0);
  } else {
    SpeedChangeOptions sc;
    sc.order_time = 0;
    run.speed_change = AnalyzeSpeedChange(run.history, sc);
  }
  if (!s.model->engine_driven()) run.notes.push_back(app::kInstantRevolutions);
  py::gil_scoped_acquire acquire;
  return Finish(s, std::move(run));
}

py::tuple CourseChangeRun(const ShipFile& ship, const RunOptions& o, double rudder_deg,
                          double change_deg, std::optional<double> counter_deg,
                          const std::string& side) {
  py::gil_scoped_release release;
  Setup s = Prepare(ship, o);
  CourseChange c;
  c.rudder = RudderOrder(rudder_deg, "rudder_deg", s.context.max_rudder);
  c.counter_rudder =
      counter_deg ? RudderOrder(*counter_deg, "counter_deg", s.context.max_rudder) : c.rudder;
  c.course_change = change_deg * kDeg;
  if (!(c.course_change > 0) || c.course_change > kPi)
    throw UsageError("change_deg must be in (0, 180] deg");
  c.side = Side(side, "side");
  char title[128];
  std::snprintf(title, sizeof title, "%g deg course change to %s with %g deg rudder",
                c.course_change / kDeg, c.side > 0 ? "starboard" : "port", c.rudder / kDeg);
  app::Run run =
      MakeRun("course_change", title, SimulateCourseChange(*s.model, s.approach, c, s.integration));
  std::vector<double> changes = {10 * kDeg};
  if (c.course_change > 10 * kDeg + 1e-9) changes.push_back(c.course_change);
  run.course_change = AnalyzeCourseChange(run.history, changes, c.course_change);
  py::gil_scoped_acquire acquire;
  return Finish(s, std::move(run));
}

// Pull-outs from steady turns both ways; the dict has the keys of `mmgkit pullout --json`
// (apps/manoeuvre_commands.cc PullOutCommand, whose JSON is built in the command itself).
py::tuple PullOutRun(const ShipFile& ship, const RunOptions& o, double rudder_deg,
                     std::optional<double> duration) {
  py::gil_scoped_release release;
  Setup s = Prepare(ship, o);
  const double L = s.context.L;
  TurningCircle turn;
  turn.rudder = RudderOrder(rudder_deg, "rudder_deg", s.context.max_rudder);
  turn.heading_change = 2 * kPi;
  turn.pull_out = true;
  turn.pull_out_duration = duration ? *duration : 40 * L / s.context.approach_speed;
  if (!(turn.pull_out_duration > 0)) throw UsageError("duration must be positive [s]");
  nlohmann::json j;
  PullOutIndices side[2];
  TimeHistory th[2];
  for (int i = 0; i < 2; ++i) {
    turn.side = i == 0 ? +1 : -1;
    th[i] = SimulateTurningCircle(*s.model, s.approach, turn, s.integration);
    side[i] = AnalyzePullOut(th[i], L);
    const char* name = i == 0 ? "starboard" : "port";
    j[name] = {{"residual_r_prime", side[i].residual_r_prime.value_or(NAN)},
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
  py::gil_scoped_acquire acquire;
  return py::make_tuple(py::cast(std::move(th[0])), py::cast(std::move(th[1])),
                        ToPython(j).cast<py::dict>());
}

}  // namespace

void RegisterManoeuvres(py::module_& m) {
  py::class_<RunOptions>(m, "RunOptions", "The conditions of a run (SI units).")
      .def(py::init([](std::optional<double> speed, std::optional<double> rps,
                       std::optional<double> depth, std::optional<double> dt,
                       std::optional<std::string> engine) {
             RunOptions o;
             o.speed = speed;
             o.rps = rps;
             o.depth = depth;
             o.dt = dt;
             o.engine = engine.value_or("");
             return o;
           }),
           py::kw_only(), py::arg("speed") = py::none(), py::arg("rps") = py::none(),
           py::arg("depth") = py::none(), py::arg("dt") = py::none(),
           py::arg("engine") = py::none());

  const auto opt = [](const char* name) { return py::arg(name) = py::none(); };
  m.def("turning", &Turning, py::arg("ship"), py::arg("options"), py::arg("rudder_deg"),
        py::arg("side"), py::arg("heading_change_deg"), opt("duration"), py::arg("pull_out"),
        opt("pull_out_duration"));
  m.def("zigzag", &ZigZagRun, py::arg("ship"), py::arg("options"), py::arg("rudder_deg"),
        opt("check_deg"), py::arg("first"), py::arg("reversals"));
  m.def("spiral", &SpiralRun, py::arg("ship"), py::arg("options"), py::arg("max_rudder_deg"),
        opt("hold"));
  m.def("reverse_spiral", &ReverseSpiralRun, py::arg("ship"), py::arg("options"),
        py::arg("max_r_prime"), py::arg("step"), opt("hold"));
  m.def("engine_order", &EngineOrderRun, py::arg("ship"), py::arg("options"), py::arg("end"),
        py::arg("order"), opt("order_rps"), py::arg("to_fraction"), opt("duration"));
  m.def("course_change", &CourseChangeRun, py::arg("ship"), py::arg("options"),
        py::arg("rudder_deg"), py::arg("change_deg"), opt("counter_deg"), py::arg("side"));
  m.def("pull_out", &PullOutRun, py::arg("ship"), py::arg("options"), py::arg("rudder_deg"),
        opt("duration"));
}

}  // namespace mmgkit::python
