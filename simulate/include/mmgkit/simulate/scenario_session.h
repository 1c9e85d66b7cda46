// A scenario run step by step, with orders given while it runs (the interactive simulator,
// `mmgkit serve`). An order given at the session's time t acts exactly as the time order
// `at: t` appended to the scenario's orders would: SimulateScenario of scenario() (with its
// duration set to time()) replays the session bit for bit.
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
  // Divergence throws SimulationError and ends the session.
  bool AdvanceTo(double t_until);

  // Gives `order` at time(): its trigger becomes `at: time()` and it is appended to
  // scenario().orders. Throws std::invalid_argument (and changes nothing) for a thruster or
  // external force the ship or environment does not have, or once the session has ended.
  void Give(ScenarioOrder order);

  double time() const;
  bool ended() const;
  const Scenario& scenario() const;  // with the orders given so far
  // History, events, end reason and the water at each sample, so far.
  const ScenarioRun& run() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mmgkit
