#pragma once

#include <memory>
#include <string>
#include <vector>

#include "framework/context.h"
#include "framework/leaf_block.h"
#include "framework/log_observer.h"

namespace iac {

/// Logs its input "u": periodically (at t_k = k * period; the value just before any event
/// at t_k, like every event handler) or, with period <= 0, after every integration step
/// and at the initial time. It keeps no rows: each row (t, u) goes to the observers
/// attached to the context (a CsvLogWriter, a running summary), so memory stays flat in
/// the length of the run. With no observer, logging costs nothing (u is not evaluated).
class SignalLogger : public LeafBlock {
 public:
  /// One column per name (the size of "u").
  SignalLogger(std::string name, std::vector<std::string> column_names, double period);

  const std::vector<std::string>& column_names() const { return column_names_; }
  /// `observer` sees every row `context` logs from now on, after the observers added
  /// before it. Not owned: it must outlive the context's simulations.
  void AddObserver(Context& context, LogObserver& observer) const;

  std::unique_ptr<BlockScratch> AllocateScratch() const override;

 private:
  void Record(const BlockContext& context, StateUpdate& next) const;

  std::vector<std::string> column_names_;
  const InputPort* u_;
};

}  // namespace iac
