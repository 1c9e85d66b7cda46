// The mmgkit command line, run as a user runs it: exit codes, JSON keys, atomic outputs.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "tests/test_data.h"

namespace mmgkit {
namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string out;
};

// Runs `mmgkit ARGS` with standard error folded into standard output.
Result RunMmgkit(const std::string& args) {
  const std::string command = std::string(MMGKIT_BINARY) + " " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(Cli, TurnPrintsJsonWithTheIndices) {
  const Result r = RunMmgkit("turn kvlcc2 --rudder 35 --side port --json -");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"advance_L", "transfer_L", "tactical_diameter_L", "steady_speed_ratio",
                          "overshoots_deg", "imo"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["overshoots_deg"].is_array());
  EXPECT_GT(j["advance_L"].get<double>(), 2.0);
  EXPECT_EQ(j["first_side"], "port");
  EXPECT_TRUE(j["imo"]["tactical_diameter"]["pass"].is_boolean());
  EXPECT_EQ(j["conditions"]["propeller_revolutions_from"], "self-propulsion");
}

TEST(Cli, ZigZagOvershootsAndImo) {
  const Result r = RunMmgkit("zigzag kvlcc2 --rudder 10 --check 10 --first port --json -");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["overshoots_deg"].size(), 4u);
  EXPECT_TRUE(j["imo"].contains("first_overshoot_10_10"));
  EXPECT_TRUE(j["advance_L"].is_null());
}

TEST(Cli, HelpAndUsageErrors) {
  for (const char* cmd : {"turn", "zigzag", "standard", "analyze", "estimate", "sensitivity"}) {
    const Result h = RunMmgkit(std::string(cmd) + " --help");
    EXPECT_EQ(h.status, 0) << cmd;
    EXPECT_NE(h.out.find("mmgkit " + std::string(cmd)), std::string::npos) << h.out;
  }
  EXPECT_EQ(RunMmgkit("").status, 2);
  EXPECT_EQ(RunMmgkit("fly kvlcc2").status, 2);
  EXPECT_EQ(RunMmgkit("turn kvlcc2 --rudder").status, 2);
  EXPECT_EQ(RunMmgkit("turn kvlcc2 --side up").status, 2);
  EXPECT_EQ(RunMmgkit("turn kvlcc2 --no-such-option 1").status, 2);
  EXPECT_EQ(RunMmgkit("analyze some.dat").status, 2);  // no length
}

