#pragma once

#include <string>

#include <Eigen/Core>

#include "framework/leaf_block.h"

namespace iac {

/// y = value: a constant source. The value is the numeric parameter "value", so a
/// Context can change it without rebuilding the diagram.
class Constant : public LeafBlock {
 public:
  Constant(std::string name, const Eigen::VectorXd& value);
};

}  // namespace iac
