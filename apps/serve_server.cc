#include "serve_server.h"

#include <httplib.h>
#include <sys/socket.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "mmgkit/app/report.h"
#include "mmgkit/database/input_error.h"
#include "mmgkit/simulate/scenario_session.h"
#include "serve_assets.h"

namespace mmgkit::app::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Simulated time of the live session: long enough for any harbour manoeuvre; an end order,
// grounding or bank contact ends it before. Shortened where the run's step limit (kMaxSteps,
// simulate/src/simulation.cc: 10^6 steps) would come first, with a tenth to spare for the
// steps events cut short.
constexpr double kLiveDuration = 24 * 3600;
constexpr double kStepLimit = 1e6;
// Request bodies: an order or a control is a few hundred bytes.
constexpr std::size_t kMaxBody = 1 << 16;
constexpr double kSpeedUpMax = 50;
constexpr std::size_t kSamplesPerReply = 5000;
// A tonne-force, as the scenario file's unit "t" (database/src/units.cc) [N].
constexpr double kTonneForce = 9806.65;

// A YAML double-quoted scalar: the text itself whatever it holds (names, paths).
std::string Quoted(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      q += '\\';
      q += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", static_cast<unsigned char>(c));
      q += b;
    } else {
      q += c;
    }
  }
  return q + "\"";
}

bool BlankOrComment(const std::string& line) {
  const std::size_t i = line.find_first_not_of(" \t\r\n");
  return i == std::string::npos || line[i] == '#';
}

// A YAML document marker at the start of a line: "---" (a document's start) or "..." (its end).
bool DocumentMarker(const std::string& line, const char* marker) {
  if (line.compare(0, 3, marker) != 0) return false;
  return line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r' ||
         line[3] == '\n';
}

// The first anchor ("&name") in `line` outside quotes and comments, or npos.
std::size_t AnchorIn(const std::string& line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    const bool token_start =
        i == 0 || std::string(" \t:{[,").find(line[i - 1]) != std::string::npos;
    if (token_start && (c == '"' || c == '\'')) quote = c;
    if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) return std::string::npos;
    if (token_start && c == '&') return i;
  }
  return std::string::npos;
}

// A message for the page (400).
class OrderRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

json ParseBody(const std::string& body, const char* example) {
  json j;
  try {
    j = json::parse(body);
  } catch (const json::exception& e) {  // parse_error, out_of_range (1e999)
    // nlohmann's text without its "[json.exception.parse_error.101] " prefix.
    std::string what = e.what();
    const std::size_t k = what.find("] ");
    if (k != std::string::npos) what = what.substr(k + 2);
    throw OrderRefused("malformed JSON: " + what);
  }
  if (!j.is_object())
    throw OrderRefused(std::string("expected a JSON object such as ") + example + ", got " +
                       j.type_name());
  return j;
}

// A number field, finite, in [lo, hi] (`what` says what the range is to the user).
double Number(const json& j, const std::string& key, double lo, double hi,
              const std::string& range) {
  if (!j.contains(key)) throw OrderRefused("missing '" + key + "'");
  const json& v = j.at(key);
  if (!v.is_number())
    throw OrderRefused("'" + key + "' must be a number, got " + std::string(v.type_name()) + " " +
                       v.dump());
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw OrderRefused("'" + key + "' must be a finite number");
  if (x < lo || x > hi) throw OrderRefused(range);
  return x;
}

std::string String(const json& j, const std::string& key) {
  if (!j.contains(key)) throw OrderRefused("missing '" + key + "'");
  const json& v = j.at(key);
  if (!v.is_string())
    throw OrderRefused("'" + key + "' must be a string, got " + std::string(v.type_name()) + " " +
                       v.dump());
  return v.get<std::string>();
}

// Only `allowed` keys.
void CheckKeys(const json& j, const std::vector<std::string>& allowed, const std::string& what) {
  for (const auto& [key, value] : j.items())
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw OrderRefused("unknown field '" + key + "' in " + what + "; expected: " + list);
    }
}

std::string Names(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
  return s.empty() ? "none" : s;
}

