#include "framework/diagram.h"

#include <stdexcept>

namespace iac {

bool Diagram::HasDirectFeedthrough(int input, int output) const {
  return feedthrough_.at(input).at(output);
}

const Block& Diagram::child(std::string_view name) const {
  std::string names;
  for (const auto& c : children_) {
    if (c->name() == name) return *c;
    names += (names.empty() ? "" : ", ") + c->name();
  }
  throw std::invalid_argument("diagram '" + path() + "' has no block '" + std::string(name) +
                              "'; its blocks are: " + names);
}

const OutputPort* Diagram::source_of(const InputPort& child_input) const {
  auto it = sources_.find(&child_input);
  return it == sources_.end() ? nullptr : it->second;
}

int Diagram::exported_input_of(const InputPort& child_input) const {
  auto it = exported_inputs_.find(&child_input);
  return it == exported_inputs_.end() ? -1 : it->second;
}

const Eigen::VectorXd* Diagram::fixed_value_of(const InputPort& child_input) const {
  auto it = fixed_inputs_.find(&child_input);
  return it == fixed_inputs_.end() ? nullptr : &it->second;
}

}  // namespace iac
