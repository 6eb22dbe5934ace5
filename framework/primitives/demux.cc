#include "framework/primitives/demux.h"

#include <numeric>

namespace iac {

Demux::Demux(std::string name, std::vector<int> output_sizes) : LeafBlock(std::move(name)) {
  const InputPort& u =
      DeclareInput("u", std::accumulate(output_sizes.begin(), output_sizes.end(), 0));
  int offset = 0;
  for (size_t k = 0; k < output_sizes.size(); ++k) {
    const int n = output_sizes[k];
    DeclareOutput("y" + std::to_string(k), n,
                  [u = &u, offset, n](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) {
                    y = u->Eval(context).segment(offset, n);
                  });
    offset += n;
  }
}

}  // namespace iac