std::string Deg(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

const Telegraph kTelegraphs[] = {
    Telegraph::kFullAhead,     Telegraph::kHalfAhead,  Telegraph::kSlowAhead,
    Telegraph::kDeadSlowAhead, Telegraph::kStop,       Telegraph::kDeadSlowAstern,
    Telegraph::kSlowAstern,    Telegraph::kHalfAstern, Telegraph::kFullAstern};

constexpr double kHuge = std::numeric_limits<double>::max();

json Nullable(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

const ServeAsset* FindAsset(const std::string& name) {
  for (std::size_t i = 0; i < kServeAssetCount; ++i)
    if (name == kServeAssets[i].name) return &kServeAssets[i];
  return nullptr;
}

std::string ContentType(const std::string& name) {
  const std::string ext = fs::path(name).extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  return "application/octet-stream";
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "", "cannot read the scenario file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::optional<ServeConfig> ParseServeArgs(const std::vector<std::string>& args) {
  po::options_description o(
      "mmgkit serve SCENARIO [options]\nthe interactive simulator: the scenario runs in real time "
      "(or faster) while rudder, engine, thruster, tug and autopilot orders are given from a page "
      "in the browser; the orders are saved as a scenario file that `mmgkit run` replays "
      "(docs/serve.md)",
      HelpWidth(), HelpWidth() / 2);
  auto add = o.add_options();
  add("help,h", "show this help");
  add("scenario", po::value<std::string>(),
      "scenario file (YAML, mmgkit-scenario/1) or a bundled one (berthing, canal_transit, ...)");
  add("port", po::value<int>()->default_value(8080), "TCP port; 0: any free port (printed)");
  add("host", po::value<std::string>()->default_value("127.0.0.1"),
      "address to listen on (127.0.0.1: this computer only; 0.0.0.0: every interface)");
  add("speed-up", po::value<double>()->default_value(1),
      "simulated seconds per second of wall-clock time at the start, 1 to 50");
  add("paused", "start paused (the page's Run button starts the clock)");
  o.add(EstimationOptions());
  auto parsed = ParseOrHelp(args, o, "scenario");
  if (!parsed) return std::nullopt;
  const po::variables_map& vm = *parsed;
  RequireFiniteNumbers(vm);
  if (!vm.count("scenario")) throw UsageError("missing SCENARIO (a scenario file)");
  ServeConfig c;
  c.scenario_path = ResolveBundled(vm["scenario"].as<std::string>(), "scenarios", "scenario");
  c.vm = vm;
  c.host = vm["host"].as<std::string>();
  c.port = vm["port"].as<int>();
  if (c.port < 0 || c.port > 65535)
    throw UsageError("--port must be 0 (any free port) to 65535, got " + std::to_string(c.port));
  c.speed_up = vm["speed-up"].as<double>();
  if (!(c.speed_up >= 1 && c.speed_up <= kSpeedUpMax))
    throw UsageError("--speed-up must be 1 to 50, got " + Deg(c.speed_up));
  c.paused = vm.count("paused") > 0;
  return c;
}

// ------------------------------------------------------------------------------------------
// The log's text.

ScenarioLogText::ScenarioLogText(const std::string& text, const std::string& ship_path) {
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      lines_.push_back(text.substr(start) + "\n");
      break;
    }
    lines_.push_back(text.substr(start, end + 1 - start));
    start = end + 1;
  }
  // One YAML document: the reader reads the first and ignores what follows a document marker,
  // so live orders appended after it would be lost. A "---" before any content starts the one
  // document; a "..." ending it is dropped with the blank or comment lines after it.
  bool content = false;
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    const bool start_marker = DocumentMarker(lines_[k], "---");
    const bool end_marker = DocumentMarker(lines_[k], "...");
    if (start_marker && !content) {
      content = true;
      continue;
    }
    if (end_marker || start_marker) {
      for (std::size_t m = k + 1; m < lines_.size(); ++m)
        if (!BlankOrComment(lines_[m]) || start_marker)
          throw UsageError("serve: line " + std::to_string(k + 1) + ": '" + lines_[k].substr(0, 3) +
                           "' starts another YAML document; mmgkit serve takes a scenario file "
                           "of one document (remove the marker and what follows it)");
      lines_.resize(k);
      break;
    }
    if (!BlankOrComment(lines_[k]) && lines_[k].rfind("%", 0) != 0) content = true;
  }
  std::string one;
  for (const std::string& l : lines_) one += l;
  const YAML::Node root = YAML::Load(one);
  if (!root.IsMap() || root.Style() == YAML::EmitterStyle::Flow)
    throw UsageError(
        "serve: the scenario file's top level must be a block mapping (one key per line)");
  // Each top-level key's lines: from its own to the next key's, less trailing blank or comment
  // lines (they may belong to the next key).
  struct Key {
    std::string name;
    std::size_t line;
  };
  std::vector<Key> keys;
  for (const auto& kv : root)
    keys.push_back({kv.first.as<std::string>(), static_cast<std::size_t>(kv.first.Mark().line)});
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.line < b.line; });
  const auto block = [&](const std::string& name, std::size_t* begin, std::size_t* end) {
    for (std::size_t k = 0; k < keys.size(); ++k) {
      if (keys[k].name != name) continue;
      *begin = keys[k].line;
      *end = k + 1 < keys.size() ? keys[k + 1].line : lines_.size();
      while (*end > *begin + 1 && BlankOrComment(lines_[*end - 1])) --*end;
      return true;
    }
    return false;
  };
  // Required keys (the reader has checked the file).
  block("ship", &ship_begin_, &ship_end_);
  block("duration", &duration_begin_, &duration_end_);
  // The log replaces these two: an anchor defined in them would be gone for its aliases.
  for (const auto& [name, b, e] : {std::make_tuple("ship", ship_begin_, ship_end_),
                                   std::make_tuple("duration", duration_begin_, duration_end_)})
    for (std::size_t k = b; k < e; ++k)
      if (AnchorIn(lines_[k]) != std::string::npos)
        throw UsageError("serve: line " + std::to_string(k + 1) + ": an anchor ('&') in '" + name +
                         "', which the order log rewrites; write the value out where it is "
                         "used instead");
  ship_line_ = "ship: " + Quoted(ship_path) + "\n";
  const YAML::Node orders = root["orders"];
  std::size_t ob = 0, oe = 0;
  const bool has_orders = block("orders", &ob, &oe);
  if (has_orders && orders.IsSequence() && orders.Style() != YAML::EmitterStyle::Flow &&
      orders.size() > 0) {
    // Live orders go after the last one, with its indentation.
    orders_at_ = oe;
    std::size_t line = static_cast<std::size_t>(orders[0].Mark().line);
    while (line > ob) {
      const std::size_t i = lines_[line].find_first_not_of(' ');
      if (i != std::string::npos && lines_[line][i] == '-') {
        indent_ = std::string(i, ' ');
        break;
      }
      --line;
    }
  } else {
    // No orders, or in flow style: a block list of its own, the file's orders first.
    orders_head_ = "orders:\n";
    indent_ = "  ";
    if (has_orders && orders.IsSequence())
      for (const YAML::Node& item : orders) {
        YAML::Emitter e;
        e << YAML::Flow << item;
        orders_head_ += indent_ + "- " + e.c_str() + "\n";
      }
    orders_begin_ = has_orders ? ob : lines_.size();
    orders_end_ = has_orders ? oe : lines_.size();
    orders_at_ = orders_begin_;
  }
}

