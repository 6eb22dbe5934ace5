#include "framework/primitives/pass_through.h"

namespace iac {

PassThrough::PassThrough(std::string name, int size) : LeafBlock(std::move(name)) {
  DeclareInput("u", size);
  DeclareOutput("y", size, [](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) {
    y = context.input(0);
  });
}

}  // namespace iac
