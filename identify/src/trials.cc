// Free-running output-error fitting with multiple shooting; instantiates the model for
// ceres::Jet (dynamic autodiff).
#include "mmgkit/identify/trials.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "mmgkit/simulate/model.h"
#include "parameters.h"

namespace mmgkit {
namespace {

// Segment state estimated by multiple shooting: u, v, r, psi.
constexpr int kSegmentState = 4;

// Measured inputs and outputs of one segment on the integration grid t_0 + k h.
struct Segment {
  double h = 0;                      // RK4 step [s]
  std::vector<double> delta, n;      // at every half step: 2 K + 1 values
  std::vector<double> u, v, r, psi;  // measured at the K + 1 grid points
  bool has_next = false;             // continuity with the next segment's state
  int log = 0;                       // which log (for its rudder offset and wind)
  double t0 = 0;                     // time of the first grid point [s]
};

// Linear interpolation in a time history (clamped).
Sample At(const std::vector<Sample>& s, double t) {
  if (t <= s.front().t) return s.front();
  if (t >= s.back().t) return s.back();
  const auto it =
      std::lower_bound(s.begin(), s.end(), t, [](const Sample& a, double tt) { return a.t < tt; });
  const Sample& b = *it;
  const Sample& a = *(it - 1);
  const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1;
  Sample out = a;
  out.t = t;
  out.u = a.u + f * (b.u - a.u);
  out.v = a.v + f * (b.v - a.v);
  out.r = a.r + f * (b.r - a.r);
  out.psi = a.psi + f * (b.psi - a.psi);
  out.delta = a.delta + f * (b.delta - a.delta);
  out.n = a.n + f * (b.n - a.n);
  return out;
}

class SegmentResidual {
 public:
  SegmentResidual(const Ship<double>& ship, const std::vector<int>& positions,
                  const Segment& segment, const Environment& environment, const TrialFitOptions& o)
      : ship_(ship), positions_(positions), seg_(segment), env_(environment), o_(o) {}

  // Parameter blocks: coefficients, this segment's state, [the next one's], [the log's offset].
  int offset_block() const { return seg_.has_next ? 3 : 2; }

  int num_residuals() const {
    return 4 * static_cast<int>(seg_.u.size() - 1) + (seg_.has_next ? kSegmentState : 0);
  }

  // parameters[0]: coefficients; [1]: this segment's initial state; [2]: the next one's.
  template <typename T>
  bool operator()(T const* const* parameters, T* residuals) const {
    const MmgModel<T> model(detail::WithValues<T>(ship_, positions_, parameters[0]), env_);
    State<T> x = State<T>::Zero();
    x[kU] = parameters[1][0];
    x[kV] = parameters[1][1];
    x[kR] = parameters[1][2];
    x[kPsi] = parameters[1][3];
    const double h = seg_.h;
    const std::size_t steps = seg_.u.size() - 1;
    // The rudder the model sees: measured minus the log's neutral offset (an asymmetry of the
    // ship, e.g. the propeller's, that needs that rudder to run straight).
    const T offset = o_.fit_rudder_offset ? parameters[offset_block()][0] : T(0);
    T* res = residuals;
    for (std::size_t k = 0; k < steps; ++k) {
      // RK4 with the measured rudder and revolutions (and the log's wind) at the stage times.
      Controls c0{seg_.delta[2 * k], seg_.n[2 * k]};
      Controls c1{seg_.delta[2 * k + 1], seg_.n[2 * k + 1]};
      Controls c2{seg_.delta[2 * k + 2], seg_.n[2 * k + 2]};
      c0.t = c1.t = c2.t = seg_.t0 + k * h;
      c1.stage = 0.5 * h;
      c2.stage = h;
      x[kDelta] = c0.rudder_command - offset;
      const State<T> k1 = model.Derivative(x, c0);
      State<T> xs = x + (0.5 * h) * k1;
      xs[kDelta] = c1.rudder_command - offset;
      const State<T> k2 = model.Derivative(xs, c1);
      xs = x + (0.5 * h) * k2;
      xs[kDelta] = c1.rudder_command - offset;
      const State<T> k3 = model.Derivative(xs, c1);
      xs = x + h * k3;
      xs[kDelta] = c2.rudder_command - offset;
      const State<T> k4 = model.Derivative(xs, c2);
      x = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      *res++ = (x[kU] - seg_.u[k + 1]) / o_.sigma_u;
      *res++ = (x[kV] - seg_.v[k + 1]) / o_.sigma_v;
      *res++ = (x[kR] - seg_.r[k + 1]) / o_.sigma_r;
      *res++ = (x[kPsi] - seg_.psi[k + 1]) / o_.sigma_psi;
    }
    if (seg_.has_next) {
      const double w = o_.continuity_weight;
      *res++ = w * (x[kU] - parameters[2][0]) / o_.sigma_u;
      *res++ = w * (x[kV] - parameters[2][1]) / o_.sigma_v;
      *res++ = w * (x[kR] - parameters[2][2]) / o_.sigma_r;
      *res++ = w * (x[kPsi] - parameters[2][3]) / o_.sigma_psi;
    }
    return true;
  }