std::string ScenarioLogText::Compose(const std::vector<std::string>& items,
                                     const std::optional<double>& duration) const {
  std::string orders = orders_head_;
  for (const std::string& item : items) {
    std::size_t start = 0;
    while (start < item.size()) {
      const std::size_t end = item.find('\n', start);
      orders += indent_ + item.substr(start, end - start) + "\n";
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  struct Edit {
    std::size_t begin, end;
    std::string text;
  };
  std::vector<Edit> edits = {{ship_begin_, ship_end_, ship_line_}};
  if (duration)
    edits.push_back(
        {duration_begin_, duration_end_,
         "duration: {value: " + ShortestNumber(*duration) + ", unit: s}  # set by mmgkit serve\n"});
  if (orders_head_.empty())
    edits.push_back({orders_at_, orders_at_, orders});
  else
    edits.push_back({orders_begin_, orders_end_, orders});
  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) {
    return a.begin != b.begin ? a.begin < b.begin : a.end < b.end;
  });
  std::string out;
  std::size_t line = 0;
  for (const Edit& e : edits) {
    for (; line < e.begin; ++line) out += lines_[line];
    out += e.text;
    line = std::max(line, e.end);
  }
  for (; line < lines_.size(); ++line) out += lines_[line];
  return out;
}

// ------------------------------------------------------------------------------------------
// The server.

SimulatorServer::SimulatorServer(const ServeConfig& config, bool clock)
    : config_(config), clock_(clock) {
  const std::string text = ReadText(config_.scenario_path);
  setup_ = SetUpScenario(config_.scenario_path, &text, config_.vm);
  // The set-up's warnings (the ship file's were given as it was loaded).
  for (std::size_t k = setup_.ship_warnings; k < setup_.warnings.size(); ++k)
    Warn(setup_.warnings[k]);
  // The ship's file as loaded, absolute: the saved log replays from any folder.
  const std::string ship = fs::absolute(setup_.ship.path).lexically_normal().string();
  try {
    log_text_ = std::make_unique<ScenarioLogText>(text, ship);
  } catch (const UsageError& e) {
    throw UsageError(std::string(e.what()) + " (in " + config_.scenario_path + ")");
  }
  Scenario live = setup_.file.scenario;
  live_duration_ =
      std::min(kLiveDuration, 0.9 * kStepLimit * ScenarioTimeStep(*setup_.model, live));
  live.duration = live_duration_;
  session_ =
      std::make_unique<ScenarioSession>(*setup_.model, live, setup_.initial_n, setup_.rated_n);
  running_ = !config_.paused;
  speed_up_ = config_.speed_up;
  scenario_json_ = ScenarioJson();
  server_ = std::make_unique<httplib::Server>();
  Route();
}

SimulatorServer::~SimulatorServer() { Stop(); }

