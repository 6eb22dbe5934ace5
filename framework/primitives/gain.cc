#include "framework/primitives/gain.h"

namespace iac {

Gain::Gain(std::string name, const Eigen::MatrixXd& K) : LeafBlock(std::move(name)), K_(K) {
  DeclareInput("u", static_cast<int>(K_.cols()));
  DeclareOutput("y", static_cast<int>(K_.rows()),
                [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) {
                  y.noalias() = K_ * context.input(0);
                });
}

}  // namespace iac
