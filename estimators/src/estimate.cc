#include "mmgkit/estimators/estimate.h"

#include <cmath>
#include <initializer_list>
#include <sstream>
#include <stdexcept>

#include "mmgkit/database/input_error.h"
#include "mmgkit/estimators/hull.h"
#include "mmgkit/estimators/interaction.h"
#include "mmgkit/estimators/rudder.h"
#include "mmgkit/estimators/validity.h"
#include "mmgkit/estimators/wageningen.h"
#include "mmgkit/estimators/wind_load.h"
#include "mmgkit/simulate/model.h"
#include "mmgkit/simulate/self_propulsion.h"

namespace mmgkit {
namespace {

constexpr double kDeg = kPi / 180;

std::string Fixed(double v, int decimals) { return FixedText(v, decimals); }

// Collects values with their provenance.
class Recorder {
 public:
  explicit Recorder(std::map<std::string, std::string>& sources) : sources_(sources) {}
  void Set(const std::string& key, double& field, double value, const std::string& source) {
    field = value;
    sources_[key] = source;
  }

 private:
  std::map<std::string, std::string>& sources_;
};

constexpr const char* kAllow =
    "; or accept the extrapolation (with a warning): --allow-extrapolation on the command line, "
    "EstimateOptions::allow_extrapolation in the library";

// What EstimateShip does with a formula outside its range (estimate.h, EstimateOptions).
class Validity {
 public:
  Validity(const ParticularsFile& file, bool allow, std::vector<std::string>& warnings)
      : file_(file), allow_(allow), warnings_(warnings) {}

  void Warn(const std::string& message) { warnings_.push_back(message); }

  // The formula cannot give a value: an InputError whatever the options.
  [[noreturn]] void Fail(const std::string& field, const std::string& message,
                         const std::string& remedy) const {
    throw InputError(file_.path, 0, 0, field, message + ". " + remedy);
  }

  // `message` says which parameter lies outside which range of which formula, by the relative
  // `excess` beyond the nearer limit.
  void Extrapolated(double excess, const std::string& message, const std::string& field,
                    const std::string& remedy) {
    switch (Classify(excess)) {
      case Extrapolation::kNone:
        return;
      case Extrapolation::kMild:
        Warn(message + " (extrapolated)");
        return;
      case Extrapolation::kFar:
        if (allow_) {
          Warn(message + " (extrapolated; accepted by allow_extrapolation)");
          return;
        }
        Fail(field,
             message + ", more than " + Fixed(100 * kMildExtrapolation, 0) +
                 " % beyond a limit: the estimate would be a far extrapolation",
             remedy + kAllow);
    }
  }
  void Check(const ValidityRange& r, double value, int decimals, const std::string& field,
             const std::string& remedy) {
    const double excess = RelativeExcess(value, r.lo, r.hi);
    if (excess > 0) Extrapolated(excess, OutsideRange(r, value, decimals), field, remedy);
  }

