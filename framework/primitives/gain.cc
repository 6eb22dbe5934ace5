#include "framework/primitives/gain.h"

namespace iac {

Gain::Gain(std::string name, const Eigen::MatrixXd& K) : LeafBlock(std::move(name)), K_(K) {
  u_ = &DeclareInput("u", static_cast<int>(K_.cols()));
  DeclareOutput("y", static_cast<int>(K_.rows()), &Gain::CalcY);
}

void Gain::CalcY(const BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) const {
  y.noalias() = K_ * u_->Eval(context);
}

}  // namespace iac
