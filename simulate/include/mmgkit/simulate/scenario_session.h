// A scenario run step by step, with orders given while it runs (the interactive simulator,
// `mmgkit serve`). An order given at the session's time t acts exactly as the time order
// `at: t` appended to the scenario's orders would: SimulateScenario of scenario() (with its
// duration set to time()) replays the session bit for bit: the same samples, events, autopilot
// log and water, but for what ending at time() changes in that replay:
//  - its last sample is marked as an event (the duration's end) and its end_reason says so;
//  - orders due at time() itself are not given (the duration ends the run first), so orders
//    given at time() should be followed by at least one AdvanceTo before the log is taken;
//  - a session that ended by itself (grounding, bank contact, an end order, a conditional end)
//    is replayed with the duration it had, not time(): a duration at an event's time would
//    plan the last step to end there and locate the event anew.
#pragma once

#include <memory>
#include <string>

#include "mmgkit/simulate/model.h"
#include "mmgkit/simulate/scenario.h"
#include "mmgkit/simulate/simulation.h"

namespace mmgkit {

class ScenarioSession {
 public:
  // As SimulateScenario (simulation.h); `model` must outlive the session. The scenario's
  // duration bounds the session (a live session sets it long).
  ScenarioSession(const MmgModel<double>& model, Scenario scenario, double initial_n,
                  double rated_n);
  ~ScenarioSession();
  ScenarioSession(const ScenarioSession&) = delete;
  ScenarioSession& operator=(const ScenarioSession&) = delete;

  // Integrates until the time reaches `t_until` (the first step end at or after it) or the run
  // ends (grounding, bank contact, an end order, the duration). Returns false once ended.
  // Divergence throws SimulationError and ends the session. The session stops only where an
  // order may act as a time order of a replay: at a recorded sample (not at an engine
  // sub-step's end) and past the step end an event cut short would have had, so time() may
  // pass `t_until` by up to about one step.
  bool AdvanceTo(double t_until);

  // Gives `order` at time(): its trigger becomes `at: time()` and it is appended to
  // scenario().orders; the sample at time() is re-recorded with the controls it sets and
  // marked as an event, as the replay records it. Before the first AdvanceTo it is an order of
  // time 0. Throws std::invalid_argument (and changes nothing) for a thruster or external
  // force the ship or environment does not have, track keeping without two waypoints, a
  // telegraph order without rated revolutions, or once the session has ended.
  void Give(ScenarioOrder order);

  double time() const;
  bool ended() const;
  const Scenario& scenario() const;  // with the orders given so far
  // The controls in force over the last step (thrust levels, external forces as they move
  // towards their orders, the rudder and revolutions ordered).
  const Controls& controls() const;
  // History, events, end reason and the water at each sample, so far.
  const ScenarioRun& run() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mmgkit
