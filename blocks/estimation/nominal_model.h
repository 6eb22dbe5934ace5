#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "framework/leaf_block.h"
#include "plant/dynamics_model.h"
#include "plant/model/robot_setup.h"

namespace iac {

/// The reduced model of eq. (46) computed from a given RobotSetup at the measured state:
/// Hbar = H_m and Vbar = V_m of a DynamicsModel of `setup` (plant/dynamics_model.h, on Simbody
/// or MuJoCo: the same numbers to round-off, tested to 1e-9). With the nominal (wrong) setup
/// it is the non-adaptive controller's model; with the true one, the "ideal" controller's
/// (Sec. VI). It also gives the estimators' initial estimates xbar(0) (eq. 17).
/// nb = the base's velocity coordinates, k = the task's rows (plant/model/coordinates.h).
///
/// Inputs: "q" (nq) and "v" (nv), measured.
/// Outputs: "H" (n x n, kg m^2), "V" (n, N m), "x" ((n+1) x n: [M | b]^T of eqs. 8-9, the
/// estimator's xbar layout), "x_extended" ((n+1) x (n+nb): [M | b; M_s | b_s]^T as
/// JointAndBaseEstimate, the model ExtendedOperationalSpaceComputedTorque's composed form
/// needs), all feeding through from q and v.
class NominalModel : public LeafBlock {
 public:
  /// With a model of `setup` of its own, on Simbody (the reference).
  NominalModel(std::string name, const RobotSetup& setup);
  /// A model shared with other blocks (one model for a whole controller): each context of
  /// this block queries it with data of its own.
  NominalModel(std::string name, std::shared_ptr<const DynamicsModel> model);

  int num_joints() const { return n_; }
  const DynamicsModel& model() const { return *model_; }

 private:
  class Scratch;
  std::unique_ptr<BlockScratch> AllocateScratch() const override;
  const Scratch& Update(const BlockContext& context) const;

  std::shared_ptr<const DynamicsModel> model_;
  int n_, nb_;
  const InputPort* q_;
  const InputPort* v_;
};

/// The estimators' initial estimates xbar(0) (eq. 17) from a model at (q, v) (finite, of the
/// model's sizes; throws std::invalid_argument naming them otherwise), in the estimator's
/// layout [x_1; x_2; ...] with x_i = [row i; its b_i].
/// For an estimator of z = qdd_m: [M | b]^T of the model, size n (n+1).
Eigen::VectorXd JointEstimate(const DynamicsModel& model, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& v);
/// For z = [qdd_m; vd_s] (the composed extended law): the rows [M | b] then [M_s | b_s] with
/// M_s = -H_ss^-1 H_sm M and b_s = -H_ss^-1 (H_sm b + V_s) (the base rows of
/// H vd + V = [0; u]); size (n+nb)(n+1).
Eigen::VectorXd JointAndBaseEstimate(const DynamicsModel& model, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& v);
/// For z = Xdd (the direct extended law): [A | d]^T with A = J_m M + J_s M_s and
/// d = J_m b + J_s b_s + bias; size k (n+1).
Eigen::VectorXd TaskEstimate(const DynamicsModel& model, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& v);

}  // namespace iac
