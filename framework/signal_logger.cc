#include "framework/signal_logger.h"

#include <fstream>
#include <stdexcept>

namespace iac {

SignalLogger::SignalLogger(std::string name, std::vector<std::string> column_names, double period,
                           int reserve_samples)
    : LeafBlock(std::move(name)),
      column_names_(std::move(column_names)),
      reserve_samples_(reserve_samples) {
  DeclareInput("u", static_cast<int>(column_names_.size()));
  auto record = [](const BlockContext& context, StateUpdate&) {
    context.scratch<SignalLog>().Append(context.time(), context.input(0));
  };
  if (period > 0.0) {
    DeclarePeriodicEvent(period, 0.0, record);
  } else {
    DeclarePerStepEvent(record);
  }
}

std::unique_ptr<BlockScratch> SignalLogger::AllocateScratch() const {
  auto log = std::make_unique<SignalLog>(static_cast<int>(column_names_.size()));
  log->Reserve(reserve_samples_);
  return log;
}

void SignalLogger::WriteCsv(const Context& context, const std::string& path) const {
  std::ofstream out(path);
  if (!out)
    throw std::runtime_error("SignalLogger '" + this->path() + "': cannot write '" + path + "'");
  log(context).WriteCsv(out, column_names_);
  if (!out)
    throw std::runtime_error("SignalLogger '" + this->path() + "': writing '" + path + "' failed");
}

}  // namespace iac
