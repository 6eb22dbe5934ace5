#include "framework/primitives/integrator.h"

namespace iac {

Integrator::Integrator(std::string name, const Eigen::VectorXd& initial_value)
    : LeafBlock(std::move(name)) {
  const int n = static_cast<int>(initial_value.size());
  u_ = &DeclareInput("u", n);
  x_ = &DeclareContinuousState("x", initial_value);
  DeclareOutput(
      "y", n,
      [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) { y = x_->Get(context); },
      Feedthrough::None());
}

void Integrator::CalcTimeDerivatives(const BlockContext& context,
                                     Eigen::Ref<Eigen::VectorXd> xdot) const {
  x_->Derivative(xdot) = u_->Eval(context);
}

}  // namespace iac
