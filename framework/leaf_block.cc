#include "framework/leaf_block.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace iac {

bool LeafBlock::HasDirectFeedthrough(int input, int output) const {
  return feedthrough_.at(output).depends_on(input);
}

int LeafBlock::parameter_index(std::string_view name) const {
  for (int i = 0; i < num_parameters(); ++i) {
    if (parameter_names_[i] == name) return i;
  }
  std::string names;
  for (const auto& n : parameter_names_) names += (names.empty() ? "" : ", ") + n;
  throw std::invalid_argument("block '" + path() + "' has no parameter '" + std::string(name) +
                              "'; its parameters are: " + (names.empty() ? "none" : names));
}

void LeafBlock::CalcTimeDerivatives(const BlockContext&, Eigen::Ref<Eigen::VectorXd>) const {
  throw std::logic_error("block '" + path() +
                         "' declares continuous state but does not override CalcTimeDerivatives");
}

const OutputPort& LeafBlock::DeclareOutput(std::string name, int size, OutputCalc calc,
                                           Feedthrough feedthrough) {
  if (!calc)
    throw std::invalid_argument("block '" + path() + "': output '" + name +
                                "' has no calc function");
  const OutputPort& port = AddOutput(std::move(name), size);
  output_calcs_.push_back(std::move(calc));
  feedthrough_.push_back(std::move(feedthrough));
  return port;
}

void LeafBlock::DeclareContinuousState(const Eigen::VectorXd& initial) {
  if (continuous_declared_)
    throw std::logic_error("block '" + path() + "' declares continuous state twice");
  continuous_declared_ = true;
  initial_continuous_ = initial;
}

void LeafBlock::DeclareDiscreteState(const Eigen::VectorXd& initial) {
  if (discrete_declared_)
    throw std::logic_error("block '" + path() + "' declares discrete state twice");
  discrete_declared_ = true;
  initial_discrete_ = initial;
}

int LeafBlock::DeclareParameter(std::string name, const Eigen::VectorXd& default_value) {
  if (std::find(parameter_names_.begin(), parameter_names_.end(), name) != parameter_names_.end()) {
    throw std::invalid_argument("block '" + path() + "' declares parameter '" + name + "' twice");
  }
  parameter_names_.push_back(std::move(name));
  parameter_defaults_.push_back(default_value);
  return num_parameters() - 1;
}

void LeafBlock::DeclarePeriodicEvent(double period, double offset, EventHandler handler) {
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw std::invalid_argument("block '" + path() +
                                "': periodic event period must be > 0 s, got " +
                                std::to_string(period));
  }
  if (!(offset >= 0.0) || !std::isfinite(offset)) {
    throw std::invalid_argument("block '" + path() +
                                "': periodic event offset must be >= 0 s, got " +
                                std::to_string(offset));
  }
  Event e;
  e.trigger = EventTrigger::kPeriodic;
  e.period = period;
  e.offset = offset;
  e.handler = std::move(handler);
  events_.push_back(std::move(e));
}

void LeafBlock::DeclareEventTimes(std::vector<double> times, EventHandler handler) {
  for (double t : times) {
    if (!(t >= 0.0) || !std::isfinite(t)) {
      throw std::invalid_argument("block '" + path() +
                                  "': event times must be finite and >= 0 s, got " +
                                  std::to_string(t));
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  Event e;
  e.trigger = EventTrigger::kTimes;
  e.times = std::move(times);
  e.handler = std::move(handler);
  events_.push_back(std::move(e));
}

void LeafBlock::DeclarePerStepEvent(EventHandler handler) {
  Event e;
  e.trigger = EventTrigger::kPerStep;
  e.handler = std::move(handler);
  events_.push_back(std::move(e));
}

}  // namespace iac
