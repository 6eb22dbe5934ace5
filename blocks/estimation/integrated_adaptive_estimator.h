#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "blocks/estimation/estimator_settings.h"
#include "framework/context.h"
#include "framework/leaf_block.h"

namespace iac {

/// Configuration of an IntegratedAdaptiveEstimator (structure: fixed at construction): the
/// user's settings (form, k0, resets, forgetting) and the diagram's sizes and sampling.
struct IntegratedAdaptiveEstimatorConfig : EstimatorSettings {
  /// n_u: size of the torque input u (the regressor is c = [u; 1], of size n_u + 1).
  int num_inputs = 2;
  /// m: size of the measurement z (rows estimated in parallel with one shared P).
  int num_measurements = 2;
  /// kSampled only: samples at t_k = sample_offset + k sample_period (s); must equal the
  /// period and offset of the ZeroOrderHold that holds u.
  double sample_period = 1e-3;
  double sample_offset = 0.0;
  /// xbar(0), size m (n_u + 1), layout [m_1; b_1; ...; m_m; b_m]. Empty: M = I (where
  /// i < min(m, n_u)), b = 0.
  Eigen::VectorXd initial_estimate;
};

/// The Integrated Adaptive Control estimator, eqs. (12-22): the dynamics
/// qdd = H^-1 u - H^-1 V are read as the linear measurement equation z = C x (eq. 12), one
/// row per measurement, z_i = c^T x_i with the regressor c = [u; 1] (eq. 19), and x is
/// estimated by m recursive least squares in parallel that share one (n_u+1) x (n_u+1)
/// covariance P (eq. 22 carries no index). z may be any vector linear in u: the joint
/// accelerations qdd_m (the paper: x = [M | b] of eqs. 8-9), joint plus spacecraft
/// accelerations (x = [M; M_s | b; b_s]), or the end-effector acceleration (x = [A | d]).
///
/// P(0) = k0 I and xbar(0) (eq. 17) are set by the initialization event from the
/// context's parameters "k0" and "initial_estimate"; covariance resets P(t_r+) = P(0) (eq. 18) at
/// the configured times t_r > 0. A reset keeps xbar (information form: Omega = P(0)^-1,
/// Xi = Omega Xbar). Between resets, with z = C x exactly, xbar is the batch least-squares
/// solution of eq. (33).
///
/// The estimate on the ports is the (n_u+1) x m matrix Xbar whose column i is
/// x_i = [m_i; b_i] (for z = qdd_m: Xbar = [M | b]^T, eqs. 8-9, 19).
///
/// Ports, continuous forms (kInformation, kCovariance):
///   input  "u" (n_u)   torques entering the regressor c = [u; 1], N m
///   input  "z" (m)     measurement, e.g. qdd_m in rad/s^2
///   output "xbar" ((n_u+1) x m)  the estimate, from state only (no feedthrough)
///   output "innovation" (m)    z - C xbar = -C x_e, the paper's driving function g of
///                              eqs. (24, 29); feedthrough from u and z
/// Ports, kSampled:
///   input  "u" (n_u)   the torque held over the sample that ends at the event (the output
///                      of the ZeroOrderHold feeding the plant)
///   input  "v" (m)     measured velocities whose derivative is z (e.g. qd_m)
///   output "xbar"      as above (discrete state)
///   output "innovation" (m)  mean over the last sample, Dv/T - C xbar(t_(k-1)) (discrete state)
/// State groups: "Omega" ("P" in the covariance form) (n_u+1) x (n_u+1) and "Xi" ("Xbar")
/// (n_u+1) x m; kSampled adds "v_prev" (m), "t_prev" (1) and "innovation" (m).
/// Parameters: "k0" (1, > 0), "forgetting" (1, 1/s, >= 0) and "initial_estimate"
/// (m (n_u+1), xbar(0) in the xbar layout; default: the configured one).
class IntegratedAdaptiveEstimator : public LeafBlock {
 public:
  IntegratedAdaptiveEstimator(std::string name, IntegratedAdaptiveEstimatorConfig config);

  const IntegratedAdaptiveEstimatorConfig& config() const { return config_; }
  /// n_u, the size of u.
  int num_torques() const { return n_u_; }
  int num_measurements() const { return m_; }
  /// n_u + 1, the size of c and of each x_i.
  int regressor_size() const { return r_; }

  /// P (allocates; for tests and diagnostics).
  Eigen::MatrixXd CalcCovariance(const Context& context) const;
  /// P^-1 = Omega (allocates; for tests and diagnostics).
  Eigen::MatrixXd CalcInformation(const Context& context) const;
  /// xbar, column-major Xbar (allocates; for tests and diagnostics; as the "xbar" output).
  Eigen::VectorXd CalcEstimate(const Context& context) const;

  /// [I | 0] rows (M = I, b = 0) for m measurements and n_u inputs, in the xbar layout.
  static Eigen::VectorXd IdentityEstimate(int num_measurements, int num_inputs);

 private:
  class Scratch;
  std::unique_ptr<BlockScratch> AllocateScratch() const override;
  void CalcTimeDerivatives(const BlockContext& context,
                           Eigen::Ref<Eigen::VectorXd> xdot) const override;
  void CalcXbar(const BlockContext& context, Eigen::Map<Eigen::MatrixXd> xbar) const;
  void CalcInnovation(const BlockContext& context, Eigen::Ref<Eigen::VectorXd> g) const;
  // The estimate Xbar (r x m) from the state; cached per epoch.
  const Eigen::MatrixXd& Estimate(const BlockContext& context) const;
  void Initialize(const BlockContext& pre, StateUpdate& next) const;
  void Reset(const BlockContext& pre, StateUpdate& next) const;
  void Sample(const BlockContext& pre, StateUpdate& next) const;
  // Adds one held sample of length T to Omega and Xi (kSampled).
  void Accumulate(const BlockContext& pre, double T, StateUpdate& next) const;
  // P = P(0) with xbar kept, in the post-event state of either form.
  void RestartCovariance(double k0, const Eigen::MatrixXd& Xbar, StateUpdate& next) const;
  bool ResetDueIn(double t_prev, double t) const;
  void ValidateConfig();
  void DeclareState();

  IntegratedAdaptiveEstimatorConfig config_;
  int n_u_, m_, r_;
  const InputPort* u_ = nullptr;
  const InputPort* z_ = nullptr;  // z, or v in the sampled form
  const Parameter* k0_ = nullptr;
  const Parameter* forgetting_ = nullptr;
  const Parameter* initial_estimate_ = nullptr;
  const StateGroup* first_ = nullptr;   // Omega, or P in the covariance form
  const StateGroup* second_ = nullptr;  // Xi = Omega Xbar, or Xbar in the covariance form
  const StateGroup* v_prev_ = nullptr;
  const StateGroup* t_prev_ = nullptr;
  const StateGroup* innovation_ = nullptr;
};

}  // namespace iac
