#include "mmgkit/simulate/uncertainty.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "mmgkit/simulate/analysis.h"
#include "mmgkit/simulate/coefficients.h"
#include "mmgkit/simulate/self_propulsion.h"
#include "mmgkit/simulate/spectra.h"

namespace mmgkit {
namespace {

constexpr int kMaxFailureMessages = 5;

void Require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("uncertainty: " + message);
}

// Standard normal deviates from the portable uniform stream (Box-Muller, both deviates used), so
// that a seed gives the same draws with every standard library.
class NormalStream {
 public:
  explicit NormalStream(std::uint64_t seed) : uniform_(seed) {}
  double Next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1 - uniform_.Uniform();  // (0, 1]: the logarithm stays finite
    const double angle = uniform_.Phase();
    const double radius = std::sqrt(-2 * std::log(u1));
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  SeededStream uniform_;
  bool has_spare_ = false;
  double spare_ = 0;
};

// The ship with the named coefficients set to `values`.
Ship<double> WithValues(const Ship<double>& ship, const std::vector<std::string>& names,
                        const Eigen::VectorXd& values) {
  Ship<double> s = ship;
  for (std::size_t j = 0; j < names.size(); ++j)
    *FindCoefficient(s, names[j]).value = values[static_cast<Eigen::Index>(j)];
  return s;
}

// A matrix A with A A^T = C from the pivoted Cholesky (LDL^T) factorisation C = P^T L D L^T P,
// which also takes a semi-definite C (a zero standard deviation, a correlation of +-1).
Eigen::MatrixXd SquareRoot(const Eigen::MatrixXd& C) {
  const Eigen::Index n = C.rows();
  if (n == 0) return Eigen::MatrixXd(0, 0);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(C);
  Eigen::VectorXd d = ldlt.vectorD();
  const double scale = std::max(C.diagonal().maxCoeff(), 0.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    Require(d[i] >= -1e-9 * scale, "the covariance is not positive semi-definite");
    d[i] = std::sqrt(std::max(d[i], 0.0));
  }
  const Eigen::MatrixXd L = ldlt.matrixL();
  const Eigen::MatrixXd M = L * d.asDiagonal();
  return ldlt.transpositionsP().transpose() * M;
}

// Running sums about a reference value (the nominal), so that identical values give exactly 0.
struct Moments {
  double reference = 0, sum = 0, sum2 = 0;
  int count = 0;
  void Add(double x) {
    const double d = x - reference;
    sum += d;
    sum2 += d * d;
    ++count;
  }
};

// The half-step h of a central difference at v, within half the distance to the bound that
// physics fixes (0, and 1 for a fraction), so that both sides stay physical.
double Step(double h, double v, Constraint c) {
  const auto within = [&](double distance) {
    if (distance > 0) h = std::min(h, 0.5 * distance);
  };
  if (c == Constraint::kPositive || c == Constraint::kNonNegative || c == Constraint::kFraction)
    within(v);
  if (c == Constraint::kNegative) within(-v);
  if (c == Constraint::kFraction) within(1 - v);
  return h;
}

bool Calm(const Environment& e) { return e.wind.calm() && e.waves.calm(); }

std::string Ordinal(std::size_t k) {
  if (k == 0) return "first_overshoot";
  if (k == 1) return "second_overshoot";
  return "overshoot_" + std::to_string(k + 1);
}

}  // namespace

UncertainManoeuvre TurnManoeuvre(const TurningCircle& turn) {
  UncertainManoeuvre m;
  m.kind = UncertainManoeuvre::Kind::kTurn;
  m.turn = turn;
  return m;
}

UncertainManoeuvre ZigZagManoeuvre(const ZigZag& zigzag) {
  UncertainManoeuvre m;
  m.kind = UncertainManoeuvre::Kind::kZigZag;
  m.zigzag = zigzag;
  return m;
}

const IndexUncertainty* UncertaintyResult::Find(const std::string& name) const {
  for (const IndexUncertainty& i : indices)
    if (i.name == name) return &i;
  return nullptr;
}

