// The Esso Osaka pond logs (FRT-DS-ESSO, NAOE-5thLab, CC BY-NC-SA 4.0; Wakita et al. 2022,
// doi:10.1007/s00773-021-00867-1; Miyauchi et al. 2022, doi:10.1007/s00773-022-00889-3), read in
// place from ../shared/data/esso_osaka_frt: every run reads, and the conventions of
// trial_log.h (ReadFrtLog) hold on the data; hand-written bad files give the exact errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "mmgkit/database/input_error.h"
#include "mmgkit/database/trial_log.h"
#include "mmgkit/simulate/model.h"
#include "tests/test_data.h"

namespace mmgkit {
namespace {

constexpr double kDeg = kPi / 180;
const char* const kFolder = "data/esso_osaka_frt";

std::vector<std::string> AllRuns() {
  std::vector<std::string> runs;
  for (const char* sub : {"berthing", "random", "turning", "zigzag"})
    for (const auto& e :
         std::filesystem::directory_iterator(test::SharedPath(std::string(kFolder) + "/" + sub)))
      if (e.path().extension() == ".csv") runs.push_back(e.path().string());
  std::sort(runs.begin(), runs.end());
  return runs;
}

std::string RunPath(const std::string& rel) {
  return test::SharedPath(std::string(kFolder) + "/" + rel + ".csv");
}

// The file's rows as numbers (the test's own reading: no shift, empty rows skipped).
std::vector<std::vector<double>> RawRows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(",\r") == std::string::npos) continue;
    std::vector<double> row;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) row.push_back(std::stod(f));
    rows.push_back(row);
  }
  return rows;
}

double Rms(const std::vector<double>& e) {
  double s = 0;
  for (double x : e) s += x * x;
  return std::sqrt(s / static_cast<double>(e.size()));
}

// RMS of the track's central difference over +-0.5 s minus u, v rotated by psi (mmgkit's
// frame), with the velocities of sample i against the positions of sample i + lag; v_sign and
// psi_sign -1 try the other conventions.
double TrackResidual(const TimeHistory& th, int lag, double v_sign = 1, double psi_sign = 1) {
  const auto& s = th.samples;
  const int w = 5, n = static_cast<int>(s.size());
  std::vector<double> e;
  for (int i = 20; i + 20 < n; ++i) {
    const int j = i + lag;
    const double dx = (s[j + w].x - s[j - w].x) / (s[j + w].t - s[j - w].t);
    const double dy = (s[j + w].y - s[j - w].y) / (s[j + w].t - s[j - w].t);
    const double c = std::cos(psi_sign * s[i].psi), sn = std::sin(psi_sign * s[i].psi);
    const double v = v_sign * s[i].v;
    e.push_back(dx - (s[i].u * c - v * sn));
    e.push_back(dy - (s[i].u * sn + v * c));
  }
  return Rms(e);
}

TEST(FrtLog, EveryRunReads) {
  MMGKIT_SKIP_WITHOUT_SHARED();
  const std::vector<std::string> runs = AllRuns();
  ASSERT_EQ(runs.size(), 22u);  // the README's table
  for (const std::string& path : runs) {
    SCOPED_TRACE(path);
    const TimeHistory th = ReadTrialLog(path);  // found by its header
    const std::size_t rows = RawRows(path).size();
    ASSERT_EQ(th.samples.size(), rows - kFrtPositionLeadSamples);
    ASSERT_EQ(th.wind_time.size(), th.samples.size());
    ASSERT_EQ(th.wind_speed.size(), th.samples.size());
    ASSERT_EQ(th.wind_from.size(), th.samples.size());
    EXPECT_EQ(th.warnings.back(),
              "positions shifted 0.7 s later (the file's positions lead its velocity, heading "
              "and wind channels by 0.7 s, measured by cross-correlation); the first 7 rows, "
              "without a position at their time, dropped");
    for (std::size_t i = 1; i < th.samples.size(); ++i) {
      const Sample &a = th.samples[i - 1], &b = th.samples[i];
      ASSERT_NEAR(b.t - a.t, 0.1, 1e-6);
      ASSERT_LT(std::abs(b.psi - a.psi), 0.2);  // unwrapped: the largest step is 0.12 rad
      ASSERT_GE(b.track, a.track);
    }
  }
}

