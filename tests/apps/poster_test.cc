// The wheelhouse poster (apps/poster.h, docs/poster.md): its numbers are those of the manoeuvre
// commands and library calls with the same inputs, its files are one A3 page of PDF or an SVG
// document, and bad output paths leave no file.
#include "apps/poster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "apps/commands.h"
#include "mmgkit/estimators/shallow_water.h"
#include "mmgkit/simulate/bank_force.h"
#include "mmgkit/simulate/equilibrium.h"
#include "tests/test_data.h"

namespace mmgkit::app::cli {
namespace {

namespace fs = std::filesystem;

// A bundled ship by its file (not its name: a folder of that name in the working directory
// would be taken for it).
std::string Ship(const std::string& name) { return test::DataPath("ships/" + name + ".yaml"); }

Setup PrepareShip(const std::vector<std::string>& args) {
  po::options_description o;
  o.add_options()("ship", po::value<std::string>());
  o.add(SimulationOptions());
  return Prepare(Parse(args, o, "ship"));
}

// The poster of one ship, built once per ship for all tests (the simulations take a second).
const PosterData& Poster(const std::string& ship) {
  static std::map<std::string, PosterData> posters;
  auto it = posters.find(ship);
  if (it == posters.end()) it = posters.emplace(ship, BuildPoster(PrepareShip({Ship(ship)}))).first;
  return it->second;
}

// A command's JSON summary, run in process (Capture: nothing printed).
nlohmann::json RunCommand(const std::string& command, const std::vector<std::string>& args) {
  Capture capture;
  EXPECT_EQ(Dispatch(command, args), 0);
  return capture.summary;
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string Shell(const std::string& command) {
  std::string out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  pclose(pipe);
  return out;
}

// The deep-water sea-speed turns are `mmgkit turn kvlcc2 --side port|starboard`: the same
// model, approach and step, so the same numbers to the last bit (the JSON's are in ship
// lengths: one division, hence 1e-12 relative).
TEST(Poster, DeepSeaSpeedTurnsAreThoseOfTheTurnCommand) {
  const PosterData& d = Poster("kvlcc2");
  ASSERT_EQ(d.turns.size(), 4u);
  const PosterTurnSet& deep = d.turns[0];
  EXPECT_FALSE(std::isfinite(deep.depth));
  for (int side = 0; side < 2; ++side) {
    const nlohmann::json j = RunCommand(
        "turn", {Ship("kvlcc2"), "--side", side == 0 ? "port" : "starboard", "--json", "-"});
    const TurningIndices& t = deep.turn[side];
    ASSERT_TRUE(t.tactical_diameter && t.advance && t.transfer) << side;
    EXPECT_NEAR(*t.tactical_diameter / d.L, j["tactical_diameter_L"].get<double>(),
                1e-12 * *t.tactical_diameter / d.L);
    EXPECT_NEAR(*t.advance / d.L, j["advance_L"].get<double>(), 1e-12 * *t.advance / d.L);
  }
  // And the library calls themselves.
  const cli::Setup s = PrepareShip({Ship("kvlcc2")});
  TurningCircle turn;
  turn.side = +1;
  const TurningIndices t =
      AnalyzeTurning(SimulateTurningCircle(*s.model, s.approach, turn, s.integration), d.L);
  EXPECT_EQ(*t.tactical_diameter, *deep.turn[1].tactical_diameter);
  EXPECT_EQ(*t.time_to_90, *deep.turn[1].time_to_90);
}

// The crash stop from sea speed is `mmgkit stop kvlcc2` (full astern by the telegraph table).
TEST(Poster, CrashStopIsThatOfTheStopCommand) {
  const PosterData& d = Poster("kvlcc2");
  ASSERT_GE(d.stops.size(), 3u);
  const nlohmann::json j = RunCommand("stop", {Ship("kvlcc2"), "--json", "-"});
  ASSERT_TRUE(d.stops[0].stopping && d.stops[0].stopping->track_reach);
  const double reach = *d.stops[0].stopping->track_reach;
  EXPECT_NEAR(reach / d.L, j["track_reach_L"].get<double>(), 1e-12 * reach / d.L) << j.dump();
  // Coasting from sea speed is `mmgkit coast kvlcc2` (to 25 % of the speed).
  ASSERT_TRUE(d.stops[2].coast);
  EXPECT_TRUE(d.stops[2].coasting);
  const nlohmann::json c = RunCommand("coast", {Ship("kvlcc2"), "--json", "-"});
  ASSERT_EQ(c["targets"].size(), 2u) << c.dump();
  for (int k = 0; k < 2; ++k) {
    const SpeedTarget& g = d.stops[2].coast->targets[k];
    ASSERT_TRUE(g.reached && g.time && g.distance) << k;
    EXPECT_EQ(*g.time, c["targets"][k]["time_s"].get<double>());
    EXPECT_NEAR(*g.distance / d.L, c["targets"][k]["distance_L"].get<double>(),
                1e-12 * *g.distance / d.L);
  }
}

// The shallow-water turn is the `--depth` model (cli.cc Prepare) at h/d 1.2, from the steady
// straight running the sea-speed revolutions give there; and it is larger than the deep one.
// Physics: in shallow water the hull's lateral added mass and its sway and yaw damping rise
// much more than the rudder force (the flow cannot pass under the keel), so the ship turns
// less for the same rudder: a larger tactical diameter (e.g. Esso Osaka trials, Crane 1979:
// about 1.6 times the deep-water diameter at h/d 1.2).
TEST(Poster, ShallowTurnIsTheDepthOptionsModelAndLarger) {
  const PosterData& d = Poster("kvlcc2");
  const PosterTurnSet& shallow = d.turns[2];
  EXPECT_NEAR(shallow.depth / d.d, kPosterShallowDepthRatio, 1e-12);
  const cli::Setup s = PrepareShip({Ship("kvlcc2"), "--depth", std::to_string(shallow.depth)});
  // The approach is a steady straight running of that model at the sea-speed revolutions.
  EXPECT_EQ(shallow.approach.n, d.turns[0].approach.n);
  const SteadyStraight st = SolveSteadyStraight(*s.model, shallow.approach.n, 0, 7.0);
  ASSERT_TRUE(st.found) << st.why;
  EXPECT_NEAR(st.u, shallow.approach.speed, 1e-6);  // Newton's tolerance, well within
  TurningCircle turn;
  turn.side = +1;
  Integration in;
  in.dt = DefaultTimeStep(*s.model, shallow.approach.speed);
  const TurningIndices t = AnalyzeTurning(
      SimulateTurningCircle(*s.model, {shallow.approach.speed, shallow.approach.n, 0}, turn, in),
      d.L);
  ASSERT_TRUE(t.tactical_diameter && shallow.turn[1].tactical_diameter);
  EXPECT_EQ(*t.tactical_diameter, *shallow.turn[1].tactical_diameter);
  for (int side = 0; side < 2; ++side)
    EXPECT_GT(*shallow.turn[side].tactical_diameter,
              1.05 * *d.turns[0].turn[side].tactical_diameter)
        << side;
  // The slow-ahead turns likewise.
  EXPECT_GT(*d.turns[3].turn[1].tactical_diameter, *d.turns[1].turn[1].tactical_diameter);
}

// The speed table: the ahead orders from full down to dead slow, revolutions and speeds falling,
// each speed a steady straight running at its revolutions: the surge acceleration there is zero
// to the solver's acceptance (residual < 1e-9 g, equilibrium.cc).
TEST(Poster, SpeedTableRowsAreSteadyRunsInOrder) {
  for (const char* ship : {"kvlcc2", "s175"}) {
    const PosterData& d = Poster(ship);
    ASSERT_EQ(d.speeds.size(), 5u) << ship;
    EXPECT_EQ(d.speeds[0].order, "full_ahead");
    EXPECT_EQ(d.speeds[3].order, "dead_slow_ahead");
    EXPECT_EQ(d.speeds[4].order, "sea speed");
    const cli::Setup s = PrepareShip({Ship(ship)});
    for (std::size_t k = 0; k < d.speeds.size(); ++k) {
      const PosterSpeedRow& r = d.speeds[k];
      ASSERT_TRUE(r.speed) << ship << " " << r.order << ": " << r.why;
      if (k > 0 && k < 4) {
        EXPECT_LT(r.n, d.speeds[k - 1].n) << r.order;
        EXPECT_LT(*r.speed, *d.speeds[k - 1].speed) << r.order;
      }
      State<double> x = State<double>::Zero();
      x[kU] = *r.speed;
      const State<double> dx = s.model->Derivative(x, Controls(0, r.n));
      EXPECT_LT(std::abs(dx[kU]), 1e-9 * kStandardGravity) << ship << " " << r.order;
      // Shallow water costs speed at the same revolutions.
      ASSERT_TRUE(r.speed_shallow);
      EXPECT_LT(*r.speed_shallow, *r.speed) << r.order;
    }
    // The sea-speed row's revolutions give the ship file's approach speed (self-propulsion).
    EXPECT_NEAR(*d.speeds[4].speed, s.context.approach_speed, 1e-6);
  }
}

// S-175 has a bow and a stern thruster: rows from rest and at speed. From rest the bow thruster
// turns the bow to starboard; at speed its effect falls (the Mitsui paper's speed effect and
// the hull's yaw damping growing with speed).
TEST(Poster, ThrusterRowsForS175) {
  const PosterData& d = Poster("s175");
  ASSERT_EQ(d.thruster_rows.size(), 5u);
  EXPECT_EQ(d.thruster_rows[0].speed, 0);
  EXPECT_GT(d.thruster_rows[0].heading_change, 0);
  EXPECT_LT(d.thruster_rows[3].rate_of_turn, d.thruster_rows[0].rate_of_turn);
  // Both thrusters turn her faster than the bow one alone.
  EXPECT_GT(d.thruster_rows[4].rate_of_turn, d.thruster_rows[0].rate_of_turn);
  EXPECT_TRUE(Poster("kvlcc2").thruster_rows.empty());
}

// The telegraph is the ship's: its rated revolutions come from the ship file's service speed
// (KVLCC2: no engine, so the self-propulsion rpm at 15.5 kn over 0.85^(1/3)), whatever --speed
// the sea-speed runs take. Same inputs, same arithmetic: equal to the last bit.
TEST(Poster, SpeedOptionDoesNotChangeTheTelegraph) {
  const PosterData& d = Poster("kvlcc2");
  const PosterData slow = BuildPoster(PrepareShip({Ship("kvlcc2"), "--speed", "10"}));
  const cli::Setup s = PrepareShip({Ship("kvlcc2")});
  EXPECT_EQ(d.telegraph_rated_n, s.context.n / std::cbrt(0.85));
  EXPECT_EQ(slow.telegraph_rated_n, d.telegraph_rated_n);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(slow.speeds[k].n, d.speeds[k].n) << k;
  // The approach is the --speed one, and a note says so.
  EXPECT_NEAR(slow.sea_speed / kKnot, 10, 1e-12);
  bool noted = false;
  for (const std::string& n : slow.notes) noted = noted || n.find("--speed") != std::string::npos;
  EXPECT_TRUE(noted);
}

// PCC at the sea-speed rpm in h/d 1.2 (10.8 m): 17.9 kn, Fnh 0.90, and `mmgkit turn pcc
// --depth 10.8 --speed 17.9` reports a negative under-keel clearance. The poster neither runs
// nor draws that turn: it marks it aground by squat, with the clearance in the notes; the
// slow-ahead shallow turn (Fnh about 0.43) is run.
TEST(Poster, ShallowRunAgroundBySquatIsFlaggedNotDrawn) {
  const PosterData& d = Poster("pcc");
  const PosterTurnSet& t = d.turns[2];
  EXPECT_TRUE(t.aground);
  EXPECT_TRUE(t.track[0].empty() && t.track[1].empty());
  EXPECT_FALSE(t.turn[0].tactical_diameter || t.turn[1].tactical_diameter);
  EXPECT_EQ(PosterTurnGap(t, 0), "\u2014 (aground by squat)");
  // The clearance is that of SquatAt at the approach (the run's highest speed).
  const Squat q =
      SquatAt(d.displacement, d.L, d.B, d.d, d.shallow_depth, t.approach.speed, BankDistances{});
  ASSERT_TRUE(t.ukc && t.Fnh);
  EXPECT_EQ(*t.ukc, d.shallow_depth - d.d - q.max_squat);
  EXPECT_TRUE(*t.Fnh > 0.7 || *t.ukc <= 0);
  // The turn command at that depth and speed says the same (report.cc AddEnvironmentToRun).
  char speed[32];
  std::snprintf(speed, sizeof speed, "%.6f", t.approach.speed / kKnot);
  const nlohmann::json j = RunCommand(
      "turn",
      {Ship("pcc"), "--depth", std::to_string(d.shallow_depth), "--speed", speed, "--json", "-"});
  EXPECT_NE(j.dump().find("least under-keel clearance -"), std::string::npos) << j.dump();
  bool noted = false;
  for (const std::string& n : d.notes)
    noted = noted ||
            (n.rfind(t.title + ": not run", 0) == 0 && n.find("touch bottom") != std::string::npos);
  EXPECT_TRUE(noted);
  // The slow-ahead shallow turn is run, with a positive clearance.
  ASSERT_TRUE(d.turns[3].ukc);
  EXPECT_GT(*d.turns[3].ukc, 0);
  EXPECT_TRUE(d.turns[3].turn[1].tactical_diameter);
  // The page says it (pdftotext).
  const fs::path p = fs::path(::testing::TempDir()) / "poster_aground.pdf";
  WritePoster(p.string(), d);
  const std::string text = Shell("pdftotext -raw '" + p.string() + "' -");
  fs::remove(p);
  EXPECT_NE(text.find("(aground by squat)"), std::string::npos) << text;
}

// A telegraph whose slow and half ahead give no revolutions has no steady approach there: the
// poster keeps the other runs and shows a dash with the reason in the notes.
TEST(Poster, UnstartableRunIsADashWithItsNote) {
  cli::Setup s = PrepareShip({Ship("kvlcc2")});
  s.file.ship.telegraph.slow_ahead = 0;
  s.file.ship.telegraph.half_ahead = 0;
  s.model.emplace(s.file.ship, s.environment);
  const PosterData d = BuildPoster(s);
  ASSERT_EQ(d.turns.size(), 4u);
  ASSERT_EQ(d.stops.size(), 4u);
  for (int k : {1, 3}) {
    EXPECT_FALSE(d.turns[k].not_run.empty()) << k;
    EXPECT_FALSE(d.turns[k].aground) << k;
    EXPECT_EQ(PosterTurnGap(d.turns[k], 1), "\u2014 (not run)") << k;
    EXPECT_TRUE(d.turns[k].track[1].empty()) << k;
  }
  EXPECT_FALSE(d.stops[1].not_run.empty());
  EXPECT_FALSE(d.stops[1].stopping);
  EXPECT_FALSE(d.stops[3].coast);
  // The others ran: the sea-speed turn is that of the unchanged ship.
  ASSERT_TRUE(d.turns[0].turn[1].tactical_diameter && d.stops[0].stopping);
  EXPECT_EQ(*d.turns[0].turn[1].tactical_diameter,
            *Poster("kvlcc2").turns[0].turn[1].tactical_diameter);
  auto noted = [&](const std::string& start) {
    for (const std::string& n : d.notes)
      if (n.rfind(start, 0) == 0 && n.find("no steady straight running") != std::string::npos)
        return true;
    return false;
  };
  EXPECT_TRUE(noted("Deep water, slow ahead: "));
  EXPECT_TRUE(noted("Crash stop from half ahead: not run: "));
  // The page draws it (nothing thrown) and shows the dash.
  const fs::path p = fs::path(::testing::TempDir()) / "poster_not_run.pdf";
  WritePoster(p.string(), d);
  const std::string text = Shell("pdftotext -raw '" + p.string() + "' -");
  fs::remove(p);
  EXPECT_NE(text.find("(not run)"), std::string::npos) << text;
}

TEST(Poster, PdfIsOneA3Page) {
  const fs::path p = fs::path(::testing::TempDir()) / "poster_test.pdf";
  fs::remove(p);
  WritePoster(p.string(), Poster("kvlcc2"));
  const std::string bytes = ReadFile(p);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(0, 4), "%PDF");
  const std::string info = Shell("pdfinfo '" + p.string() + "'");
  EXPECT_NE(info.find("Pages:           1\n"), std::string::npos) << info;
  // A3 landscape: 420 x 297 mm = 1190.55 x 841.89 pt.
  EXPECT_NE(info.find("1190.55 x 841.89 pts (A3)"), std::string::npos) << info;
  fs::remove(p);
}

// The printed page carries the run's numbers: pdftotext finds the deep-water tactical diameter,
// the crash stop's track reach and the 1st zig-zag overshoot as DrawPoster rounds them (whole
// metres, 0.1 deg).
TEST(Poster, PrintedNumbersAreTheRunsNumbers) {
  const PosterData& d = Poster("kvlcc2");
  const fs::path p = fs::path(::testing::TempDir()) / "poster_text.pdf";
  WritePoster(p.string(), d);
  const std::string text = Shell("pdftotext -raw '" + p.string() + "' -");
  fs::remove(p);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f m (%.1f L)", *d.turns[0].turn[1].tactical_diameter,
                *d.turns[0].turn[1].tactical_diameter / d.L);
  EXPECT_NE(text.find(buf), std::string::npos) << buf << "\n" << text;
  std::snprintf(buf, sizeof buf, "%.0f m (%.1f L)", *d.stops[0].stopping->track_reach,
                *d.stops[0].stopping->track_reach / d.L);
  EXPECT_NE(text.find(buf), std::string::npos) << buf;
  ASSERT_TRUE(d.zigzag && !d.zigzag->overshoots.empty());
  std::snprintf(buf, sizeof buf, "%.1f\u00b0", d.zigzag->overshoots[0] / kDeg);
  EXPECT_NE(text.find(buf), std::string::npos) << buf;
}

TEST(Poster, SvgIsXmlWithManyPaths) {
  const fs::path p = fs::path(::testing::TempDir()) / "poster_test.svg";
  fs::remove(p);
  WritePoster(p.string(), Poster("s175"));
  const std::string text = ReadFile(p);
  // xmllint parses it; its root element is <svg>.
  EXPECT_EQ(Shell("xmllint --noout '" + p.string() + "' && echo ok"), "ok\n");
  EXPECT_NE(Shell("xmllint --xpath 'name(/*)' '" + p.string() + "'").find("svg"),
            std::string::npos);
  std::size_t paths = 0;
  for (std::size_t k = text.find("<path"); k != std::string::npos; k = text.find("<path", k + 1))
    ++paths;
  // Eight tracks, dozens of outlines, grid lines and the glyphs of the text: hundreds.
  EXPECT_GT(paths, 200u);
  fs::remove(p);
}

TEST(Poster, ONRTTwinScrewDoesNotFail) {
  const PosterData& d = Poster("onrt");
  EXPECT_EQ(d.propellers, 2);
  EXPECT_FALSE(RenderPoster(d, "pdf").empty());
}

TEST(Poster, BadOutputIsRefusedAndLeavesNoFile) {
  const fs::path dir = fs::path(::testing::TempDir()) / "poster_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // An unknown extension: a usage error naming the accepted ones, before any simulation.
  try {
    Dispatch("poster", {Ship("kvlcc2"), "-o", (dir / "poster.png").string()});
    ADD_FAILURE() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(".pdf or .svg"), std::string::npos) << e.what();
  }
  // A folder that does not exist, and a target that is a folder.
  const PosterData& d = Poster("kvlcc2");
  EXPECT_THROW(WritePoster((dir / "missing" / "poster.pdf").string(), d), std::runtime_error);
  fs::create_directories(dir / "taken.pdf");
  EXPECT_THROW(WritePoster((dir / "taken.pdf").string(), d), std::runtime_error);
  // No poster and no temporary left behind.
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 0u);
  // Conditions other than the poster's are refused.
  EXPECT_THROW(
      Dispatch("poster", {Ship("kvlcc2"), "-o", (dir / "p.pdf").string(), "--depth", "30"}),
      UsageError);
  EXPECT_FALSE(fs::exists(dir / "p.pdf"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mmgkit::app::cli
