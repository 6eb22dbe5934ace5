#include "framework/primitives/time_function_source.h"

#include <stdexcept>

namespace iac {

TimeFunctionSource::TimeFunctionSource(std::string name, int size, Function f)
    : TimeFunctionSource(std::move(name), size, std::move(f), {}) {}

TimeFunctionSource::TimeFunctionSource(std::string name, int size, Function f,
                                       std::vector<double> breakpoints)
    : LeafBlock(std::move(name)) {
  if (!f) throw std::invalid_argument("TimeFunctionSource '" + this->name() + "': empty function");
  DeclareOutput(
      "y", size,
      [f = std::move(f)](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) {
        f(context.time(), y);
      },
      Feedthrough::None());
  if (!breakpoints.empty()) DeclareEventTimes("breakpoint", std::move(breakpoints), nullptr);
}

}  // namespace iac
