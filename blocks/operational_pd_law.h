#pragma once

#include <string>

#include <Eigen/Core>

#include "framework/leaf_block.h"

namespace iac {

/// The end-effector PD law, eq. (50):
///   Xdd_c = Xdd_d - k_v (Xd - Xd_d) - k_p (X - X_d),   e = X - X_d,
/// with gains per coordinate (element-wise products).
///
/// Inputs (each of size `dimension`): "X" measured end-effector position (m), "Xd" its
/// velocity (m/s), "X_d", "Xd_d", "Xdd_d" the desired motion (EndEffectorTrajectory).
/// Output: "Xdd_c" commanded acceleration (m/s^2), direct feedthrough from every input.
/// Parameters: "k_p" (1/s^2) and "k_v" (1/s), each of size `dimension`; default 4 and 4
/// for every coordinate (the paper's Sec. VI).
class OperationalPdLaw : public LeafBlock {
 public:
  OperationalPdLaw(std::string name, int dimension = 2);
  /// Gains given per coordinate; requires finite gains of size `dimension`.
  OperationalPdLaw(std::string name, const Eigen::VectorXd& k_p, const Eigen::VectorXd& k_v);

  int dimension() const { return dimension_; }

 private:
  void CalcXdd_c(const BlockContext& context, Eigen::Ref<Eigen::VectorXd> Xdd_c) const;

  int dimension_;
  const InputPort *X_, *Xd_, *X_d_, *Xd_d_, *Xdd_d_;
  const Parameter *k_p_, *k_v_;
};

}  // namespace iac
