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
    DeclareContinuousState(Eigen::Vector2d(x0, v0));
    DeclareOutput(
        "x", 2,
        [](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) { y = c.continuous_state(); },
        Feedthrough::None());
  }
  void CalcTimeDerivatives(const BlockContext& c, Eigen::Ref<Eigen::VectorXd> xdot) const override {
    xdot[0] = c.continuous_state()[1];
    xdot[1] = -omega_ * omega_ * c.continuous_state()[0];
  }

 private:
  double omega_;
};

/// A discrete counter: "count" incremented at each of its events (periodic or listed);
/// it records into "last" the time each event saw, and "seen" the input it saw.
class EventCounter : public LeafBlock {
 public:
  EventCounter(std::string name, double period, double offset) : LeafBlock(std::move(name)) {
    Init();
    DeclarePeriodicEvent(period, offset, Handler());
  }
  EventCounter(std::string name, std::vector<double> times) : LeafBlock(std::move(name)) {
    Init();
    DeclareEventTimes(std::move(times), Handler());
  }

 private:
  void Init() {
    DeclareDiscreteState(Eigen::Vector2d(0.0, -1.0));  // count, last time
    DeclareOutput(
        "count", 2,
        [](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) { y = c.discrete_state(); },
        Feedthrough::None());
  }
  static EventHandler Handler() {
    return [](const BlockContext& c, StateUpdate& next) {
      next.discrete()[0] = c.discrete_state()[0] + 1.0;
      next.discrete()[1] = c.time();
    };
  }
};

}  // namespace iac::testing
