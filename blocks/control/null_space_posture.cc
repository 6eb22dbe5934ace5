#include "blocks/control/null_space_posture.h"

#include <stdexcept>
#include <string>

namespace iac {

namespace {

Eigen::VectorXd RestPosture(const NullSpacePosture::Defaults& defaults, int num_joints) {
  if (defaults.q_rest.size() == 0) return Eigen::VectorXd::Zero(num_joints);
  if (defaults.q_rest.size() != num_joints) {
    throw std::invalid_argument("null-space posture: q_rest must have " +
                                std::to_string(num_joints) + " entries, got " +
                                std::to_string(defaults.q_rest.size()));
  }
  return defaults.q_rest;
}

}  // namespace

NullSpacePosture::NullSpacePosture(const Defaults& defaults, int num_joints, const Declare& declare)
    : kp_(&declare("null_kp", Eigen::VectorXd::Constant(1, defaults.kp),
                   ParameterSign::kNonNegative)),
      kv_(&declare("null_kv", Eigen::VectorXd::Constant(1, defaults.kv),
                   ParameterSign::kNonNegative)),
      q_rest_(&declare("q_rest", RestPosture(defaults, num_joints), ParameterSign::kAny)) {}

bool NullSpacePosture::Active(const BlockContext& context) const {
  return kp_ != nullptr && (kp_->Scalar(context) != 0.0 || kv_->Scalar(context) != 0.0);
}

void NullSpacePosture::CalcPull(const BlockContext& context,
                                const Eigen::Ref<const Eigen::VectorXd>& q_m,
                                const Eigen::Ref<const Eigen::VectorXd>& qd_m,
                                Eigen::Ref<Eigen::VectorXd> z) const {
  z = -kp_->Scalar(context) * (q_m - q_rest_->Eval(context));
  z.noalias() -= kv_->Scalar(context) * qd_m;
}

}  // namespace iac
