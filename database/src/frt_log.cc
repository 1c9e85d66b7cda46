// Free-running logs of the Esso Osaka 3 m model in the Inukai pond of Osaka University (dataset
// FRT-DS-ESSO of NAOE-5thLab, CC BY-NC-SA 4.0; Wakita et al. 2022, Miyauchi et al. 2022; see
// ../shared/data/esso_osaka_frt/README.md). The format and the conventions measured on the
// data are described at ReadFrtLog in trial_log.h and in docs/identify.md.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "mmgkit/database/input_error.h"
#include "mmgkit/database/trial_log.h"
#include "mmgkit/simulate/model.h"
#include "plausible.h"

namespace mmgkit {
namespace {

constexpr double kDeg = kPi / 180;
constexpr int kColumns = 13;
constexpr const char* kColumnNames[kColumns] = {"t [s]",
                                                "x_position_mid [m]",
                                                "u_velo [m/s]",
                                                "y_position_mid [m]",
                                                "vm_velo [m/s]",
                                                "psi_hat [rad]",
                                                "r_angvelo [rad/s]",
                                                "n_prop [rps]",
                                                "delta_rudder [rad]",
                                                "wind_velo_relative_mid [m/s]",
                                                "wind_dir_relative_mid [rad]",
                                                "wind_velo_true [m/s]",
                                                "wind_dir_true [rad]"};
enum Column {
  kColT,
  kColX,
  kColU,
  kColY,
  kColV,
  kColPsi,
  kColR,
  kColN,
  kColDelta,
  kColWindRel,
  kColWindRelDir,
  kColWind,
  kColWindDir
};

// The fields of one CSV row (no quoting in this format); an all-blank row has no numbers.
std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields(1);
  for (char c : line) {
    if (c == ',')
      fields.emplace_back();
    else
      fields.back() += c;
  }
  return fields;
}

std::string Trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

bool IsEmptyRow(const std::string& line) {
  return line.find_first_not_of(", \t\r") == std::string::npos;
}

std::string Format(const char* fmt, double a, double b = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

}  // namespace

const char* const kFrtLogHeader =
    "t [s],x_position_mid [m],u_velo [m/s],y_position_mid [m],vm_velo [m/s],psi_hat [rad],"
    "r_angvelo [rad/s],n_prop [rps],delta_rudder [rad],wind_velo_relative_mid [m/s],"
    "wind_dir_relative_mid [rad],wind_velo_true [m/s],wind_dir_true [rad]";

TimeHistory ReadFrtLog(const std::string& path) {
  std::ifstream in = detail::OpenInput(path, "free-running log");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, 1, 0, "", "empty file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kFrtLogHeader)
    throw InputError(path, 1, 1, "", std::string("expected the header ") + kFrtLogHeader);

  // The rows as read, one per sample; positions are shifted afterwards.
  struct Row {
    double v[kColumns];
  };
  std::vector<Row> rows;
  int line_no = 1, empty = 0, first_empty = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (IsEmptyRow(line)) {
      if (empty++ == 0) first_empty = line_no;
      continue;
    }
    if (empty > 0)
      throw InputError(path, first_empty, 0, "",
                       "empty row inside the data (only empty rows at the end are dropped)");
    const std::vector<std::string> fields = SplitFields(line);
    if (fields.size() != kColumns)
      throw InputError(path, line_no, 0, "",
                       "expected " + std::to_string(kColumns) + " comma-separated fields, got " +
                           std::to_string(fields.size()));
    Row row;
    for (int c = 0; c < kColumns; ++c) {
      const std::string f = Trim(fields[c]);
      if (!detail::ParseNumber(f, &row.v[c]))
        throw InputError(path, line_no, c + 1, kColumnNames[c],
                         "expected a finite number, got '" + f + "'");
    }
    const double* v = row.v;
    if (!rows.empty()) {
      const double dt = v[kColT] - rows.back().v[kColT];
      if (!(dt > 0))
        throw InputError(path, line_no, 1, kColumnNames[kColT],
                         Format("time does not increase (%.10g s after %.10g s)", v[kColT],
                                rows.back().v[kColT]));
      if (std::abs(dt - kFrtSamplePeriod) > 0.05 * kFrtSamplePeriod)
        throw InputError(path, line_no, 1, kColumnNames[kColT],
                         Format("expected a time step of 0.1 s (10 Hz), got %.6g s after %.10g s",
                                dt, rows.back().v[kColT]));
    }
    using namespace detail;
    RequireWithin(v[kColT], 1e9, path, line_no, 1, kColumnNames[kColT], "s");
    RequireWithin(v[kColX], kPlausiblePosition, path, line_no, 2, kColumnNames[kColX], "m");
    RequireWithin(v[kColU], kPlausibleSpeed, path, line_no, 3, kColumnNames[kColU], "m/s");
    RequireWithin(v[kColY], kPlausiblePosition, path, line_no, 4, kColumnNames[kColY], "m");
    RequireWithin(v[kColV], kPlausibleSpeed, path, line_no, 5, kColumnNames[kColV], "m/s");
    RequireWithin(v[kColPsi] / kDeg, kPlausibleHeadingDeg, path, line_no, 6, kColumnNames[kColPsi],
                  "deg");
    RequireWithin(v[kColR] / kDeg, kPlausibleYawRate / kDeg, path, line_no, 7, kColumnNames[kColR],
                  "deg/s");
    RequireWithin(v[kColN], kPlausibleRevolutions, path, line_no, 8, kColumnNames[kColN], "1/s");
    RequireWithin(v[kColDelta] / kDeg, kPlausibleRudderDeg, path, line_no, 9,
                  kColumnNames[kColDelta], "deg");
    RequireWithin(v[kColWindRel], kPlausibleSpeed, path, line_no, 10, kColumnNames[kColWindRel],
                  "m/s");
    RequireWithin(v[kColWindRelDir] / kDeg, kPlausibleHeadingDeg, path, line_no, 11,
                  kColumnNames[kColWindRelDir], "deg");
    RequireWithin(v[kColWind], kPlausibleSpeed, path, line_no, 12, kColumnNames[kColWind], "m/s");
    RequireWithin(v[kColWindDir] / kDeg, kPlausibleHeadingDeg, path, line_no, 13,
                  kColumnNames[kColWindDir], "deg");
    if (v[kColWind] < 0 || v[kColWindRel] < 0)
      throw InputError(path, line_no, v[kColWind] < 0 ? 12 : 10,
                       kColumnNames[v[kColWind] < 0 ? kColWind : kColWindRel],
                       Format("a wind speed cannot be negative (%.6g m/s)",
                              v[kColWind] < 0 ? v[kColWind] : v[kColWindRel]));
    rows.push_back(row);
  }
  // The positions of sample i are those recorded kFrtPositionLeadSamples rows earlier (they
  // lead the other channels); the first samples have none and are dropped.
  const std::size_t lead = kFrtPositionLeadSamples;
  if (rows.size() < lead + 3)
    throw InputError(path, line_no, 0, "",
                     "fewer than " + std::to_string(lead + 3) +
                         " data rows (the positions are shifted by " + std::to_string(lead) +
                         " rows)");

