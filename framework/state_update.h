#pragma once

namespace iac {

class Block;

/// The post-event state of one block, written by its event handlers through the block's
/// StateGroup handles (StateGroup::Mutable). It starts equal to the pre-event state; a
/// handler overwrites what the event changes. Every handler due at the same time reads the
/// same pre-event state (from its BlockContext) and writes here.
class StateUpdate {
 public:
  StateUpdate(const Block* block, double* continuous, double* discrete)
      : block_(block), continuous_(continuous), discrete_(discrete) {}

  const Block& block() const { return *block_; }

 private:
  friend class StateGroup;
  const Block* block_;
  double* continuous_;
  double* discrete_;
};

}  // namespace iac