std::string SimulatorServer::ScenarioJson() const {
  const Scenario& sc = setup_.file.scenario;
  const Ship<double>& ship = setup_.ship.ship;
  const Particulars& p = ship.particulars;
  json j;
  j["name"] = sc.name;
  j["description"] = sc.description;
  json outline = json::array();
  const Series o = ShipOutline(Sample(), p.L_pp, p.B);  // at the origin heading north
  for (std::size_t i = 0; i < o.x.size(); ++i)
    outline.push_back({o.y[i] * p.L_pp, o.x[i] * p.L_pp});  // forward, to starboard
  j["ship"] = {{"name", setup_.ship.name},
               {"L", p.L_pp},
               {"B", p.B},
               {"d", p.d},
               {"rudder_max_deg", p.rudder_max / kDeg},
               {"rated_rpm", setup_.rated_n > 0 ? json(setup_.rated_n * 60) : json(nullptr)},
               {"outline", outline}};
  json telegraph = json::array();
  if (setup_.rated_n > 0)
    for (Telegraph t : kTelegraphs) telegraph.push_back(TelegraphName(t));
  j["telegraph"] = telegraph;
  json thrusters = json::array();
  for (const LateralThruster& t : ship.thrusters)
    thrusters.push_back({{"name", t.name}, {"max_thrust_kN", t.bollard_thrust / 1e3}});
  j["thrusters"] = thrusters;
  json tugs = json::array();
  for (const ExternalForceDevice& d : sc.environment.external_forces)
    if (d.tug)
      tugs.push_back({{"name", d.name},
                      {"bollard_pull_t", d.max_force / kTonneForce},
                      {"x_m", d.x},
                      {"y_m", d.y}});
  j["tugs"] = tugs;
  json banks = json::array();
  for (const Bank& b : sc.environment.banks) {
    json pts = json::array();
    for (const auto& q : b.line) pts.push_back({q[0], q[1]});
    banks.push_back({{"name", b.name}, {"points", pts}, {"surface_piercing", b.surface_piercing}});
  }
  j["banks"] = banks;
  // Depth contours at the draught (aground) and 1.2 times it, as `mmgkit run --svg` draws them.
  json contours = json::array();
  for (const double level : {p.d, 1.2 * p.d}) {
    json segments = json::array();
    for (const DepthGrid& g : sc.environment.grids)
      for (const std::array<double, 4>& s : DepthContourSegments(g, level))
        segments.push_back({{s[0], s[1]}, {s[2], s[3]}});
    contours.push_back({{"level_m", level}, {"segments", segments}});
  }
  j["depth"] = {{"uniform_m", Nullable(sc.environment.depth)}, {"contours", contours}};
  json waypoints = json::array();
  for (const auto& w : sc.track.waypoints) waypoints.push_back({w[0], w[1]});
  j["waypoints"] = waypoints;
  j["dt_s"] = ScenarioTimeStep(*setup_.model, sc);
  j["speed_up_max"] = kSpeedUpMax;
  j["initial_rpm"] = setup_.initial_n * 60;
  j["warnings"] = setup_.warnings;
  return j.dump();
}

void SimulatorServer::Route() {
  httplib::Server& s = *server_;
  s.set_payload_max_length(kMaxBody);
  // httplib's limit above does not cover a chunked body (read whole in 0.11.4): a body is
  // taken only with a Content-Length within the limit, decided before it is read.
  s.set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
    const auto refuse = [&](int status, const std::string& m) {
      res.status = status;
      res.set_header("Connection", "close");  // the body is not read: the stream is lost
      res.set_content(json({{"error", m}}).dump(), "application/json");
      return httplib::Server::HandlerResponse::Handled;
    };
    if (req.has_header("Transfer-Encoding"))
      return refuse(411,
                    "a chunked request body is not accepted: send a Content-Length of at most "
                    "65536 bytes");
    if (req.method == "POST" || req.method == "PUT" || req.has_header("Content-Length")) {
      const std::string n = req.get_header_value("Content-Length");
      if (n.empty() || n.size() > 9 || n.find_first_not_of("0123456789") != std::string::npos)
        return refuse(411, "a request body needs a Content-Length of at most 65536 bytes");
      if (std::stoul(n) > kMaxBody)
        return refuse(413, "the request body of " + n + " bytes is over the 65536 bytes allowed");
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  // A few idle or slow connections must not hold every worker: short keep-alive and read
  // timeouts (httplib's defaults are 5 s) and more workers than httplib's 8.
  s.set_keep_alive_timeout(1);
  s.set_read_timeout(2, 0);
  s.set_write_timeout(2, 0);
  s.new_task_queue = [] { return new httplib::ThreadPool(32); };
  // SO_REUSEADDR (a restart reuses the port at once) but not httplib's default SO_REUSEPORT,
  // with which a second mmgkit serve on the same port would silently share its connections.
  s.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  // Every handler replies; an exception here would otherwise end the connection without one.
  const auto guard = [](httplib::Response& res, const auto& f) {
    try {
      f();
    } catch (const std::exception& e) {
      res.status = 500;
      res.set_content(json({{"error", std::string("internal error: ") + e.what()}}).dump(),
                      "application/json");
    }
  };
  const auto send = [](httplib::Response& res, const Reply& r) {
    res.status = r.status;
    res.set_header("Cache-Control", "no-store");
    res.set_content(r.body, r.content_type);
  };
  const auto asset = [guard](const std::string& name) {
    return [guard, name](const httplib::Request&, httplib::Response& res) {
      guard(res, [&] {
        const ServeAsset* a = FindAsset(name);
        if (!a) {
          res.status = 404;
          res.set_content("the page file " + name + " was not built into this mmgkit\n",
                          "text/plain");
          return;
        }
        res.set_content(reinterpret_cast<const char*>(a->data), a->size, ContentType(name));
      });
    };
  };
  s.Get("/", asset("index.html"));
  for (std::size_t i = 0; i < kServeAssetCount; ++i)
    s.Get("/" + std::string(kServeAssets[i].name), asset(kServeAssets[i].name));
  s.Get("/api/scenario", [this, guard, send](const httplib::Request&, httplib::Response& res) {
    guard(res, [&] { send(res, {200, scenario_json_}); });
  });
  s.Get("/api/state", [this, guard, send](const httplib::Request& req, httplib::Response& res) {
    guard(res,
          [&] { send(res, State(req.has_param("since") ? req.get_param_value("since") : "0")); });
  });
  s.Post("/api/order", [this, guard, send](const httplib::Request& req, httplib::Response& res) {
    guard(res, [&] { send(res, Order(req.body)); });
  });
  s.Post("/api/control", [this, guard, send](const httplib::Request& req, httplib::Response& res) {
    guard(res, [&] { send(res, Control(req.body)); });
  });
  s.Get("/api/log.yaml", [this, guard](const httplib::Request&, httplib::Response& res) {
    guard(res, [&] {
      const std::string stem = fs::path(config_.scenario_path).stem().string();
      res.set_header("Cache-Control", "no-store");
      const std::optional<std::string> log = Log();
      if (!log) {
        // A scenario file's duration is > 0: nothing to replay yet.
        res.status = 409;
        res.set_content("nothing to save yet: the simulation has not started\n", "text/plain");
        return;
      }
      res.set_header("Content-Disposition", "attachment; filename=\"" + stem + "_log.yaml\"");
      res.set_content(*log, "text/yaml; charset=utf-8");
    });
  });
  s.Get("/api/history.csv", [this, guard](const httplib::Request&, httplib::Response& res) {
    guard(res, [&] {
      std::string csv;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        SettleLocked();
        csv = ScenarioCsv(session_->run(), true);
      }
      const std::string stem = fs::path(config_.scenario_path).stem().string();
      res.set_header("Cache-Control", "no-store");
      res.set_header("Content-Disposition", "attachment; filename=\"" + stem + "_history.csv\"");
      res.set_content(csv, "text/csv; charset=utf-8");
    });
  });
}

