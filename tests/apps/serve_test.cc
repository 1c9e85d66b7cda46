// mmgkit serve (apps/serve_server.h): the server in process on a free port, its clock off (the
// tests advance the session themselves, so no value depends on the wall clock), spoken to by
// httplib::Client as the page does (docs/serve.md, /tmp/api.md's contract).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli.h"
#include "mmgkit/database/scenario_file.h"
#include "scenario_command.h"
#include "serve_server.h"
// Last: with its Debian build's definitions it includes <resolv.h>, whose macro _res would
// rename a parameter of Eigen's headers.
#include <httplib.h>

namespace mmgkit::app::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kData = MMGKIT_DATA_DIR;

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mmgkit_serve_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A server on a free port of 127.0.0.1, paused, no clock thread, and a client for it.
struct Served {
  explicit Served(const std::string& scenario)
      : server(*ParseServeArgs({scenario, "--port", "0", "--paused"}), /*clock=*/false),
        port(server.Start()),
        client("127.0.0.1", port) {}
  json Get(const std::string& path, int expect = 200) {
    const auto r = client.Get(path.c_str());
    EXPECT_TRUE(r) << path;
    if (!r) return json();
    EXPECT_EQ(r->status, expect) << path << ": " << r->body;
    return json::parse(r->body);
  }
  // The reply to a POST of `body` (its status in `status`).
  json Post(const std::string& path, const std::string& body, int* status) {
    const auto r = client.Post(path.c_str(), body, "application/json");
    EXPECT_TRUE(r) << path;
    if (!r) return json();
    *status = r->status;
    return json::parse(r->body);
  }
  json Order(const std::string& body) {
    int status = 0;
    const json j = Post("/api/order", body, &status);
    EXPECT_EQ(status, 200) << body << " -> " << j.dump();
    return j;
  }
  // The error message of a refused order.
  std::string Refused(const std::string& path, const std::string& body) {
    int status = 0;
    const json j = Post(path, body, &status);
    EXPECT_EQ(status, 400) << body << " -> " << j.dump();
    return j.value("error", std::string("(no error field)"));
  }
  std::string Text(const std::string& path) {
    const auto r = client.Get(path.c_str());
    EXPECT_TRUE(r && r->status == 200) << path;
    return r ? r->body : std::string();
  }
  SimulatorServer server;
  int port;
  httplib::Client client;
};

const std::string kBerthing = kData + "/scenarios/berthing.yaml";

TEST(Serve, PageAndAssetsEmbeddedWithTheirContentTypes) {
  Served s(kBerthing);
  // The bytes of apps/serve/ at build time (the source tree here).
  const fs::path page = fs::path(kData) / ".." / "apps" / "serve";
  const std::pair<const char*, const char*> files[] = {
      {"index.html", "text/html"}, {"app.js", "text/javascript"}, {"style.css", "text/css"}};
  for (const auto& [name, type] : files) {
    const auto r = s.client.Get(("/" + std::string(name)).c_str());
    ASSERT_TRUE(r) << name;
    EXPECT_EQ(r->status, 200) << name;
    EXPECT_EQ(r->get_header_value("Content-Type").rfind(type, 0), 0u) << name;
    EXPECT_EQ(r->body, ReadFile(page / name)) << name;
  }
  const auto root = s.client.Get("/");
  ASSERT_TRUE(root);
  EXPECT_EQ(root->body, ReadFile(page / "index.html"));
  const auto missing = s.client.Get("/no_such_file.js");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
}

TEST(Serve, APortInUseIsAClearError) {
  Served s(kBerthing);
  ServeConfig c = *ParseServeArgs({kBerthing, "--paused"});
  c.port = s.port;
  SimulatorServer second(c, false);
  try {
    second.Start();
    ADD_FAILURE() << "a second server on port " << s.port;
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  "serve: cannot listen on 127.0.0.1:" + std::to_string(s.port) + " (in use", 0),
              0u)
        << e.what();
  }
  EXPECT_THROW(ParseServeArgs({kBerthing, "--speed-up", "60"}), UsageError);
  EXPECT_THROW(ParseServeArgs({kBerthing, "--port", "70000"}), UsageError);
}

