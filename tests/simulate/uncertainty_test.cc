// Uncertainty of a prediction: the covariance of coefficients propagated to the KVLCC2's indices
// by linearisation and by sampling, the two against each other within the sampling error of a
// standard deviation, the nominal against the plain run, and the edge cases.
#include "mmgkit/simulate/uncertainty.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "mmgkit/simulate/analysis.h"
#include "mmgkit/simulate/coefficients.h"
#include "mmgkit/simulate/self_propulsion.h"
#include "tests/simulate/kvlcc2_fixture.h"

namespace mmgkit {
namespace {

constexpr double kDeg = kPi / 180;
using test::Kvlcc2;

const std::vector<std::string> kLinear = {"hull.Y_v", "hull.Y_r", "hull.N_v", "hull.N_r"};

// 2 % of each linear derivative, Y_v with N_v and Y_r with N_r correlated as a captive fit
// leaves them (the sway and yaw equations share their data).
CoefficientCovariance TwoPercent(const Ship<double>& ship) {
  std::vector<double> s;
  for (const std::string& n : kLinear) s.push_back(0.02 * std::abs(CoefficientValue(ship, n)));
  Eigen::MatrixXd rho = Eigen::MatrixXd::Identity(4, 4);
  rho(0, 2) = rho(2, 0) = 0.6;   // Y_v, N_v
  rho(1, 3) = rho(3, 1) = 0.6;   // Y_r, N_r
  rho(0, 1) = rho(1, 0) = -0.3;  // Y_v, Y_r
  return CovarianceFromCorrelation(kLinear, s, rho);
}

UncertaintyOptions Options(const Kvlcc2& k, int samples) {
  UncertaintyOptions o;
  o.speed = k.U;
  o.samples = samples;
  return o;
}

// The sampled standard deviation of N normal draws has a relative standard deviation of
// 1/sqrt(2 (N - 1)); four of them (a 1 in 15000 chance of a false failure per index) plus the
// linearisation's own error, which at 2 % of the coefficients is below 1 %.
double Tolerance(int n) { return 4 / std::sqrt(2.0 * (n - 1)) + 0.01; }

TEST(Uncertainty, NominalIsThePlainTurnAndSamplingAgreesWithTheLinearisation) {
  const Kvlcc2 k;
  constexpr int kSamples = 400;
  const TurningCircle turn;  // 35 deg to starboard for 720 deg, as `mmgkit turn`
  const UncertaintyResult r = PredictionUncertainty(k.file.ship, TwoPercent(k.file.ship),
                                                    TurnManoeuvre(turn), Options(k, kSamples));
  // The plain turn as the command runs it: self-propulsion, the model's default step.
  const TurningIndices plain = AnalyzeTurning(
      SimulateTurningCircle(k.model, k.approach, turn, {DefaultTimeStep(k.model, k.U), 0}), k.L);
  ASSERT_TRUE(r.Find("tactical_diameter") && r.Find("steady_diameter"));
  EXPECT_EQ(*r.Find("advance")->nominal, *plain.advance);
  EXPECT_EQ(*r.Find("transfer")->nominal, *plain.transfer);
  EXPECT_EQ(*r.Find("tactical_diameter")->nominal, *plain.tactical_diameter);
  EXPECT_EQ(*r.Find("steady_diameter")->nominal, *plain.steady_diameter);
  EXPECT_EQ(*r.Find("time_to_90")->nominal, *plain.time_to_90);
  EXPECT_EQ(r.nominal_revolutions, k.approach.n);
  EXPECT_EQ(r.simulated, kSamples);
  EXPECT_EQ(r.rejected, 0);
  EXPECT_EQ(r.failed, 0);
  for (const IndexUncertainty& i : r.indices) {
    ASSERT_TRUE(i.linear_std && i.std && i.mean) << i.name << ": " << i.linear_note;
    EXPECT_EQ(i.count, kSamples) << i.name;
    EXPECT_GT(*i.linear_std, 0) << i.name;
    EXPECT_NEAR(*i.std / *i.linear_std, 1, Tolerance(kSamples)) << i.name;
    // The mean within four standard errors of the nominal (plus the curvature's shift).
    EXPECT_NEAR(*i.mean, *i.nominal, 4 * *i.std / std::sqrt(kSamples) + 0.01 * *i.std) << i.name;
  }
  // About 2 % of the derivatives move the tactical diameter by a few per cent of itself.
  const double td = *r.Find("tactical_diameter")->linear_std / k.L;
  EXPECT_GT(td, 0.01);
  EXPECT_LT(td, 0.5);
}

TEST(Uncertainty, ZigZagOvershootsAgreeBetweenTheMethods) {
  const Kvlcc2 k;
  constexpr int kSamples = 400;
  ZigZag z;  // 10/10 starboard first, 4 reversals
  z.reversals = 2;
  const UncertaintyResult r = PredictionUncertainty(k.file.ship, TwoPercent(k.file.ship),
                                                    ZigZagManoeuvre(z), Options(k, kSamples));
  const ZigZagIndices plain = AnalyzeZigZag(
      SimulateZigZag(k.model, k.approach, z, {DefaultTimeStep(k.model, k.U), 0}), z.check);
  ASSERT_EQ(plain.overshoots.size(), 2u);
  EXPECT_EQ(*r.Find("first_overshoot")->nominal, plain.overshoots[0]);
  EXPECT_EQ(*r.Find("second_overshoot")->nominal, plain.overshoots[1]);
  EXPECT_EQ(*r.Find("time_to_first_check")->nominal, *plain.time_to_first_check);
  EXPECT_FALSE(r.Find("period")->nominal);  // first to third reversal: only two here
  EXPECT_EQ(r.Find("period")->linear_note, "the nominal run gives no value");
  EXPECT_EQ(r.Find("period")->count, 0);
  EXPECT_EQ(r.Find("period")->missing, kSamples);
  for (const char* name : {"first_overshoot", "second_overshoot", "time_to_first_check"}) {
    const IndexUncertainty& i = *r.Find(name);
    ASSERT_TRUE(i.linear_std && i.std) << name << ": " << i.linear_note;
    EXPECT_NEAR(*i.std / *i.linear_std, 1, Tolerance(kSamples)) << name;
  }
}

TEST(Uncertainty, ZeroCovarianceGivesZeroSpread) {
  const Kvlcc2 k;
  const CoefficientCovariance zero =
      CovarianceFromCorrelation(kLinear, {0, 0, 0, 0}, Eigen::MatrixXd::Identity(4, 4));
  TurningCircle turn;
  turn.heading_change = kPi;
  const UncertaintyResult r =
      PredictionUncertainty(k.file.ship, zero, TurnManoeuvre(turn), Options(k, 5));
  EXPECT_EQ(r.steps, std::vector<double>(4, 0.0));
  for (const char* name : {"advance", "transfer", "tactical_diameter", "time_to_180"}) {
    const IndexUncertainty& i = *r.Find(name);
    ASSERT_TRUE(i.linear_std && i.std) << name;
    EXPECT_EQ(*i.linear_std, 0) << name;
    EXPECT_EQ(*i.std, 0) << name;
    EXPECT_EQ(*i.mean, *i.nominal) << name;
  }
  // Without a whole turn there is no steady diameter: none, by either method, and said so.
  const IndexUncertainty& steady = *r.Find("steady_diameter");
  EXPECT_FALSE(steady.nominal || steady.linear_std || steady.std);
  EXPECT_EQ(steady.missing, 5);
}

// One coefficient: the linear standard deviation is |dI/dtheta| sigma, the derivative checked
// against differences of plain runs.
TEST(Uncertainty, OneCoefficientIsItsDerivativeTimesItsStd) {
  const Kvlcc2 k;
  const double sigma = 0.03 * std::abs(k.file.ship.hull.N_r);
  const CoefficientCovariance c =
      CovarianceFromCorrelation({"hull.N_r"}, {sigma}, Eigen::MatrixXd::Identity(1, 1));
  TurningCircle turn;
  turn.heading_change = kPi;
  const UncertaintyResult r =
      PredictionUncertainty(k.file.ship, c, TurnManoeuvre(turn), Options(k, 0));
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.steps[0], sigma);
  const auto td = [&](double dN_r) {
    Ship<double> s = k.file.ship;
    s.hull.N_r += dN_r;
    const MmgModel<double> m(s);
    const Approach a{k.U, SelfPropulsionRevolutions(m, k.U), 0};
    return *AnalyzeTurning(SimulateTurningCircle(m, a, turn, {DefaultTimeStep(k.model, k.U), 0}),
                           k.L)
                .tactical_diameter;
  };
  const IndexUncertainty& i = *r.Find("tactical_diameter");
  ASSERT_TRUE(i.linear_std);
  ASSERT_EQ(i.gradient.size(), 1u);
  const double slope = (td(sigma) - td(-sigma)) / (2 * sigma);
  EXPECT_NEAR(i.gradient[0], slope, 1e-9 * std::abs(slope));
  EXPECT_NEAR(*i.linear_std, std::abs(slope) * sigma, 1e-9 * std::abs(slope) * sigma);
  // A smaller step gives the same slope: the index is smooth over +-sigma.
  const double fine = (td(sigma / 4) - td(-sigma / 4)) / (sigma / 2);
  EXPECT_NEAR(fine / slope, 1, 0.01);
  EXPECT_FALSE(i.std);  // not sampled
}

TEST(Uncertainty, TheSeedReproducesTheDraws) {
  const Kvlcc2 k;
  TurningCircle turn;
  turn.heading_change = kPi;
  UncertaintyOptions o = Options(k, 20);
  const CoefficientCovariance c = TwoPercent(k.file.ship);
  const UncertaintyResult a = PredictionUncertainty(k.file.ship, c, TurnManoeuvre(turn), o);
  const UncertaintyResult b = PredictionUncertainty(k.file.ship, c, TurnManoeuvre(turn), o);
  o.seed = 2;
  const UncertaintyResult other = PredictionUncertainty(k.file.ship, c, TurnManoeuvre(turn), o);
  const IndexUncertainty &ia = *a.Find("tactical_diameter"), &ib = *b.Find("tactical_diameter");
  EXPECT_EQ(*ia.mean, *ib.mean);
  EXPECT_EQ(*ia.std, *ib.std);
  EXPECT_NE(*ia.std, *other.Find("tactical_diameter")->std);
}

// A draw outside a physical bound is drawn again, and counted: N_r < 0 with a standard
// deviation of 60 % of itself leaves about 5 % of the draws at N_r >= 0.
TEST(Uncertainty, DrawsOutsideABoundAreRejectedAndCounted) {
  const Kvlcc2 k;
  const double N_r = k.file.ship.hull.N_r;
  const CoefficientCovariance c = CovarianceFromCorrelation({"hull.N_r"}, {0.6 * std::abs(N_r)},
                                                            Eigen::MatrixXd::Identity(1, 1));
  TurningCircle turn;
  turn.heading_change = kPi / 2;
  const UncertaintyResult r =
      PredictionUncertainty(k.file.ship, c, TurnManoeuvre(turn), Options(k, 100));
  EXPECT_EQ(r.simulated, 100);
  EXPECT_GT(r.rejected, 0);
  EXPECT_LT(r.rejected, 20);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("outside a physical bound"), std::string::npos) << r.warnings[0];
  // The central difference stays inside: +-sigma would reach 0.6 |N_r|, within the half distance.
  EXPECT_EQ(r.steps[0], 0.5 * std::abs(N_r));
  // 1.4 |N_r| standard deviation: most draws cross zero, and the sampling stops short.
  UncertaintyOptions o = Options(k, 10);
  o.max_attempts_per_sample = 1;
  const CoefficientCovariance wide = CovarianceFromCorrelation({"hull.N_r"}, {1.4 * std::abs(N_r)},
                                                               Eigen::MatrixXd::Identity(1, 1));
  const UncertaintyResult s = PredictionUncertainty(k.file.ship, wide, TurnManoeuvre(turn), o);
  EXPECT_LT(s.simulated, 10);
  EXPECT_EQ(s.simulated + s.rejected, 10);
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_NE(s.warnings[0].find("sampling stopped"), std::string::npos) << s.warnings[0];
}

