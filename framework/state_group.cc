#include "framework/state_group.h"

#include <stdexcept>

#include "framework/block_context.h"
#include "framework/context.h"
#include "framework/leaf_block.h"
#include "framework/state_update.h"

namespace iac {

std::string StateGroup::Describe() const {
  return std::string(kind_ == Kind::kContinuous ? "continuous" : "discrete") + " state '" + name_ +
         "' of block '" + block_->path() + "'";
}

const double* StateGroup::Data(const BlockContext& context) const {
  if (&context.block() != block_) {
    throw std::logic_error(Describe() + " read from the context of block '" + context.path() + "'");
  }
  return (kind_ == Kind::kContinuous ? context.continuous_data() : context.discrete_data()) +
         offset_;
}

double* StateGroup::Data(StateUpdate& next) const {
  if (&next.block() != block_) {
    throw std::logic_error(Describe() + " written in the update of block '" + next.block().path() +
                           "'");
  }
  return (kind_ == Kind::kContinuous ? next.continuous_ : next.discrete_) + offset_;
}

double* StateGroup::Data(Context& context) const {
  auto segment = kind_ == Kind::kContinuous ? context.mutable_continuous_state(*block_)
                                            : context.mutable_discrete_state(*block_);
  return segment.data() + offset_;
}

Eigen::Map<const Eigen::VectorXd> StateGroup::Get(const BlockContext& context) const {
  return Eigen::Map<const Eigen::VectorXd>(Data(context), size());
}

Eigen::Map<const Eigen::MatrixXd> StateGroup::GetMatrix(const BlockContext& context) const {
  return Eigen::Map<const Eigen::MatrixXd>(Data(context), rows_, cols_);
}

Eigen::Map<Eigen::VectorXd> StateGroup::Mutable(StateUpdate& next) const {
  return Eigen::Map<Eigen::VectorXd>(Data(next), size());
}

Eigen::Map<Eigen::MatrixXd> StateGroup::MutableMatrix(StateUpdate& next) const {
  return Eigen::Map<Eigen::MatrixXd>(Data(next), rows_, cols_);
}

Eigen::Map<Eigen::VectorXd> StateGroup::Mutable(Context& context) const {
  return Eigen::Map<Eigen::VectorXd>(Data(context), size());
}

Eigen::Map<Eigen::MatrixXd> StateGroup::MutableMatrix(Context& context) const {
  return Eigen::Map<Eigen::MatrixXd>(Data(context), rows_, cols_);
}

Eigen::Map<Eigen::VectorXd> StateGroup::Derivative(Eigen::Ref<Eigen::VectorXd> xdot) const {
  if (kind_ != Kind::kContinuous) {
    throw std::logic_error(Describe() + " has no time derivative (it is discrete)");
  }
  return Eigen::Map<Eigen::VectorXd>(xdot.data() + offset_, size());
}

Eigen::Map<Eigen::MatrixXd> StateGroup::DerivativeMatrix(Eigen::Ref<Eigen::VectorXd> xdot) const {
  return Eigen::Map<Eigen::MatrixXd>(Derivative(xdot).data(), rows_, cols_);
}

}  // namespace iac