ManoeuvreIndexValues EvaluateManoeuvreIndices(const Ship<double>& ship,
                                              const UncertainManoeuvre& manoeuvre,
                                              const UncertaintyOptions& options) {
  Require(options.speed > 0 && std::isfinite(options.speed), "the approach speed must be > 0");
  Require(Calm(options.environment), "wind and waves are not supported (calm water only)");
  const MmgModel<double> model(ship, options.environment);
  const double L = ship.particulars.L_pp;
  // As the manoeuvre commands: the given revolutions, else the self-propulsion point of this
  // ship at the approach speed; the step of the nominal ship unless given.
  const double n =
      options.revolutions ? *options.revolutions : SelfPropulsionRevolutions(model, options.speed);
  const Approach approach{options.speed, n, 0};
  const Integration step{options.dt > 0 ? options.dt : DefaultTimeStep(model, options.speed), 0};
  ManoeuvreIndexValues out;
  out.revolutions = n;
  const auto add = [&](const std::string& name, const char* unit, std::optional<double> v) {
    out.names.push_back(name);
    out.units.push_back(unit);
    out.values.push_back(v);
  };
  if (manoeuvre.kind == UncertainManoeuvre::Kind::kTurn) {
    const TurningIndices t =
        AnalyzeTurning(SimulateTurningCircle(model, approach, manoeuvre.turn, step), L);
    add("advance", "m", t.advance);
    add("transfer", "m", t.transfer);
    add("tactical_diameter", "m", t.tactical_diameter);
    add("steady_diameter", "m", t.steady_diameter);
    add("time_to_90", "s", t.time_to_90);
    add("time_to_180", "s", t.time_to_180);
  } else {
    const ZigZag& z = manoeuvre.zigzag;
    const ZigZagIndices zz = AnalyzeZigZag(SimulateZigZag(model, approach, z, step), z.check);
    for (std::size_t k = 0; k < static_cast<std::size_t>(std::max(z.reversals, 0)); ++k)
      add(Ordinal(k), "rad",
          k < zz.overshoots.size() ? std::optional<double>(zz.overshoots[k]) : std::nullopt);
    add("time_to_first_check", "s", zz.time_to_first_check);
    add("track_to_first_check", "m", zz.track_to_first_check);
    add("period", "s", zz.period);
  }
  return out;
}

