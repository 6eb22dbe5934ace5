#pragma once

#include <string>

#include <Eigen/Core>

#include "framework/leaf_block.h"

namespace iac {

/// Joint-space PD computed torque, eq. (4):
///   u = Hbar (qdd_d - k_v e_dot - k_p e) + Vbar,   e = q - q_d,
/// with gains per joint (element-wise; the paper writes k_v twice, eq. 28 shows the
/// intended k_p, k_v pair).
///
/// Inputs: "q", "v" measured joint angles (rad) and rates (rad/s); "q_d", "v_d", "qdd_d"
/// the desired motion; "H" (n x n) and "V" (n) the estimates Hbar, Vbar (from
/// InverseEstimate or NominalModel). Output: "u" (n) joint torques, N m.
/// Parameters: "k_p" (1/s^2) and "k_v" (1/s), size n; default 4 for every joint.
class JointSpaceComputedTorque : public LeafBlock {
 public:
  JointSpaceComputedTorque(std::string name, int num_joints);
  JointSpaceComputedTorque(std::string name, const Eigen::VectorXd& k_p,
                           const Eigen::VectorXd& k_v);

  int num_joints() const { return n_; }

 private:
  class Scratch;
  std::unique_ptr<BlockScratch> AllocateScratch() const override;

  void CalcU(const BlockContext& context, Eigen::Ref<Eigen::VectorXd> u) const;

  int n_;
  const InputPort *q_, *v_, *q_d_, *v_d_, *qdd_d_, *H_, *V_;
  const Parameter *k_p_, *k_v_;
};

}  // namespace iac
