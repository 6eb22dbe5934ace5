#include "framework/primitives/zero_order_hold.h"

#include "framework/state_update.h"

namespace iac {

ZeroOrderHold::ZeroOrderHold(std::string name, double period, const Eigen::VectorXd& initial_value,
                             double offset)
    : LeafBlock(std::move(name)), period_(period) {
  const int n = static_cast<int>(initial_value.size());
  DeclareInput("u", n);
  DeclareDiscreteState(initial_value);
  DeclareOutput(
      "y", n,
      [](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) {
        y = context.discrete_state();
      },
      Feedthrough::None());
  DeclarePeriodicEvent(period, offset, [](const BlockContext& context, StateUpdate& next) {
    next.discrete() = context.input(0);
  });
}

}  // namespace iac
