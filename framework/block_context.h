#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace iac {

class Block;
class Context;
class InputPort;
class LeafBlock;
class BlockScratch;
class Parameter;
class StateGroup;

/// What a leaf block sees of a Context: its time, inputs (through InputPort::Eval),
/// state (through its StateGroup handles), parameters (through Parameter::Eval) and
/// scratch. Obtained from Context::block_context; it stays valid as long as the Context.
class BlockContext {
 public:
  /// Simulation time, s.
  double time() const;
  /// The block's scratch (see LeafBlock::AllocateScratch), downcast to its type.
  template <class T>
  T& scratch() const {
    return static_cast<T&>(*raw_scratch());
  }
  /// Changes whenever time, any state, parameter or fixed input of the context changes:
  /// a block may cache a result computed at one epoch (e.g. a realized Simbody state).
  std::uint64_t epoch() const;
  const LeafBlock& block() const { return *block_; }
  /// The block's path from the root, as used in error messages.
  const std::string& path() const;

 private:
  friend class Context;
  friend class InputPort;
  friend class Parameter;
  friend class StateGroup;
  BlockContext(const Context* context, int leaf, const LeafBlock* block, const Block* owner)
      : context_(context), leaf_(leaf), block_(block), owner_(owner) {}
  const Eigen::VectorXd& EvalInput(const InputPort& port) const;
  const Eigen::VectorXd& ParameterValue(const Parameter& parameter) const;
  const double* continuous_data() const;
  const double* discrete_data() const;
  BlockScratch* raw_scratch() const;
  [[noreturn]] void ThrowForeign(const std::string& what) const;
  /// ThrowForeign for an input; out of line and cold, so that the inlined EvalInput (every
  /// input read of every block) keeps no message-building code.
  [[noreturn, gnu::cold, gnu::noinline]] void ThrowForeignInput(const InputPort& port) const;

  const Context* context_;
  int leaf_;
  const LeafBlock* block_;
  const Block* owner_;  // block_ as a Block, for the checks of the inline hot paths
};

}  // namespace iac