int SimulatorServer::Start() {
  int port = -1;
  if (config_.port == 0)
    port = server_->bind_to_any_port(config_.host);
  else if (server_->bind_to_port(config_.host, config_.port))
    port = config_.port;
  if (port < 0)
    throw UsageError("serve: cannot listen on " + config_.host + ":" +
                     std::to_string(config_.port) +
                     " (in use, or not an address of this computer?); --port 0 takes a free port");
  listen_thread_ = std::thread([this] { server_->listen_after_bind(); });
  // stop() before the server runs would be lost: wait until it does.
  while (!server_->is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (clock_) clock_thread_ = std::thread([this] { ClockLoop(); });
  return port;
}

void SimulatorServer::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (server_) server_->stop();
  if (listen_thread_.joinable()) listen_thread_.join();
  if (clock_thread_.joinable()) clock_thread_.join();
}

void SimulatorServer::ClockLoop() {
  using Clock = std::chrono::steady_clock;
  Clock::time_point last = Clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, std::chrono::milliseconds(50), [this] { return stopping_; });
    if (stopping_) break;
    const Clock::time_point now = Clock::now();
    // A stall (a suspended laptop) is not made up for: at most a quarter second a tick.
    const double wall = std::min(std::chrono::duration<double>(now - last).count(), 0.25);
    last = now;
    if (!running_ || session_->ended() || !failure_.empty()) continue;
    clock_target_ += speed_up_ * wall;
    AdvanceLocked(clock_target_);
  }
}

void SimulatorServer::AdvanceLocked(double t_until) {
  if (session_->ended() || !failure_.empty()) return;
  try {
    session_->AdvanceTo(t_until);
  } catch (const SimulationError& e) {
    failure_ = std::string("the simulation diverged: ") + e.what();
  } catch (const std::exception& e) {
    failure_ = std::string("the simulation stopped: ") + e.what();
  }
}

void SimulatorServer::Advance(double t_until) {
  std::lock_guard<std::mutex> lock(mutex_);
  AdvanceLocked(t_until);
  clock_target_ = session_->time();
}

std::string SimulatorServer::StatusLocked() const {
  if (session_->ended() || !failure_.empty()) return "ended";
  return running_ ? "running" : "paused";
}

