#pragma once

#include <string>
#include <vector>

#include "framework/context.h"
#include "framework/leaf_block.h"
#include "framework/signal_log.h"

namespace iac {

/// Records its input "u" into a SignalLog kept in the context: periodically (at
/// t_k = k * period; the value just before any event at t_k, like every event handler)
/// or, with period <= 0, after every integration step and at the initial time.
class SignalLogger : public LeafBlock {
 public:
  /// One column per name; `reserve_samples` rows are allocated up front.
  SignalLogger(std::string name, std::vector<std::string> column_names, double period,
               int reserve_samples = 0);

  const std::vector<std::string>& column_names() const { return column_names_; }
  const SignalLog& log(const Context& context) const { return context.scratch<SignalLog>(*this); }
  /// Writes the context's log as CSV to `path`; throws naming the file if it cannot.
  void WriteCsv(const Context& context, const std::string& path) const;

  std::unique_ptr<BlockScratch> AllocateScratch() const override;

 private:
  std::vector<std::string> column_names_;
  int reserve_samples_;
};

}  // namespace iac