 private:
  const ParticularsFile& file_;
  bool allow_;
  std::vector<std::string>& warnings_;
};

// "give interaction.epsilon under coefficients: in the particulars file"
std::string GiveUnderCoefficients(const std::string& keys) {
  return "Give " + keys + " under coefficients: in the particulars file";
}

// The text of an exception from a formula, without a trailing period.
std::string Reason(const std::exception& e) {
  std::string s = e.what();
  while (!s.empty() && (s.back() == '.' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

Estimate EstimateShip(const ParticularsFile& file, const EstimateOptions& options) {
  // Method names first: an unknown one is a usage error, not a property of the hull.
  if (options.added_mass != "zhou1983" && options.added_mass != "clarke1983")
    throw std::invalid_argument("added-mass method must be zhou1983 or clarke1983");
  if (options.hull != "auto" && options.hull != "kijima1990" && options.hull != "yoshimura2012")
    throw std::invalid_argument("hull-derivative method must be auto, kijima1990 or yoshimura2012");
  if (options.residual != "holtrop" && options.residual != "guldhammer_harvald")
    throw std::invalid_argument("residual-resistance method must be holtrop or guldhammer_harvald");
  if (options.wake != "holtrop1984" && options.wake != "taylor" && options.wake != "kristensen2012")
    throw std::invalid_argument("wake method must be holtrop1984, taylor or kristensen2012");
  if (options.epsilon != "auto" && options.epsilon != "kijima1990" &&
      options.epsilon != "lee_shin1998")
    throw std::invalid_argument("epsilon method must be auto, kijima1990 or lee_shin1998");
  if (!(options.model_scale >= 1)) throw std::invalid_argument("model scale must be >= 1");

  const DesignParticulars& d = file.particulars;
  Estimate out;
  Validity check(file, options.allow_extrapolation, out.warnings);
  ShipFile& sf = out.ship;
  sf.path = file.path;
  sf.name = file.name;
  sf.description =
      file.description.empty() ? "estimated from principal particulars" : file.description;
  sf.references = file.references;
  Recorder rec(sf.sources);
  const auto given = [&](const std::string& key) {
    const auto it = file.sources.find(key);
    return "given: " + (it != file.sources.end() ? it->second : std::string("particulars file"));
  };
  const auto is_given = [&](const char* key) { return file.coefficients.count(key) > 0; };
  const auto any_estimated = [&](std::initializer_list<const char*> keys) {
    for (const char* k : keys)
      if (!is_given(k)) return true;
    return false;
  };
  const double L = d.L_pp, B = d.B, T = d.d();

  // Form coefficients and displacement.
  const double C_B = d.C_B ? *d.C_B : *d.displacement / (L * B * T);
  const double volume = d.displacement ? *d.displacement : C_B * L * B * T;
  if (!(C_B > 0.3 && C_B < 1))
    throw InputError(file.path, 0, 0, d.C_B ? "hull.C_B" : "hull.displacement",
                     "block coefficient " + Fixed(C_B, 3) + " is outside (0.3, 1)");
  // Kerlen (1970), as given by Schneekluth & Bertram (1998), Ship Design for Efficiency, eq. 1.x:
  // C_M = 1.006 - 0.0056 C_B^-3.56.
  const double C_M = d.C_M ? *d.C_M : std::min(0.998, 1.006 - 0.0056 * std::pow(C_B, -3.56));
  const double x_G = d.x_G ? *d.x_G : (d.lcb ? *d.lcb : 0.0);
  if (!d.x_G && !d.lcb)
    check.Warn("hull.x_G and hull.lcb not given: x_G = lcb = 0 (midship) assumed");
  // The centre of buoyancy for Holtrop & Mennen: lcb if given, else x_G (a ship floating at the
  // trim it is given has its centre of gravity above its centre of buoyancy, so x_G = lcb
  // apart from the trim's small shift).
  const double lcb = d.lcb ? *d.lcb : x_G;
  const char* lcb_field = d.lcb ? "hull.lcb" : (d.x_G ? "hull.x_G" : "hull.lcb");

  Particulars& p = sf.ship.particulars;
  rec.Set("particulars.L_pp", p.L_pp, L, given("hull.L_pp"));
  rec.Set("particulars.B", p.B, B, given("hull.B"));
  rec.Set("particulars.d", p.d, T,
          d.d_fore == d.d_aft ? given(file.sources.count("hull.d") ? "hull.d" : "hull.d_aft")
                              : "mean of the given draughts d_fore, d_aft");
  rec.Set("particulars.displacement", p.displacement, volume,
          d.displacement ? given("hull.displacement") : "C_B L_pp B d with the given C_B");
  rec.Set("particulars.x_G", p.x_G, x_G,
          d.x_G ? given("hull.x_G") : (d.lcb ? "= lcb (given)" : "assumed 0 (not given)"));
  rec.Set("particulars.k_zz", p.k_zz, d.k_zz ? *d.k_zz : 0.25,
          d.k_zz ? given("hull.k_zz")
                 : "assumed 0.25, the usual yaw radius of gyration of merchant ships "
                   "(Y&Y 2015 use it for KVLCC2)");
  rec.Set("particulars.water_density", p.rho, d.water_density,
          file.sources.count("hull.water_density") ? given("hull.water_density")
                                                   : "sea water, 1025 kg/m3 assumed");
  rec.Set("particulars.D_P", p.D_P, d.D_P, given("propeller.D_P"));
  rec.Set("particulars.A_R", p.A_R, d.A_R, given("rudder.A_R"));
  rec.Set("particulars.H_R", p.H_R, d.H_R, given("rudder.H_R"));
  // SOLAS II-1/29.3.2: 35 deg on one side to 30 deg on the other in 28 s, i.e. 65/28 deg/s.
  rec.Set("particulars.rudder_rate", p.rudder_rate,
          d.rudder_rate ? *d.rudder_rate : 65.0 / 28 * kDeg,
          d.rudder_rate ? given("rudder.rate")
                        : "SOLAS II-1/29.3.2 minimum: 65 deg in 28 s (2.32 deg/s)");
  rec.Set("particulars.rudder_max", p.rudder_max, d.rudder_max ? *d.rudder_max : 35 * kDeg,
          d.rudder_max ? given("rudder.max_angle") : "35 deg, the usual hard-over angle");
  sf.approach_speed = d.approach_speed;
  sf.sources["service.approach_speed"] = given("service.approach_speed");
  if (d.propeller_revolutions) {
    sf.propeller_revolutions = d.propeller_revolutions;
    sf.sources["service.propeller_revolutions"] = given("service.propeller_revolutions");
  }

  // Hull derivatives and added masses.
  HullShape shape{L, B, T, C_B, d.trim(), x_G};
  Ship<double>& s = sf.ship;

  // Wind: the given areas and Isherwood (1972), the method whose inputs a particulars file
  // holds (LoadShip builds the table, wind_load.h).
  if (d.L_oa && d.A_F && d.A_L) {
    WindAreas& a = s.wind_areas;
    a.L_oa = *d.L_oa;
    a.B = B;
    a.A_F = *d.A_F;
    a.A_L = *d.A_L;
    a.A_SS = d.A_SS.value_or(0);
    a.C = d.wind_C.value_or(0);
    a.S_P = d.S_P.value_or(0);
    a.M = d.masts.value_or(0);
    s.wind.A_F = a.A_F;
    s.wind.A_L = a.A_L;
    s.wind.L_oa = a.L_oa;
    for (const char* key : {"L_oa", "A_F", "A_L", "A_SS", "C", "S_P"})
      if (file.sources.count(std::string("wind.") + key))
        sf.sources[std::string("wind.") + key] = given(std::string("wind.") + key);
    if (d.S_P && d.wind_C) {
      s.wind_method = "isherwood";
      check.Warn(
          "wind: the middle of L_oa is taken at midship of L_pp (x_mid = 0; the particulars "
          "file does not place it)");
    } else {
      check.Warn(
          "wind: Isherwood (1972) needs S_P and C too; no wind-load table (give them, or a "
          "method or table in the ship file)");
    }
  }
  // Given coefficients override their estimates. Applied as soon as each group is estimated, so
  // that what follows from them (C_2 from w_P0, the propeller's Reynolds number from the
  // self-propulsion point) uses the given values, and once more at the end.
  const auto apply_given = [&]() {
    for (const auto& given_value : file.coefficients) {
      // Named copies: clang (C++17) cannot capture structured bindings in the lambda below.
      const std::string& key = given_value.first;
      const double value = given_value.second;
      bool found = false;
      s.VisitCoefficients([&](const char* group, const char* name, double& v, Constraint) {
        if (key == std::string(group) + "." + name) {
          v = value;
          found = true;
        }
      });
      if (!found) throw std::logic_error("unknown coefficient " + key);
      sf.sources[key] = given("coefficients." + key);
    }
  };
  const AddedMasses am =
      options.added_mass == "clarke1983" ? ClarkeAddedMasses(shape) : ZhouAddedMasses(shape);
  const std::string am_source = options.added_mass == "clarke1983"
                                    ? "estimated: Clarke, Gedling & Hine (1983)"
                                    : "estimated: Zhou (1983), fits of Motora's charts";
  rec.Set("inertia.m_x", s.inertia.m_x, am.m_x, "estimated: Zhou (1983), fits of Motora's charts");
  rec.Set("inertia.m_y", s.inertia.m_y, am.m_y, am_source);
  rec.Set("inertia.J_z", s.inertia.J_z, am.J_z, am_source);

  const bool full = C_B >= kFullHullBlock;
  // "auto": Kijima et al. (1990) for every hull. Across the bundled ships with published sets
  // (docs/estimators_across_ships.md, tests/estimators/across_ships_test.cc) Kijima's set gives
  // the turning and zig-zag indices nearer the published sets' on the fine hulls (KCS, S-175:
  // tactical diameter 16 % and 13 % off, against 41 % and 50 % with Yoshimura & Masumoto's)
  // and on the full hulls the two split (KVLCC2 better with Y&M, Esso Osaka with Kijima), so
  // the line at C_B 0.70 between them, drawn by the regressions' ship types, is not kept.
  const std::string hull = options.hull == "auto" ? "kijima1990" : options.hull;
  const bool kijima = hull == "kijima1990";
  if (!kijima && full &&
      any_estimated({"hull.Y_v", "hull.Y_r", "hull.N_v", "hull.N_r", "hull.Y_vvv", "hull.Y_vvr",
                     "hull.Y_vrr", "hull.Y_rrr", "hull.N_vvv", "hull.N_vvr", "hull.N_vrr",
                     "hull.N_rrr"}))
    check.Warn(
        "Yoshimura & Masumoto (2012) hull derivatives, regressed on medium high-speed "
        "merchant ships and fishing vessels, applied to C_B = " +
        Fixed(C_B, 3) + " at or above " + Fixed(kFullHullBlock, 2) +
        ", a full hull outside that sample");
  const LinearDerivatives lin =
      kijima ? KijimaLinear(shape, am.m_x) : YoshimuraMasumotoLinear(shape, am.m_x);
  const NonlinearDerivatives nl =
      kijima ? KijimaNonlinear(shape, am.m_y) : YoshimuraMasumotoNonlinear(shape, am.m_y);
  const std::string why = options.hull == "auto"
                              ? " (automatic choice: nearer the published sets across ships, "
                                "docs/estimators_across_ships.md)"
                              : "";
  const std::string lin_src =
      kijima
          ? "estimated: Kijima et al. (1990) with the trim correction of Inoue et al. (1981)" + why
          : "estimated: Yoshimura & Masumoto (2012)" + why;
  const std::string nl_src =
      kijima ? "estimated: Kijima et al. (1990), second-order terms as cubic by least squares "
               "over |v'| <= 0.5, |r'| <= 1" +
                   why
             : "estimated: Yoshimura & Masumoto (2012)" + why;
  const std::string cross_src = kijima ? "estimated: Kijima et al. (1990)" + why
                                       : "estimated: Yoshimura & Masumoto (2012)" + why;
  const std::string surge_src = "estimated: Yoshimura & Masumoto (2012)";
  HullCoefficients<double>& h = s.hull;
  rec.Set("hull.X_vv", h.X_vv, nl.X_vv, surge_src);
  rec.Set("hull.X_vr", h.X_vr, nl.X_vr, surge_src);
  rec.Set("hull.X_rr", h.X_rr, nl.X_rr, surge_src);
  rec.Set("hull.X_vvvv", h.X_vvvv, nl.X_vvvv, surge_src);
  rec.Set("hull.Y_v", h.Y_v, lin.Y_v, lin_src);
  rec.Set("hull.Y_r", h.Y_r, lin.Y_r, lin_src);
  rec.Set("hull.N_v", h.N_v, lin.N_v, lin_src);
  rec.Set("hull.N_r", h.N_r, lin.N_r, lin_src);
  rec.Set("hull.Y_vvv", h.Y_vvv, nl.Y_vvv, nl_src);
  rec.Set("hull.Y_rrr", h.Y_rrr, nl.Y_rrr, nl_src);
  rec.Set("hull.N_vvv", h.N_vvv, nl.N_vvv, nl_src);
  rec.Set("hull.N_rrr", h.N_rrr, nl.N_rrr, nl_src);
  rec.Set("hull.Y_vvr", h.Y_vvr, nl.Y_vvr, cross_src);
  rec.Set("hull.Y_vrr", h.Y_vrr, nl.Y_vrr, cross_src);
  rec.Set("hull.N_vvr", h.N_vvr, nl.N_vvr, cross_src);
  rec.Set("hull.N_vrr", h.N_vrr, nl.N_vrr, cross_src);

  // Resistance (Holtrop & Mennen), at the approach speed and over a range for the report.
  HullForm form;
  form.L_wl = d.L_wl ? *d.L_wl : L;
  form.B = B;
  form.T = T;
  form.T_F = d.d_fore;
  form.displacement = volume;
  form.C_B = C_B * L / form.L_wl;  // Holtrop's coefficients are on the waterline length
  form.C_M = C_M;
  form.C_WP = d.C_WP ? *d.C_WP : 0;
  form.C_P = d.C_P ? *d.C_P : 0;
  form.lcb = 100 * lcb / form.L_wl;
  form.A_BT = d.A_BT;
  form.h_B = d.h_B;
  form.A_T = d.A_T;
  form.C_stern = d.C_stern;
  form.D_P = d.D_P;
  const double U0 = d.approach_speed, q = 0.5 * d.water_density * L * T;
  // At model scale: every length / lambda, speeds / sqrt(lambda), fresh water, no C_A.
  const double lambda = options.model_scale;
  const bool model = lambda > 1;
  double nu = 0;
  try {
    nu = model ? FreshWaterViscosity(d.water_temperature) : SeaWaterViscosity(d.water_temperature);
  } catch (const std::invalid_argument& e) {
    check.Fail("hull.water_temperature", Reason(e), "Give the water temperature within 0-40 deg C");
  }
  const double rho_test = model ? 1000.0 : d.water_density;
  HullForm test_form = form;
  if (model) {
    for (double* len : {&test_form.L_wl, &test_form.B, &test_form.T, &test_form.T_F, &test_form.h_B,
                        &test_form.D_P})
      *len /= lambda;
    test_form.A_BT /= lambda * lambda;
    test_form.A_T /= lambda * lambda;
    test_form.displacement /= lambda * lambda * lambda;
  }
  HoltropOptions h_options;
  h_options.correlation_allowance = !model;
  // Resistance of the ship at speed U [m/s], from the test (ship or model) scaled up by Froude.
  const auto total = [&](double U) {
    const double U_test = U / std::sqrt(lambda);
    Resistance r = HoltropMennen(test_form, U_test, rho_test, nu, options.friction,
                                 HoltropVersion::k1984, h_options);
    const double to_ship = (d.water_density / rho_test) * lambda * lambda * lambda;
    r.R_T *= to_ship;
    if (options.residual == "guldhammer_harvald") {
      const double C_R = GuldhammerHarvaldResidual(test_form, U_test);
      r.R_T = 0.5 * d.water_density * U * U * r.S * lambda * lambda * (r.C_F + C_R + r.C_A);
    }
    return r;
  };
  const std::string scale_text =
      model ? "model 1:" + Fixed(lambda, 3) + " in fresh water without C_A" : "full scale";
  const bool holtrop_wake = options.wake == "holtrop1984";
  const bool need_R0 = !is_given("hull.R_0");
  const bool need_wake = holtrop_wake && any_estimated({"interaction.w_P0", "interaction.t_P"});
  const std::string res_remedy =
      GiveUnderCoefficients(
          "hull.R_0" + std::string(holtrop_wake ? ", interaction.w_P0 and interaction.t_P" : "")) +
      (options.residual == "holtrop" ? ", or choose the residual resistance guldhammer_harvald"
                                     : "") +
      (holtrop_wake ? " and the wake estimate taylor or kristensen2012" : "");
  // The sample of Holtrop & Mennen (1982) Table 1 covers their resistance and Holtrop's wake and
  // thrust deduction. The Guldhammer-Harvald option takes only H&M's wetted surface and C_A; its
  // own range (Harvald's charts) is not in the reference, so it is not checked here.
  const bool holtrop_resistance = need_R0 && options.residual == "holtrop";
  if (holtrop_resistance || need_wake) {
    const HoltropSampleCheck hs = CheckHoltropSample(
        U0 / std::sqrt(9.80665 * form.L_wl), d.C_P ? *d.C_P : form.C_B / C_M, form.L_wl / B, B / T);
    const std::string worst = hs.worst;
    const char* field = worst == "Fn"    ? "service.approach_speed"
                        : worst == "C_P" ? (d.C_P   ? "hull.C_P"
                                            : d.C_B ? "hull.C_B"
                                                    : "hull.displacement")
                        : worst == "L/B" ? "hull.B"
                                         : "hull.d";
    check.Extrapolated(hs.excess, hs.message, field, res_remedy);
  }
  Resistance r0;
  bool have_r0 = false;
  try {
    r0 = total(U0);
    have_r0 = true;
    for (int i = 4; i <= 12; ++i) {
      const double U = U0 * i / 10.0;
      const double R = total(U).R_T;
      out.resistance.push_back({U, R, R / (q * U * U)});
    }
  } catch (const std::invalid_argument& e) {
    if (need_R0 || need_wake)
      check.Fail(lcb_field, "the resistance cannot be estimated for this hull: " + Reason(e),
                 res_remedy);
    out.resistance.clear();
    check.Warn("no resistance curve: " + Reason(e));
  }
  for (const std::string& w : r0.warnings)
    if (w.rfind("Holtrop & Mennen (1982) resistance", 0) != 0)  // the sample: checked above
      check.Warn("resistance: " + w);
  const std::string friction =
      options.friction == FrictionLine::kSchoenherr ? "Schoenherr (ATTC-1947)" : "ITTC-1957";
  const std::string res_method = options.residual == "holtrop"
                                     ? "Holtrop & Mennen (1984)"
                                     : "Guldhammer & Harvald (Kristensen & Lutzen 2012)";
  if (have_r0)
    rec.Set("hull.R_0", h.R_0, r0.R_T / (q * U0 * U0),
            "estimated: " + res_method + ", " + friction + " friction, at " +
                Fixed(U0 / (1852.0 / 3600), 2) + " kn, " + scale_text);

  // Wake and thrust deduction.
  double w_P0 = 0, t_P = 0;
  std::string w_src, t_src;
  const std::string wake_remedy =
      GiveUnderCoefficients("interaction.w_P0 and interaction.t_P") +
      " (from a self-propulsion test), or choose another wake estimate (" +
      (holtrop_wake               ? "taylor or kristensen2012"
       : options.wake == "taylor" ? "holtrop1984 or kristensen2012"
                                  : "holtrop1984 or taylor") +
      ")";
  try {
    if (holtrop_wake) {
      if (need_wake) {
        w_P0 = HoltropWake(test_form, r0);  // the wake depends on the Reynolds number via C_V
        t_P = HoltropThrustDeduction(form);
      }
      w_src = "estimated: Holtrop (1984), single screw, " + scale_text;
      t_src = "estimated: Holtrop (1984), single screw";
    } else if (options.wake == "taylor") {
      w_P0 = TaylorWake(C_B);
      t_P = 0.6 * w_P0;
      w_src = "estimated: Taylor, w = 0.5 C_B - 0.05";
      t_src = "estimated: t = 0.6 w (rule of thumb)";
    } else {
      w_P0 = KristensenWake(form);
      t_P = KristensenThrustDeduction(form);
      w_src = "estimated: Kristensen & Lutzen (2012), single screw";
      t_src = w_src;
    }
  } catch (const std::invalid_argument& e) {
    check.Fail(lcb_field, Reason(e), wake_remedy);
  }
  const std::string wake_formula =
      holtrop_wake               ? "Holtrop (1984) wake fraction and thrust deduction"
      : options.wake == "taylor" ? "Taylor wake fraction w = 0.5 C_B - 0.05, t = 0.6 w"
                                 : "Kristensen & Lutzen (2012) wake fraction and thrust deduction";
  if (!is_given("interaction.w_P0") && !(w_P0 >= 0 && w_P0 < 1))
    check.Fail(holtrop_wake ? lcb_field : "hull.C_B",
               wake_formula + ": w_P0 = " + Fixed(w_P0, 3) +
                   " is not a wake fraction (it must lie in [0, 1)): the regression has no value "
                   "for this hull (C_B " +
                   Fixed(C_B, 3) + ", lcb " + Fixed(form.lcb, 2) + " % L)",
               wake_remedy);
  if (!is_given("interaction.t_P") && !(t_P >= 0 && t_P < 1))
    check.Fail(holtrop_wake ? lcb_field : "hull.C_B",
               wake_formula + ": t_P = " + Fixed(t_P, 3) +
                   " is not a thrust deduction fraction (it must lie in [0, 1))",
               wake_remedy);
  InteractionCoefficients<double>& in = s.interaction;
  rec.Set("interaction.w_P0", in.w_P0, w_P0, w_src);
  rec.Set("interaction.t_P", in.t_P, t_P, t_src);
  apply_given();

  // Rudder and interaction.
  const InteractionEstimate ie = EstimateInteraction(C_B, B / L, in.w_P0);
  const std::string src_c12 =
      "estimated: matched to w_P = w_P0 exp(-4 beta_P^2) (see estimators/src/interaction.cc)";
  rec.Set("interaction.C_1", in.C_1, ie.C_1, src_c12);
  rec.Set("interaction.C_2_pos", in.C_2_pos, ie.C_2, src_c12);
  rec.Set("interaction.C_2_neg", in.C_2_neg, ie.C_2, src_c12);
  rec.Set("interaction.t_R", in.t_R, ie.t_R, "estimated: Yoshimura & Masumoto (2012), constant");
  rec.Set("interaction.a_H", in.a_H, ie.a_H, "estimated: Kijima et al. (1990), 0.627 C_B - 0.153");
  rec.Set("interaction.x_H", in.x_H, ie.x_H, "estimated: Aoki et al. (2006) / Kijima, -0.45");
  // epsilon: neither regression publishes its sample's range; each is taken as valid where it
  // agrees with the published captive-test values (interaction.h). Kijima's on full hulls (C_B
  // >= 0.7, its sample); on fine hulls whichever of the two lies nearer that spread (Kijima's
  // inside C_B B/L 0.109-0.157, Lee & Shin's on the slender fine hulls it was checked on).
  const double cbl = C_B * B / L;
  const double eps_k = ie.epsilon, eps_l = LeeShinEpsilon(C_B, T / L);
  // epsilon = (1 - w_R)/(1 - w_P) (the u_R of Y&Y 2015, sec. 3.4): 0 < epsilon <= 1/(1 - w_P0),
  // since the rudder works in the hull's wake (w_R >= 0). Beyond that a regression has no value.
  const double eps_max = 1 / (1 - in.w_P0);
  const auto off = [&](double e, const ValidityRange& r) {
    return e > 0 && e <= eps_max ? RelativeExcess(e, r.lo, r.hi) : INFINITY;
  };
  const double off_k = off(eps_k, kKijimaEpsilonRange), off_l = off(eps_l, kLeeShinEpsilonRange);
  const bool eps_kijima =
      options.epsilon == "auto" ? full || off_k <= off_l : options.epsilon == "kijima1990";
  const double epsilon = eps_kijima ? eps_k : eps_l;
  const std::string eps_why =
      options.epsilon == "auto"
          ? (full         ? " (chosen for C_B >= 0.7: regressed on full hulls)"
             : eps_kijima ? " (chosen for C_B < 0.7: nearer the captive-test values than Lee "
                            "& Shin's " +
                                Fixed(eps_l, 3) + ")"
                          : " (chosen for C_B < 0.7: nearer the captive-test values than "
                            "Kijima's " +
                                Fixed(eps_k, 3) + ")")
          : "";
  rec.Set("interaction.epsilon", in.epsilon, epsilon,
          (eps_kijima ? "estimated: Kijima et al. (1990), -156.2 (C_B B/L)^2 + 41.6 C_B B/L - 1.76"
                      : "estimated: Lee & Shin (1998)") +
              eps_why);
  if (!is_given("interaction.epsilon")) {
    const ValidityRange& r = eps_kijima ? kKijimaEpsilonRange : kLeeShinEpsilonRange;
    const double excess = RelativeExcess(epsilon, r.lo, r.hi);
    const bool no_value = !(epsilon > 0 && epsilon <= eps_max);
    // The messages only for a hull outside (estimation runs in hot loops: identify, sweeps).
    const std::string at = !no_value && excess == 0 ? std::string()
                           : eps_kijima
                               ? " at C_B B/L = " + Fixed(cbl, 3)
                               : " at C_B = " + Fixed(C_B, 3) + ", 2d/L = " + Fixed(2 * T / L, 3);
    const std::string remedy =
        !no_value && excess == 0
            ? std::string()
            : GiveUnderCoefficients("interaction.epsilon") +
                  " (from captive rudder tests or a similar ship), or choose the other epsilon "
                  "estimate (" +
                  (eps_kijima ? "lee_shin1998" : "kijima1990") + ")";
    if (no_value)
      check.Fail("hull.C_B",
                 OutsideRange(eps_kijima ? kKijimaEpsilonRange : kLeeShinEpsilonRange, epsilon, 3) +
                     at + ": not a wake ratio (1 - w_R)/(1 - w_P), which lies in (0, " +
                     Fixed(eps_max, 3) + "] with w_P0 = " + Fixed(in.w_P0, 3) +
                     " and a rudder wake w_R >= 0",
                 remedy);
    if (excess > 0)
      check.Extrapolated(excess, OutsideRange(r, epsilon, 3) + at, "hull.C_B", remedy);
  }
  rec.Set("interaction.kappa", in.kappa, ie.kappa,
          "estimated: Yoshimura & Masumoto (2012), 0.55 - 0.8 C_B B/L");
  rec.Set("interaction.l_R", in.l_R, ie.l_R, "estimated: Yoshimura & Masumoto (2012), -0.9");
  const std::string g_src = "estimated: Yoshimura & Masumoto (2012), 2.06 C_B B/L + 0.14";
  rec.Set("interaction.gamma_R_pos", in.gamma_R_pos, ie.gamma_R, g_src);
  rec.Set("interaction.gamma_R_neg", in.gamma_R_neg, ie.gamma_R, g_src);
  const double aspect = d.H_R * d.H_R / d.A_R;
  rec.Set("rudder.f_alpha", s.rudder.f_alpha, FujiiLiftGradient(aspect),
          "estimated: Fujii & Tsuda (1961) with aspect ratio H_R^2/A_R = " + Fixed(aspect, 3));
  rec.Set("rudder.x_R", s.rudder.x_R, d.x_R ? *d.x_R / L : -0.5,
          d.x_R ? "rudder.x_R / L_pp (given)" : "-0.5, the usual rudder position (not given)");
  rec.Set("propeller.x_P", s.propeller.x_P, d.x_P ? *d.x_P / L : -0.48,
          d.x_P ? "propeller.x_P / L_pp (given)"
                : "-0.48, a typical single-screw position (KVLCC2, Y&Y 2015; not given)");

  // Open water: B-series at the Reynolds number of the self-propulsion point. The point depends
  // on K_T, so fit at Rn = 2e6 first, then once more at the Rn that point gives.
  const BSeriesPropeller prop{d.P_D, d.Ae_A0, d.blades};
  const bool need_kt = any_estimated({"propeller.k_0", "propeller.k_1", "propeller.k_2"});
  const std::string kt_remedy =
      GiveUnderCoefficients("propeller.k_0, propeller.k_1 and propeller.k_2") +
      " (a quadratic fit of the propeller's open-water K_T)";
  if (need_kt) {
    check.Check(kBSeriesPitchRange, d.P_D, 3, "propeller.P_D", kt_remedy);
    check.Check(kBSeriesAreaRange, d.Ae_A0, 3, "propeller.Ae_A0", kt_remedy);
    check.Check(kBSeriesBladesRange, d.blades, 0, "propeller.blades", kt_remedy);
  }
  double Rn = 2e6;
  QuadraticKT kt{};
  apply_given();
  for (int pass = 0; pass < 2; ++pass) {
    try {
      kt = FitQuadraticKT(prop, 0, Rn);
    } catch (const std::invalid_argument& e) {
      if (need_kt)
        check.Fail("propeller.P_D",
                   "Wageningen B-series open water (Oosterveld & van Oossanen 1975), P/D " +
                       Fixed(d.P_D, 3) + ", Ae/A0 " + Fixed(d.Ae_A0, 3) + ", Z " +
                       std::to_string(d.blades) + ": " + Reason(e),
                   kt_remedy);
      kt = QuadraticKT{};
    }
    s.propeller.k_0 = kt.k_0;
    s.propeller.k_1 = kt.k_1;
    s.propeller.k_2 = kt.k_2;
    apply_given();  // given k_i win
    double n = 0;
    if (d.propeller_revolutions) {
      n = *d.propeller_revolutions;
    } else {
      try {
        n = SelfPropulsionRevolutions(MmgModel<double>(s), U0);
      } catch (const std::exception& e) {
        check.Fail(
            "service.approach_speed",
            "the self-propulsion point of the estimated model at " +
                Fixed(U0 / (1852.0 / 3600), 2) +
                " kn (needed for the propeller's Reynolds number) cannot be found: " + Reason(e),
            "Give service.propeller_revolutions, or give hull.R_0, interaction.t_P and "
            "the propeller's k_0, k_1, k_2 under coefficients: in the particulars file");
      }
    }
    // The polynomial holds at Rn = 2e6; below it (a model propeller) no correction is made.
    const double sq = std::sqrt(lambda);
    Rn = std::max(2e6,
                  BSeriesReynolds075(prop, d.D_P / lambda, U0 / sq * (1 - in.w_P0), n * sq, nu));
  }
  const std::string kt_src =
      "estimated: Wageningen B-series (Oosterveld & van Oossanen 1975), "
      "P/D " +
      Fixed(d.P_D, 3) + ", Ae/A0 " + Fixed(d.Ae_A0, 3) + ", Z " + std::to_string(d.blades) +
      ", Rn(0.75R) " + Fixed(Rn / 1e6, 1) + "e6; quadratic fit over J in [0, " +
      Fixed(kt.J_max, 3) + "], rms " + Fixed(kt.rms, 4);
  sf.sources["propeller.k_0"] = sf.sources["propeller.k_1"] = sf.sources["propeller.k_2"] = kt_src;
  if (need_kt && !InBSeriesReynoldsRange(Rn))
    check.Warn(
        "Wageningen B-series Reynolds correction (Oosterveld & van Oossanen 1975): Rn(0.75R) "
        "= " +
        Fixed(Rn / 1e6, 1) + "e6 outside the range 2e6-2e9 it is usually quoted for");

  apply_given();

  // Every estimated coefficient must have the sign physics fixes (the ship-file reader's check);
  // a regression that gives another has no value for this hull.
  s.VisitCoefficients([&](const char* group, const char* name, double& v, Constraint c) {
    const std::string key = std::string(group) + "." + name;
    if (is_given(key.c_str())) return;
    const bool ok =
        std::isfinite(v) &&
        (c == Constraint::kNone || (c == Constraint::kPositive && v > 0) ||
         (c == Constraint::kNegative && v < 0) || (c == Constraint::kNonNegative && v >= 0) ||
         (c == Constraint::kFraction && v >= 0 && v < 1));
    if (ok) return;
    const char* want = c == Constraint::kPositive      ? "positive"
                       : c == Constraint::kNegative    ? "negative"
                       : c == Constraint::kNonNegative ? ">= 0"
                       : c == Constraint::kFraction    ? "in [0, 1)"
                                                       : "finite";
    const auto it = sf.sources.find(key);
    const std::string g = group;
    check.Fail(g == "propeller" ? "propeller.P_D"
               : g == "rudder"  ? "rudder.H_R"
                                : "hull.C_B",
               key + " " + (it != sf.sources.end() ? it->second : std::string("estimated")) +
                   " is " + Fixed(v, 5) + ", but it must be " + want +
                   ": the formula has no physical value for this hull (C_B " + Fixed(C_B, 3) +
                   ", L/B " + Fixed(L / B, 2) + ", B/d " + Fixed(B / T, 2) + ")",
               GiveUnderCoefficients(key));
  });
  sf.warnings = out.warnings;
  return out;
}

ShipFile LoadShip(const std::string& path, const EstimateOptions& options) {
  const FormattedText file = ReadFormattedFile(path);
  ShipFile f = file.format == "mmgkit-particulars/1"
                   ? EstimateShip(ParseParticularsFile(file.text, path), options).ship
                   : ParseShipFile(file.text, path);
  try {
    CompleteWindLoad(f.ship);
  } catch (const std::invalid_argument& e) {
    throw InputError(path, 0, 0, "wind", e.what());
  }
  return f;
}

}  // namespace mmgkit
