#include "framework/primitives/zero_order_hold.h"

#include "framework/state_update.h"

namespace iac {

ZeroOrderHold::ZeroOrderHold(std::string name, double period, const Eigen::VectorXd& initial_value,
                             double offset)
    : LeafBlock(std::move(name)), period_(period) {
  const int n = static_cast<int>(initial_value.size());
  const InputPort& u = DeclareInput("u", n);
  const StateGroup& held = DeclareDiscreteState("held", initial_value);
  DeclareOutput(
      "y", n,
      [held = &held](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) {
        y = held->Get(context);
      },
      Feedthrough::None());
  DeclarePeriodicEvent("sample", period, offset,
                       [u = &u, held = &held](const BlockContext& context, StateUpdate& next) {
                         held->Mutable(next) = u->Eval(context);
                       });
}

}  // namespace iac
