#pragma once

namespace iac {

/// Per-context working memory of a leaf block (e.g. a Simbody State to realize, a signal
/// log). It belongs to a Context, not to the block, so one block serves many contexts.
/// It holds no state of the system: it is recomputable from the context (a cache), or it
/// is a record the block writes (a log).
class BlockScratch {
 public:
  virtual ~BlockScratch() = default;
};

}  // namespace iac
