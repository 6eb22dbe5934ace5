#pragma once

#include <string>

#include <Eigen/Core>

#include "framework/leaf_block.h"

namespace iac {

/// Sample-and-hold: at t_k = offset + k * period the input "u" is sampled (its value just
/// before the event, like every event) into the discrete state; output "y" is the held
/// sample. No direct feedthrough, so it breaks algebraic loops (one sample of delay).
class ZeroOrderHold : public LeafBlock {
 public:
  /// `initial_value` is held until the first sample (at `offset`, s).
  ZeroOrderHold(std::string name, double period, const Eigen::VectorXd& initial_value,
                double offset = 0.0);

  double period() const { return period_; }

 private:
  double period_;
};

}  // namespace iac
