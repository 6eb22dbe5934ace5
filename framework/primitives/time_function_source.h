#pragma once

#include <functional>
#include <string>

#include <Eigen/Core>

#include "framework/leaf_block.h"

namespace iac {

/// y = f(t): a source from a function of time. `f` writes `size` elements into y and must
/// not allocate if the simulation is to stay allocation-free.
class TimeFunctionSource : public LeafBlock {
 public:
  using Function = std::function<void(double t, Eigen::Ref<Eigen::VectorXd> y)>;
  TimeFunctionSource(std::string name, int size, Function f);
  /// Declares times where f is discontinuous, so that no integration step crosses them.
  TimeFunctionSource(std::string name, int size, Function f, std::vector<double> breakpoints);
};

}  // namespace iac
