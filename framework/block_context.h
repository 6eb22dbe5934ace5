#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace iac {

class Context;
class LeafBlock;
class BlockScratch;

/// What a leaf block sees of a Context: its time, inputs (evaluated on demand from the
/// outputs that feed them), state, parameters and scratch. Obtained from
/// Context::block_context; it stays valid as long as the Context.
class BlockContext {
 public:
  /// Simulation time, s.
  double time() const;
  /// Value of input port `index`, computing upstream outputs if they are stale.
  const Eigen::VectorXd& input(int index) const;
  Eigen::VectorBlock<const Eigen::VectorXd> continuous_state() const;
  Eigen::VectorBlock<const Eigen::VectorXd> discrete_state() const;
  /// Numeric parameter `index` (LeafBlock::DeclareParameter's return value).
  const Eigen::VectorXd& parameter(int index) const;
  /// The block's scratch (see LeafBlock::AllocateScratch), downcast to its type.
  template <class T>
  T& scratch() const {
    return static_cast<T&>(*raw_scratch());
  }
  /// Changes whenever time, any state, parameter or fixed input of the context changes:
  /// a block may cache a result computed at one epoch (e.g. a realized Simbody state).
  std::uint64_t epoch() const;
  const LeafBlock& block() const;
  /// The block's path from the root, as used in error messages.
  const std::string& path() const;

 private:
  friend class Context;
  BlockContext(const Context* context, int leaf) : context_(context), leaf_(leaf) {}
  BlockScratch* raw_scratch() const;
  const Context* context_;
  int leaf_;
};

}  // namespace iac
