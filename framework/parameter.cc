#include "framework/parameter.h"

#include <cmath>
#include <stdexcept>

#include "framework/block.h"
#include "framework/block_context.h"
#include "framework/number_text.h"

namespace iac {

Parameter::Parameter(const Block* block, int index, std::string name, Eigen::VectorXd default_value,
                     ParameterSign sign)
    : block_(block),
      index_(index),
      name_(std::move(name)),
      default_value_(std::move(default_value)),
      sign_(sign) {}

const Eigen::VectorXd& Parameter::Eval(const BlockContext& context) const {
  return context.ParameterValue(*this);
}

void Parameter::Check(const Eigen::VectorXd& value) const {
  const std::string me = "parameter '" + name_ + "' of block '" + block_->path() + "'";
  if (value.size() != default_value_.size()) {
    throw std::invalid_argument(me + " has size " + std::to_string(default_value_.size()) +
                                " but the value has size " + std::to_string(value.size()));
  }
  for (int i = 0; i < value.size(); ++i) {
    const double v = value[i];
    const char* rule = !std::isfinite(v)                                     ? "finite"
                       : sign_ == ParameterSign::kPositive && !(v > 0.0)     ? "> 0"
                       : sign_ == ParameterSign::kNonNegative && !(v >= 0.0) ? ">= 0"
                                                                             : nullptr;
    if (rule != nullptr) {
      const std::string element = value.size() > 1 ? "[" + std::to_string(i) + "]" : "";
      throw std::invalid_argument(me + element + " must be " + rule + ", got " + NumberText(v));
    }
  }
}

}  // namespace iac