 private:
  const Ship<double>& ship_;
  const std::vector<int>& positions_;
  const Segment& seg_;
  const Environment& env_;
  const TrialFitOptions& o_;
};

// Gaussian prior on the coefficients: (theta - theta_0) / sigma.
struct PriorResidual {
  std::vector<double> mean, sigma;
  bool operator()(const double* const* parameters, double* residuals, double** jacobians) const {
    const std::size_t p = mean.size();
    for (std::size_t k = 0; k < p; ++k) residuals[k] = (parameters[0][k] - mean[k]) / sigma[k];
    if (jacobians && jacobians[0])
      for (std::size_t i = 0; i < p; ++i)
        for (std::size_t k = 0; k < p; ++k) jacobians[0][i * p + k] = i == k ? 1 / sigma[k] : 0;
    return true;
  }
};

class PriorCost : public ceres::CostFunction {
 public:
  explicit PriorCost(PriorResidual r) : r_(std::move(r)) {
    const int p = static_cast<int>(r_.mean.size());
    set_num_residuals(p);
    mutable_parameter_block_sizes()->push_back(p);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    return r_(parameters, residuals, jacobians);
  }

 private:
  PriorResidual r_;
};

}  // namespace

FitResult FitTrials(const Ship<double>& ship, const std::vector<TimeHistory>& logs,
                    const std::vector<std::string>& names, const TrialFitOptions& o) {
  if (names.empty()) throw std::invalid_argument("nothing to fit: give coefficient names");
  if (logs.empty()) throw std::invalid_argument("no trial logs to fit");
  // The residuals are divided by the sigmas: zero, negative or NaN ones would make every
  // residual infinite or flip its weight, and Ceres would fail far from the cause.
  for (const auto& [value, what] : {std::pair{o.sigma_psi, "sigma_psi"},
                                    {o.sigma_r, "sigma_r"},
                                    {o.sigma_u, "sigma_u"},
                                    {o.sigma_v, "sigma_v"}})
    if (!(value > 0) || !std::isfinite(value))
      throw std::invalid_argument(std::string("the measurement noise ") + what +
                                  " must be a positive number");
  if (!(o.prior_relative_sigma >= 0) || !std::isfinite(o.prior_relative_sigma))
    throw std::invalid_argument("the prior's relative standard deviation must be >= 0");
  for (std::size_t l = 0; l < logs.size(); ++l)
    for (std::size_t i = 0; i < logs[l].samples.size(); ++i) {
      const Sample& a = logs[l].samples[i];
      for (double v : {a.t, a.x, a.y, a.psi, a.u, a.v, a.r, a.delta, a.n})
        if (!std::isfinite(v))
          throw std::invalid_argument("trial log " + std::to_string(l + 1) + ", sample " +
                                      std::to_string(i) + " has a value that is not finite");
      if (i > 0 && !(a.t > logs[l].samples[i - 1].t))
        throw std::invalid_argument("trial log " + std::to_string(l + 1) +
                                    ": time does not "
                                    "increase at sample " +
                                    std::to_string(i));
    }
  const std::vector<int> positions = detail::Positions(ship, names);
  const int p = static_cast<int>(names.size());
  FitResult fit;
  fit.names = names;
  fit.initial = detail::Values(ship, positions);
  std::vector<double> theta = fit.initial;

  // Cut every log into segments on a grid of step h.
  const double L = ship.particulars.L_pp;
  std::vector<Segment> segments;
  std::vector<std::vector<double>> states;  // initial state of each segment
  std::vector<double> offsets(logs.size(), 0.0);
  for (const TimeHistory& log : logs) {
    const std::vector<Sample>& s = log.samples;
    if (s.size() < 10) throw std::invalid_argument("a trial log has fewer than 10 samples");
    // The log's mean speed sets the segments and the default step (a free-running model may
    // start almost at rest and gather way).
    double U = 0;
    for (const Sample& a : s) U += std::hypot(a.u, a.v) / s.size();
    if (!(U > 0)) throw std::invalid_argument("a trial log never moves");
    const double h = o.dt > 0 ? o.dt : o.step * L / U;
    const int per_segment = std::max(2, static_cast<int>(std::round(o.segment_length * L / U / h)));
    const int total = static_cast<int>((s.back().t - s.front().t) / h);
    if (total < 2)
      throw std::invalid_argument("a trial log is shorter than two integration steps (" +
                                  std::to_string(2 * h) + " s)");
    if (!(s.front().n > 0))
      throw std::invalid_argument("a trial log has no propeller revolutions (n = 0 at its start)");
    for (int start = 0; start + 2 <= total; start += per_segment) {
      const int steps = std::min(per_segment, total - start);
      Segment seg;
      seg.h = h;
      const double t0 = s.front().t + start * h;
      for (int k = 0; k <= 2 * steps; ++k) {
        const Sample a = At(s, t0 + 0.5 * k * h);
        seg.delta.push_back(a.delta);
        seg.n.push_back(a.n);
        if (k % 2 == 0) {
          seg.u.push_back(a.u);
          seg.v.push_back(a.v);
          seg.r.push_back(a.r);
          seg.psi.push_back(a.psi);
        }
      }
      seg.has_next = start + per_segment + 2 <= total;
      seg.log = static_cast<int>(&log - &logs[0]);
      seg.t0 = t0;
      segments.push_back(seg);
      states.push_back({seg.u[0], seg.v[0], seg.r[0], seg.psi[0]});
    }
  }

  // Each log's measured wind (when the ship has wind data), as in a replay (simulate/replay.h).
  // Every segment gets the part of the history it spans (a sample beyond each end), because the
  // model, and with it its environment, is built at every evaluation of the residuals: a whole
  // pond log's history is 7 000 samples.
  std::vector<Environment> environments(segments.size());
  std::vector<bool> windy(logs.size(), false);
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const Segment& seg = segments[k];
    const TimeHistory& log = logs[seg.log];
    if (!o.measured_wind || log.wind_time.empty() || !ship.wind.given()) continue;
    windy[seg.log] = true;
    const std::vector<double>& t = log.wind_time;
    const double t1 = seg.t0 + (seg.u.size() - 1) * seg.h;
    const std::size_t a =
        std::max<std::ptrdiff_t>(0, std::lower_bound(t.begin(), t.end(), seg.t0) - t.begin() - 1);
    const std::size_t b =
        std::min<std::size_t>(t.size(), std::upper_bound(t.begin(), t.end(), t1) - t.begin() + 1);
    Wind& w = environments[k].wind;
    w.history_time.assign(t.begin() + a, t.begin() + b);
    w.history_speed.assign(log.wind_speed.begin() + a, log.wind_speed.begin() + b);
    w.history_from.assign(log.wind_from.begin() + a, log.wind_from.begin() + b);
  }
  fit.measured_wind = static_cast<int>(std::count(windy.begin(), windy.end(), true));

