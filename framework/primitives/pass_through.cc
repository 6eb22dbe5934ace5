#include "framework/primitives/pass_through.h"

namespace iac {

PassThrough::PassThrough(std::string name, int size) : LeafBlock(std::move(name)) {
  u_ = &DeclareInput("u", size);
  DeclareOutput("y", size, [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) {
    y = u_->Eval(context);
  });
}

}  // namespace iac
