#include "framework/block_context.h"

#include <stdexcept>

#include "framework/context.h"

namespace iac {

double BlockContext::time() const { return context_->time_; }

const Eigen::VectorXd& BlockContext::input(int index) const {
  return context_->EvalInput(leaf_, index);
}

Eigen::VectorBlock<const Eigen::VectorXd> BlockContext::continuous_state() const {
  const auto& l = context_->leaves_[leaf_];
  return context_->continuous_.segment(l.x_offset, l.x_size);
}

Eigen::VectorBlock<const Eigen::VectorXd> BlockContext::discrete_state() const {
  const auto& l = context_->leaves_[leaf_];
  return context_->discrete_.segment(l.d_offset, l.d_size);
}

const Eigen::VectorXd& BlockContext::parameter(int index) const {
  return context_->leaves_[leaf_].parameters.at(index);
}

std::uint64_t BlockContext::epoch() const { return context_->epoch_; }

const LeafBlock& BlockContext::block() const { return *context_->leaves_[leaf_].block; }

const std::string& BlockContext::path() const { return context_->leaves_[leaf_].path; }

BlockScratch* BlockContext::raw_scratch() const {
  BlockScratch* s = context_->leaves_[leaf_].scratch.get();
  if (s == nullptr) {
    throw std::logic_error("block '" + path() + "' has no scratch; override AllocateScratch");
  }
  return s;
}

}  // namespace iac