  ceres::Problem problem;
  std::vector<ceres::ResidualBlockId> segment_blocks;
  problem.AddParameterBlock(theta.data(), p);  // first, so the Jacobian's first columns are it
  for (std::size_t i = 0; i < segments.size(); ++i) {
    auto* functor = new SegmentResidual(ship, positions, segments[i], environments[i], o);
    auto* cost = new ceres::DynamicAutoDiffCostFunction<SegmentResidual, 4>(functor);
    cost->AddParameterBlock(p);
    cost->AddParameterBlock(kSegmentState);
    std::vector<double*> blocks = {theta.data(), states[i].data()};
    if (segments[i].has_next) {
      cost->AddParameterBlock(kSegmentState);
      blocks.push_back(states[i + 1].data());
    }
    if (o.fit_rudder_offset) {
      cost->AddParameterBlock(1);
      blocks.push_back(&offsets[segments[i].log]);
    }
    cost->SetNumResiduals(functor->num_residuals());
    fit.residuals += functor->num_residuals();
    segment_blocks.push_back(problem.AddResidualBlock(cost, nullptr, blocks));
  }
  if (o.prior_relative_sigma > 0) {
    PriorResidual prior;
    prior.mean = fit.initial;
    for (double m : fit.initial)
      prior.sigma.push_back(m != 0 ? o.prior_relative_sigma * std::abs(m) : 1e300);
    problem.AddResidualBlock(new PriorCost(prior), nullptr, theta.data());
    fit.residuals += p;
  }
  const std::vector<Constraint> constraints = detail::Constraints(ship, positions);
  detail::SetBounds(problem, theta.data(), constraints);

  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;  // SuiteSparse CHOLMOD
  solver.max_num_iterations = o.max_iterations;
  solver.num_threads = 1;
  solver.function_tolerance = 1e-10;
  solver.parameter_tolerance = 1e-10;
  detail::Progress progress(o.progress);
  solver.callbacks.push_back(&progress);
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  detail::FillFromSummary(summary, theta, fit);
  if (o.fit_rudder_offset) fit.rudder_offsets = offsets;
  detail::WarnAtBounds(constraints, fit);

