#include "framework/signal_logger.h"

#include <fstream>
#include <stdexcept>

namespace iac {

SignalLogger::SignalLogger(std::string name, std::vector<std::string> column_names, double period,
                           int reserve_samples)
    : LeafBlock(std::move(name)),
      column_names_(std::move(column_names)),
      reserve_samples_(reserve_samples) {
  const InputPort& u = DeclareInput("u", static_cast<int>(column_names_.size()));
  auto record = [u = &u](const BlockContext& context, StateUpdate&) {
    context.scratch<SignalLog>().Append(context.time(), u->Eval(context));
  };
  if (period > 0.0) {
    DeclarePeriodicEvent("record", period, 0.0, record);
  } else {
    DeclarePerStepEvent("record", record);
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
