#pragma once

#include <string>

#include <Eigen/Core>

#include "framework/leaf_block.h"

namespace iac {

/// x' = u, y = x: a vector integrator (input "u", output "y"; no direct feedthrough).
class Integrator : public LeafBlock {
 public:
  Integrator(std::string name, const Eigen::VectorXd& initial_value);
  void CalcTimeDerivatives(const BlockContext& context,
                           Eigen::Ref<Eigen::VectorXd> xdot) const override;

 private:
  const InputPort* u_;
  const StateGroup* x_;
};

}  // namespace iac