// A run that fails is counted and its message kept, not dropped: in a 2/2 zig-zag the KVLCC2,
// slightly unstable on course, cannot be checked by the weakest rudders of f_alpha +- 30 %
// (the rudder lies inside her spiral loop). A failed difference step says why the linear value
// is missing.
TEST(Uncertainty, FailedRunsAreCountedAndReported) {
  const Kvlcc2 k;
  ZigZag z;
  z.rudder = z.check = 2 * kDeg;
  z.reversals = 2;
  constexpr int kSamples = 100;
  const CoefficientCovariance c = CovarianceFromCorrelation(
      {"rudder.f_alpha"}, {0.3 * k.file.ship.rudder.f_alpha}, Eigen::MatrixXd::Identity(1, 1));
  const UncertaintyResult r =
      PredictionUncertainty(k.file.ship, c, ZigZagManoeuvre(z), Options(k, kSamples));
  EXPECT_EQ(r.simulated, kSamples);
  EXPECT_GT(r.failed, 0);
  EXPECT_LT(r.failed, kSamples / 4);
  ASSERT_FALSE(r.failures.empty());
  EXPECT_NE(r.failures[0].find("the rudder cannot check it"), std::string::npos) << r.failures[0];
  const IndexUncertainty& first = *r.Find("first_overshoot");
  EXPECT_EQ(first.count + r.failed, kSamples);
  EXPECT_EQ(first.missing, 0);
  bool said = false;
  for (const std::string& w : r.warnings)
    said = said || w.find(std::to_string(r.failed) + " of 100 sampled runs failed") == 0;
  EXPECT_TRUE(said);

  // Half the yaw damping less on the + step: that run fails, and the linearisation says so.
  const CoefficientCovariance n_r = CovarianceFromCorrelation(
      {"hull.N_r"}, {0.5 * std::abs(k.file.ship.hull.N_r)}, Eigen::MatrixXd::Identity(1, 1));
  const UncertaintyResult l =
      PredictionUncertainty(k.file.ship, n_r, ZigZagManoeuvre(z), Options(k, 0));
  const IndexUncertainty& o = *l.Find("first_overshoot");
  EXPECT_FALSE(o.linear_std);
  EXPECT_EQ(o.linear_note.rfind("hull.N_r + step: zig-zag abandoned at t = ", 0), 0u)
      << o.linear_note;
}

