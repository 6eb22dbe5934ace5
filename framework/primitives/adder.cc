#include "framework/primitives/adder.h"

#include <stdexcept>

#include "framework/number_text.h"

namespace iac {

Adder::Adder(std::string name, int size, std::vector<double> signs)
    : LeafBlock(std::move(name)), signs_(std::move(signs)) {
  if (signs_.empty())
    throw std::invalid_argument("Adder '" + this->name() + "' needs at least one input");
  for (size_t k = 0; k < signs_.size(); ++k) {
    if (signs_[k] != 1.0 && signs_[k] != -1.0) {
      throw std::invalid_argument("Adder '" + this->name() + "': sign " + std::to_string(k) +
                                  " must be +1 or -1, got " + NumberText(signs_[k]));
    }
    inputs_.push_back(&DeclareInput("u" + std::to_string(k), size));
  }
  DeclareOutput("y", size, [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) {
    y.setZero();
    for (size_t k = 0; k < signs_.size(); ++k) y += signs_[k] * inputs_[k]->Eval(context);
  });
}

Adder::Adder(std::string name, int num_inputs, int size)
    : Adder(std::move(name), size, std::vector<double>(num_inputs > 0 ? num_inputs : 0, 1.0)) {}

}  // namespace iac
