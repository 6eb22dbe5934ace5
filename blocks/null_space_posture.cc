#include "blocks/null_space_posture.h"

namespace iac {

NullSpacePosture::NullSpacePosture(double kp, double kv, const Eigen::VectorXd& q_rest,
                                   const Declare& declare)
    : kp_(&declare("null_kp", Eigen::VectorXd::Constant(1, kp), ParameterSign::kNonNegative)),
      kv_(&declare("null_kv", Eigen::VectorXd::Constant(1, kv), ParameterSign::kNonNegative)),
      q_rest_(&declare("q_rest", q_rest, ParameterSign::kAny)) {}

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