TEST(Cli, BadShipFileIsARuntimeErrorAndLeavesNoOutput) {
  const fs::path dir = fs::path(::testing::TempDir()) / "cli_bad_ship";
  fs::create_directories(dir);
  std::ifstream in(test::DataPath("ships/kvlcc2.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("Y_v: {value: -0.315"), 19, "Y_v: {value: +0.315");
  std::ofstream((dir / "bad.yaml").string()) << text;
  const fs::path csv = dir / "out.csv";
  fs::remove(csv);
  const Result r = RunMmgkit("turn " + (dir / "bad.yaml").string() + " --csv " + csv.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("hull.Y_v: expected a negative value"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(csv));
  EXPECT_EQ(RunMmgkit("turn /nonexistent.yaml").status, 1);
}

TEST(Cli, DivergingRunFailsWithoutWritingOutput) {
  const fs::path csv = fs::path(::testing::TempDir()) / "diverged.csv";
  fs::remove(csv);
  const Result r = RunMmgkit("turn kvlcc2 --dt 1000 --csv " + csv.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("diverged"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(csv));
}

TEST(Cli, AnalyzeMeasuredAndSimulatedLogs) {
  MMGKIT_SKIP_WITHOUT_SHARED();
  const Result m = RunMmgkit(
      "analyze " + test::SharedPath("data/kvlcc2_simman2008/MARIN_FREE_KVLCC2_zz_10_m.dat") +
      " --length 320 --json -");
  ASSERT_EQ(m.status, 0) << m.out;
  const nlohmann::json j = nlohmann::json::parse(m.out);
  EXPECT_EQ(j["manoeuvre"], "zigzag");
  EXPECT_NEAR(j["overshoots_deg"][0].get<double>(), 9.3, 0.5);  // kvlcc2_mmg.md

  // A simulated CSV analysed again gives the indices the simulation reported.
  const fs::path csv = fs::path(::testing::TempDir()) / "turn.csv";
  const Result t = RunMmgkit("turn kvlcc2 --json - --csv " + csv.string());
  ASSERT_EQ(t.status, 0) << t.out;
  const Result a = RunMmgkit("analyze " + csv.string() + " --ship kvlcc2 --json -");
  ASSERT_EQ(a.status, 0) << a.out;
  const nlohmann::json jt = nlohmann::json::parse(t.out), ja = nlohmann::json::parse(a.out);
  EXPECT_NEAR(ja["tactical_diameter_L"].get<double>(), jt["tactical_diameter_L"].get<double>(),
              1e-6);
  EXPECT_NEAR(ja["advance_L"].get<double>(), jt["advance_L"].get<double>(), 1e-6);
}

// Issue 3: `mmgkit estimate` writes a complete ship file that the simulation commands take, and
// they take the particulars file directly too, with the same result.
TEST(Cli, EstimateWritesAShipFileAndParticularsSimulateDirectly) {
  const fs::path ship = fs::path(::testing::TempDir()) / "estimated.yaml";
  fs::remove(ship);
  const Result e = RunMmgkit("estimate kvlcc2_particulars -o " + ship.string());
  ASSERT_EQ(e.status, 0) << e.out;
  EXPECT_NE(e.out.find("hull.Y_v"), std::string::npos);
  EXPECT_NE(e.out.find("estimated: Kijima"), std::string::npos);
  // Angles in the units people use, as ship files give them (not rad and rad/s).
  EXPECT_NE(e.out.find("particulars.rudder_max             35 deg "), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("deg/s"), std::string::npos);
  ASSERT_TRUE(fs::exists(ship));
  const Result a = RunMmgkit("turn " + ship.string() + " --json -");
  const Result b = RunMmgkit("turn kvlcc2_particulars --json -");
  ASSERT_EQ(a.status, 0) << a.out;
  ASSERT_EQ(b.status, 0) << b.out;
  const nlohmann::json ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  // The ship file carries 10 significant digits.
  EXPECT_NEAR(ja["tactical_diameter_L"].get<double>(), jb["tactical_diameter_L"].get<double>(),
              1e-6);
  EXPECT_EQ(RunMmgkit("estimate kvlcc2").status, 1);  // a ship file, not particulars
  EXPECT_EQ(RunMmgkit("estimate kvlcc2_particulars --hull nonsense").status, 2);
}

// 3.111 L: KVLCC2's starboard 35 deg tactical diameter, which an independent Python
// implementation of Y&Y 2015 also gives (the issue 2 note).
TEST(Cli, SensitivityTable) {
  const Result r = RunMmgkit("sensitivity kvlcc2 --step 10");
  ASSERT_EQ(r.status, 0) << r.out;
  // Both sides (port 3.096 L, also the issue 2 note's figure), so that the asymmetric
  // coefficients of each side show.
  EXPECT_NE(r.out.find("baseline (port / starboard): tactical diameter 3.096 / 3.111 L"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("interaction.epsilon"), std::string::npos);
  for (const char* side_coefficient : {"interaction.gamma_R_neg", "interaction.C_2_neg"}) {
    const std::size_t at = r.out.find(side_coefficient);
    ASSERT_NE(at, std::string::npos) << side_coefficient;
    const std::string line = r.out.substr(at, r.out.find('\n', at) - at);
    EXPECT_EQ(line.find("+0.0000 +0.0000 +0.0000 +0.0000"), std::string::npos)
        << "no effect on either side: " << line;
  }
}

TEST(Cli, IdentifyCaptiveWritesAFittedShipFile) {
  MMGKIT_SKIP_WITHOUT_SHARED();
  const fs::path out = fs::path(::testing::TempDir()) / "fitted.yaml";
  fs::remove(out);
  const Result r =
      RunMmgkit("identify captive " + test::SharedPath("data/kvlcc2_simman2008/captive.csv") +
                " --ship kvlcc2 --scale 45.714 --fit hull.Y_v,hull.N_v -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("iteration   1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("hull.Y_v"), std::string::npos);
  ASSERT_TRUE(fs::exists(out));
  std::ifstream in(out.string());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("identified from"), std::string::npos);
  const Result t = RunMmgkit("turn " + out.string() + " --json -");
  EXPECT_EQ(t.status, 0) << t.out;
  // Usage (the names) is checked before the files: a missing file with good names is 1.
  EXPECT_EQ(RunMmgkit("identify captive x.csv --ship kvlcc2 --fit hull.Y_v").status, 1);
  EXPECT_EQ(RunMmgkit("identify captive x.csv --ship kvlcc2 --fit hull.nothing").status, 2);
  EXPECT_EQ(RunMmgkit("identify captive " + test::SharedPath("data/kvlcc2_simman2008/captive.csv") +
                      " --ship kvlcc2 --fit hull.nothing")
                .status,
            2);
}

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p.string());
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(Cli, StandardSetWritesTheReport) {
  const fs::path dir = fs::path(::testing::TempDir()) / "standard";
  fs::remove_all(dir);
  const Result r = RunMmgkit("standard kvlcc2 -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  // One zig-zag figure per first side, so that neither hides the other's overshoots.
  for (const char* f :
       {"report.html", "summary.json", "turning.svg", "zigzag_10_port_first.svg",
        "zigzag_10_starboard_first.svg", "zigzag_20_port_first.svg",
        "zigzag_20_starboard_first.svg", "turn_35_port.csv", "turn_35_starboard.csv",
        "zigzag_10_port_first.csv", "zigzag_20_starboard_first.csv"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  // The figures mark what MSC.137(76) judges.
  const std::string zz = ReadAll(dir / "zigzag_10_port_first.svg");
  EXPECT_NE(zz.find("overshoot 2: "), std::string::npos);
  EXPECT_NE(zz.find("check angle +/-10 deg"), std::string::npos);
  const std::string turn = ReadAll(dir / "turning.svg");
  EXPECT_NE(turn.find("tactical diameter 3.10 L"), std::string::npos);
  EXPECT_NE(turn.find("advance 3.09 L, transfer 1.33 L"), std::string::npos);
  std::ifstream in((dir / "summary.json").string());
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["runs"].size(), 8u);  // 2 turns, 4 zig-zags, the crash stop, the spiral
}

// Hostile input at the command line (issue "Hostile input", items 4 to 7).

bool HasTemporaries(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".mmgkit-") != std::string::npos) return true;
  return false;
}

// `turn --csv ok.csv --json /nonexistent/x.json` wrote ok.csv and exited 1: a set is all or
// nothing.
TEST(CliOutputs, ASetIsCommittedAllOrNothing) {
  const fs::path dir = fs::path(::testing::TempDir()) / "cli_set";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Result r =
      RunMmgkit("turn kvlcc2 --csv " + (dir / "ok.csv").string() + " --json /nonexistent/x.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("/nonexistent/x.json: cannot create a file in its folder"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir / "ok.csv"));
  EXPECT_FALSE(HasTemporaries(dir));
}

// A blocked `standard` rerun left new CSVs beside the old report.
TEST(CliOutputs, BlockedStandardRerunLeavesTheOldSet) {
  const fs::path dir = fs::path(::testing::TempDir()) / "cli_blocked";
  fs::remove_all(dir);
  fs::create_directories(dir / "report.html");  // a folder where the report must go
  std::ofstream((dir / "turn_35_port.csv").string()) << "old\n";
  const Result r = RunMmgkit("standard kvlcc2 -o " + dir.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("report.html: is a directory"), std::string::npos) << r.out;
  EXPECT_EQ(ReadAll(dir / "turn_35_port.csv"), "old\n");
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
  EXPECT_FALSE(HasTemporaries(dir));
}

// As root, `--csv` onto a device node replaced it with a regular file. A FIFO stands in for the
// device here (written in place, never replaced), read by a thread as `cat` would.
TEST(CliOutputs, NonRegularTargetIsWrittenNotReplaced) {
  const fs::path fifo = fs::path(::testing::TempDir()) / "cli_fifo";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] {
    std::ifstream in(fifo.string());
    got.assign((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  });
  const Result r = RunMmgkit("turn kvlcc2 --json " + fifo.string());
  // Should mmgkit fail before opening the FIFO, the reader still waits in open(): a writer that
  // opens and closes releases it, so the test fails instead of hanging.
  const int release = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
  if (release >= 0) ::close(release);
  reader.join();
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_NE(got.find("tactical_diameter_L"), std::string::npos);
  fs::remove(fifo);
}

TEST(CliHostile, NonFiniteNumbersAndTinySteps) {
  const Result inf = RunMmgkit("analyze x.dat --length inf");
  EXPECT_EQ(inf.status, 2);
  EXPECT_NE(inf.out.find("--length must be a finite number, got inf"), std::string::npos)
      << inf.out;
  const Result dt = RunMmgkit("turn kvlcc2 --dt 1e-300");
  EXPECT_EQ(dt.status, 1);
  EXPECT_NE(dt.out.find("stopped after 1000000 steps"), std::string::npos) << dt.out;
}

// The SIMMAN model's data fitted to the full-scale ship without --scale gave Y_v = -27 at
// rms 123 and exit 0.
TEST(CliHostile, CaptiveScaleMismatchIsRefused) {
  MMGKIT_SKIP_WITHOUT_SHARED();
  const std::string data = test::SharedPath("data/kvlcc2_simman2008/captive.csv");
  const Result r = RunMmgkit("identify captive " + data + " --ship kvlcc2 --fit hull.Y_v");
  EXPECT_EQ(r.status, 2);  // a usage error: the scale must be given
  EXPECT_NE(r.out.find("the data look like a model of scale 1:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("give --scale LAMBDA"), std::string::npos) << r.out;
  const Result forced =
      RunMmgkit("identify captive " + data + " --ship kvlcc2 --fit hull.Y_v --scale 1");
  EXPECT_NE(forced.out.find("warning: " + data + ": the data look like"), std::string::npos);
}

// A Latin-1 byte in a name (here the log's file name, which becomes the run's id) made --json
// fail after the analysis with a JSON library error.
TEST(CliHostile, Latin1NameStillGivesJson) {
  const fs::path path = fs::path(::testing::TempDir()) / "latin1_\xe4.dat";
  {
    std::ofstream out(path.string());
    out << "MARIN\nFahrt \xe4\n\n";
    for (int i = 0; i < 400; ++i) {
      const double t = 0.5 * i, delta = i < 20 ? 0.0 : -35.0;
      out << t << "\t0\t0\t0\t" << (i < 20 ? 0.0 : 0.5 * (i - 20)) << "\t7.9\t0\t0\t0\t" << delta
          << "\t91\n";
    }
  }
  const Result r = RunMmgkit("analyze " + path.string() + " --length 320 --json -");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["id"], "latin1_\xef\xbf\xbd");  // U+FFFD
}

// Outputs that must not mislead (issue "What a new user trips over", items 1 to 6, 9).
TEST(CliTruthful, VerdictsBelowTheTestSpeedAreNotApplicable) {
  const Result r = RunMmgkit("zigzag kvlcc2 --speed 8 --json -");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* k :
       {"initial_turning_track", "first_overshoot_10_10", "second_overshoot_10_10"}) {
    EXPECT_EQ(j["imo"][k]["status"], "not applicable") << k;
    EXPECT_TRUE(j["imo"][k]["pass"].is_null()) << k;
    EXPECT_NE(j["imo"][k]["reason"].get<std::string>().find("test speed"), std::string::npos);
  }
  EXPECT_EQ(j["mmgkit_version"], MMGKIT_VERSION);
  const Result ok = RunMmgkit("zigzag kvlcc2 --json -");
  const nlohmann::json k = nlohmann::json::parse(ok.out);
  EXPECT_EQ(k["imo"]["first_overshoot_10_10"]["status"], "pass");
  // KVLCC2's file states full load and even keel: nothing conditional about its verdicts. The
  // particulars file states no loading condition and its coefficients are estimates: both said.
  EXPECT_EQ(k["imo_conditions"]["caveat"], "");
  const Result e = RunMmgkit("zigzag kvlcc2_particulars --json -");
  ASSERT_EQ(e.status, 0) << e.out;
  const std::string caveat =
      nlohmann::json::parse(e.out)["imo_conditions"]["caveat"].get<std::string>();
  EXPECT_NE(caveat.find("loading condition"), std::string::npos) << caveat;
  EXPECT_NE(caveat.find("coefficients estimated from particulars"), std::string::npos) << caveat;
}

// With the crash stop in the set every criterion of MSC.137(76) is evaluated, so the overall
// verdict is given; for KVLCC2 (Y&Y 2015, full load and even keel, at its test speed) it passes,
// with the caveat that the model is of the ship's standard conditions as the file states them.
TEST(CliTruthful, StandardSetGivesTheOverallVerdictWithItsStoppingRun) {
  const fs::path dir = fs::path(::testing::TempDir()) / "cli_overall";
  fs::remove_all(dir);
  const Result r = RunMmgkit("standard kvlcc2 -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("IMO MSC.137(76) overall: PASS: every criterion met"), std::string::npos)
      << r.out;
  const nlohmann::json s = nlohmann::json::parse(ReadAll(dir / "summary.json"));
  EXPECT_TRUE(s["imo_overall"]["given"].get<bool>());
  EXPECT_TRUE(s["imo_overall"]["pass"].get<bool>());
  bool stopping = false;
  for (const nlohmann::json& run : s["runs"])
    if (run["manoeuvre"] == "stopping") {
      stopping = true;
      EXPECT_EQ(run["imo"]["stopping_track_reach"]["status"], "pass");
    }
  EXPECT_TRUE(stopping);
  EXPECT_TRUE(fs::exists(dir / "stop_full_astern.csv"));
  EXPECT_TRUE(fs::exists(dir / "spiral.csv"));
}

TEST(CliTruthful, OrdersTheGearCannotGiveAreRefused) {
  const Result over = RunMmgkit("turn kvlcc2 --rudder 40");
  EXPECT_EQ(over.status, 2);
  EXPECT_NE(over.out.find("--rudder 40 deg exceeds the steering gear's limit of 35 deg"),
            std::string::npos)
      << over.out;
  const Result zz = RunMmgkit("zigzag kvlcc2 --rudder 40");
  EXPECT_EQ(zz.status, 2);
  const Result negative = RunMmgkit("turn kvlcc2 --rudder -35");
  EXPECT_EQ(negative.status, 2);
  EXPECT_NE(negative.out.find("choose the side with --side"), std::string::npos) << negative.out;
  EXPECT_EQ(RunMmgkit("zigzag kvlcc2 --rudder -10").status, 2);
}

// --rps is full scale like --speed: the same full-scale order gives the same non-dimensional
// turn at model scale.
TEST(CliTruthful, ScaledRunTakesFullScaleOrders) {
  const Result full = RunMmgkit("turn kvlcc2 --rpm 105 --json -");
  const Result model = RunMmgkit("turn kvlcc2 --rpm 105 --scale 45.714 --json -");
  ASSERT_EQ(full.status, 0) << full.out;
  ASSERT_EQ(model.status, 0) << model.out;
  const nlohmann::json a = nlohmann::json::parse(full.out), b = nlohmann::json::parse(model.out);
  // Froude similarity: the same indices in L (to the RK4 step's accuracy, 1e-5 L).
  EXPECT_NEAR(a["tactical_diameter_L"].get<double>(), b["tactical_diameter_L"].get<double>(), 1e-4);
  EXPECT_NEAR(b["conditions"]["propeller_rpm"].get<double>(), 105 * std::sqrt(45.714), 1e-6);
}

TEST(CliTruthful, AnalyzeRefusesTheWrongManoeuvreType) {
  MMGKIT_SKIP_WITHOUT_SHARED();
  const Result r = RunMmgkit(
      "analyze " + test::SharedPath("data/kvlcc2_simman2008/MARIN_FREE_KVLCC2_tc_35_m.dat") +
      " --length 320 --type zigzag");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("the rudder never reverses in this log: not a zig-zag"), std::string::npos)
      << r.out;
}

// Four MARIN logs, 200 iterations: not converged, N_r on its bound, and still exit 0 with a ship
// file. Here 2 iterations cannot converge: exit 1, no file, unless accepted; the file records it.
TEST(CliTruthful, UnconvergedFitIsNotAResult) {
  MMGKIT_SKIP_WITHOUT_SHARED();
  const fs::path out = fs::path(::testing::TempDir()) / "unconverged.yaml";
  fs::remove(out);
  const std::string args =
      "identify trials kvlcc2 --log " +
      test::SharedPath("data/kvlcc2_simman2008/MARIN_FREE_KVLCC2_tc_35_m.dat") +
      " --fit hull.N_r,hull.Y_v --max-iterations 2 -o " + out.string();
  const Result r = RunMmgkit(args);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("*** THE FIT IS NOT A RESULT: NOT converged after"), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(out));
  const Result accepted = RunMmgkit(args + " --accept-unconverged");
  EXPECT_EQ(accepted.status, 0) << accepted.out;
  EXPECT_NE(ReadAll(out).find("accepted with --accept-unconverged"), std::string::npos);
}

TEST(CliTruthful, VersionHelpDefaultsAndPortableFolder) {
  const Result v = RunMmgkit("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out, std::string("mmgkit ") + MMGKIT_VERSION + "\n");
  const Result h = RunMmgkit("identify trials --help");
  EXPECT_NE(h.out.find("(=0.02)"), std::string::npos) << h.out;
  EXPECT_EQ(h.out.find("0.0200000"), std::string::npos) << h.out;
  const fs::path dir = fs::path(::testing::TempDir()) / "cli_portable";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cmd = "cd " + dir.string() + " && " + std::string(MMGKIT_BINARY) +
                          " standard kvlcc2_particulars > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(fs::exists(dir / "mmgkit-output" / "KVLCC2_particulars" / "report.html"));
}

// Review findings: a failing device target leaves the regular files untouched; a replaced file
// keeps its permissions; a dangling symbolic link stays a link, its target written.
TEST(CliOutputs, FailingDeviceLeavesTheRegularFiles) {
  const fs::path dir = fs::path(::testing::TempDir()) / "cli_full";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Result r = RunMmgkit("turn kvlcc2 --csv " + (dir / "a.csv").string() + " --json /dev/full");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("/dev/full: write failed"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "a.csv"));
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  EXPECT_FALSE(HasTemporaries(dir));
}

TEST(CliOutputs, PermissionsAndSymbolicLinksAreKept) {
  const fs::path dir = fs::path(::testing::TempDir()) / "cli_links";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream((dir / "private.json").string()) << "old\n";
  fs::permissions(dir / "private.json", fs::perms::owner_read | fs::perms::owner_write);
  fs::create_symlink("target.json", dir / "link.json");  // dangling until written
  ASSERT_EQ(RunMmgkit("turn kvlcc2 --json " + (dir / "private.json").string()).status, 0);
  ASSERT_EQ(RunMmgkit("turn kvlcc2 --json " + (dir / "link.json").string()).status, 0);
  EXPECT_EQ(fs::status(dir / "private.json").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  EXPECT_NE(ReadAll(dir / "target.json").find("tactical_diameter_L"), std::string::npos);
}

}  // namespace
}  // namespace mmgkit

namespace mmgkit {
namespace {

// The bundled scenarios run to their planned end (the canal transit to its end order, the
// berthing to the quay, which she reaches at under 0.5 m/s), with the clearances in the summary.
TEST(CliScenario, BundledScenariosRun) {
  Result r = RunMmgkit("run " + test::DataPath("scenarios/canal_transit.yaml") + " --json -");
  ASSERT_EQ(r.status, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NE(j["end"].get<std::string>().find("end order"), std::string::npos) << j["end"];
  EXPECT_GT(j["min_bank_clearance_m"].get<double>(), 0);
  EXPECT_GT(j["min_under_keel_clearance_m"].get<double>(), 0);
  r = RunMmgkit("run " + test::DataPath("scenarios/berthing.yaml") + " --json -");
  ASSERT_EQ(r.status, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  EXPECT_NE(j["end"].get<std::string>().find("bank contact"), std::string::npos) << j["end"];
  EXPECT_LT(j["final"]["speed_m_s"].get<double>(), 0.5);
  // The chart shows the quay, the track and the grid's contour at the draught (the 8 m shoal
  // under an 8.5 m draught); the history plot the clearances.
  const fs::path dir = fs::temp_directory_path() / "mmgkit_cli_scenario";
  fs::create_directories(dir);
  r = RunMmgkit("run berthing --svg " + (dir / "chart.svg").string() + " --history-svg " +
                (dir / "history.svg").string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream chart(dir / "chart.svg"), history(dir / "history.svg");
  const std::string c((std::istreambuf_iterator<char>(chart)), std::istreambuf_iterator<char>());
  const std::string h((std::istreambuf_iterator<char>(history)), std::istreambuf_iterator<char>());
  for (const char* label : {"quay (toe line)", "track of midship", "depth = draught"})
    EXPECT_NE(c.find(label), std::string::npos) << label;
  EXPECT_NE(h.find("under-keel clearance [m]"), std::string::npos);
  fs::remove_all(dir);
}

// --depth turns every manoeuvre into a shallow-water one and says so; a depth at the keel is a
// usage error, not a run.
TEST(CliScenario, DepthOption) {
  Result r = RunMmgkit("turn kvlcc2 --depth 31.2 --json -");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["conditions"]["water_depth_m"].get<double>(), 31.2);
  EXPECT_EQ(j["imo"]["tactical_diameter"]["status"], "not applicable");  // MSC/Circ.1053: h/d >= 4
  // ICORELS squat at 15.5 kn in 25 m: 2.21 m (S = 2.4 nabla/L^2 Fnh^2/sqrt(1 - Fnh^2)).
  r = RunMmgkit("turn kvlcc2 --depth 25");
  EXPECT_NE(r.out.find("least under-keel clearance 1.99 m"), std::string::npos) << r.out;
  r = RunMmgkit("turn kvlcc2 --depth 20");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("aground"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace mmgkit

namespace mmgkit {
namespace {

// Wind and waves on a manoeuvre command: the approach is the steady run in them (its check helm
// printed), the IMO verdicts are not applicable outside a calm environment, and a ship without
// above-water areas refuses --wind with the reason.
TEST(CliEnvironment, WindAndWavesOnAManoeuvre) {
  Result r = RunMmgkit("turn kvlcc2 --wind 20 --wind-from 90 --json -");
  ASSERT_EQ(r.status, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NE(j["conditions"]["disturbance"].get<std::string>().find("check helm"),
            std::string::npos);
  EXPECT_EQ(j["imo"]["tactical_diameter"]["status"], "not applicable");
  r = RunMmgkit("turn s175 --wind 20");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("has no wind section"), std::string::npos) << r.out;
  // Regular head waves: added resistance costs speed before the execute.
  r = RunMmgkit("zigzag kvlcc2 --wave-height 4 --wave-period 9 --wave-from 0");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("approach in the wind and waves"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wave drift coefficients estimated"), std::string::npos) << r.out;
  r = RunMmgkit("turn kvlcc2 --wave-height 4");
  EXPECT_EQ(r.status, 2) << r.out;
}

// Speeds take a unit: 2kn is 1852 x 2 / 3600 m/s (the track drifts by the same current).
TEST(CliEnvironment, CurrentWithAUnitIsTheSameCurrent) {
  Result a = RunMmgkit("turn kvlcc2 --current 2kn --current-from 90 --json -");
  Result b = RunMmgkit("turn kvlcc2 --current 1.028888888888889m/s --current-from 90 --json -");
  ASSERT_EQ(a.status, 0) << a.out;
  ASSERT_EQ(b.status, 0) << b.out;
  const nlohmann::json ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_NEAR(ja["conditions"]["current_east_m_s"].get<double>(),
              jb["conditions"]["current_east_m_s"].get<double>(), 1e-12);
  // A bare number is m/s, with a warning (it was knots before wind came in).
  const Result bare = RunMmgkit("turn kvlcc2 --current 1 --current-from 90");
  EXPECT_EQ(bare.status, 0) << bare.out;
  EXPECT_NE(bare.out.find("is read as m/s"), std::string::npos) << bare.out;
  const Result bad = RunMmgkit("turn kvlcc2 --current 2furlongs");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("must be a speed"), std::string::npos) << bad.out;
}

// checkhelm: every case, and a limit per direction; the balance in calm water's direction of
// a following wind needs no helm (a port-starboard symmetric ship, wind from astern).
TEST(CliEnvironment, CheckHelmTableAndLimits) {
  const Result r = RunMmgkit("checkhelm pcc --ratios 2,4 --step 45 --thrusters --json -");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["cases"].size(), 2u * 5u * 2u);  // 2 ratios, 5 directions, with and without
  EXPECT_EQ(j["limits"].size(), 5u * 2u);
  for (const auto& c : j["cases"]) {
    if (c["wind_from_deg"].get<double>() == 180 && c["found"].get<bool>()) {
      EXPECT_NEAR(c["rudder_deg"].get<double>(), 0, 0.05);
    }
  }
  EXPECT_EQ(RunMmgkit("checkhelm s175").status, 2);  // no windage
}

// The bundled course-keeping run reports its statistics; the same run twice gives the same
// JSON (seeded gusts and sea).
TEST(CliEnvironment, CourseKeepingStatisticsAreReproducible) {
  const Result a = RunMmgkit("run tanker_course_keeping --json -");
  ASSERT_EQ(a.status, 0) << a.out;
  const nlohmann::json j = nlohmann::json::parse(a.out);
  const nlohmann::json& k = j["course_keeping"];
  EXPECT_GT(k["rms_heading_error_deg"].get<double>(), 0);
  EXPECT_GT(k["rudder_movements_per_hour"].get<double>(), 0);
  EXPECT_GT(k["speed_loss_kn"].get<double>(), 0);
  EXPECT_GT(k["added_power_percent"].get<double>(), 0);
  EXPECT_EQ(RunMmgkit("run tanker_course_keeping --json -").out, a.out);
  for (const char* s : {"car_carrier_beam_wind", "tanker_port_entry"})
    EXPECT_EQ(RunMmgkit(std::string("run ") + s).status, 0) << s;
}

}  // namespace
}  // namespace mmgkit

namespace mmgkit {
namespace {

// `compare` on a log the model itself made: the replay and the model's own manoeuvre both give
// back the simulated run's indices (the same equations, the log's own inputs and execute).
TEST(Cli, CompareASimulatedLogWithItsOwnModel) {
  const fs::path csv = fs::path(::testing::TempDir()) / "compare_turn.csv";
  const Result t = RunMmgkit("turn kvlcc2 --dt 1 --json - --csv " + csv.string());
  ASSERT_EQ(t.status, 0) << t.out;
  const nlohmann::json jt = nlohmann::json::parse(t.out);
  const Result c = RunMmgkit("compare kvlcc2 " + csv.string() + " --dt 1 --json -");
  ASSERT_EQ(c.status, 0) << c.out;
  const nlohmann::json j = nlohmann::json::parse(c.out)["runs"][0];
  EXPECT_EQ(j["type"], "turn");
  EXPECT_TRUE(j["complete"].get<bool>());
  bool found = false;
  for (const auto& i : j["indices"])
    if (i["key"] == "tactical_diameter_L") {
      found = true;
      const double td = jt["tactical_diameter_L"].get<double>();
      // The CSV holds 7 significant digits; the replay interpolates the rudder ramp linearly
      // between 1 s samples (replay_test.cc): far below the 0.01 L a reader can see.
      EXPECT_NEAR(i["measured"].get<double>(), td, 1e-6);
      EXPECT_NEAR(i["replayed"].get<double>(), td, 1e-3);
      EXPECT_NEAR(i["predicted"].get<double>(), td, 1e-3);
    }
  EXPECT_TRUE(found);
  EXPECT_LT(j["errors"]["rms_heading_deg"].get<double>(), 0.01);
}

// -o in the logs' own folder: the outputs are named RUN.compare.*, and a name that would be a log
// read is refused before anything is written.
TEST(Cli, CompareNeverOverwritesALog) {
  const fs::path dir = fs::path(::testing::TempDir()) / "compare_in_place";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path log = dir / "turn.csv";
  ASSERT_EQ(RunMmgkit("turn kvlcc2 --dt 2 --csv " + log.string()).status, 0);
  const auto size = fs::file_size(log);
  ASSERT_EQ(RunMmgkit("compare kvlcc2 " + log.string() + " -o " + dir.string()).status, 0);
  EXPECT_EQ(fs::file_size(log), size);
  ASSERT_TRUE(fs::exists(dir / "turn.compare.csv"));
  const auto written = fs::file_size(dir / "turn.compare.csv");
  // a.csv's output would be the second log, a.compare.csv.
  fs::copy_file(log, dir / "a.csv");
  fs::copy_file(log, dir / "a.compare.csv");
  const auto log_size = fs::file_size(dir / "a.compare.csv");
  const Result r = RunMmgkit("compare kvlcc2 " + (dir / "a.csv").string() + " " +
                             (dir / "a.compare.csv").string() + " -o " + dir.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("would overwrite the log"), std::string::npos) << r.out;
  EXPECT_EQ(fs::file_size(dir / "turn.compare.csv"), written);
  EXPECT_EQ(fs::file_size(dir / "a.compare.csv"), log_size);
}

// `validate` writes the report with every run's figure and both scatter plots; a bad --case
// is a usage error and writes nothing.
TEST(Cli, ValidateWritesTheReport) {
  MMGKIT_SKIP_WITHOUT_SHARED();
  const fs::path dir = fs::path(::testing::TempDir()) / "validation";
  fs::remove_all(dir);
  const std::string D = test::SharedPath("data/kvlcc2_simman2008/MARIN_FREE_KVLCC2_");
  const Result r =
      RunMmgkit("validate kvlcc2 " + D + "tc_35_m.dat " + D + "zz_10_m.dat -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f :
       {"report.html", "tactical_diameter.svg", "overshoots.svg",
        "MARIN_FREE_KVLCC2_tc_35_m.compare.svg", "MARIN_FREE_KVLCC2_zz_10_m.compare.svg",
        "MARIN_FREE_KVLCC2_zz_10_m.compare.csv", "validation.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ifstream in(dir / "report.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("src=\"MARIN_FREE_KVLCC2_zz_10_m.compare.svg\""), std::string::npos);
  EXPECT_NE(html.find("1st overshoot"), std::string::npos);
  const fs::path bad = fs::path(::testing::TempDir()) / "validation_bad";
  fs::remove_all(bad);
  EXPECT_EQ(
      RunMmgkit("validate kvlcc2 " + D + "tc_35_m.dat --case kvlcc2 -o " + bad.string()).status, 2);
  EXPECT_FALSE(fs::exists(bad / "report.html"));
}

// identify trials --asymmetry --validate: the held-out table is printed, the fitted file carries
// N_T and the fit's covariance, and `turn --uncertainty` propagates it (the two methods agree to
// the sampling error of 300 draws, 1/sqrt(2 x 299) = 4 %, taken as 15 % for the linearisation's
// own error on the small curvature of the index).
TEST(Cli, IdentifyTrialsValidatesAndCarriesTheUncertainty) {
  MMGKIT_SKIP_WITHOUT_SHARED();
  const std::string D = test::SharedPath("data/kvlcc2_simman2008/MARIN_FREE_KVLCC2_");
  const fs::path out = fs::path(::testing::TempDir()) / "fitted_validate.yaml";
  fs::remove(out);
  const Result r = RunMmgkit("identify trials kvlcc2 --log " + D + "tc_35_m.dat --log " + D +
                             "zz_10_m.dat --fit hull.N_v,hull.N_r --asymmetry --validate " + D +
                             "zz_-10_m.dat -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("held-out logs (not fitted)"), std::string::npos);
  EXPECT_NE(r.out.find("held-out indices better"), std::string::npos);
  EXPECT_NE(r.out.find("serially correlated residuals"), std::string::npos);
  std::ifstream in(out);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(file.find("propeller_lateral:"), std::string::npos);
  EXPECT_NE(file.find("uncertainty:"), std::string::npos);
  const Result u = RunMmgkit("zigzag " + out.string() + " --uncertainty --samples 300");
  ASSERT_EQ(u.status, 0) << u.out;
  const std::size_t at = u.out.find("first overshoot [deg]");
  ASSERT_NE(at, std::string::npos) << u.out;
  std::istringstream row(u.out.substr(at + 21));
  double nominal = 0, linear = 0, mean = 0, sampled = 0;
  std::string pm;
  row >> nominal >> linear >> mean >> pm >> sampled;
  EXPECT_GT(linear, 0);
  EXPECT_NEAR(sampled, linear, 0.15 * linear) << u.out;
  EXPECT_EQ(RunMmgkit("zigzag kvlcc2 --uncertainty").status, 2);  // no section: usage error
}

}  // namespace
}  // namespace mmgkit