// The README: zigzag_31-Jul-2020_13_50_28 ends with 327 empty rows.
TEST(FrtLog, TrailingEmptyRowsDroppedWithAWarning) {
  MMGKIT_SKIP_WITHOUT_SHARED();
  const TimeHistory th = ReadFrtLog(RunPath("zigzag/zigzag_31-Jul-2020_13_50_28"));
  ASSERT_EQ(th.warnings.size(), 2u);
  EXPECT_EQ(th.warnings[0], "327 empty rows at the end of the file dropped");
  EXPECT_EQ(th.samples.size(), 2028u - 327 - 7);  // 2029 lines: a header, 2028 rows
  EXPECT_NEAR(th.samples.back().t, 170.0, 1e-9);
}

// turn_cut_14-Sep-2020_15_58_08 is the first 287 s of turn_14-Sep-2020_15_58_08.
TEST(FrtLog, TurnCutIsTheFirstPartOfItsParent) {
  MMGKIT_SKIP_WITHOUT_SHARED();
  const TimeHistory cut = ReadFrtLog(RunPath("turning/turn_cut_14-Sep-2020_15_58_08"));
  const TimeHistory all = ReadFrtLog(RunPath("turning/turn_14-Sep-2020_15_58_08"));
  ASSERT_EQ(cut.samples.size(), 2869u - 7);
  ASSERT_GT(all.samples.size(), cut.samples.size());
  EXPECT_NEAR(cut.samples.back().t, 286.8, 1e-9);
  for (std::size_t i = 0; i < cut.samples.size(); ++i) {
    const Sample &a = cut.samples[i], &b = all.samples[i];
    ASSERT_EQ(a.t, b.t) << i;
    ASSERT_EQ(a.x, b.x) << i;
    ASSERT_EQ(a.y, b.y) << i;
    ASSERT_EQ(a.psi, b.psi) << i;
    ASSERT_EQ(a.u, b.u) << i;
    ASSERT_EQ(a.v, b.v) << i;
    ASSERT_EQ(a.r, b.r) << i;
    ASSERT_EQ(a.delta, b.delta) << i;
    ASSERT_EQ(a.n, b.n) << i;
    ASSERT_EQ(a.track, b.track) << i;
    ASSERT_EQ(cut.wind_from[i], all.wind_from[i]) << i;
    ASSERT_EQ(cut.wind_speed[i], all.wind_speed[i]) << i;
  }
}