SimulatorServer::Reply SimulatorServer::State(const std::string& since_text) const {
  long long since = 0;
  {
    std::size_t used = 0;
    bool ok =
        !since_text.empty() && since_text.find_first_not_of("0123456789") == std::string::npos;
    if (ok) {
      try {
        since = std::stoll(since_text, &used);
      } catch (const std::exception&) {
        ok = false;
      }
    }
    if (!ok)
      return {
          400,
          json({{"error", "since must be a sample index 0, 1, 2 ..., got '" + since_text + "'"}})
              .dump()};
  }
  std::lock_guard<std::mutex> lock(mutex_);
  const ScenarioRun& run = session_->run();
  const std::vector<Sample>& h = run.history.samples;
  json j;
  j["t"] = session_->time();
  j["status"] = StatusLocked();
  const bool ended = StatusLocked() == "ended";
  j["end_reason"] = !ended              ? json(nullptr)
                    : !failure_.empty() ? json(failure_)
                                        : json(run.end_reason);
  j["speed_up"] = speed_up_;
  j["samples_total"] = h.size();
  json samples = json::array();
  const std::size_t first =
      static_cast<std::size_t>(std::min<long long>(since, static_cast<long long>(h.size())));
  const std::size_t last = std::min(h.size(), first + kSamplesPerReply);
  const Environment& env = setup_.model->environment();
  for (std::size_t i = first; i < last; ++i) {
    const Sample& a = h[i];
    const WaterSample& w = run.water[i];
    // Over the ground: the motion through the water turned to earth axes plus the current.
    const CurrentAt c = env.CurrentAtPoint(a.x, a.y, a.t);
    const double cs = std::cos(a.psi), sn = std::sin(a.psi);
    samples.push_back({{"i", i},
                       {"t", a.t},
                       {"x", a.x},
                       {"y", a.y},
                       {"heading_deg", a.psi / kDeg},  // unwrapped, as the --csv psi_deg
                       {"speed_kn", std::hypot(a.u, a.v) / kKnot},
                       {"u", a.u},
                       {"v", a.v},
                       {"vn", a.u * cs - a.v * sn + c.north},
                       {"ve", a.u * sn + a.v * cs + c.east},
                       {"rot_deg_min", a.r / kDeg * 60},
                       {"rudder_deg", a.delta / kDeg},
                       {"rudder_order_deg", a.rudder_command / kDeg},
                       {"rpm", a.n * 60},
                       {"roll_deg", a.phi / kDeg},
                       {"under_keel_m", Nullable(w.under_keel)},
                       {"bank_clearance_m", Nullable(w.bank_clearance)}});
  }
  j["samples"] = samples;
  // The thrusters' levels and the tugs' forces in force now (as they move towards their orders).
  const Controls& now = session_->controls();
  json thrusters = json::array();
  const std::vector<LateralThruster>& th = setup_.model->ship().thrusters;
  for (std::size_t k = 0; k < th.size(); ++k)
    thrusters.push_back({{"name", th[k].name}, {"thrust_percent", 100 * now.thrust[k]}});
  j["thrusters"] = thrusters;
  json tugs = json::array();
  for (std::size_t k = 0; k < env.external_forces.size(); ++k) {
    const ExternalForceDevice& d = env.external_forces[k];
    if (!d.tug) continue;
    const Controls::ExternalForce& f = now.external[k];
    const double force = std::hypot(f.a, f.b);
    tugs.push_back({{"name", d.name},
                    {"force_t", force / kTonneForce},
                    {"direction_deg", force > 0 ? std::atan2(f.b, f.a) / kDeg : 0.0},
                    {"axes", f.earth_axes ? "earth" : "ship"}});
  }
  j["tugs"] = tugs;
  json events = json::array();
  // The autopilot's state from the events (an order's event says what it switched), the heading
  // from the order that gave it (the event's text is rounded).
  const Scenario& sc = session_->scenario();
  json autopilot_deg = nullptr;
  std::string autopilot = "off";
  for (const ScenarioEvent& ev : run.events) {
    events.push_back({{"t", ev.t}, {"what", ev.what}});
    if (ev.what.rfind("autopilot heading ", 0) == 0) {
      autopilot = "heading";
      for (const ScenarioOrder& o : sc.orders) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "autopilot heading %.1f deg", o.value / kDeg);
        if (o.kind == ScenarioOrder::Kind::kAutopilot && ev.what == buf &&
            (o.when.kind != OrderTrigger::Kind::kTime || o.when.time <= ev.t))
          autopilot_deg = o.value / kDeg;
      }
    } else if (ev.what.rfind("track keeping", 0) == 0) {
      autopilot = "track";
      autopilot_deg = nullptr;
    } else if (ev.what == "autopilot off" || ev.what.rfind("rudder ", 0) == 0) {
      autopilot = "off";
      autopilot_deg = nullptr;
    }
  }
  j["events"] = events;
  json orders = json::array();
  for (std::size_t k = 0; k < items_.size(); ++k)
    orders.push_back({{"t", item_times_[k]}, {"yaml", items_[k]}});
  j["orders"] = orders;
  j["autopilot_deg"] = autopilot_deg;
  j["autopilot"] = autopilot;
  return {200, j.dump()};
}

