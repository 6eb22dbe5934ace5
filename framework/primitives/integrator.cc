#include "framework/primitives/integrator.h"

namespace iac {

Integrator::Integrator(std::string name, const Eigen::VectorXd& initial_value)
    : LeafBlock(std::move(name)) {
  const int n = static_cast<int>(initial_value.size());
  DeclareInput("u", n);
  DeclareContinuousState(initial_value);
  DeclareOutput(
      "y", n,
      [](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) {
        y = context.continuous_state();
      },
      Feedthrough::None());
}

void Integrator::CalcTimeDerivatives(const BlockContext& context,
                                     Eigen::Ref<Eigen::VectorXd> xdot) const {
  xdot = context.input(0);
}

}  // namespace iac