// A correlation of 1 makes the covariance singular: the pivoted Cholesky factor still samples
// it, along the one direction it has.
TEST(Uncertainty, ASemiDefiniteCovarianceIsSampled) {
  const Kvlcc2 k;
  const Ship<double>& s = k.file.ship;
  Eigen::MatrixXd one = Eigen::MatrixXd::Ones(2, 2);
  const CoefficientCovariance c = CovarianceFromCorrelation(
      {"hull.Y_v", "hull.N_v"}, {0.02 * std::abs(s.hull.Y_v), 0.02 * std::abs(s.hull.N_v)}, one);
  TurningCircle turn;
  turn.heading_change = kPi;
  constexpr int kSamples = 400;
  const UncertaintyResult r =
      PredictionUncertainty(s, c, TurnManoeuvre(turn), Options(k, kSamples));
  const IndexUncertainty& td = *r.Find("tactical_diameter");
  ASSERT_TRUE(td.linear_std && td.std);
  EXPECT_NEAR(*td.std / *td.linear_std, 1, Tolerance(kSamples));
}

TEST(Uncertainty, BadInputsAreRefused) {
  const Kvlcc2 k;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_THROW(CovarianceFromCorrelation({"hull.Y_v"}, {0.01, 0.02}, I), std::invalid_argument);
  Eigen::MatrixXd asym = I;
  asym(0, 1) = 0.5;
  EXPECT_THROW(CovarianceFromCorrelation({"a", "b"}, {0.01, 0.02}, asym), std::invalid_argument);
  Eigen::MatrixXd indefinite = Eigen::MatrixXd::Identity(3, 3);
  indefinite(0, 1) = indefinite(1, 0) = 0.9;
  indefinite(0, 2) = indefinite(2, 0) = 0.9;
  indefinite(1, 2) = indefinite(2, 1) = -0.9;
  EXPECT_THROW(CovarianceFromCorrelation({"a", "b", "c"}, {1, 1, 1}, indefinite),
               std::invalid_argument);
  CoefficientCovariance negative;  // a covariance not from a correlation: still checked
  negative.names = {"hull.Y_v", "hull.N_v"};
  negative.covariance = Eigen::MatrixXd::Identity(2, 2) * 1e-4;
  negative.covariance(0, 1) = negative.covariance(1, 0) = 2e-4;
  EXPECT_THROW(PredictionUncertainty(k.file.ship, negative, UncertainManoeuvre(), Options(k, 0)),
               std::invalid_argument);
  const CoefficientCovariance unknown =
      CovarianceFromCorrelation({"hull.Y_x"}, {0.01}, Eigen::MatrixXd::Identity(1, 1));
  try {
    PredictionUncertainty(k.file.ship, unknown, UncertainManoeuvre(), Options(k, 0));
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("uncertainty: unknown coefficient 'hull.Y_x'; known: "
                                          "hull.R_0, hull.X_vv",
                                          0),
              0u)
        << e.what();
  }
}

}  // namespace
}  // namespace mmgkit