SimulatorServer::Reply SimulatorServer::Order(const std::string& body) {
  const auto refuse = [](const std::string& m) { return Reply{400, json({{"error", m}}).dump()}; };
  try {
    const json j = ParseBody(body, "{\"rudder_deg\": 10}");
    const std::vector<std::string> kinds = {"rudder_deg", "telegraph",     "rpm",      "thruster",
                                            "tug",        "autopilot_deg", "autopilot"};
    std::vector<std::string> given;
    for (const std::string& k : kinds)
      if (j.contains(k)) given.push_back(k);
    if (given.empty())
      throw OrderRefused(
          "no order; expected one of: rudder_deg, telegraph, rpm, thruster (with "
          "thrust_percent), tug (with force_t, direction_deg, axes), autopilot_deg, "
          "autopilot: \"off\"");
    if (given.size() > 1)
      throw OrderRefused("one order at a time: got '" + given[0] + "' and '" + given[1] + "'");
    const std::string& kind = given[0];
    const Ship<double>& ship = setup_.ship.ship;
    const Environment& env = setup_.file.scenario.environment;
    std::string action;  // the order's action in the scenario file's syntax
    if (kind == "rudder_deg") {
      CheckKeys(j, {"rudder_deg"}, "a rudder order");
      const double max = ship.particulars.rudder_max / kDeg;
      // Any finite angle here: the steering gear's limit below says what the range is.
      const double x = Number(j, "rudder_deg", -kHuge, kHuge, "");
      // The limit as the steering gear's, in radians; a relative 1e-12 lets the limit itself
      // through its conversion to degrees and back.
      if (std::abs(x * kDeg) > ship.particulars.rudder_max * (1 + 1e-12))
        throw OrderRefused("rudder " + Deg(x) + " deg is beyond the rudder's limit of " + Deg(max) +
                           " deg either side");
      action = "rudder: {value: " + ShortestNumber(x) + ", unit: deg}";
    } else if (kind == "telegraph") {
      CheckKeys(j, {"telegraph"}, "a telegraph order");
      const std::string name = String(j, "telegraph");
      const std::optional<Telegraph> t = ParseTelegraph(name);
      if (!t) {
        std::vector<std::string> names;
        for (Telegraph k : kTelegraphs) names.push_back(TelegraphName(k));
        throw OrderRefused("unknown telegraph order '" + name +
                           "'; expected one of: " + Names(names));
      }
      if (!(setup_.rated_n > 0))
        throw OrderRefused(
            "this ship has no rated revolutions for the telegraph (an engine or "
            "service.propeller_revolutions in its ship file): order revolutions (rpm) instead");
      action = std::string("telegraph: ") + TelegraphName(*t);
    } else if (kind == "rpm") {
      CheckKeys(j, {"rpm"}, "a revolutions order");
      const double x = Number(j, "rpm", -kHuge, kHuge, "");  // the limit below
      double limit = 0;
      std::string of;
      if (setup_.rated_n > 0) {
        limit = 1.2 * setup_.rated_n * 60;
        of = "1.2 times the rated " + Deg(setup_.rated_n * 60) + " rpm";
      } else {
        // Not physics: a bound on what can be meant, the tip speed pi D n at 60 m/s (merchant
        // propellers run at about 30 to 45 m/s).
        limit = 60 / (kPi * ship.particulars.D_P) * 60;
        of = "a propeller tip speed of 60 m/s (the ship has no rated revolutions)";
      }
      if (std::abs(x) > limit)
        throw OrderRefused("revolutions " + Deg(x) + " rpm are beyond " + Deg(limit) +
                           " rpm either way, " + of);
      action = "revolutions: {value: " + ShortestNumber(x) + ", unit: rpm}";
    } else if (kind == "thruster") {
      CheckKeys(j, {"thruster", "thrust_percent"}, "a thruster order");
      const std::string name = String(j, "thruster");
      std::vector<std::string> names;
      for (const LateralThruster& t : ship.thrusters) names.push_back(t.name);
      if (std::find(names.begin(), names.end(), name) == names.end())
        throw OrderRefused(names.empty() ? "this ship has no thrusters"
                                         : "unknown thruster '" + name +
                                               "'; the ship's thrusters are " + Names(names));
      const double x = Number(j, "thrust_percent", -100, 100,
                              "thrust_percent must be -100 (full to port) to 100 (full to "
                              "starboard)");
      action = "thruster: {name: " + Quoted(name) + ", thrust: " + ShortestNumber(x) + "}";
    } else if (kind == "tug") {
      CheckKeys(j, {"tug", "force_t", "direction_deg", "axes"}, "a tug order");
      const std::string name = String(j, "tug");
      const ExternalForceDevice* tug = nullptr;
      std::vector<std::string> names;
      for (const ExternalForceDevice& d : env.external_forces)
        if (d.tug) {
          names.push_back(d.name);
          if (d.name == name) tug = &d;
        }
      if (!tug)
        throw OrderRefused(names.empty()
                               ? "this scenario has no tugs"
                               : "unknown tug '" + name + "'; the tugs are " + Names(names));
      const double pull = tug->max_force / kTonneForce;
      const double f =
          Number(j, "force_t", 0, kHuge,
                 "force_t must be 0 to the bollard pull of '" + name + "', " + Deg(pull) + " t");
      if (f * kTonneForce > tug->max_force * (1 + 1e-12))
        throw OrderRefused(Deg(f) + " t is above the bollard pull of '" + name + "', " + Deg(pull) +
                           " t");
      const double d =
          Number(j, "direction_deg", -360, 360, "direction_deg must be -360 to 360 deg");
      std::string axes = "ship";
      if (j.contains("axes")) {
        axes = String(j, "axes");
        if (axes != "ship" && axes != "earth")
          throw OrderRefused(
              "axes must be \"ship\" (direction from the bow, + to starboard) or "
              "\"earth\" (from north), got '" +
              axes + "'");
      }
      action = "tug: {name: " + Quoted(name) + ", force: {value: " + ShortestNumber(f) +
               ", unit: t}, direction: {value: " + ShortestNumber(d) +
               ", unit: deg}, axes: " + axes + "}";
    } else if (kind == "autopilot_deg") {
      CheckKeys(j, {"autopilot_deg"}, "an autopilot order");
      const double h = Number(j, "autopilot_deg", -360, 360,
                              "autopilot_deg must be a heading of -360 to 360 deg");
      action = "autopilot: {value: " + ShortestNumber(h) + ", unit: deg}";
    } else {
      CheckKeys(j, {"autopilot"}, "an autopilot order");
      const std::string a = String(j, "autopilot");
      if (a != "off")
        throw OrderRefused("autopilot must be \"off\" (or give autopilot_deg, a heading), got '" +
                           a + "'");
      action = "autopilot: off";
    }

    std::lock_guard<std::mutex> lock(mutex_);
    if (session_->ended() || !failure_.empty())
      throw OrderRefused("the run has ended (" +
                         (failure_.empty() ? session_->run().end_reason : failure_) +
                         "): no more orders; save the log, or restart mmgkit serve");
    const double t = session_->time();
    const std::string item =
        "- at: {value: " + ShortestNumber(t) + ", unit: s}\n  " + action + "\n";
    std::vector<std::string> items = items_;
    items.push_back(item);
    // The order as the file reader reads it, so that its replay gives the same doubles.
    ScenarioFile sf;
    try {
      sf = ParseScenarioFile(log_text_->Compose(items, std::nullopt), config_.scenario_path);
      ResolveThrusters(sf, setup_.ship.ship);
    } catch (const InputError& e) {
      throw OrderRefused(e.what());
    }
    // The last order read must be this one: the file's orders, then the live ones.
    const std::size_t expected = setup_.file.scenario.orders.size() + items.size();
    if (sf.scenario.orders.size() != expected)
      throw std::logic_error("the order log's text reads as " +
                             std::to_string(sf.scenario.orders.size()) + " orders, not " +
                             std::to_string(expected) + " (the file's and the live ones)");
    try {
      session_->Give(sf.scenario.orders.back());
    } catch (const std::invalid_argument& e) {
      throw OrderRefused(e.what());
    }
    items_.push_back(item);
    item_times_.push_back(t);
    return {200, json({{"ok", true}, {"t", t}, {"yaml", item}}).dump()};
  } catch (const OrderRefused& e) {
    return refuse(e.what());
  }
}

