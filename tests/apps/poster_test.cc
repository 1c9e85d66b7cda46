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
