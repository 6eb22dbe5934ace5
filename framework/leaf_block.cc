#include "framework/leaf_block.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "framework/number_text.h"

namespace iac {

namespace {

template <class Items, class Name>
std::string NameList(const Items& items, Name name) {
  std::string names;
  for (const auto& item : items) names += (names.empty() ? "" : ", ") + name(*item);
  return names.empty() ? "none" : names;
}

}  // namespace

bool LeafBlock::HasDirectFeedthrough(int input, int output) const {
  return feedthrough_.at(output).depends_on(input);
}

const StateGroup& LeafBlock::state_group(std::string_view name) const {
  for (const auto& g : groups_) {
    if (g->name() == name) return *g;
  }
  throw std::invalid_argument(
      "block '" + path() + "' has no state group '" + std::string(name) +
      "'; its groups are: " + NameList(groups_, [](const StateGroup& g) { return g.name(); }));
}

const Parameter& LeafBlock::parameter(std::string_view name) const {
  for (const auto& p : parameters_) {
    if (p->name() == name) return *p;
  }
  throw std::invalid_argument("block '" + path() + "' has no parameter '" + std::string(name) +
                              "'; its parameters are: " +
                              NameList(parameters_, [](const Parameter& p) { return p.name(); }));
}

void LeafBlock::CalcTimeDerivatives(const BlockContext&, Eigen::Ref<Eigen::VectorXd>) const {
  throw std::logic_error("block '" + path() +
                         "' declares continuous state but does not override CalcTimeDerivatives");
}

const OutputPort& LeafBlock::DeclareOutput(std::string name, int size, OutputCalc calc,
                                           Feedthrough feedthrough) {
  if (!calc) {
    throw std::invalid_argument("block '" + path() + "': output '" + name +
                                "' has no calc function");
  }
  const OutputPort& port = AddOutput(std::move(name), size, 1);
  output_calcs_.push_back(std::move(calc));
  feedthrough_.push_back(std::move(feedthrough));
  return port;
}

const OutputPort& LeafBlock::DeclareMatrixOutput(std::string name, int rows, int cols,
                                                 MatrixOutputCalc calc, Feedthrough feedthrough) {
  if (!calc) {
    throw std::invalid_argument("block '" + path() + "': output '" + name +
                                "' has no calc function");
  }
  const OutputPort& port = AddOutput(std::move(name), rows, cols);
  output_calcs_.push_back(
      [calc = std::move(calc), rows, cols](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
        calc(c, Eigen::Map<Eigen::MatrixXd>(y.data(), rows, cols));
      });
  feedthrough_.push_back(std::move(feedthrough));
  return port;
}

void LeafBlock::AddGroup(std::unique_ptr<StateGroup> group, const Eigen::VectorXd& initial) {
  for (const auto& g : groups_) {
    if (g->name() == group->name()) {
      throw std::invalid_argument("block '" + path() + "' declares state group '" + g->name() +
                                  "' twice");
    }
  }
  Eigen::VectorXd& all =
      group->kind() == StateGroup::Kind::kContinuous ? initial_continuous_ : initial_discrete_;
  Eigen::VectorXd grown(all.size() + initial.size());
  grown << all, initial;
  all = std::move(grown);
  groups_.push_back(std::move(group));
}

const StateGroup& LeafBlock::DeclareContinuousState(std::string name,
                                                    const Eigen::VectorXd& initial) {
  return DeclareContinuousMatrixState(std::move(name), initial);
}

const StateGroup& LeafBlock::DeclareContinuousMatrixState(std::string name,
                                                          const Eigen::MatrixXd& initial) {
  auto group = std::make_unique<StateGroup>(
      this, StateGroup::Kind::kContinuous, std::move(name), num_continuous_states(),
      static_cast<int>(initial.rows()), static_cast<int>(initial.cols()));
  const StateGroup& handle = *group;
  AddGroup(std::move(group), Eigen::Map<const Eigen::VectorXd>(initial.data(), initial.size()));
  return handle;
}

const StateGroup& LeafBlock::DeclareDiscreteState(std::string name,
                                                  const Eigen::VectorXd& initial) {
  return DeclareDiscreteMatrixState(std::move(name), initial);
}

const StateGroup& LeafBlock::DeclareDiscreteMatrixState(std::string name,
                                                        const Eigen::MatrixXd& initial) {
  auto group = std::make_unique<StateGroup>(this, StateGroup::Kind::kDiscrete, std::move(name),
                                            num_discrete_states(), static_cast<int>(initial.rows()),
                                            static_cast<int>(initial.cols()));
  const StateGroup& handle = *group;
  AddGroup(std::move(group), Eigen::Map<const Eigen::VectorXd>(initial.data(), initial.size()));
  return handle;
}

const Parameter& LeafBlock::DeclareParameter(std::string name, const Eigen::VectorXd& default_value,
                                             ParameterSign sign) {
  for (const auto& p : parameters_) {
    if (p->name() == name) {
      throw std::invalid_argument("block '" + path() + "' declares parameter '" + name + "' twice");
    }
  }
  auto parameter =
      std::make_unique<Parameter>(this, num_parameters(), std::move(name), default_value, sign);
  parameter->Check(default_value);
  parameters_.push_back(std::move(parameter));
  return *parameters_.back();
}

void LeafBlock::AddEvent(Event event) {
  if (event.name.empty()) throw std::invalid_argument("block '" + path() + "': unnamed event");
  events_.push_back(std::move(event));
}

void LeafBlock::DeclareInitializationEvent(std::string name, EventHandler handler) {
  Event e;
  e.name = std::move(name);
  e.trigger = EventTrigger::kInitialization;
  e.handler = std::move(handler);
  AddEvent(std::move(e));
}

void LeafBlock::DeclarePeriodicEvent(std::string name, double period, double offset,
                                     EventHandler handler) {
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw std::invalid_argument("block '" + path() + "': event '" + name +
                                "': the period must be finite and > 0 s, got " +
                                NumberText(period));
  }
  if (!(offset >= 0.0) || !std::isfinite(offset)) {
    throw std::invalid_argument("block '" + path() + "': event '" + name +
                                "': the offset must be finite and >= 0 s, got " +
                                NumberText(offset));
  }
  Event e;
  e.name = std::move(name);
  e.trigger = EventTrigger::kPeriodic;
  e.period = period;
  e.offset = offset;
  e.handler = std::move(handler);
  AddEvent(std::move(e));
}

void LeafBlock::DeclareEventTimes(std::string name, std::vector<double> times,
                                  EventHandler handler) {
  for (double t : times) {
    if (!(t >= 0.0) || !std::isfinite(t)) {
      throw std::invalid_argument("block '" + path() + "': event '" + name +
                                  "': times must be finite and >= 0 s, got " + NumberText(t));
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  Event e;
  e.name = std::move(name);
  e.trigger = EventTrigger::kTimes;
  e.times = std::move(times);
  e.handler = std::move(handler);
  AddEvent(std::move(e));
}

void LeafBlock::DeclarePerStepEvent(std::string name, EventHandler handler) {
  Event e;
  e.name = std::move(name);
  e.trigger = EventTrigger::kPerStep;
  e.handler = std::move(handler);
  AddEvent(std::move(e));
}

}  // namespace iac
