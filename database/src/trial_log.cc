#include "mmgkit/database/trial_log.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "mmgkit/database/input_error.h"
#include "mmgkit/simulate/model.h"
#include "plausible.h"

namespace mmgkit {
namespace {

constexpr double kDeg = kPi / 180;

std::ifstream Open(const std::string& path) { return detail::OpenInput(path, "time-history file"); }

// Numbers of one line, split by tabs, spaces or commas; false on a non-number.
bool SplitNumbers(const std::string& line, std::vector<double>& out, std::size_t* bad_column) {
  out.clear();
  std::size_t i = 0, column = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size()) break;
    std::size_t end = i;
    while (end < line.size() && line[end] != ',' && line[end] != '\t' && line[end] != ' ' &&
           line[end] != '\r')
      ++end;
    const std::string token = line.substr(i, end - i);
    char* stop = nullptr;
    const double v = std::strtod(token.c_str(), &stop);
    ++column;
    if (token.empty() || *stop != '\0' || !std::isfinite(v)) {
      *bad_column = column;
      return false;
    }
    out.push_back(v);
    i = end;
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i < line.size() && line[i] == ',') ++i;
  }
  return true;
}

// Heading made continuous: each step taken as the nearest equivalent angle (the readers have
// already bounded |psi|, so this is exact and takes one operation per sample).
void Unwrap(std::vector<Sample>& s) {
  for (std::size_t i = 1; i < s.size(); ++i)
    s[i].psi = s[i - 1].psi + std::remainder(s[i].psi - s[i - 1].psi, 2 * kPi);
}

// The plausibility checks of one sample (file units in the messages).
void CheckSample(const Sample& s, const std::string& path, int line, const char* const* columns) {
  using namespace detail;
  RequireWithin(s.u, kPlausibleSpeed, path, line, 0, columns[0], "m/s");
  RequireWithin(s.v, kPlausibleSpeed, path, line, 0, columns[1], "m/s");
  RequireWithin(s.r / kDeg, kPlausibleYawRate / kDeg, path, line, 0, columns[2], "deg/s");
  RequireWithin(s.delta / kDeg, kPlausibleRudderDeg, path, line, 0, columns[3], "deg");
  RequireWithin(s.n * 60, kPlausibleRevolutions * 60, path, line, 0, columns[4], "rpm");
  RequireWithin(s.x, kPlausiblePosition, path, line, 0, columns[5], "m");
  RequireWithin(s.y, kPlausiblePosition, path, line, 0, columns[6], "m");
  RequireWithin(s.track, kPlausiblePosition, path, line, 0, columns[7], "m");
}

}  // namespace

TimeHistory ReadMarinFreeRunning(const std::string& path, double sample_period) {
  static const char* kColumns[] = {"t",      "x0", "y0", "phi",   "psi", "dx0/dt",
                                   "dy0/dt", "p",  "r",  "delta", "rev"};
  std::ifstream in = Open(path);
  TimeHistory th;
  std::string line;
  int line_no = 0;
  std::vector<double> v;
  while (std::getline(in, line)) {
    ++line_no;
    if (line_no <= 2) {
      if (line_no == 2) th.name = line;
      continue;
    }
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::size_t bad = 0;
    if (!SplitNumbers(line, v, &bad))
      throw InputError(path, line_no, 0, bad <= 11 ? kColumns[bad - 1] : "",
                       "expected a number in column " + std::to_string(bad));
    if (v.size() != 11)
      throw InputError(path, line_no, 0, "",
                       "expected 11 columns (t x0 y0 phi psi dx0/dt dy0/dt p r delta rev), got " +
                           std::to_string(v.size()));
    detail::RequireWithin(v[4], detail::kPlausibleHeadingDeg, path, line_no, 5, "psi", "deg");
    Sample s;
    s.t = static_cast<double>(th.samples.size()) * sample_period;
    s.x = v[1];
    s.y = v[2];
    s.psi = v[4] * kDeg;
    const double c = std::cos(s.psi), sn = std::sin(s.psi);
    s.u = v[5] * c + v[6] * sn;
    s.v = -v[5] * sn + v[6] * c;
    s.r = v[8] * kDeg;
    // Roll as recorded: the README states no sign; taken as starboard down, like mmgkit's.
    s.phi = v[3] * kDeg;
    s.p = v[7] * kDeg;
    s.delta = -v[9] * kDeg;  // MARIN: positive rudder turns to port
    s.rudder_command = s.delta;
    s.n = v[10] / 60;
    static const char* kChecked[] = {
        "dx0/dt, dy0/dt", "dx0/dt, dy0/dt", "r", "delta", "rev", "x0", "y0", ""};
    CheckSample(s, path, line_no, kChecked);
    th.samples.push_back(s);
  }
  if (th.samples.size() < 3)
    throw InputError(path, line_no, 0, "", "fewer than 3 data rows in a MARIN file");
  Unwrap(th.samples);
  // Track from the measured speed (trapezoidal rule), not from the positions: these carry 3
  // significant digits (10 m steps beyond 1 km), and their chords would add up the steps.
  for (std::size_t i = 1; i < th.samples.size(); ++i) {
    Sample& s = th.samples[i];
    const Sample& a = th.samples[i - 1];
    s.track = a.track + 0.5 * (s.t - a.t) * (std::hypot(s.u, s.v) + std::hypot(a.u, a.v));
  }
  return th;
}

