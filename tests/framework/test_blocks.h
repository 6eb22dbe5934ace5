#pragma once

// Small leaf blocks used only by the framework tests.

#include <string>

#include "framework/leaf_block.h"
#include "framework/state_update.h"

namespace iac::testing {

/// x'' = -omega^2 x as a two-state block; output "x" = [position, velocity].
class HarmonicOscillator : public LeafBlock {
 public:
  HarmonicOscillator(std::string name, double omega, double x0, double v0)
      : LeafBlock(std::move(name)), omega_(omega) {
    position_ = &DeclareContinuousState("position", Eigen::VectorXd::Constant(1, x0));
    velocity_ = &DeclareContinuousState("velocity", Eigen::VectorXd::Constant(1, v0));
    DeclareOutput(
        "x", 2,
        [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
          y << position_->Get(c)[0], velocity_->Get(c)[0];
        },
        Feedthrough::None());
  }
  void CalcTimeDerivatives(const BlockContext& c, Eigen::Ref<Eigen::VectorXd> xdot) const override {
    position_->Derivative(xdot) = velocity_->Get(c);
    velocity_->Derivative(xdot) = -omega_ * omega_ * position_->Get(c);
  }

 private:
  double omega_;
  const StateGroup* position_;
  const StateGroup* velocity_;
};

/// A discrete counter: "count" incremented at each of its events (periodic or listed);
/// it records into "last" the time each event saw, and "seen" the input it saw.
class EventCounter : public LeafBlock {
 public:
  EventCounter(std::string name, double period, double offset) : LeafBlock(std::move(name)) {
    Init();
    DeclarePeriodicEvent("count", period, offset, Bind(&EventCounter::Count));
  }
  EventCounter(std::string name, std::vector<double> times) : LeafBlock(std::move(name)) {
    Init();
    DeclareEventTimes("count", std::move(times), Bind(&EventCounter::Count));
  }

 private:
  void Init() {
    count_ = &DeclareDiscreteValue<int>("count", 0);
    last_ = &DeclareDiscreteState("last_time", Eigen::VectorXd::Constant(1, -1.0));
    DeclareOutput(
        "count", 2,
        [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
          y << count_->Get(c), last_->Get(c)[0];
        },
        Feedthrough::None());
  }
  void Count(const BlockContext& c, StateUpdate& next) const {
    count_->Set(next, count_->Get(c) + 1);
    last_->Mutable(next)[0] = c.time();
  }
  const DiscreteValue<int>* count_;
  const StateGroup* last_;
};

}  // namespace iac::testing
