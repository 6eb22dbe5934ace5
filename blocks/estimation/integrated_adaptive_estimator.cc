#include "blocks/estimation/integrated_adaptive_estimator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "framework/number_text.h"
#include "framework/numerical_failure.h"
#include "framework/state_update.h"

namespace iac {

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
  ValidateConfig();
  k0_ = &DeclareScalarParameter("k0", config_.k0, ParameterSign::kPositive);
  const bool sampled = config_.form == EstimatorForm::kSampled;
  u_ = &DeclareInput("u", n_u_);
  z_ = &DeclareInput(sampled ? "v" : "z", m_);
  forgetting_ =
      &DeclareScalarParameter("forgetting", config_.forgetting, ParameterSign::kNonNegative);
  initial_estimate_ = &DeclareParameter("initial_estimate", config_.initial_estimate);
  DeclareState();
  DeclareInitializationEvent("initialize", Bind(&IntegratedAdaptiveEstimator::Initialize));
  if (sampled) {
    DeclarePeriodicEvent("sample", config_.sample_period, config_.sample_offset,
                         Bind(&IntegratedAdaptiveEstimator::Sample));
  } else if (!config_.reset_times.empty()) {
    DeclareEventTimes("reset", config_.reset_times, Bind(&IntegratedAdaptiveEstimator::Reset));
  } else if (config_.reset_period > 0.0) {
    DeclarePeriodicEvent("reset", config_.reset_period, 0.0,
                         Bind(&IntegratedAdaptiveEstimator::Reset));
  }
  DeclareMatrixOutput("xbar", r_, m_, &IntegratedAdaptiveEstimator::CalcXbar, Feedthrough::None());
  DeclareOutput("innovation", m_, &IntegratedAdaptiveEstimator::CalcInnovation,
                sampled ? Feedthrough::None() : Feedthrough::All());
}

void IntegratedAdaptiveEstimator::ValidateConfig() {
  const std::string me = "IntegratedAdaptiveEstimator '" + name() + "': ";
  n_u_ = config_.num_inputs;
  m_ = config_.num_measurements;
  r_ = n_u_ + 1;
  if (n_u_ < 1 || m_ < 1) {
    throw std::invalid_argument(me + "num_inputs and num_measurements must be >= 1, got " +
                                std::to_string(n_u_) + " and " + std::to_string(m_));
  }
  if (!(config_.reset_period >= 0.0) || !std::isfinite(config_.reset_period)) {
    throw std::invalid_argument(me + "reset_period must be finite and >= 0 s (0: none), got " +
                                NumberText(config_.reset_period));
  }
  for (double t : config_.reset_times) {
    if (!(t > 0.0) || !std::isfinite(t)) {
      throw std::invalid_argument(me + "reset times must be finite and > 0 s, got " +
                                  NumberText(t));
    }
  }
  std::sort(config_.reset_times.begin(), config_.reset_times.end());
  if (config_.form == EstimatorForm::kSampled &&
      (!(config_.sample_period > 0.0) || !std::isfinite(config_.sample_period) ||
       !(config_.sample_offset >= 0.0))) {
    throw std::invalid_argument(me + "sample_period must be > 0 s and sample_offset >= 0 s");
  }
  if (config_.initial_estimate.size() == 0) {
    config_.initial_estimate = IdentityEstimate(m_, n_u_);
  }
  if (config_.initial_estimate.size() != m_ * r_ || !config_.initial_estimate.allFinite()) {
    throw std::invalid_argument(
        me + "initial_estimate must be finite of size m (n_u + 1) = " + std::to_string(m_ * r_) +
        ", got size " + std::to_string(config_.initial_estimate.size()));
  }
}

