#pragma once

#include <string>

#include <Eigen/Core>

#include "framework/leaf_block.h"

namespace iac {

/// y = K u: a matrix gain (K is m x n; input "u" has n elements, output "y" m).
/// The smallest complete block: copy it to start a block of your own.
class Gain : public LeafBlock {
 public:
  Gain(std::string name, const Eigen::MatrixXd& K);

  const Eigen::MatrixXd& K() const { return K_; }

 private:
  void CalcY(const BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) const;

  Eigen::MatrixXd K_;
  const InputPort* u_;
};

}  // namespace iac