TEST(Serve, ScenarioFactsOfBerthing) {
  Served s(kBerthing);
  const json j = s.Get("/api/scenario");
  EXPECT_EQ(j["name"], "Berthing approach, S-175 with thrusters and a tug");
  // s175.yaml: L_pp 175 m, B 25.4 m, d 8.5 m, rudder_max 35 deg; no engine or service
  // revolutions, hence no telegraph.
  EXPECT_EQ(j["ship"]["L"], 175.0);
  EXPECT_EQ(j["ship"]["d"], 8.5);
  EXPECT_NEAR(j["ship"]["rudder_max_deg"].get<double>(), 35, 1e-12);
  EXPECT_TRUE(j["ship"]["rated_rpm"].is_null());
  EXPECT_TRUE(j["telegraph"].empty());
  // The outline's bow at L/2 on the centreline (report.cc's ShipOutline shape).
  EXPECT_EQ(j["ship"]["outline"][0], json({87.5, 0.0}));
  // The thrusters of s175.yaml, their bollard thrust as the ship file reader gave it.
  const Ship<double>& ship = s.server.setup().ship.ship;
  ASSERT_EQ(j["thrusters"].size(), 2u);
  EXPECT_EQ(j["thrusters"][0]["name"], "bow");
  EXPECT_EQ(j["thrusters"][1]["name"], "stern");
  EXPECT_EQ(j["thrusters"][0]["max_thrust_kN"].get<double>(),
            ship.thrusters[0].bollard_thrust / 1e3);
  // berthing.yaml: the tug's bollard pull 40 t; the quay from (-300, 150) to (1500, 150) m.
  ASSERT_EQ(j["tugs"].size(), 1u);
  EXPECT_EQ(j["tugs"][0]["name"], "aft tug");
  EXPECT_NEAR(j["tugs"][0]["bollard_pull_t"].get<double>(), 40, 1e-12);
  ASSERT_EQ(j["banks"].size(), 1u);
  EXPECT_EQ(j["banks"][0]["name"], "quay");
  EXPECT_EQ(j["banks"][0]["points"], json({{-300.0, 150.0}, {1500.0, 150.0}}));
  EXPECT_EQ(j["depth"]["uniform_m"], 14.0);
  // The draught contour crosses the grid's rows x = 300 .. 600 m, where the depth goes from 8 m
  // at y = -300 m to 11 m at y = -200 m: at y = -300 + 100 (8.5 - 8) / (11 - 8) m.
  ASSERT_EQ(j["depth"]["contours"].size(), 2u);
  const json& c = j["depth"]["contours"][0];
  EXPECT_EQ(c["level_m"], 8.5);
  bool found = false;
  for (const json& seg : c["segments"])
    for (const json& p : seg)
      if (p[0] == 400.0 && std::abs(p[1].get<double>() - (-300 + 100 * 0.5 / 3)) < 1e-9)
        found = true;
  EXPECT_TRUE(found) << c.dump();
  EXPECT_EQ(j["dt_s"], 0.5);  // berthing.yaml's time_step
  EXPECT_EQ(j["speed_up_max"], 50.0);
}

TEST(Serve, StateSinceAnIndex) {
  Served s(kBerthing);
  s.server.Advance(10);
  const json all = s.Get("/api/state?since=0");
  EXPECT_EQ(all["status"], "paused");
  EXPECT_TRUE(all["end_reason"].is_null());
  // time_step 0.5 s: samples at 0, 0.5, ... 10 s.
  ASSERT_EQ(all["samples_total"], 21u);
  ASSERT_EQ(all["samples"].size(), 21u);
  EXPECT_EQ(all["t"], 10.0);
  const json& first = all["samples"][0];
  // berthing.yaml's initial state: 4 kn heading north; 14 m deep, the draught 8.5 m.
  EXPECT_NEAR(first["speed_kn"].get<double>(), 4, 1e-12);
  EXPECT_EQ(first["heading_deg"], 0.0);
  EXPECT_GT(first["under_keel_m"].get<double>(), 0);
  EXPECT_LT(first["under_keel_m"].get<double>(), 14 - 8.5);
  for (const char* key : {"i", "t", "x", "y", "u", "v", "rot_deg_min", "rudder_deg",
                          "rudder_order_deg", "rpm", "roll_deg", "bank_clearance_m"})
    EXPECT_TRUE(first.contains(key)) << key;
  // The autopilot order at 0 s of the file.
  EXPECT_EQ(all["autopilot_deg"], 0.0);
  ASSERT_FALSE(all["events"].empty());
  const json tail = s.Get("/api/state?since=15");
  ASSERT_EQ(tail["samples"].size(), 6u);
  EXPECT_EQ(tail["samples"][0]["i"], 15u);
  EXPECT_EQ(tail["samples"][0], all["samples"][15]);
  EXPECT_TRUE(s.Get("/api/state?since=99")["samples"].empty());
  EXPECT_TRUE(s.Get("/api/state?since=-1", 400).contains("error"));
  EXPECT_TRUE(s.Get("/api/state?since=x", 400).contains("error"));
}