// (a) The rudder: in the steady part of each turning run (the longest stretch with the rudder
// beyond 15 deg, from 60 s into it) the median r has the sign of the rudder in the README's
// table, and the heading turns that way: a positive rudder turns to starboard, as in mmgkit.
// And (c) sway: v at midship points out of the turn (v r < 0), as in mmgkit's frame.
TEST(FrtLog, PositiveRudderTurnsToStarboard) {
  MMGKIT_SKIP_WITHOUT_SHARED();
  const std::map<std::string, double> table = {
      // rudder [deg], README
      {"turn_14-Sep-2020_13_39_32", 35},      {"turn_14-Sep-2020_14_16_04", -35},
      {"turn_14-Sep-2020_15_58_08", 20},      {"turn_cut_14-Sep-2020_15_58_08", 20},
      {"turn_cut_14-Sep-2020_16_09_02", -20}, {"turn_14-Oct-2020_14_08_51", 35},
      {"turn_14-Oct-2020_14_29_49", 20},      {"turn_14-Oct-2020_14_56_07", -20},
      {"turn_14-Oct-2020_15_21_57", -35}};
  for (const auto& [name, rudder_deg] : table) {
    SCOPED_TRACE(name);
    const TimeHistory th = ReadFrtLog(RunPath("turning/" + name));
    const auto& s = th.samples;
    std::size_t best_begin = 0, best_end = 0;
    for (std::size_t i = 0; i < s.size();) {
      std::size_t j = i;
      while (j < s.size() && s[j].delta * rudder_deg > 0 && std::abs(s[j].delta) > 15 * kDeg) ++j;
      if (j - i > best_end - best_begin) best_begin = i, best_end = j;
      i = j + 1;
    }
    ASSERT_GT(best_end - best_begin, 1200u);  // at least 2 min of steady rudder
    std::vector<double> r, vr, delta;
    for (std::size_t i = best_begin + 600; i < best_end; ++i) {
      r.push_back(s[i].r);
      vr.push_back(s[i].v * s[i].r);
      delta.push_back(s[i].delta);
    }
    const auto median = [](std::vector<double> x) {
      std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
      return x[x.size() / 2];
    };
    EXPECT_NEAR(median(delta) / kDeg, rudder_deg, 0.6);  // 34.9/-35.3, 19.5/-20.2 deg
    EXPECT_GT(median(r) * rudder_deg, 0);
    EXPECT_GT(std::abs(median(r)), 0.03);  // 0.033 to 0.049 rad/s
    EXPECT_GT((s[best_end - 1].psi - s[best_begin].psi) * rudder_deg, 0);
    EXPECT_LT(median(vr), 0);
  }
}

// (b) The earth frame and (e) the lag. After the reader's shift the track's derivative matches
// u, v rotated by psi in mmgkit's right-handed frame: RMS below 0.05 m/s in every run (measured
// 0.0055 to 0.047 m/s; GNSS noise over a 1 s difference, the positions held over dropouts in 1 to
// 8 % of the rows; the noisiest run, zigzag 13_57_45, is also the fastest, 0.39 m/s rms), better
// than without the shift in every run, and at least 1.5 times better than with v or psi reversed
// (measured 1.9 to 11 times with v, 3.5 to 24 with psi). The lag that fits best after the shift is
// within 2 rows of 0.
TEST(FrtLog, TrackDerivativeMatchesRotatedVelocities) {
  MMGKIT_SKIP_WITHOUT_SHARED();
  for (const std::string& path : AllRuns()) {
    SCOPED_TRACE(path);
    const TimeHistory th = ReadFrtLog(path);
    const double corrected = TrackResidual(th, 0);
    EXPECT_LT(corrected, 0.05);
    EXPECT_LT(corrected, TrackResidual(th, 7));  // the file's own alignment
    EXPECT_GT(TrackResidual(th, 0, -1, 1), 1.5 * corrected);
    EXPECT_GT(TrackResidual(th, 0, 1, -1), 1.5 * corrected);
    int best = 0;
    for (int lag = -12; lag <= 12; ++lag)
      if (TrackResidual(th, lag) < TrackResidual(th, best)) best = lag;
    EXPECT_LE(std::abs(best), 2);
  }
}

