// Readers and writer of manoeuvre time histories: the MARIN free-running files of SIMMAN 2008
// (../shared/data/kvlcc2_simman2008/README.md), mmgkit's own CSV, NMEA logs and the Esso Osaka
// pond logs of FRT-DS-ESSO (../shared/data/esso_osaka_frt/README.md).
#pragma once

#include <ostream>
#include <string>

#include "mmgkit/simulate/time_history.h"

namespace mmgkit {

// MARIN free-running file: two title lines, a blank line, then 11 tab-separated columns
// t, x0, y0, phi, psi, dx0/dt, dy0/dt, p, r, delta, rev (m, deg, m/s, deg/s, rpm).
// Converted at the boundary: time rebuilt as row index x `sample_period` (the file's time has
// 3 significant digits), earth velocities rotated to body axes, the rudder sign flipped (the
// files' positive rudder turns to port), heading unwrapped, track integrated from the measured
// speed.
TimeHistory ReadMarinFreeRunning(const std::string& path, double sample_period = 0.13524);

// mmgkit CSV: a header line naming the columns (see kTimeHistoryCsvHeader), then one row per
// sample, SI units except angles in degrees.
extern const char* const kTimeHistoryCsvHeader;
// The header of files written before roll was modelled (no phi_deg, p_deg_s); still read.
extern const char* const kTimeHistoryCsvHeader3Dof;
void WriteTimeHistoryCsv(std::ostream& out, const TimeHistory& th);
TimeHistory ReadTimeHistoryCsv(const std::string& path);

// NMEA 0183 log of a ship (RMC, HDT, ROT, RSA, RPM sentences; see nmea_log.cc): positions
// in a local flat-earth frame about the first fix (x north, y east), body velocities from speed
// and course over ground and the heading, checksums verified.
TimeHistory ReadNmeaLog(const std::string& path);

// Free-running log of the Esso Osaka 3 m model in the Inukai pond of Osaka University (dataset
// FRT-DS-ESSO, NAOE-5thLab, CC BY-NC-SA 4.0: cite Wakita et al. 2022, J. Mar. Sci. Technol.
// 27(1):772-785, doi:10.1007/s00773-021-00867-1, and Miyauchi et al. 2022, J. Mar. Sci. Technol.
// 27(2):1065-1083, doi:10.1007/s00773-022-00889-3; the files are read in place, never copied).
// CSV, the header line kFrtLogHeader, then one row per 0.1 s of 13 numbers: t [s], x, u, y, v
// (sway at midship), psi, r, n [rps], delta, the relative wind at midship (speed, angle) and the
// true wind (speed, angle); SI and radians. Empty rows (commas only) at the end are dropped with
// a warning; one inside the data, a row of another length, a non-finite or implausible number
// (plausible.h), or a time step other than 0.1 s (+-5 %) is an InputError.
// Conventions, checked on all 22 published runs (tests/database/frt_log_test.cc; figures in
// docs/identify.md), all already mmgkit's, so no sign is changed:
// - rudder: a positive delta_rudder turns the model to starboard (r > 0, psi increasing) in
//   every turning run, with the rudder of the README's table;
// - earth frame: (x, y, psi) as mmgkit's (the pond's axes, origin near the berth, not geographic
//   north and east; psi from x towards y, y is x turned clockwise seen from above, z down):
//   dx/dt = u cos psi - v sin psi, dy/dt = u sin psi + v cos psi to the GNSS noise (RMS 0.006 to
//   0.047 m/s), 1.9 to 11 times better than with v reversed, 3.5 to 24 with psi reversed;
// - vm_velo is + to starboard (v < 0 at midship in a starboard turn, as the frame check gives);
// - r_angvelo = d(psi_hat)/dt at no lag;
// - wind_dir_true: where the true wind comes FROM, clockwise from x (psi's frame);
//   wind_dir_relative_mid: where the relative wind comes from, clockwise from the bow (mmgkit's
//   gamma); the relative wind follows from the true wind and u, v, psi of the same row to 1e-3
//   m/s (the file's true wind was computed that way);
// - positions lead the velocity, heading and wind channels by kFrtPositionLeadSamples rows
//   (0.7 s; the README says they lag: the data say otherwise). The reader gives sample i the
//   positions of row i - 7 and drops the first 7 rows (a warning says so).
// Filled: t, x, y, psi (unwrapped), u, v, r, delta (= rudder_command), n, track (from the speed),
// and the true wind (wind_time, wind_speed, wind_from) at the samples' times.
extern const char* const kFrtLogHeader;
constexpr double kFrtSamplePeriod = 0.1;  // [s]
// The positions' lead over the other channels, in rows of 0.1 s: the lag that maximises the
// normalised cross-correlation of the track's central difference (+-0.5 s) with u, v rotated
// by psi, parabola-refined, is 0.60 to 0.87 s over the 22 runs, median 0.72 s (the speed over
// ground against hypot(u, v) gives median 0.70 s); 7 rows keeps the samples on their times.
constexpr int kFrtPositionLeadSamples = 7;
TimeHistory ReadFrtLog(const std::string& path);

// By content: the mmgkit CSV header, an NMEA sentence ($...), a pond log's header
// ("t [s],x_position_mid"), or else a MARIN file.
TimeHistory ReadTrialLog(const std::string& path);

}  // namespace mmgkit