TEST(Serve, OrdersAcceptedAndRefusedWithTheirMessages) {
  Served s(kBerthing);
  s.server.Advance(30);
  const json ok = s.Order(R"({"rudder_deg": 10})");
  EXPECT_EQ(ok["ok"], true);
  EXPECT_EQ(ok["t"], 30.0);
  EXPECT_EQ(ok["yaml"], "- at: {value: 30, unit: s}\n  rudder: {value: 10, unit: deg}\n");
  // The rudder's limit, 35 deg in s175.yaml; the limit itself is accepted.
  EXPECT_EQ(s.Order(R"({"rudder_deg": -35})")["ok"], true);
  EXPECT_EQ(s.Refused("/api/order", R"({"rudder_deg": 35.5})"),
            "rudder 35.5 deg is beyond the rudder's limit of 35 deg either side");
  EXPECT_EQ(s.Refused("/api/order", R"({"thruster": "bridge", "thrust_percent": 50})"),
            "unknown thruster 'bridge'; the ship's thrusters are 'bow', 'stern'");
  EXPECT_EQ(s.Refused("/api/order", R"({"thruster": "bow", "thrust_percent": 101})"),
            "thrust_percent must be -100 (full to port) to 100 (full to starboard)");
  EXPECT_EQ(s.Refused("/api/order", R"({"tug": "aft tug", "force_t": 41, "direction_deg": 90})"),
            "41 t is above the bollard pull of 'aft tug', 40 t");
  EXPECT_EQ(s.Refused("/api/order", R"({"tug": "bow tug", "force_t": 1, "direction_deg": 90})"),
            "unknown tug 'bow tug'; the tugs are 'aft tug'");
  EXPECT_EQ(s.Refused("/api/order",
                      R"({"tug": "aft tug", "force_t": 1, "direction_deg": 90, "axes": "up"})")
                .rfind("axes must be \"ship\"", 0),
            0u);
  EXPECT_EQ(s.Refused("/api/order", R"({"rudder_deg": 5)").rfind("malformed JSON: ", 0), 0u);
  EXPECT_EQ(s.Refused("/api/order", R"({"rudder_deg": NaN})").rfind("malformed JSON: ", 0), 0u);
  EXPECT_EQ(s.Refused("/api/order", R"({"rudder_deg": 1e999})").rfind("malformed JSON: ", 0), 0u);
  EXPECT_EQ(s.Refused("/api/order", R"({"rudder_deg": "10"})"),
            "'rudder_deg' must be a number, got string \"10\"");
  EXPECT_EQ(s.Refused("/api/order", R"({"rudder_deg": 5, "port": true})"),
            "unknown field 'port' in a rudder order; expected: rudder_deg");
  EXPECT_EQ(s.Refused("/api/order", R"({"rudder_deg": 5, "rpm": 10})"),
            "one order at a time: got 'rudder_deg' and 'rpm'");
  EXPECT_EQ(s.Refused("/api/order", "[1, 2]"),
            "expected a JSON object such as {\"rudder_deg\": 10}, got array");
  EXPECT_EQ(s.Refused("/api/order", R"({"telegraph": "half_astern"})")
                .rfind("this ship has no rated revolutions", 0),
            0u);
  EXPECT_EQ(s.Refused("/api/order", R"({"autopilot": "on"})"),
            "autopilot must be \"off\" (or give autopilot_deg, a heading), got 'on'");
  EXPECT_EQ(s.Refused("/api/order", R"({"autopilot_deg": 1e300})"),
            "autopilot_deg must be a heading of -360 to 360 deg");
  // Refused orders leave no trace: two given.
  EXPECT_EQ(s.Get("/api/state?since=0")["orders"].size(), 2u);
}

TEST(Serve, ControlRunPauseAndSpeedUpLimits) {
  Served s(kBerthing);
  int status = 0;
  json j = s.Post("/api/control", R"({"run": true, "speed_up": 50})", &status);
  EXPECT_EQ(status, 200);
  EXPECT_EQ(j["status"], "running");
  EXPECT_EQ(j["speed_up"], 50.0);
  j = s.Post("/api/control", R"({"run": false})", &status);
  EXPECT_EQ(j["status"], "paused");
  EXPECT_EQ(s.Post("/api/control", R"({"speed_up": 1})", &status)["speed_up"], 1.0);
  EXPECT_EQ(s.Refused("/api/control", R"({"speed_up": 0.5})"), "speed_up must be 1 to 50");
  EXPECT_EQ(s.Refused("/api/control", R"({"speed_up": 51})"), "speed_up must be 1 to 50");
  EXPECT_EQ(s.Refused("/api/control", R"({"run": "yes"})"),
            "'run' must be true or false, got \"yes\"");
  EXPECT_EQ(s.Refused("/api/control", "{}"),
            "expected 'run' (true or false) and/or 'speed_up' (1 to 50)");
  EXPECT_EQ(s.Refused("/api/control", R"({"pause": true})"),
            "unknown field 'pause' in a control; expected: run, speed_up");
  EXPECT_EQ(s.Get("/api/state?since=0")["speed_up"], 1.0);
}

