#pragma once

#include <functional>
#include <string>

#include <Eigen/Core>

#include "framework/block_context.h"
#include "framework/parameter.h"

namespace iac {

/// The optional null-space term of a redundant operational-space law (n joints > k task
/// rows): a joint-space pull toward a rest posture, z = -k_p (q_m - q_rest) - k_v qd_m, added
/// only in the null space of the task matrix A, so the task is not disturbed:
///   y = z + A^# (r - A z)   (A^# the damped least-squares inverse; with no damping,
///   A y = r exactly and y - A^# r = (I - A^+ A) z).
/// Its block parameters are "null_kp" and "null_kv" (1 each, >= 0; both 0 disables it) and
/// "q_rest" (n). Units: the law's (rad/s^2 for eq. 49's joint accelerations, N m for the
/// extended law's torques) per rad and per rad/s.
class NullSpacePosture {
 public:
  /// The parameters' defaults: gains 0 (off) and q_rest empty (zeros).
  struct Defaults {
    double kp = 0.0, kv = 0.0;
    Eigen::VectorXd q_rest;
  };

  /// The block's LeafBlock::DeclareParameter (protected there: pass a lambda).
  using Declare = std::function<const Parameter&(std::string name, const Eigen::VectorXd& value,
                                                 ParameterSign sign)>;

  NullSpacePosture() = default;
  /// Declares the three parameters with these defaults, for `num_joints` joints (a q_rest
  /// of another size is rejected: std::invalid_argument).
  NullSpacePosture(const Defaults& defaults, int num_joints, const Declare& declare);

  /// False while both gains are zero in `context`.
  bool Active(const BlockContext& context) const;
  /// z at the measured joint angles and rates (allocation-free).
  void CalcPull(const BlockContext& context, const Eigen::Ref<const Eigen::VectorXd>& q_m,
                const Eigen::Ref<const Eigen::VectorXd>& qd_m, Eigen::Ref<Eigen::VectorXd> z) const;

 private:
  const Parameter* kp_ = nullptr;
  const Parameter* kv_ = nullptr;
  const Parameter* q_rest_ = nullptr;
};

}  // namespace iac
