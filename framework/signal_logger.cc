#include "framework/signal_logger.h"

namespace iac {

namespace {

/// A context's observers of one SignalLogger.
struct Observers : BlockScratch {
  std::vector<LogObserver*> list;
};

}  // namespace

SignalLogger::SignalLogger(std::string name, std::vector<std::string> column_names, double period)
    : LeafBlock(std::move(name)), column_names_(std::move(column_names)) {
  u_ = &DeclareInput("u", static_cast<int>(column_names_.size()));
  if (period > 0.0) {
    DeclarePeriodicEvent("record", period, 0.0, Bind(&SignalLogger::Record));
  } else {
    DeclarePerStepEvent("record", Bind(&SignalLogger::Record));
  }
}

void SignalLogger::AddObserver(Context& context, LogObserver& observer) const {
  context.scratch<Observers>(*this).list.push_back(&observer);
}

std::unique_ptr<BlockScratch> SignalLogger::AllocateScratch() const {
  return std::make_unique<Observers>();
}

void SignalLogger::Record(const BlockContext& context, StateUpdate&) const {
  const std::vector<LogObserver*>& observers = context.scratch<Observers>().list;
  if (observers.empty()) return;
  const Eigen::VectorXd& row = u_->Eval(context);
  for (LogObserver* observer : observers) observer->OnRow(context.time(), row);
}

}  // namespace iac