// The text of the scenario file `path` with its ship path made absolute (to write it elsewhere).
std::string WithAbsoluteShip(const std::string& path, const std::string& ship) {
  std::string t = ReadFile(path);
  const std::string from = "ship: " + ship + "\n";
  const std::size_t k = t.find(from);
  EXPECT_NE(k, std::string::npos);
  t.replace(k, from.size(),
            "ship: " + (fs::path(path).parent_path() / ship).lexically_normal().string() + "\n");
  return t;
}

// Gives the orders, each after advancing to its time; then the log replayed by `mmgkit run
// --exact` must give /api/history.csv byte for byte: the same doubles (shortest round-trip text).
// `duration`: the log's.
void ExpectReplayEqualsLive(Served& s, const std::vector<std::pair<double, std::string>>& orders,
                            double end, double duration, const fs::path& dir,
                            std::size_t* samples) {
  for (const auto& [t, body] : orders) {
    s.server.Advance(t);
    s.Order(body);
  }
  s.server.Advance(end);
  const std::string live = s.Text("/api/history.csv");
  const std::string log = s.Text("/api/log.yaml");
  const auto r = s.client.Get("/api/log.yaml");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->get_header_value("Content-Disposition").rfind("attachment", 0), 0u);
  const fs::path log_path = dir / "log.yaml", csv = dir / "replay.csv";
  std::ofstream(log_path) << log;
  {
    Capture capture;  // nothing printed
    ScenarioCommand({log_path.string(), "--exact", "--csv", csv.string()});
  }
  const std::string replay = ReadFile(csv);
  *samples = static_cast<std::size_t>(std::count(live.begin(), live.end(), '\n')) - 1;
  EXPECT_EQ(replay, live) << log;
  // The orders given are in the log as time orders, read back exactly.
  const ScenarioFile sf = ParseScenarioFile(log, log_path.string());
  ASSERT_GE(sf.scenario.orders.size(), orders.size());
  for (std::size_t k = 0; k < orders.size(); ++k) {
    const ScenarioOrder& o = sf.scenario.orders[sf.scenario.orders.size() - orders.size() + k];
    EXPECT_EQ(o.when.kind, OrderTrigger::Kind::kTime);
    EXPECT_EQ(o.when.time, orders[k].first);
  }
  EXPECT_EQ(sf.scenario.duration, duration);
}

TEST(Serve, AnEndedRunTakesNoOrdersAndReplaysWithItsDuration) {
  const fs::path dir = TempDir("ended");
  const std::string path = (dir / "berthing_end.yaml").string();
  // berthing.yaml with an end order at 20 s (its orders are the file's last section).
  std::ofstream(path) << WithAbsoluteShip(kBerthing, "../ships/s175.yaml")
                      << "  - at: {value: 20, unit: s}\n    end: true\n";
  Served s(path);
  std::size_t samples = 0;
  // The log of a run that ended by itself keeps the session's duration, 24 h (scenario_session.h:
  // a duration at the end's time would locate the end anew).
  ExpectReplayEqualsLive(s, {{5, R"({"rudder_deg": 5})"}}, 30, 24 * 3600, dir, &samples);
  // 0 to 20 s every 0.5 s, and the sample where the rudder reaches its order (located inside
  // the step, at 5.91 s: 5 deg at the S-175's rudder rate from 0.43 deg at 5 s).
  EXPECT_EQ(samples, 42u);
  const json st = s.Get("/api/state?since=0");
  EXPECT_EQ(st["status"], "ended");
  EXPECT_EQ(st["t"], 20.0);
  EXPECT_EQ(st["end_reason"].get<std::string>().rfind("end order", 0), 0u) << st["end_reason"];
  EXPECT_EQ(
      s.Refused("/api/order", R"({"rudder_deg": 5})").rfind("the run has ended (end order", 0), 0u);
  EXPECT_EQ(s.Refused("/api/control", R"({"run": true})"), "the run has ended: it cannot run on");
}

TEST(Serve, AnOrderAtThePresentTimeActsBeforeTheLogIsTaken) {
  Served s(kBerthing);
  std::size_t samples = 0;
  // Paused at 40 s, the rudder ordered, the log taken at once: the session runs on one step
  // (0.5 s) first, or the replay, ending at 40 s, would not give the order.
  ExpectReplayEqualsLive(s, {{40, R"({"rudder_deg": 15})"}}, 40, 40.5, TempDir("present"),
                         &samples);
  EXPECT_EQ(s.Get("/api/state?since=0")["t"], 40.5);
  // Nothing due at the present time: no further step.
  EXPECT_EQ(s.Text("/api/log.yaml"), s.Text("/api/log.yaml"));
  EXPECT_EQ(s.Get("/api/state?since=0")["t"], 40.5);
}

