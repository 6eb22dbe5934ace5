#pragma once

#include <vector>

namespace iac {

/// The numerical form of the recursive least-squares estimator (all estimate the same x).
enum class EstimatorForm {
  /// Information (square-root-free inverse-covariance) form: Omega' = c c^T,
  /// xi_i' = c z_i, xbar_i = Omega^-1 xi_i. The same estimator as eqs. (20-22), linear in
  /// its state, so not stiff right after a reset. The default.
  kInformation,
  /// Covariance form, eqs. (20-22): xbar_i' = P c (z_i - c^T xbar_i), P' = -P c c^T P.
  kCovariance,
  /// Information form for torques held constant over each sample (a ZeroOrderHold before
  /// the plant): over a sample of length T, the integral of c c^T is T c c^T and the
  /// integral of c z_i is c (v_i(t_k) - v_i(t_(k-1))), with v the measured velocities whose
  /// derivatives are z. No acceleration measurement is needed.
  kSampled,
};

/// What a user chooses of an IntegratedAdaptiveEstimator (a scenario's `adaptation` keys:
/// Scenario::Adaptation is one of these), with the defaults of the paper's Sec. VI written
/// here once. The rest of its configuration is the diagram's structure.
struct EstimatorSettings {
  EstimatorForm form = EstimatorForm::kInformation;
  /// Default of parameter "k0": P(0) = k0 I, eq. (17).
  double k0 = 50.0;
  /// Covariance resets P(t_r+) = P(0), eq. (18), at t_r = reset_period, 2 reset_period, ...
  /// (s); 0 disables periodic resets. Ignored when reset_times is not empty.
  double reset_period = 0.1;
  /// An explicit list of reset times t_r (s, >= 0); replaces reset_period when not empty.
  /// kSampled applies a reset at the first sample at or after t_r (within 1e-9 periods).
  std::vector<double> reset_times;
  /// Default of parameter "forgetting" (1/s, >= 0): Omega' = -lambda Omega + c c^T, i.e.
  /// P' = lambda P - P c c^T P. In kSampled form applied per sample as exp(-lambda T).
  double forgetting = 0.0;
};

}  // namespace iac