  // Covariance of the coefficients: the coefficient block of (J^T J)^-1 over all parameters
  // (coefficients first, in the order Ceres numbers them: the blocks as first added).
  std::vector<double*> blocks = {theta.data()};
  for (std::vector<double>& st : states) blocks.push_back(st.data());
  if (o.fit_rudder_offset)
    for (double& off : offsets) blocks.push_back(&off);
  const Eigen::MatrixXd J = detail::DenseJacobian(problem, blocks);
  FitResult all = fit;  // for the full decomposition
  all.undetermined.clear();
  const Eigen::MatrixXd cov_all = CovarianceFromJacobian(J, all);
  for (int i : all.undetermined)
    if (i < p) fit.undetermined.push_back(i);
  // The residuals are not independent: the model's error at one step persists over many (a
  // wrong N_r shows as a slow drift of the heading, not as noise). Treating them as white would
  // make the standard errors far too small, so the covariance is scaled by the residuals'
  // integrated autocorrelation time tau = 1 + 2 sum rho_k, summed up to the first lag whose
  // autocorrelation is not positive (a heuristic truncation; each channel's series runs on
  // across segments), the largest over the channels: the number of residuals that carry one
  // independent piece of information.
  {
    ceres::Problem::EvaluateOptions eo;
    eo.residual_blocks = segment_blocks;
    std::vector<double> r;
    problem.Evaluate(eo, nullptr, &r, nullptr, nullptr);
    double tau = 1;
    std::size_t at = 0;
    std::vector<std::vector<double>> channel(4);
    for (const Segment& seg : segments) {
      const std::size_t steps = seg.u.size() - 1;
      for (std::size_t k = 0; k < steps; ++k)
        for (int c = 0; c < 4; ++c) channel[c].push_back(r[at + 4 * k + c]);
      at += 4 * steps + (seg.has_next ? kSegmentState : 0);
    }
    for (const std::vector<double>& e : channel) {
      const std::size_t n = e.size();
      double mean = 0, var = 0;
      for (double v : e) mean += v / n;
      for (double v : e) var += (v - mean) * (v - mean) / n;
      if (!(var > 0)) continue;
      double t = 1;
      for (std::size_t lag = 1; lag < n / 2; ++lag) {
        double c = 0;
        for (std::size_t i = 0; i + lag < n; ++i) c += (e[i] - mean) * (e[i + lag] - mean);
        const double rho = c / (n * var);
        if (!(rho > 0)) break;
        t += 2 * rho;
      }
      tau = std::max(tau, t);
    }
    fit.serial_correlation_factor = std::sqrt(tau);
  }
  FinishFit(
      cov_all.topLeftCorner(p, p) * (fit.serial_correlation_factor * fit.serial_correlation_factor),
      static_cast<int>(J.cols()), fit);
  return fit;
}

}  // namespace mmgkit