TEST(Serve, LiveOrdersOfBerthingReplayBitForBit) {
  Served s(kBerthing);
  std::size_t samples = 0;
  // Times on the 0.5 s step of berthing.yaml (so each order's time is the session's).
  ExpectReplayEqualsLive(
      s,
      {{20, R"({"rudder_deg": -7.25})"},
       {35.5, R"({"autopilot_deg": 2.5})"},
       {50, R"({"rpm": -12.3})"},
       {80, R"({"thruster": "bow", "thrust_percent": 62.5})"},
       {80.5, R"({"thruster": "stern", "thrust_percent": -40})"},
       {95, R"({"tug": "aft tug", "force_t": 7.7, "direction_deg": 95})"},
       {110, R"({"autopilot": "off"})"},
       {111, R"({"tug": "aft tug", "force_t": 3, "direction_deg": 80, "axes": "earth"})"}},
      150, 150, TempDir("berthing"), &samples);
  // Every step end from 0 to 150 s at 0.5 s, and the samples where the file's conditional
  // orders were located inside a step (its `near` trigger at x = 250 - 30 m).
  EXPECT_GT(samples, 301u);
}

TEST(Serve, TelegraphAndTugOrdersOfAFileWithoutOrdersReplayBitForBit) {
  const fs::path dir = TempDir("telegraph");
  const std::string path = (dir / "model.yaml").string();
  // The Esso Osaka model (esso_osaka.yaml has service revolutions: the telegraph works) with a
  // tug of the scenario's own, in a file with no orders at all.
  std::ofstream(path) << "format: mmgkit-scenario/1\nname: telegraph test\nship: " << kData
                      << "/ships/esso_osaka.yaml\nduration: {value: 100, unit: s}\n"
                         "environment:\n  tugs:\n    - name: stern tug\n"
                         "      x: {value: -1.4, unit: m}\n"
                         "      bollard_pull: {value: 20, unit: N}\n"
                         "      time_to_full: {value: 2, unit: s}\n"
                         "initial:\n  speed: {value: 0.5, unit: m/s}\n";
  Served s(path);
  const json sc = s.Get("/api/scenario");
  ASSERT_EQ(sc["telegraph"].size(), 9u);
  EXPECT_EQ(sc["telegraph"][7], "half_astern");
  const double dt = sc["dt_s"].get<double>();
  std::size_t samples = 0;
  ExpectReplayEqualsLive(s,
                         {{0, R"({"telegraph": "half_ahead"})"},
                          {10 * dt, R"({"rudder_deg": 20})"},
                          {20 * dt, R"({"autopilot_deg": 30})"},
                          {30 * dt, R"({"tug": "stern tug", "force_t": 0.0015,
                                         "direction_deg": -90})"},
                          {40 * dt, R"({"telegraph": "half_astern"})"}},
                         60 * dt, 60 * dt, dir, &samples);
  EXPECT_EQ(samples, 61u);
  EXPECT_EQ(s.Refused("/api/order", R"({"telegraph": "full_speed"})")
                .rfind("unknown telegraph order 'full_speed'; expected one of: 'full_ahead'", 0),
            0u);
}

// The log's text for a file whose orders are a flow list: rewritten as a block list, the file's
// orders first.
TEST(Serve, LogTextOfFlowStyleOrders) {
  const std::string text =
      "format: mmgkit-scenario/1\nname: n\nship: s.yaml\n"
      "orders: [{at: {value: 1, unit: s}, rudder: {value: 5, unit: deg}}]\n"
      "duration: {value: 10, unit: s}\n";
  const ScenarioLogText log(text, "/abs/s.yaml");
  const std::string out =
      log.Compose({"- at: {value: 2.5, unit: s}\n  rudder: {value: -5, unit: deg}\n"}, 2.5);
  const ScenarioFile sf = ParseScenarioFile(out, "/somewhere/log.yaml");
  EXPECT_EQ(sf.scenario.ship, "/abs/s.yaml");
  EXPECT_EQ(sf.scenario.duration, 2.5);
  ASSERT_EQ(sf.scenario.orders.size(), 2u) << out;
  EXPECT_EQ(sf.scenario.orders[0].when.time, 1);
  EXPECT_EQ(sf.scenario.orders[1].when.time, 2.5);
  EXPECT_EQ(sf.scenario.orders[1].value, -5 * kDeg);
}

// The columns of a CSV line (no quoting: mmgkit's CSV has none).
std::vector<std::string> CsvFields(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream in(line);
  std::string x;
  while (std::getline(in, x, ',')) f.push_back(x);
  if (!line.empty() && line.back() == ',') f.push_back("");
  return f;
}

// berthing.yaml written to `dir` with its ship path absolute and `tail` appended.
std::string BerthingWith(const fs::path& dir, const std::string& tail) {
  const std::string path = (dir / "berthing.yaml").string();
  std::ofstream(path) << WithAbsoluteShip(kBerthing, "../ships/s175.yaml") << tail;
  return path;
}

