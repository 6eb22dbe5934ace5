#include "blocks/integrated_adaptive_estimator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "framework/state_update.h"

namespace iac {

namespace {

using MatrixMap = Eigen::Map<Eigen::MatrixXd>;
using ConstMatrixMap = Eigen::Map<const Eigen::MatrixXd>;

}  // namespace

class IntegratedAdaptiveEstimator::Scratch : public BlockScratch {
 public:
  Scratch(int r, int m) : llt(r), c(r), w(r), Xbar(r, m), dz(m) {}
  std::uint64_t epoch = 0;
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::VectorXd c, w;
  Eigen::MatrixXd Xbar;  // r x m, column i = xbar_i
  Eigen::VectorXd dz;
};

IntegratedAdaptiveEstimator::IntegratedAdaptiveEstimator(std::string name,
                                                         IntegratedAdaptiveEstimatorConfig config)
    : LeafBlock(std::move(name)), config_(std::move(config)) {
  const std::string me = "IntegratedAdaptiveEstimator '" + this->name() + "': ";
  n_u_ = config_.num_inputs;
  m_ = config_.num_measurements;
  r_ = n_u_ + 1;
  if (n_u_ < 1 || m_ < 1) {
    throw std::invalid_argument(me + "num_inputs and num_measurements must be >= 1, got " +
                                std::to_string(n_u_) + " and " + std::to_string(m_));
  }
  if (!(config_.k0 > 0.0) || !std::isfinite(config_.k0)) {
    throw std::invalid_argument(me + "k0 must be finite and > 0, got " +
                                std::to_string(config_.k0));
  }
  if (!(config_.forgetting >= 0.0) || !std::isfinite(config_.forgetting)) {
    throw std::invalid_argument(me + "forgetting must be finite and >= 0 1/s, got " +
                                std::to_string(config_.forgetting));
  }
  if (!(config_.reset_period >= 0.0) || !std::isfinite(config_.reset_period)) {
    throw std::invalid_argument(me + "reset_period must be finite and >= 0 s (0: none), got " +
                                std::to_string(config_.reset_period));
  }
  for (double t : config_.reset_times) {
    if (!(t >= 0.0) || !std::isfinite(t)) {
      throw std::invalid_argument(me + "reset times must be finite and >= 0 s, got " +
                                  std::to_string(t));
    }
  }
  std::sort(config_.reset_times.begin(), config_.reset_times.end());
  if (config_.initial_estimate.size() == 0) {
    config_.initial_estimate = IdentityEstimate(m_, n_u_);
  }
  if (config_.initial_estimate.size() != m_ * r_ || !config_.initial_estimate.allFinite()) {
    throw std::invalid_argument(
        me + "initial_estimate must be finite of size m (n_u + 1) = " + std::to_string(m_ * r_) +
        ", got size " + std::to_string(config_.initial_estimate.size()));
  }

  DeclareInput("u", n_u_);
  const bool sampled = config_.form == EstimatorForm::kSampled;
  DeclareInput(sampled ? "v" : "z", m_);
  k0_param_ = DeclareParameter("k0", Eigen::VectorXd::Constant(1, config_.k0));
  forgetting_param_ =
      DeclareParameter("forgetting", Eigen::VectorXd::Constant(1, config_.forgetting));

  // Initial state: P(0) = k0 I, xbar(0).
  const Eigen::MatrixXd Xbar0 = ConstMatrixMap(config_.initial_estimate.data(), r_, m_);
  const Eigen::MatrixXd Omega0 = Eigen::MatrixXd::Identity(r_, r_) / config_.k0;
  Eigen::VectorXd x0;
  if (config_.form == EstimatorForm::kCovariance) {
    x0.resize(r_ * r_ + r_ * m_);
    MatrixMap(x0.data(), r_, r_) = config_.k0 * Eigen::MatrixXd::Identity(r_, r_);
    MatrixMap(x0.data() + r_ * r_, r_, m_) = Xbar0;
  } else {
    x0.resize(r_ * r_ + r_ * m_);
    MatrixMap(x0.data(), r_, r_) = Omega0;
    MatrixMap(x0.data() + r_ * r_, r_, m_) = Omega0 * Xbar0;
  }
  off_xi_ = r_ * r_;
  off_v_prev_ = off_xi_ + r_ * m_;
  off_t_prev_ = off_v_prev_ + m_;
  off_started_ = off_t_prev_ + 1;
  off_innovation_ = off_started_ + 1;
  if (sampled) {
    if (!(config_.sample_period > 0.0) || !std::isfinite(config_.sample_period) ||
        !(config_.sample_offset >= 0.0)) {
      throw std::invalid_argument(me + "sample_period must be > 0 s and sample_offset >= 0 s");
    }
    Eigen::VectorXd d = Eigen::VectorXd::Zero(off_innovation_ + m_);
    d.head(x0.size()) = x0;
    DeclareDiscreteState(d);
    DeclarePeriodicEvent(config_.sample_period, config_.sample_offset,
                         [this](const BlockContext& pre, StateUpdate& next) { Sample(pre, next); });
  } else {
    DeclareContinuousState(x0);
    std::vector<double> resets = config_.reset_times;
    if (resets.empty() && config_.reset_period > 0.0) {
      DeclarePeriodicEvent(
          config_.reset_period, 0.0,
          [this](const BlockContext& pre, StateUpdate& next) { Reset(pre, next); });
    } else {
      resets.push_back(0.0);
      DeclareEventTimes(resets,
                        [this](const BlockContext& pre, StateUpdate& next) { Reset(pre, next); });
    }
  }

  DeclareOutput(
      "xbar", m_ * r_,
      [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> xbar) {
        const Eigen::MatrixXd& Xbar = Estimate(context);
        xbar = Eigen::Map<const Eigen::VectorXd>(Xbar.data(), m_ * r_);
      },
      Feedthrough::None());
  if (sampled) {
    DeclareOutput(
        "innovation", m_,
        [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> g) {
          g = context.discrete_state().segment(off_innovation_, m_);
        },
        Feedthrough::None());
  } else {
    DeclareOutput("innovation", m_,
                  [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> g) {
                    const Eigen::MatrixXd& Xbar = Estimate(context);
                    auto& s = context.scratch<Scratch>();
                    s.c.head(n_u_) = context.input(0);
                    s.c(n_u_) = 1.0;
                    g = context.input(1);
                    g.noalias() -= Xbar.transpose() * s.c;
                  });
  }
}

Eigen::VectorXd IntegratedAdaptiveEstimator::IdentityEstimate(int num_measurements,
                                                              int num_inputs) {
  const int r = num_inputs + 1;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(num_measurements * r);
  for (int i = 0; i < std::min(num_measurements, num_inputs); ++i) x(i * r + i) = 1.0;
  return x;
}

std::unique_ptr<BlockScratch> IntegratedAdaptiveEstimator::AllocateScratch() const {
  return std::make_unique<Scratch>(r_, m_);
}

double IntegratedAdaptiveEstimator::k0(const BlockContext& context) const {
  const double k0 = context.parameter(k0_param_)(0);
  if (!(k0 > 0.0)) {
    throw std::invalid_argument("IntegratedAdaptiveEstimator '" + context.path() +
                                "': parameter 'k0' must be > 0, got " + std::to_string(k0));
  }
  return k0;
}

double IntegratedAdaptiveEstimator::forgetting(const BlockContext& context) const {
  const double lambda = context.parameter(forgetting_param_)(0);
  if (!(lambda >= 0.0)) {
    throw std::invalid_argument("IntegratedAdaptiveEstimator '" + context.path() +
                                "': parameter 'forgetting' must be >= 0 1/s, got " +
                                std::to_string(lambda));
  }
  return lambda;
}

const Eigen::MatrixXd& IntegratedAdaptiveEstimator::Estimate(const BlockContext& context) const {
  auto& s = context.scratch<Scratch>();
  if (s.epoch == context.epoch()) return s.Xbar;
  const bool sampled = config_.form == EstimatorForm::kSampled;
  const double* state =
      sampled ? context.discrete_state().data() : context.continuous_state().data();
  if (config_.form == EstimatorForm::kCovariance) {
    s.Xbar = ConstMatrixMap(state + off_xi_, r_, m_);
  } else {
    s.llt.compute(ConstMatrixMap(state, r_, r_));
    if (s.llt.info() != Eigen::Success) {
      throw std::runtime_error(
          "IntegratedAdaptiveEstimator '" + context.path() +
          "': the information matrix Omega = P^-1 is not positive definite at t = " +
          std::to_string(context.time()) + " s");
    }
    s.Xbar = ConstMatrixMap(state + off_xi_, r_, m_);
    s.llt.solveInPlace(s.Xbar);
  }
  s.epoch = context.epoch();
  return s.Xbar;
}

void IntegratedAdaptiveEstimator::CalcTimeDerivatives(const BlockContext& context,
                                                      Eigen::Ref<Eigen::VectorXd> xdot) const {
  auto& s = context.scratch<Scratch>();
  const Eigen::VectorXd& z = context.input(1);
  s.c.head(n_u_) = context.input(0);
  s.c(n_u_) = 1.0;
  const double lambda = forgetting(context);
  const double* state = context.continuous_state().data();
  ConstMatrixMap first(state, r_, r_);             // Omega or P
  ConstMatrixMap second(state + off_xi_, r_, m_);  // Xi or Xbar
  MatrixMap d_first(xdot.data(), r_, r_);
  MatrixMap d_second(xdot.data() + off_xi_, r_, m_);
  if (config_.form == EstimatorForm::kInformation) {
    // Omega' = -lambda Omega + c c^T,  xi_i' = -lambda xi_i + c z_i.
    d_first.noalias() = s.c * s.c.transpose();
    d_second.noalias() = s.c * z.transpose();
    if (lambda != 0.0) {
      d_first -= lambda * first;
      d_second -= lambda * second;
    }
  } else {
    // Eqs. (20-22): w = P c, P' = lambda P - w w^T, xbar_i' = w (z_i - c^T xbar_i).
    s.w.noalias() = first * s.c;
    d_first.noalias() = -s.w * s.w.transpose();
    if (lambda != 0.0) d_first += lambda * first;
    s.dz = z;
    s.dz.noalias() -= second.transpose() * s.c;
    d_second.noalias() = s.w * s.dz.transpose();
  }
}

void IntegratedAdaptiveEstimator::Reset(const BlockContext& pre, StateUpdate& next) const {
  const double k = k0(pre);
  const Eigen::MatrixXd& Xbar = Estimate(pre);
  MatrixMap first(next.continuous().data(), r_, r_);
  MatrixMap second(next.continuous().data() + off_xi_, r_, m_);
  if (config_.form == EstimatorForm::kCovariance) {
    first.setIdentity();
    first *= k;  // P(t_r+) = P(0), eq. (18); xbar is kept
  } else {
    first.setIdentity();
    first /= k;         // Omega(t_r+) = P(0)^-1
    second = Xbar / k;  // xi_i = Omega xbar_i: xbar is kept
  }
}

bool IntegratedAdaptiveEstimator::ResetDueIn(double t_prev, double t) const {
  // Is a reset time in (t_prev, t]? Times within 1e-9 sample periods count as equal.
  const double tol = 1e-9 * config_.sample_period;
  if (!config_.reset_times.empty()) {
    const auto it =
        std::upper_bound(config_.reset_times.begin(), config_.reset_times.end(), t_prev + tol);
    return it != config_.reset_times.end() && *it <= t + tol;
  }
  if (config_.reset_period <= 0.0) return false;
  return std::floor((t + tol) / config_.reset_period) >
         std::floor((t_prev + tol) / config_.reset_period);
}

void IntegratedAdaptiveEstimator::Sample(const BlockContext& pre, StateUpdate& next) const {
  auto& s = pre.scratch<Scratch>();
  const double t = pre.time();
  const auto d_pre = pre.discrete_state();
  const Eigen::VectorXd& v = pre.input(1);
  double* d = next.discrete().data();
  MatrixMap Omega(d, r_, r_);
  MatrixMap Xi(d + off_xi_, r_, m_);
  const bool started = d_pre(off_started_) != 0.0;
  const double t_prev = d_pre(off_t_prev_);
  bool reset = !started;  // the first sample (re)initializes P from "k0"
  if (started) {
    const double T = t - t_prev;
    if (T > 0.0) {
      const Eigen::MatrixXd& Xbar = Estimate(pre);  // a priori estimate
      s.c.head(n_u_) = pre.input(0);
      s.c(n_u_) = 1.0;
      auto dv = d_pre.segment(off_v_prev_, m_);
      s.dz = v - dv;  // velocity increments = integral of z over the sample
      Eigen::Map<Eigen::VectorXd> innovation(d + off_innovation_, m_);
      innovation = s.dz / T;
      innovation.noalias() -= Xbar.transpose() * s.c;
      const double decay = std::exp(-forgetting(pre) * T);
      if (decay != 1.0) {
        Omega *= decay;
        Xi *= decay;
      }
      Omega.noalias() += T * s.c * s.c.transpose();
      Xi.noalias() += s.c * s.dz.transpose();
    }
    reset = ResetDueIn(t_prev, t);
  }
  if (reset) {
    const double k = k0(pre);
    s.llt.compute(Omega);
    s.Xbar = Xi;
    s.llt.solveInPlace(s.Xbar);
    Omega.setIdentity();
    Omega /= k;
    Xi = s.Xbar / k;
    s.epoch = 0;  // s.Xbar now holds a post-event value: invalidate the cache
  }
  Eigen::Map<Eigen::VectorXd>(d + off_v_prev_, m_) = v;
  d[off_t_prev_] = t;
  d[off_started_] = 1.0;
}

void IntegratedAdaptiveEstimator::SetEstimate(Context* context, const Eigen::VectorXd& xbar) const {
  if (xbar.size() != m_ * r_ || !xbar.allFinite()) {
    throw std::invalid_argument(
        "IntegratedAdaptiveEstimator '" + path() + "'::SetEstimate: xbar must be finite of size " +
        std::to_string(m_ * r_) + ", got size " + std::to_string(xbar.size()));
  }
  const double k = context->parameter(*this, "k0")(0);
  if (!(k > 0.0)) {
    throw std::invalid_argument("IntegratedAdaptiveEstimator '" + path() +
                                "': parameter 'k0' must be > 0");
  }
  const ConstMatrixMap Xbar(xbar.data(), r_, m_);
  const bool sampled = config_.form == EstimatorForm::kSampled;
  auto state =
      sampled ? context->mutable_discrete_state(*this) : context->mutable_continuous_state(*this);
  MatrixMap first(state.data(), r_, r_);
  MatrixMap second(state.data() + off_xi_, r_, m_);
  if (config_.form == EstimatorForm::kCovariance) {
    first = k * Eigen::MatrixXd::Identity(r_, r_);
    second = Xbar;
  } else {
    first = Eigen::MatrixXd::Identity(r_, r_) / k;
    second = Xbar / k;
  }
  if (sampled) state.tail(state.size() - off_v_prev_).setZero();
}

Eigen::MatrixXd IntegratedAdaptiveEstimator::CalcInformation(const Context& context) const {
  const bool sampled = config_.form == EstimatorForm::kSampled;
  const auto state = sampled ? context.discrete_state(*this) : context.continuous_state(*this);
  const Eigen::MatrixXd first = ConstMatrixMap(state.data(), r_, r_);
  return config_.form == EstimatorForm::kCovariance ? Eigen::MatrixXd(first.inverse()) : first;
}

Eigen::MatrixXd IntegratedAdaptiveEstimator::CalcCovariance(const Context& context) const {
  const bool sampled = config_.form == EstimatorForm::kSampled;
  const auto state = sampled ? context.discrete_state(*this) : context.continuous_state(*this);
  const Eigen::MatrixXd first = ConstMatrixMap(state.data(), r_, r_);
  return config_.form == EstimatorForm::kCovariance ? first : Eigen::MatrixXd(first.inverse());
}

Eigen::VectorXd IntegratedAdaptiveEstimator::CalcEstimate(const Context& context) const {
  const Eigen::MatrixXd& Xbar = Estimate(context.block_context(*this));
  return Eigen::Map<const Eigen::VectorXd>(Xbar.data(), m_ * r_);
}

}  // namespace iac
