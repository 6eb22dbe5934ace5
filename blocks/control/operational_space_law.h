#pragma once

#include <string>

#include <Eigen/Core>

#include "blocks/control/damped_least_squares.h"
#include "blocks/control/null_space_posture.h"
#include "framework/leaf_block.h"

namespace iac {

/// What the operational-space computed-torque laws declare alike (the paper's eqs. 49 and
/// 51, OperationalSpaceComputedTorque, and our ExtendedOperationalSpaceComputedTorque): n
/// joints for a task of k <= n rows, the damped least-squares inverse's parameters
/// "singular_threshold" and "max_damping", for n > k the null-space posture's "null_kp",
/// "null_kv" and "q_rest" (NullSpacePosture), and the outputs "u" (n, N m) and "singular"
/// (1: 1 when the damping acts), both computed by Solve() once per context epoch.
class OperationalSpaceLaw : public LeafBlock {
 public:
  int num_joints() const { return n_; }
  int task_dimension() const { return k_; }

 protected:
  /// What a law's Solve gives: the joint torques (n, N m) and whether damping acted.
  struct Torques {
    explicit Torques(int n) : u(n) {}
    Eigen::VectorXd u;
    bool singular = false;
  };

  /// `law` names the class in messages. Throws std::invalid_argument naming the block if n
  /// or k is below 1 or n < k (the laws need at least as many joints as task rows).
  OperationalSpaceLaw(std::string name, const char* law, int num_joints, int task_dimension);

  /// Declares the damped least-squares parameters with `dls`'s values, the posture's (for
  /// n > k) with `posture`'s, then the outputs "u" and "singular". A law calls it after
  /// declaring its inputs.
  void DeclareSettingsAndOutputs(DampedLeastSquares dls, const NullSpacePosture::Defaults& posture);

  /// The law at the context's inputs, cached per context epoch.
  virtual const Torques& Solve(const BlockContext& context) const = 0;

  const int n_, k_;
  DampedLeastSquaresParameters dls_;
  NullSpacePosture posture_;
};

}  // namespace iac