const char* const kTimeHistoryCsvHeader =
    "t_s,x_m,y_m,psi_deg,u_m_s,v_m_s,r_deg_s,delta_deg,rudder_command_deg,n_rps,track_m,event,"
    "phi_deg,p_deg_s";
// Files of mmgkit before roll was modelled: the same without the last two columns.
const char* const kTimeHistoryCsvHeader3Dof =
    "t_s,x_m,y_m,psi_deg,u_m_s,v_m_s,r_deg_s,delta_deg,rudder_command_deg,n_rps,track_m,event";

void WriteTimeHistoryCsv(std::ostream& out, const TimeHistory& th) {
  out << kTimeHistoryCsvHeader << '\n';
  char buf[384];
  for (const Sample& s : th.samples) {
    std::snprintf(buf, sizeof buf,
                  "%.10g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%.9g,%.9g\n", s.t,
                  s.x, s.y, s.psi / kDeg, s.u, s.v, s.r / kDeg, s.delta / kDeg,
                  s.rudder_command / kDeg, s.n, s.track, s.event ? 1 : 0, s.phi / kDeg, s.p / kDeg);
    out << buf;
  }
}

TimeHistory ReadTimeHistoryCsv(const std::string& path) {
  std::ifstream in = Open(path);
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, 1, 0, "", "empty file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const bool with_roll = line == kTimeHistoryCsvHeader;
  if (!with_roll && line != kTimeHistoryCsvHeader3Dof)
    throw InputError(path, 1, 1, "", std::string("expected the header ") + kTimeHistoryCsvHeader);
  const std::size_t columns = with_roll ? 14 : 12;
  TimeHistory th;
  th.name = path;
  std::vector<double> v;
  int line_no = 1, repeated = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::size_t bad = 0;
    if (!SplitNumbers(line, v, &bad))
      throw InputError(path, line_no, 0, "", "expected a number in column " + std::to_string(bad));
    if (v.size() != columns)
      throw InputError(
          path, line_no, 0, "",
          "expected " + std::to_string(columns) + " columns, got " + std::to_string(v.size()));
    Sample s;
    s.t = v[0];
    if (!th.samples.empty() && s.t < th.samples.back().t)
      throw InputError(path, line_no, 1, "t_s",
                       "time decreases (" + std::to_string(s.t) + " s after " +
                           std::to_string(th.samples.back().t) + " s)");
    detail::RequireWithin(v[3], detail::kPlausibleHeadingDeg, path, line_no, 4, "psi_deg", "deg");
    s.x = v[1];
    s.y = v[2];
    s.psi = v[3] * kDeg;
    s.u = v[4];
    s.v = v[5];
    s.r = v[6] * kDeg;
    s.delta = v[7] * kDeg;
    s.rudder_command = v[8] * kDeg;
    s.n = v[9];
    s.track = v[10];
    s.event = v[11] != 0;
    if (with_roll) {
      detail::RequireWithin(v[12], detail::kPlausibleRollDeg, path, line_no, 13, "phi_deg", "deg");
      detail::RequireWithin(v[13], detail::kPlausibleYawRate / kDeg, path, line_no, 14, "p_deg_s",
                            "deg/s");
      s.phi = v[12] * kDeg;
      s.p = v[13] * kDeg;
    }
    static const char* kChecked[] = {"u_m_s", "v_m_s", "r_deg_s", "delta_deg",
                                     "n_rps", "x_m",   "y_m",     "track_m"};
    CheckSample(s, path, line_no, kChecked);
    detail::RequireWithin(v[8], detail::kPlausibleRudderDeg, path, line_no, 9, "rudder_command_deg",
                          "deg");
    if (!th.samples.empty() && s.t == th.samples.back().t) {
      ++repeated;  // a repeated time stamp: the first sample of that time is kept
      continue;
    }
    th.samples.push_back(s);
  }
  if (repeated > 0)
    th.warnings.push_back(std::to_string(repeated) +
                          " rows repeat the time of the row before; the first of each kept");
  if (th.samples.size() < 3) throw InputError(path, line_no, 0, "", "fewer than 3 data rows");
  Unwrap(th.samples);  // a no-op on mmgkit's own files, which are unwrapped already
  return th;
}

TimeHistory ReadTrialLog(const std::string& path) {
  std::ifstream in = Open(path);
  std::string first;
  std::getline(in, first);
  if (!first.empty() && first.back() == '\r') first.pop_back();
  if (first == kTimeHistoryCsvHeader || first == kTimeHistoryCsvHeader3Dof)
    return ReadTimeHistoryCsv(path);
  if (!first.empty() && (first[0] == '$' || first[0] == '!')) return ReadNmeaLog(path);
  if (first.rfind("t [s],x_position_mid", 0) == 0) return ReadFrtLog(path);
  return ReadMarinFreeRunning(path);
}

}  // namespace mmgkit
