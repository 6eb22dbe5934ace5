#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "framework/leaf_block.h"
#include "plant/model/robot_setup.h"
#include "plant/simbody/simbody_model.h"

namespace iac {

/// The reduced model of eq. (46) computed from a given RobotSetup at the measured state:
/// Hbar = H_m and Vbar = V_m of a SimbodyModel of `setup`. With the nominal (wrong)
/// setup it is the non-adaptive controller's model; with the true one, the "ideal"
/// controller's (Sec. VI). It also gives the estimators' initial estimates xbar(0) (eq. 17).
/// nb = the base's velocity coordinates, k = the task's rows (plant/model/coordinates.h).
///
/// Inputs: "q" (nq) and "v" (nv), measured.
/// Outputs: "H" (n x n, kg m^2), "V" (n, N m), "x" ((n+1) x n: [M | b]^T of eqs. 8-9, the
/// estimator's xbar layout), "x_extended" ((n+1) x (n+nb): [M | b; M_s | b_s]^T as
/// JointAndBaseEstimate, the model ExtendedOperationalSpaceComputedTorque's composed form
/// needs), all feeding through from q and v.
class NominalModel : public LeafBlock {
 public:
  NominalModel(std::string name, const RobotSetup& setup);

  int num_joints() const { return n_; }
  const SimbodyModel& model() const { return model_; }

  /// xbar(0) for an estimator of z = qdd_m: [M | b]^T of this model at (q, v), n (n+1).
  Eigen::VectorXd JointEstimate(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
  /// xbar(0) for z = [qdd_m; vd_s] (the composed extended law): the rows [M | b] then
  /// [M_s | b_s] with M_s = -H_ss^-1 H_sm M and b_s = -H_ss^-1 (H_sm b + V_s) (the base rows
  /// of H vd + V = [0; u]); size (n+nb)(n+1).
  Eigen::VectorXd JointAndBaseEstimate(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
  /// xbar(0) for z = Xdd (the direct extended law): [A | d]^T with A = J_m M + J_s M_s and
  /// d = J_m b + J_s b_s + bias; size k (n+1).
  Eigen::VectorXd TaskEstimate(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
  /// M = I, b = 0 (the paper's arbitrary initial estimate), size n(n+1).
  static Eigen::VectorXd IdentityEstimate(int num_joints);

 private:
  class Scratch;
  std::unique_ptr<BlockScratch> AllocateScratch() const override;
  const Scratch& Update(const BlockContext& context) const;
  void CheckState(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;

  SimbodyModel model_;
  int n_, nb_;
  const InputPort* q_;
  const InputPort* v_;
};

}  // namespace iac