// Review item 1, repro A: a document end marker after the orders. Live orders were appended
// after it, where the reader does not look: the session got the file's last order instead.
TEST(Serve, ADocumentEndAfterTheOrdersKeepsTheLiveOrders) {
  const fs::path dir = TempDir("docend");
  Served s(BerthingWith(dir, "...\n# after the end\n"));
  std::size_t samples = 0;
  ExpectReplayEqualsLive(s, {{20, R"({"rudder_deg": 15})"}}, 40, 40, dir, &samples);
  // The rudder order in force: the live order's 15 deg, not the file's last (a tug order).
  const json st = s.Get("/api/state?since=0");
  // 15 deg to radians and back: within a few ulps of 15.
  EXPECT_NEAR(st["samples"].back()["rudder_order_deg"].get<double>(), 15, 1e-12);
  EXPECT_EQ(s.Text("/api/log.yaml").find("\n...\n"), std::string::npos);
}

// Repro B: a file with no orders and a document end: the server died on the first order
// (orders.back() of no orders).
TEST(Serve, ADocumentEndInAFileWithoutOrders) {
  const fs::path dir = TempDir("docend_no_orders");
  const std::string path = (dir / "model.yaml").string();
  std::ofstream(path) << "---\nformat: mmgkit-scenario/1\nname: no orders\nship: " << kData
                      << "/ships/esso_osaka.yaml\nduration: {value: 100, unit: s}\n"
                         "initial:\n  speed: {value: 0.5, unit: m/s}\n...\n";
  Served s(path);
  const double dt = s.Get("/api/scenario")["dt_s"].get<double>();
  std::size_t samples = 0;
  ExpectReplayEqualsLive(s, {{10 * dt, R"({"rudder_deg": 15})"}}, 20 * dt, 20 * dt, dir, &samples);
  EXPECT_NEAR(s.Get("/api/state?since=0")["samples"].back()["rudder_order_deg"].get<double>(), 15,
              1e-12);  // 15 deg to radians and back
}

// A second document is refused at start-up, naming its line.
TEST(Serve, ASecondYamlDocumentIsRefused) {
  const fs::path dir = TempDir("two_docs");
  const std::string path = BerthingWith(dir, "---\nname: another\n");
  try {
    SimulatorServer server(*ParseServeArgs({path, "--port", "0", "--paused"}), false);
    ADD_FAILURE() << "accepted";
  } catch (const UsageError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'---' starts another YAML document"), std::string::npos) << m;
    // The marker's line: berthing.yaml's lines and one.
    const std::string original = ReadFile(kBerthing);
    const std::size_t lines = std::count(original.begin(), original.end(), '\n');
    EXPECT_NE(m.find("line " + std::to_string(lines + 1) + ":"), std::string::npos) << m;
    EXPECT_NE(m.find(path), std::string::npos) << m;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a UsageError: " << e.what();
  }
}

// Review item 2: paused exactly at the time of the file's own time orders (none given live),
// the replay ending there would not give them: the log is taken a step later.
TEST(Serve, PausedAtTheFilesOwnTimeOrdersTheReplayGivesThem) {
  const fs::path dir = TempDir("own_time_orders");
  const std::string path = BerthingWith(dir,
                                        "  - at: {value: 10, unit: s}\n"
                                        "    rudder: {value: 20, unit: deg}\n"
                                        "  - at: {value: 10, unit: s}\n"
                                        "    revolutions: {value: 20, unit: rpm}\n");
  Served s(path);
  std::size_t samples = 0;
  // 10 s is on the 0.5 s step: the session rests there; the log ends one step later.
  ExpectReplayEqualsLive(s, {}, 10, 10.5, dir, &samples);
  // Line 22 of the CSV (the header, then 0 to 10 s every 0.5 s): the file's rudder order of
  // 20 deg in force (the replay without the step gave the autopilot's 0.85 deg).
  std::stringstream csv(s.Text("/api/history.csv"));
  std::string line;
  for (int k = 0; k < 22; ++k) std::getline(csv, line);
  const std::vector<std::string> f = CsvFields(line);
  ASSERT_GE(f.size(), 10u) << line;
  EXPECT_EQ(f[0], "10");
  EXPECT_EQ(f[8], "20");  // rudder_command_deg
  EXPECT_EQ(f[9], "20");  // n_rpm
}

