// The interactive simulator's web server (`mmgkit serve`, docs/serve.md): one scenario session
// advanced in time by a clock thread, the page and a JSON API over cpp-httplib (apps/ internal).
#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli.h"
#include "scenario_command.h"

namespace httplib {
class Server;
}

namespace mmgkit {
class ScenarioSession;
}

namespace mmgkit::app::cli {

// The command line of `mmgkit serve`.
struct ServeConfig {
  std::string scenario_path;  // resolved (a bundled name turned into its file)
  po::variables_map vm;       // the estimation options
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port
  double speed_up = 1;
  bool paused = false;
};
// Parses `mmgkit serve` arguments; none when --help was asked for (the help printed).
std::optional<ServeConfig> ParseServeArgs(const std::vector<std::string>& args);

// The scenario text as the live log writes it: the file's own lines, with the ship's path made
// absolute, the live orders appended to `orders` and, for the log, `duration` replaced.
class ScenarioLogText {
 public:
  // `text`: the scenario file's text; `ship_path`: the ship file to name in it. Throws
  // UsageError for a file whose top level is not a block mapping (one key per line).
  ScenarioLogText(const std::string& text, const std::string& ship_path);
  // The whole text with `items` (order items as OrderYaml gives them) at the end of the orders;
  // `duration` [s] replaces the file's duration where given.
  std::string Compose(const std::vector<std::string>& items,
                      const std::optional<double>& duration) const;

 private:
  std::vector<std::string> lines_;  // each with its '\n'
  std::size_t ship_begin_ = 0, ship_end_ = 0, duration_begin_ = 0, duration_end_ = 0;
  std::size_t orders_at_ = 0;  // the line before which live orders go
  std::string orders_head_;    // "orders:\n" (and the file's own orders) where it has none
  std::size_t orders_begin_ = 0, orders_end_ = 0;  // replaced by orders_head_ where it is set
  std::string indent_;                             // of the orders' "- "
  std::string ship_line_;
};

class SimulatorServer {
 public:
  // Sets up the scenario (SetUpScenario) and its session. With `clock` false no thread advances
  // the session: tests do it with Advance.
  explicit SimulatorServer(const ServeConfig& config, bool clock = true);
  ~SimulatorServer();
  SimulatorServer(const SimulatorServer&) = delete;
  SimulatorServer& operator=(const SimulatorServer&) = delete;

  // Binds, then serves on threads of its own; returns the port. UsageError if it cannot bind.
  int Start();
  // Stops serving and the clock (idempotent).
  void Stop();

  // Test hook: advances the session to `t_until` [s] now (as the clock would, paused or not).
  void Advance(double t_until);
  const ScenarioSetup& setup() const { return setup_; }

 private:
  struct Reply {
    int status = 200;
    std::string body, content_type = "application/json";
  };
  void Route();
  void ClockLoop();
  void AdvanceLocked(double t_until);  // mutex_ held
  std::string StatusLocked() const;
  Reply State(const std::string& since) const;
  Reply Order(const std::string& body);
  Reply Control(const std::string& body);
  // The order log (docs/serve.md); none before the session has run (a duration is > 0).
  std::optional<std::string> Log();
  // An order given at the present time acts from the next step on: a replay whose duration
  // ends at that time would not give it (scenario_session.h). Before the history or the log is
  // taken, the session runs on to its next sample then, paused or not.
  void SettleLocked();
  std::string ScenarioJson() const;

  ServeConfig config_;
  ScenarioSetup setup_;
  std::string scenario_text_;  // as read, ship path made absolute
  std::unique_ptr<ScenarioLogText> log_text_;
  std::string scenario_json_;
  std::unique_ptr<httplib::Server> server_;
  std::thread listen_thread_, clock_thread_;
  bool clock_ = true;

  mutable std::mutex mutex_;  // guards everything below and the session
  std::condition_variable wake_;
  std::unique_ptr<ScenarioSession> session_;
  std::vector<std::string> items_;  // the live orders' YAML items
  std::vector<double> item_times_;
  bool running_ = true, stopping_ = false;
  double speed_up_ = 1;
  double clock_target_ = 0;   // simulated time the clock has reached [s]
  double live_duration_ = 0;  // the session's duration [s]
  std::string failure_;       // why the session stopped where it diverged
};

}  // namespace mmgkit::app::cli
