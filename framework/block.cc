#include "framework/block.h"

#include <stdexcept>

#include "framework/block_context.h"
#include "framework/context.h"
#include "framework/diagram.h"

namespace iac {

namespace {

template <class PortPtrs>
std::string PortNames(const PortPtrs& ports) {
  std::string names;
  for (const auto& p : ports) names += (names.empty() ? "" : ", ") + p->name();
  return names.empty() ? "none" : names;
}

}  // namespace

Block::Block(std::string name) : name_(std::move(name)) {
  if (name_.empty()) throw std::invalid_argument("Block: the name must not be empty");
  if (name_.find_first_of("/.") != std::string::npos) {
    throw std::invalid_argument("Block '" + name_ + "': the name must not contain '/' or '.'");
  }
}

Block::~Block() = default;

std::string Block::path() const {
  if (parent_ == nullptr || parent_->parent() == nullptr) return name_;
  return parent_->path() + "/" + name_;
}

std::string Port::path() const { return block_->path() + "." + name_; }

Eigen::Map<const Eigen::MatrixXd> InputPort::EvalMatrix(const BlockContext& context) const {
  return Eigen::Map<const Eigen::MatrixXd>(Eval(context).data(), rows(), cols());
}

const InputPort& Block::input(int index) const {
  if (index < 0 || index >= num_inputs()) {
    throw std::out_of_range("block '" + path() + "' has no input port " + std::to_string(index) +
                            " (it has " + std::to_string(num_inputs()) + ")");
  }
  return *inputs_[index];
}

const OutputPort& Block::output(int index) const {
  if (index < 0 || index >= num_outputs()) {
    throw std::out_of_range("block '" + path() + "' has no output port " + std::to_string(index) +
                            " (it has " + std::to_string(num_outputs()) + ")");
  }
  return *outputs_[index];
}

const InputPort& Block::input(std::string_view name) const {
  for (const auto& p : inputs_) {
    if (p->name() == name) return *p;
  }
  throw std::invalid_argument("block '" + path() + "' has no input port '" + std::string(name) +
                              "'; its inputs are: " + PortNames(inputs_));
}

const OutputPort& Block::output(std::string_view name) const {
  for (const auto& p : outputs_) {
    if (p->name() == name) return *p;
  }
  throw std::invalid_argument("block '" + path() + "' has no output port '" + std::string(name) +
                              "'; its outputs are: " + PortNames(outputs_));
}

const InputPort& Block::AddInput(std::string name, int rows, int cols) {
  if (rows < 0 || cols < 1) {
    throw std::invalid_argument("block '" + path() + "': input '" + name + "' has shape " +
                                std::to_string(rows) + " x " + std::to_string(cols));
  }
  for (const auto& p : inputs_) {
    if (p->name() == name) {
      throw std::invalid_argument("block '" + path() + "' already has an input port '" + name +
                                  "'");
    }
  }
  inputs_.push_back(std::make_unique<InputPort>(this, num_inputs(), std::move(name), rows, cols));
  return *inputs_.back();
}

const OutputPort& Block::AddOutput(std::string name, int rows, int cols) {
  if (rows < 0 || cols < 1) {
    throw std::invalid_argument("block '" + path() + "': output '" + name + "' has shape " +
                                std::to_string(rows) + " x " + std::to_string(cols));
  }
  for (const auto& p : outputs_) {
    if (p->name() == name) {
      throw std::invalid_argument("block '" + path() + "' already has an output port '" + name +
                                  "'");
    }
  }
  outputs_.push_back(
      std::make_unique<OutputPort>(this, num_outputs(), std::move(name), rows, cols));
  return *outputs_.back();
}

std::unique_ptr<Context> Block::CreateDefaultContext() const {
  return std::make_unique<Context>(*this);
}

}  // namespace iac
