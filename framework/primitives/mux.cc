#include "framework/primitives/mux.h"

#include <numeric>

namespace iac {

Mux::Mux(std::string name, std::vector<int> input_sizes) : LeafBlock(std::move(name)) {
  for (size_t k = 0; k < input_sizes.size(); ++k)
    inputs_.push_back(&DeclareInput("u" + std::to_string(k), input_sizes[k]));
  const int total = std::accumulate(input_sizes.begin(), input_sizes.end(), 0);
  DeclareOutput("y", total, [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) {
    int offset = 0;
    for (const InputPort* input : inputs_) {
      y.segment(offset, input->size()) = input->Eval(context);
      offset += input->size();
    }
  });
}

}  // namespace iac