// Review item 3: an anchor on `duration` (or `ship`), which the log rewrites, is refused at
// start-up: its aliases would be left undefined in the log.
TEST(Serve, AnAnchorOnTheDurationIsRefused) {
  const fs::path dir = TempDir("anchor");
  std::string text = WithAbsoluteShip(kBerthing, "../ships/s175.yaml");
  const std::string from = "duration: {value: 1500, unit: s}";
  text.replace(text.find(from), from.size(), "duration: &end {value: 1500, unit: s}");
  const std::string path = (dir / "anchored.yaml").string();
  std::ofstream(path) << text << "  - at: *end\n    rudder: {value: 5, unit: deg}\n";
  try {
    SimulatorServer server(*ParseServeArgs({path, "--port", "0", "--paused"}), false);
    ADD_FAILURE() << "accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("an anchor ('&') in 'duration'"), std::string::npos)
        << e.what();
  }
}

// Review item 4: a chunked body (which httplib's payload limit does not bound) and one over
// 64 kB are refused before they are read.
TEST(Serve, ChunkedAndLargeBodiesAreRefused) {
  Served s(kBerthing);
  const auto chunked = s.client.Post(
      "/api/order",
      [](std::size_t, httplib::DataSink& sink) {
        const std::string part = R"({"rudder_deg": 5})";
        sink.write(part.data(), part.size());
        sink.done();
        return true;
      },
      "application/json");
  ASSERT_TRUE(chunked);
  EXPECT_EQ(chunked->status, 411);
  EXPECT_NE(json::parse(chunked->body)["error"].get<std::string>().find("chunked"),
            std::string::npos);
  httplib::Client c2("127.0.0.1", s.port);
  const auto large = c2.Post("/api/order", std::string(70000, ' '), "application/json");
  ASSERT_TRUE(large);
  EXPECT_EQ(large->status, 413);
  EXPECT_EQ(json::parse(large->body)["error"],
            "the request body of 70000 bytes is over the 65536 bytes allowed");
  // Neither was taken as an order; an ordinary one still is.
  httplib::Client c3("127.0.0.1", s.port);
  const auto ok = c3.Post("/api/order", R"({"rudder_deg": 5})", "application/json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200) << ok->body;
  EXPECT_EQ(s.Get("/api/state?since=0")["orders"].size(), 1u);
}

// Review item 9: values far out of range are refused with the range, not an empty message.
TEST(Serve, HugeValuesAreRefusedWithTheirRange) {
  Served s(kBerthing);
  // The S-175's rudder limit (s175.yaml, 35 deg) and rated revolutions; the tug's 40 t.
  EXPECT_EQ(s.Refused("/api/order", R"({"rudder_deg": 1e301})"),
            "rudder 1e+301 deg is beyond the rudder's limit of 35 deg either side");
  EXPECT_EQ(
      s.Refused("/api/order", R"({"rpm": 1e308})").rfind("revolutions 1e+308 rpm are beyond ", 0),
      0u);
  EXPECT_EQ(s.Refused("/api/order", R"({"tug": "aft tug", "force_t": 1e301, "direction_deg": 0})"),
            "1e+301 t is above the bollard pull of 'aft tug', 40 t");
  EXPECT_EQ(s.Refused("/api/order", R"({"tug": "aft tug", "force_t": -1, "direction_deg": 0})"),
            "force_t must be 0 to the bollard pull of 'aft tug', 40 t");
}

// The state's thrusters and tugs: the levels in force, the file's orders' as well as the
// page's, moving towards their orders at the device's rate.
TEST(Serve, StateHasTheThrustersAndTugsInForce) {
  Served s(kBerthing);
  json st = s.Get("/api/state?since=0");
  ASSERT_EQ(st["thrusters"].size(), 2u);
  EXPECT_EQ(st["thrusters"][0]["thrust_percent"], 0.0);
  ASSERT_EQ(st["tugs"].size(), 1u);
  EXPECT_EQ(st["tugs"][0]["name"], "aft tug");
  EXPECT_EQ(st["tugs"][0]["force_t"], 0.0);
  s.server.Advance(10);
  s.Order(R"({"tug": "aft tug", "force_t": 8, "direction_deg": 90})");
  s.Order(R"({"thruster": "bow", "thrust_percent": 50})");
  s.server.Advance(25);
  st = s.Get("/api/state?since=0");
  // 15 s at the tug's 40 t in 30 s (berthing.yaml) would be 20 t: it has reached the 8 t
  // ordered. The bow thruster, 10 s to full (s175.yaml), has reached its 50 % in 5 s.
  EXPECT_NEAR(st["tugs"][0]["force_t"].get<double>(), 8, 1e-9);
  EXPECT_NEAR(st["tugs"][0]["direction_deg"].get<double>(), 90, 1e-9);
  EXPECT_EQ(st["tugs"][0]["axes"], "ship");
  EXPECT_EQ(st["thrusters"][0]["name"], "bow");
  EXPECT_NEAR(st["thrusters"][0]["thrust_percent"].get<double>(), 50, 1e-9);
  EXPECT_EQ(st["thrusters"][1]["thrust_percent"], 0.0);
}

// A state sample later in a turn against /api/history.csv, field by field, so that a unit
// error (deg/s against deg/min, 1/s against rpm, rad against deg) would show.
TEST(Serve, StateSamplesInATurnAgreeWithTheHistoryCsv) {
  Served s(kBerthing);
  s.server.Advance(20);
  s.Order(R"({"rudder_deg": 35})");
  s.server.Advance(80);
  const json st = s.Get("/api/state?since=0");
  std::stringstream csv(s.Text("/api/history.csv"));
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> rows;
  while (std::getline(csv, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), st["samples"].size());
  const json& p = st["samples"].back();
  const std::vector<std::string> f = CsvFields(rows.back());
  const auto col = [&](std::size_t k) { return std::stod(f.at(k)); };
  EXPECT_GT(std::abs(p["rot_deg_min"].get<double>()), 5) << "not turning";
  // The CSV's numbers round-trip (--exact): the state's own product by 60 may differ from
  // the CSV's times 60 in the last bit only (1e-12 relative).
  EXPECT_EQ(p["t"].get<double>(), col(0));
  EXPECT_EQ(p["x"].get<double>(), col(1));
  EXPECT_EQ(p["y"].get<double>(), col(2));
  EXPECT_EQ(p["heading_deg"].get<double>(), col(3));
  EXPECT_EQ(p["u"].get<double>(), col(4));
  EXPECT_EQ(p["v"].get<double>(), col(5));
  EXPECT_NEAR(p["rot_deg_min"].get<double>(), 60 * col(6), 1e-12 * std::abs(60 * col(6)));
  EXPECT_EQ(p["rudder_deg"].get<double>(), col(7));
  EXPECT_EQ(p["rudder_order_deg"].get<double>(), col(8));
  EXPECT_EQ(p["rpm"].get<double>(), col(9));
  EXPECT_EQ(p["roll_deg"].get<double>(), col(10));
  EXPECT_EQ(p["under_keel_m"].get<double>(), col(12));
  // No current in berthing.yaml: over the ground is through the water turned by the heading.
  const double psi = col(3) * kDeg;
  EXPECT_NEAR(p["vn"].get<double>(), col(4) * std::cos(psi) - col(5) * std::sin(psi), 1e-12);
  EXPECT_NEAR(p["ve"].get<double>(), col(4) * std::sin(psi) + col(5) * std::cos(psi), 1e-12);
}

// The log's text of files written in other ways: a document end with comments after it,
// comments and anchors elsewhere, CRLF line ends, `duration` last without a final newline.
TEST(Serve, LogTextOfDocumentEndAnchorsCommentsCrlfAndATrailingDuration) {
  const std::string item = "- at: {value: 2.5, unit: s}\n  rudder: {value: -5, unit: deg}\n";
  const auto check = [&](const std::string& text, std::size_t file_orders) {
    SCOPED_TRACE(text);
    const ScenarioLogText log(text, "/abs/s.yaml");
    const std::string out = log.Compose({item}, 2.5);
    const ScenarioFile sf = ParseScenarioFile(out, "/somewhere/log.yaml");
    EXPECT_EQ(sf.scenario.ship, "/abs/s.yaml");
    EXPECT_EQ(sf.scenario.duration, 2.5);
    ASSERT_EQ(sf.scenario.orders.size(), file_orders + 1) << out;
    EXPECT_EQ(sf.scenario.orders.back().when.time, 2.5);
    EXPECT_EQ(sf.scenario.orders.back().value, -5 * kDeg);
  };
  const std::string head = "format: mmgkit-scenario/1\nname: n\nship: s.yaml\n";
  check(head +
            "orders:\n  - at: {value: 1, unit: s}\n    rudder: {value: 5, unit: deg}\n"
            "duration: {value: 10, unit: s}\n...\n# the end\n",
        1);
  // An anchor on an order's value, its alias in another order: both kept.
  check(head +
            "duration: {value: 10, unit: s}\norders:\n"
            "  - at: {value: 1, unit: s}  # first\n    rudder: &five {value: 5, unit: deg}\n"
            "  # between\n  - at: {value: 2, unit: s}\n    rudder: *five\n# after\n",
        2);
  std::string crlf = head +
                     "orders:\n  - at: {value: 1, unit: s}\n    rudder: {value: 5, unit: "
                     "deg}\nduration: {value: 10, unit: s}\n";
  for (std::size_t k = crlf.find('\n'); k != std::string::npos; k = crlf.find('\n', k + 2))
    crlf.insert(k, "\r");
  check(crlf, 1);
  check(head +
            "orders:\n  - at: {value: 1, unit: s}\n    rudder: {value: 5, unit: deg}\n"
            "duration: {value: 10, unit: s}",
        1);
  check(head + "duration: {value: 10, unit: s}  # no orders\n", 0);
}

}  // namespace
}  // namespace mmgkit::app::cli