UncertaintyResult PredictionUncertainty(const Ship<double>& ship,
                                        const CoefficientCovariance& coefficients,
                                        const UncertainManoeuvre& manoeuvre,
                                        const UncertaintyOptions& options) {
  using Clock = std::chrono::steady_clock;
  const std::vector<std::string>& names = coefficients.names;
  const std::size_t n = names.size();
  const Eigen::MatrixXd& C = coefficients.covariance;
  Require(C.rows() == C.cols() && static_cast<std::size_t>(C.rows()) == n,
          std::to_string(n) + " names but a " + std::to_string(C.rows()) + " x " +
              std::to_string(C.cols()) + " covariance");
  Require(C.allFinite() && C.isApprox(C.transpose(), 1e-12),
          "the covariance must be finite and symmetric");
  Require(options.step_in_std > 0 && std::isfinite(options.step_in_std), "step_in_std must be > 0");
  Require(options.samples >= 0 && options.max_attempts_per_sample >= 1,
          "samples must be >= 0 and max_attempts_per_sample >= 1");
  Ship<double> probe = ship;
  Eigen::VectorXd theta(static_cast<Eigen::Index>(n));
  std::vector<Constraint> constraints(n);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t k = 0; k < j; ++k)
      Require(names[k] != names[j], "coefficient '" + names[j] + "' given twice");
    const CoefficientSlot slot = FindCoefficient(probe, names[j]);
    if (!slot.value) {
      std::string known;
      for (const std::string& a : CoefficientKeys(ship)) known += (known.empty() ? "" : ", ") + a;
      Require(false, "unknown coefficient '" + names[j] + "'; known: " + known);
    }
    Require(SatisfiesConstraint(*slot.value, slot.constraint),
            names[j] + " is outside its physical bound in the ship");
    theta[static_cast<Eigen::Index>(j)] = *slot.value;
    constraints[j] = slot.constraint;
  }

  const Eigen::MatrixXd A = SquareRoot(C);  // also refuses a covariance that is not PSD
  UncertaintyResult out;
  out.coefficients = coefficients;
  out.nominal_values.assign(theta.data(), theta.data() + n);
  out.revolutions = options.revolutions;
  out.requested = options.samples;

  // The nominal run fixes the step for every other, so that no difference or spread comes from
  // a change of the discretisation.
  const auto t0 = Clock::now();
  UncertaintyOptions run = options;
  if (!(run.dt > 0)) {
    const MmgModel<double> model(ship, options.environment);
    run.dt = DefaultTimeStep(model, options.speed);
  }
  out.dt = run.dt;
  const ManoeuvreIndexValues nominal = EvaluateManoeuvreIndices(ship, manoeuvre, run);
  out.nominal_revolutions = nominal.revolutions;
  const std::size_t m = nominal.names.size();
  out.indices.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    out.indices[i].name = nominal.names[i];
    out.indices[i].unit = nominal.units[i];
    out.indices[i].nominal = nominal.values[i];
    if (!nominal.values[i]) out.indices[i].linear_note = "the nominal run gives no value";
  }

  // (a) Linearised. Central differences over +-h_j, h_j = step_in_std sigma_j: the slope over
  // the range the coefficient is uncertain in (scale-free, and far above the simulation's
  // rounding), exact for a quadratic index; within half the distance to a bound.
  Eigen::MatrixXd G =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
  std::vector<bool> usable(m);
  for (std::size_t i = 0; i < m; ++i) usable[i] = nominal.values[i].has_value();
  out.steps.assign(n, 0);
  for (std::size_t j = 0; j < n; ++j) {
    const Eigen::Index J = static_cast<Eigen::Index>(j);
    const double sigma = std::sqrt(std::max(C(J, J), 0.0));
    if (sigma == 0) continue;  // no spread: no contribution, no run
    const double h = Step(options.step_in_std * sigma, theta[J], constraints[j]);
    out.steps[j] = h;
    ManoeuvreIndexValues side[2];
    std::string error[2];
    for (int k = 0; k < 2; ++k) {
      Eigen::VectorXd x = theta;
      x[J] += k == 0 ? h : -h;
      try {
        // A value on its bound (a non-negative one at 0) cannot be differenced centrally.
        if (!SatisfiesConstraint(x[J], constraints[j]))
          throw std::invalid_argument("outside its physical bound");
        side[k] = EvaluateManoeuvreIndices(WithValues(ship, names, x), manoeuvre, run);
      } catch (const std::exception& e) {
        error[k] = e.what();
      }
    }
    for (std::size_t i = 0; i < m; ++i) {
      if (!usable[i]) continue;
      for (int k = 0; k < 2 && usable[i]; ++k) {
        const std::string what = !error[k].empty()    ? error[k]
                                 : !side[k].values[i] ? "the run gives no value"
                                                      : "";
        if (what.empty()) continue;
        usable[i] = false;
        out.indices[i].linear_note = names[j] + (k == 0 ? " + " : " - ") + "step: " + what;
      }
      if (usable[i])
        G(static_cast<Eigen::Index>(i), J) = (*side[0].values[i] - *side[1].values[i]) / (2 * h);
    }
  }
  for (std::size_t i = 0; i < m; ++i) {
    if (!usable[i]) continue;
    const Eigen::VectorXd g = G.row(static_cast<Eigen::Index>(i)).transpose();
    out.indices[i].gradient.assign(g.data(), g.data() + n);
    out.indices[i].linear_std = std::sqrt(std::max(g.dot(C * g), 0.0));
  }
  const auto t1 = Clock::now();
  out.seconds_linear = std::chrono::duration<double>(t1 - t0).count();

  // (b) Sampling: theta + A z, A A^T = C, z standard normal from the seeded stream; a draw
  // outside a physical bound is rejected and drawn again.
  std::vector<Moments> moments(m);
  for (std::size_t i = 0; i < m; ++i) moments[i].reference = nominal.values[i].value_or(0);
  if (options.samples > 0) {
    NormalStream normal(options.seed);
    const long long attempts_allowed =
        static_cast<long long>(options.samples) * options.max_attempts_per_sample;
    long long attempts = 0;
    while (out.simulated < options.samples && attempts < attempts_allowed) {
      ++attempts;
      Eigen::VectorXd z(static_cast<Eigen::Index>(n));
      for (Eigen::Index j = 0; j < z.size(); ++j) z[j] = normal.Next();
      const Eigen::VectorXd x = theta + A * z;
      bool inside = true;
      for (std::size_t j = 0; j < n; ++j)
        inside = inside && SatisfiesConstraint(x[static_cast<Eigen::Index>(j)], constraints[j]);
      if (!inside) {
        ++out.rejected;
        continue;
      }
      ++out.simulated;
      ManoeuvreIndexValues v;
      try {
        v = EvaluateManoeuvreIndices(WithValues(ship, names, x), manoeuvre, run);
      } catch (const std::exception& e) {
        ++out.failed;
        if (out.failures.size() < kMaxFailureMessages) out.failures.push_back(e.what());
        continue;
      }
      for (std::size_t i = 0; i < m; ++i) {
        if (v.values[i]) {
          moments[i].Add(*v.values[i]);
        } else {
          ++out.indices[i].missing;
        }
      }
    }
    if (out.simulated < options.samples)
      out.warnings.push_back("sampling stopped after " + std::to_string(attempts) +
                             " attempts with " + std::to_string(out.simulated) + " of " +
                             std::to_string(options.samples) +
                             " draws inside the physical bounds: the covariance reaches far "
                             "beyond them, and the draws are not a normal distribution");
    else if (out.rejected > 0)
      out.warnings.push_back(std::to_string(out.rejected) +
                             " draws fell outside a physical bound and were drawn again (a "
                             "truncated normal)");
    if (out.failed > 0)
      out.warnings.push_back(std::to_string(out.failed) + " of " + std::to_string(out.simulated) +
                             " sampled runs failed (in no statistic): the sampled spread "
                             "leaves out what these draws would do");
  }
  for (std::size_t i = 0; i < m; ++i) {
    IndexUncertainty& idx = out.indices[i];
    const Moments& s = moments[i];
    idx.count = s.count;
    if (s.count >= 2) {
      const double mean = s.sum / s.count;
      idx.mean = s.reference + mean;
      idx.std = std::sqrt(std::max(s.sum2 - s.sum * mean, 0.0) / (s.count - 1));
    }
    if (idx.missing > 0)
      out.warnings.push_back(idx.name + ": " + std::to_string(idx.missing) +
                             " sampled runs gave no value (not in its statistics)");
  }
  out.seconds_sampling = std::chrono::duration<double>(Clock::now() - t1).count();
  return out;
}

}  // namespace mmgkit
