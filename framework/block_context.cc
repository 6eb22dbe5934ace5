#include "framework/block_context.h"

#include <stdexcept>

#include "framework/context.h"
#include "framework/leaf_block.h"

namespace iac {

double BlockContext::time() const { return context_->time_; }

std::uint64_t BlockContext::epoch() const { return context_->epoch_; }

const std::string& BlockContext::path() const { return context_->leaves_[leaf_].path; }

void BlockContext::ThrowForeign(const std::string& what) const {
  throw std::logic_error(what + " read from the context of block '" + path() + "'");
}

void BlockContext::ThrowForeignInput(const InputPort& port) const {
  ThrowForeign("input '" + port.path() + "'");
}

const Eigen::VectorXd& BlockContext::ParameterValue(const Parameter& parameter) const {
  const auto& values = context_->leaves_[leaf_].parameters;
  if (parameter.index() >= static_cast<int>(values.size()) ||
      &block_->parameter(parameter.index()) != &parameter) {
    ThrowForeign("parameter '" + parameter.name() + "'");
  }
  return values[parameter.index()];
}

const double* BlockContext::continuous_data() const {
  return context_->continuous_.data() + context_->leaves_[leaf_].x_offset;
}

const double* BlockContext::discrete_data() const {
  return context_->discrete_.data() + context_->leaves_[leaf_].d_offset;
}

BlockScratch* BlockContext::raw_scratch() const {
  BlockScratch* s = context_->leaves_[leaf_].scratch.get();
  if (s == nullptr) {
    throw std::logic_error("block '" + path() + "' has no scratch; override AllocateScratch");
  }
  return s;
}

}  // namespace iac
