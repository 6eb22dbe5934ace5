#include "framework/primitives/constant.h"

namespace iac {

Constant::Constant(std::string name, const Eigen::VectorXd& value) : LeafBlock(std::move(name)) {
  const int value_index = DeclareParameter("value", value);
  DeclareOutput(
      "y", static_cast<int>(value.size()),
      [value_index](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) {
        y = context.parameter(value_index);
      },
      Feedthrough::None());
}

}  // namespace iac