// (d) The wind: the relative wind at midship rebuilt from the true wind (speed, direction it
// comes from, clockwise from x) and the ship's velocity over ground (u, v, psi of the same row)
// matches the file's relative columns (direction it comes from, clockwise from the bow) to
// 0.002 m/s RMS of the vector difference (measured at most 0.0008 m/s: the file's true wind was
// computed that way); the "goes to" reading of both angles is off by 0.1 to 0.56 m/s.
TEST(FrtLog, RelativeWindRebuiltFromTrueWind) {
  MMGKIT_SKIP_WITHOUT_SHARED();
  for (const std::string& path : AllRuns()) {
    SCOPED_TRACE(path);
    const TimeHistory th = ReadFrtLog(path);
    const std::vector<std::vector<double>> raw = RawRows(path);
    std::vector<double> e, e_to;
    for (std::size_t i = 0; i < th.samples.size(); ++i) {
      const Sample& s = th.samples[i];
      const std::vector<double>& row = raw[i + kFrtPositionLeadSamples];
      ASSERT_EQ(row[0], s.t);
      const double c = std::cos(s.psi), sn = std::sin(s.psi);
      for (const double sense : {1.0, -1.0}) {  // comes from, goes to
        // The air's velocity over ground (where it goes), then relative to the ship, body axes.
        const double north = -sense * th.wind_speed[i] * std::cos(th.wind_from[i]);
        const double east = -sense * th.wind_speed[i] * std::sin(th.wind_from[i]);
        const double ru = c * north + sn * east - s.u, rv = -sn * north + c * east - s.v;
        const double gamma = row[10], speed = row[9];
        const double fu = -sense * speed * std::cos(gamma), fv = -sense * speed * std::sin(gamma);
        (sense > 0 ? e : e_to).push_back(fu - ru);
        (sense > 0 ? e : e_to).push_back(fv - rv);
      }
    }
    EXPECT_LT(Rms(e), 0.002);
    EXPECT_GT(Rms(e_to), 0.05);
  }
}

// Hand-written files: the exact messages.
std::string ErrorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string Row(double t, const std::string& rest = "0,0.3,0,0,0.1,0.001,10,0.1,1,3.1,1.2,3.1") {
  std::ostringstream os;
  os << t << "," << rest;
  return os.str();
}