  TimeHistory th;
  th.name = path;
  if (empty > 0)
    th.warnings.push_back(std::to_string(empty) + " empty rows at the end of the file dropped");
  th.warnings.push_back(
      "positions shifted 0.7 s later (the file's positions lead its velocity, heading and wind "
      "channels by 0.7 s, measured by cross-correlation); the first " +
      std::to_string(lead) + " rows, without a position at their time, dropped");
  for (std::size_t i = lead; i < rows.size(); ++i) {
    const double* v = rows[i].v;
    Sample s;
    s.t = v[kColT];
    s.x = rows[i - lead].v[kColX];
    s.y = rows[i - lead].v[kColY];
    s.psi = v[kColPsi];
    s.u = v[kColU];
    s.v = v[kColV];
    s.r = v[kColR];
    s.delta = v[kColDelta];
    s.rudder_command = s.delta;
    s.n = v[kColN];
    th.samples.push_back(s);
    th.wind_time.push_back(s.t);
    th.wind_speed.push_back(v[kColWind]);
    th.wind_from.push_back(v[kColWindDir]);
  }
  // Heading made continuous (the file's is wrapped into [-pi, pi]); track from the measured
  // speed (trapezoidal rule): the positions hold their value over GNSS gaps and carry its
  // noise, so their chords would add both up.
  for (std::size_t i = 1; i < th.samples.size(); ++i) {
    Sample& s = th.samples[i];
    const Sample& a = th.samples[i - 1];
    s.psi = a.psi + std::remainder(s.psi - a.psi, 2 * kPi);
    s.track = a.track + 0.5 * (s.t - a.t) * (std::hypot(s.u, s.v) + std::hypot(a.u, a.v));
  }
  return th;
}

}  // namespace mmgkit