SimulatorServer::Reply SimulatorServer::Control(const std::string& body) {
  try {
    const json j = ParseBody(body, "{\"run\": true, \"speed_up\": 5}");
    CheckKeys(j, {"run", "speed_up"}, "a control");
    if (!j.contains("run") && !j.contains("speed_up"))
      throw OrderRefused("expected 'run' (true or false) and/or 'speed_up' (1 to 50)");
    std::optional<bool> run;
    if (j.contains("run")) {
      if (!j["run"].is_boolean())
        throw OrderRefused("'run' must be true or false, got " + j["run"].dump());
      run = j["run"].get<bool>();
    }
    std::optional<double> speed_up;
    if (j.contains("speed_up"))
      speed_up = Number(j, "speed_up", 1, kSpeedUpMax, "speed_up must be 1 to 50");
    std::lock_guard<std::mutex> lock(mutex_);
    if (run && *run && StatusLocked() == "ended")
      throw OrderRefused("the run has ended: it cannot run on");
    if (speed_up) speed_up_ = *speed_up;
    if (run) {
      if (*run && !running_) clock_target_ = session_->time();  // no jump for the pause
      running_ = *run;
    }
    return {200,
            json({{"status", StatusLocked()}, {"speed_up", speed_up_}, {"t", session_->time()}})
                .dump()};
  } catch (const OrderRefused& e) {
    return {400, json({{"error", e.what()}}).dump()};
  }
}

void SimulatorServer::SettleLocked() {
  const double t = session_->time();
  bool settle = !item_times_.empty() && item_times_.back() >= t;
  if (t > 0) {
    // The file's own time orders due now (OnSwitchTime gives those within 1e-9 s) and an event
    // sample last (a conditional order located there) would not be in a replay ending now.
    for (const ScenarioOrder& o : session_->scenario().orders)
      if (o.when.kind == OrderTrigger::Kind::kTime && std::abs(o.when.time - t) <= 1e-9)
        settle = true;
    const std::vector<Sample>& h = session_->run().history.samples;
    if (!h.empty() && h.back().event) settle = true;
  }
  if (!settle) return;
  AdvanceLocked(std::nextafter(t, live_duration_));
  clock_target_ = std::max(clock_target_, session_->time());
}

std::optional<std::string> SimulatorServer::Log() {
  std::lock_guard<std::mutex> lock(mutex_);
  SettleLocked();
  const double t = session_->time();
  if (!(t > 0)) return std::nullopt;
  // A run that ended by itself (grounding, bank contact, an end order) replays with the duration
  // it had: a duration at the end's time would plan the last step to end there and locate the
  // end anew (scenario_session.h).
  const double duration = session_->ended() && failure_.empty() ? live_duration_ : t;
  const std::string head =
      "# mmgkit serve: the orders given live, saved at t = " + ShortestNumber(t) +
      " s. Replay: mmgkit run THIS_FILE\n# (with --csv F --exact the history as /api/history.csv "
      "gave it; and the estimation options\n# mmgkit serve was given, if any).\n";
  return head + log_text_->Compose(items_, duration);
}

}  // namespace mmgkit::app::cli