// A header and n good rows from t = 0, then the extra text.
std::string WriteLog(const std::string& name, int n, const std::string& extra = "") {
  std::string text = std::string(kFrtLogHeader) + "\n";
  for (int i = 0; i < n; ++i) text += Row(0.1 * i) + "\n";
  text += extra;
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(FrtLog, SmallFileReadsWithTheShift) {
  std::string text = std::string(kFrtLogHeader) + "\r\n";  // CRLF is taken too
  for (int i = 0; i < 12; ++i) {
    std::ostringstream os;  // x = 10 t, y = -t: the row index is visible in the positions
    os << 0.1 * i << "," << i << ",0.3," << -0.1 * i << ",0,4,0.01,10,-0.2,1,0.5,1.2,6.2\r\n";
    text += os.str();
  }
  text += ",,,,,,,,,,,,\r\n,,,,,,,,,,,,\r\n";
  const std::string path = ::testing::TempDir() + "small_frt.csv";
  std::ofstream(path) << text;
  const TimeHistory th = ReadTrialLog(path);
  ASSERT_EQ(th.samples.size(), 5u);
  EXPECT_EQ(th.warnings[0], "2 empty rows at the end of the file dropped");
  const Sample& s = th.samples[0];
  EXPECT_NEAR(s.t, 0.7, 1e-12);
  EXPECT_EQ(s.x, 0);  // row 0's position at row 7's time
  EXPECT_NEAR(th.samples[4].x, 4, 1e-12);
  EXPECT_EQ(s.psi, 4);  // unwrapped from the first sample on, which is kept as it is
  EXPECT_NEAR(th.samples[4].psi, s.psi, 1e-12);
  EXPECT_EQ(s.u, 0.3);
  EXPECT_EQ(s.r, 0.01);
  EXPECT_EQ(s.delta, -0.2);
  EXPECT_EQ(s.rudder_command, -0.2);
  EXPECT_EQ(s.n, 10);
  EXPECT_EQ(th.wind_speed[0], 1.2);
  EXPECT_EQ(th.wind_from[0], 6.2);
  EXPECT_NEAR(th.samples[4].track, 0.4 * 0.3, 1e-12);
}

TEST(FrtLog, BadFilesGiveExactMessages) {
  const std::string header = WriteLog("frt_header.csv", 0, "");
  std::ofstream(header) << "t [s],x_position_mid [m],u_velo [m/s]\n" << Row(0) << "\n";
  EXPECT_EQ(ErrorOf([&] { ReadFrtLog(header); }),
            header + ":1:1: expected the header " + kFrtLogHeader);
  // The detection takes the header's start; the reader then wants all of it.
  EXPECT_EQ(ErrorOf([&] { ReadTrialLog(header); }),
            header + ":1:1: expected the header " + kFrtLogHeader);

  const std::string empty = ::testing::TempDir() + "frt_empty.csv";
  std::ofstream(empty) << "";
  EXPECT_EQ(ErrorOf([&] { ReadFrtLog(empty); }), empty + ":1: empty file");

  const std::string columns = WriteLog("frt_columns.csv", 3, "0.3,1,2,3\n");
  EXPECT_EQ(ErrorOf([&] { ReadFrtLog(columns); }),
            columns + ":5: expected 13 comma-separated fields, got 4");

  const std::string nan = WriteLog("frt_nan.csv", 3, Row(0.3, "0,nan,0,0,0,0,10,0,1,3,1,3") + "\n");
  EXPECT_EQ(ErrorOf([&] { ReadFrtLog(nan); }),
            nan + ":5:3: u_velo [m/s]: expected a finite number, got 'nan'");
  const std::string huge =
      WriteLog("frt_huge.csv", 3, Row(0.3, "0,0.3,0,0,0,0,10,0,1,3,1e400,3") + "\n");
  EXPECT_EQ(ErrorOf([&] { ReadFrtLog(huge); }),
            huge + ":5:12: wind_velo_true [m/s]: expected a finite number, got '1e400'");
  const std::string blank =
      WriteLog("frt_blank.csv", 3, Row(0.3, "0,0.3,0,,0,0,10,0,1,3,1,3") + "\n");
  EXPECT_EQ(ErrorOf([&] { ReadFrtLog(blank); }),
            blank + ":5:5: vm_velo [m/s]: expected a finite number, got ''");

  const std::string back = WriteLog("frt_back.csv", 3, Row(0.1) + "\n");
  EXPECT_EQ(ErrorOf([&] { ReadFrtLog(back); }),
            back + ":5:1: t [s]: time does not increase (0.1 s after 0.2 s)");
  const std::string repeat = WriteLog("frt_repeat.csv", 3, Row(0.2) + "\n");
  EXPECT_EQ(ErrorOf([&] { ReadFrtLog(repeat); }),
            repeat + ":5:1: t [s]: time does not increase (0.2 s after 0.2 s)");
  const std::string gap = WriteLog("frt_gap.csv", 3, Row(0.5) + "\n");
  EXPECT_EQ(ErrorOf([&] { ReadFrtLog(gap); }),
            gap + ":5:1: t [s]: expected a time step of 0.1 s (10 Hz), got 0.3 s after 0.2 s");

  const std::string inside = WriteLog("frt_inside.csv", 3, ",,,,,,,,,,,,\n" + Row(0.3) + "\n");
  EXPECT_EQ(ErrorOf([&] { ReadFrtLog(inside); }),
            inside + ":5: empty row inside the data (only empty rows at the end are dropped)");

  const std::string rudder =
      WriteLog("frt_rudder.csv", 3, Row(0.3, "0,0.3,0,0,0,0,10,2,1,3,1,3") + "\n");
  EXPECT_EQ(ErrorOf([&] { ReadFrtLog(rudder); }),
            rudder +
                ":5:9: delta_rudder [rad]: 114.592 deg is not a plausible value (expected "
                "|value| <= 90 deg)");
  const std::string wind =
      WriteLog("frt_wind.csv", 3, Row(0.3, "0,0.3,0,0,0,0,10,0,1,3,-1,3") + "\n");
  EXPECT_EQ(ErrorOf([&] { ReadFrtLog(wind); }),
            wind + ":5:12: wind_velo_true [m/s]: a wind speed cannot be negative (-1 m/s)");

  const std::string few = WriteLog("frt_few.csv", 9);
  EXPECT_EQ(ErrorOf([&] { ReadFrtLog(few); }),
            few + ":10: fewer than 10 data rows (the positions are shifted by 7 rows)");
}

}  // namespace
}  // namespace mmgkit