void IntegratedAdaptiveEstimator::DeclareState() {
  // The default state is the initialization of the default parameters, so a default
  // context is consistent; the initialization event redoes it from the context's.
  const Eigen::Map<const Eigen::MatrixXd> Xbar0(config_.initial_estimate.data(), r_, m_);
  const Eigen::MatrixXd P0 = config_.k0 * Eigen::MatrixXd::Identity(r_, r_);
  const Eigen::MatrixXd Omega0 = Eigen::MatrixXd::Identity(r_, r_) / config_.k0;
  const Eigen::MatrixXd Xi0 = Omega0 * Xbar0;
  switch (config_.form) {
    case EstimatorForm::kInformation:
      first_ = &DeclareContinuousMatrixState("Omega", Omega0);
      second_ = &DeclareContinuousMatrixState("Xi", Xi0);
      break;
    case EstimatorForm::kCovariance:
      first_ = &DeclareContinuousMatrixState("P", P0);
      second_ = &DeclareContinuousMatrixState("Xbar", Xbar0);
      break;
    case EstimatorForm::kSampled:
      first_ = &DeclareDiscreteMatrixState("Omega", Omega0);
      second_ = &DeclareDiscreteMatrixState("Xi", Xi0);
      v_prev_ = &DeclareDiscreteState("v_prev", Eigen::VectorXd::Zero(m_));
      t_prev_ = &DeclareDiscreteState("t_prev", Eigen::VectorXd::Zero(1));
      innovation_ = &DeclareDiscreteState("innovation", Eigen::VectorXd::Zero(m_));
      break;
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

const Eigen::MatrixXd& IntegratedAdaptiveEstimator::Estimate(const BlockContext& context) const {
  auto& s = context.scratch<Scratch>();
  if (s.epoch == context.epoch()) return s.Xbar;
  if (config_.form == EstimatorForm::kCovariance) {
    s.Xbar = second_->GetMatrix(context);
  } else {
    s.llt.compute(first_->GetMatrix(context));
    if (s.llt.info() != Eigen::Success) {
      throw NumericalFailure("the information matrix Omega = P^-1 is not positive definite");
    }
    s.Xbar = second_->GetMatrix(context);
    s.llt.solveInPlace(s.Xbar);
  }
  s.epoch = context.epoch();
  return s.Xbar;
}

void IntegratedAdaptiveEstimator::CalcXbar(const BlockContext& context,
                                           Eigen::Map<Eigen::MatrixXd> xbar) const {
  xbar = Estimate(context);
}

void IntegratedAdaptiveEstimator::CalcInnovation(const BlockContext& context,
                                                 Eigen::Ref<Eigen::VectorXd> g) const {
  if (config_.form == EstimatorForm::kSampled) {
    g = innovation_->Get(context);
    return;
  }
  const Eigen::MatrixXd& Xbar = Estimate(context);
  auto& s = context.scratch<Scratch>();
  s.c.head(n_u_) = u_->Eval(context);
  s.c(n_u_) = 1.0;
  g = z_->Eval(context);
  g.noalias() -= Xbar.transpose() * s.c;
}

void IntegratedAdaptiveEstimator::CalcTimeDerivatives(const BlockContext& context,
                                                      Eigen::Ref<Eigen::VectorXd> xdot) const {
  auto& s = context.scratch<Scratch>();
  const Eigen::VectorXd& z = z_->Eval(context);
  s.c.head(n_u_) = u_->Eval(context);
  s.c(n_u_) = 1.0;
  const double lambda = forgetting_->Scalar(context);
  const auto first = first_->GetMatrix(context);    // Omega or P
  const auto second = second_->GetMatrix(context);  // Xi or Xbar
  auto d_first = first_->DerivativeMatrix(xdot);
  auto d_second = second_->DerivativeMatrix(xdot);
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

void IntegratedAdaptiveEstimator::RestartCovariance(double k0, const Eigen::MatrixXd& Xbar,
                                                    StateUpdate& next) const {
  auto first = first_->MutableMatrix(next);
  auto second = second_->MutableMatrix(next);
  first.setIdentity();
  if (config_.form == EstimatorForm::kCovariance) {
    first *= k0;  // P = P(0), eq. (18)
    second = Xbar;
  } else {
    first /= k0;         // Omega = P(0)^-1
    second = Xbar / k0;  // Xi = Omega Xbar: xbar is kept
  }
}

void IntegratedAdaptiveEstimator::Initialize(const BlockContext& pre, StateUpdate& next) const {
  // P(0) = k0 I and xbar(0), eq. (17); the information form holds Xi(0) = Omega(0) xbar(0).
  const Eigen::Map<const Eigen::MatrixXd> Xbar0(initial_estimate_->Eval(pre).data(), r_, m_);
  const double k0 = k0_->Scalar(pre);
  auto first = first_->MutableMatrix(next);
  auto second = second_->MutableMatrix(next);
  first.setIdentity();
  if (config_.form == EstimatorForm::kCovariance) {
    first *= k0;
    second = Xbar0;
  } else {
    first /= k0;
    second.noalias() = first * Xbar0;
  }
  if (config_.form == EstimatorForm::kSampled) {
    v_prev_->Mutable(next) = z_->Eval(pre);
    t_prev_->Mutable(next)[0] = pre.time();
    innovation_->Mutable(next).setZero();
  }
}

void IntegratedAdaptiveEstimator::Reset(const BlockContext& pre, StateUpdate& next) const {
  RestartCovariance(k0_->Scalar(pre), Estimate(pre), next);  // P(t_r+) = P(0), eq. (18)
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

void IntegratedAdaptiveEstimator::Accumulate(const BlockContext& pre, double T,
                                             StateUpdate& next) const {
  auto& s = pre.scratch<Scratch>();
  const Eigen::MatrixXd& Xbar = Estimate(pre);  // a priori estimate
  s.c.head(n_u_) = u_->Eval(pre);
  s.c(n_u_) = 1.0;
  s.dz = z_->Eval(pre) - v_prev_->Get(pre);  // velocity increments = integral of z
  auto innovation = innovation_->Mutable(next);
  innovation = s.dz / T;
  innovation.noalias() -= Xbar.transpose() * s.c;
  auto Omega = first_->MutableMatrix(next);
  auto Xi = second_->MutableMatrix(next);
  const double decay = std::exp(-forgetting_->Scalar(pre) * T);
  if (decay != 1.0) {
    Omega *= decay;
    Xi *= decay;
  }
  Omega.noalias() += T * s.c * s.c.transpose();
  Xi.noalias() += s.c * s.dz.transpose();
}

void IntegratedAdaptiveEstimator::Sample(const BlockContext& pre, StateUpdate& next) const {
  const double t = pre.time();
  const double t_prev = t_prev_->Get(pre)[0];
  if (t > t_prev) {
    Accumulate(pre, t - t_prev, next);
    if (ResetDueIn(t_prev, t)) {
      auto& s = pre.scratch<Scratch>();
      s.llt.compute(first_->MutableMatrix(next));
      if (s.llt.info() != Eigen::Success) {
        throw NumericalFailure("the information matrix Omega = P^-1 is not positive definite");
      }
      s.Xbar = second_->MutableMatrix(next);
      s.llt.solveInPlace(s.Xbar);
      RestartCovariance(k0_->Scalar(pre), s.Xbar, next);
      s.epoch = 0;  // s.Xbar now holds a post-event value: invalidate the cache
    }
  }
  v_prev_->Mutable(next) = z_->Eval(pre);
  t_prev_->Mutable(next)[0] = t;
}

Eigen::MatrixXd IntegratedAdaptiveEstimator::CalcInformation(const Context& context) const {
  const Eigen::MatrixXd first = first_->GetMatrix(context.block_context(*this));
  return config_.form == EstimatorForm::kCovariance ? Eigen::MatrixXd(first.inverse()) : first;
}

Eigen::MatrixXd IntegratedAdaptiveEstimator::CalcCovariance(const Context& context) const {
  const Eigen::MatrixXd first = first_->GetMatrix(context.block_context(*this));
  return config_.form == EstimatorForm::kCovariance ? first : Eigen::MatrixXd(first.inverse());
}

Eigen::VectorXd IntegratedAdaptiveEstimator::CalcEstimate(const Context& context) const {
  const Eigen::MatrixXd& Xbar = Estimate(context.block_context(*this));
  return Eigen::Map<const Eigen::VectorXd>(Xbar.data(), m_ * r_);
}

}  // namespace iac
