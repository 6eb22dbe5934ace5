#include "framework/primitives/constant.h"

namespace iac {

Constant::Constant(std::string name, const Eigen::VectorXd& value) : LeafBlock(std::move(name)) {
  const Parameter& parameter = DeclareParameter("value", value);
  DeclareOutput(
      "y", static_cast<int>(value.size()),
      [parameter = &parameter](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) {
        y = parameter->Eval(context);
      },
      Feedthrough::None());
}

}  // namespace iac
