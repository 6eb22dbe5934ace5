#pragma once

#include <Eigen/Core>

namespace iac {

/// The post-event state of one block, written by its event handlers. It starts equal to
/// the pre-event state; a handler overwrites what the event changes. Every handler due at
/// the same time reads the same pre-event state (from its BlockContext) and writes here.
class StateUpdate {
 public:
  StateUpdate(double* continuous, int num_continuous, double* discrete, int num_discrete)
      : continuous_(continuous, num_continuous), discrete_(discrete, num_discrete) {}

  /// x+ of the block's continuous state (a change here restarts the integrator).
  Eigen::Map<Eigen::VectorXd>& continuous() { return continuous_; }
  /// x+ of the block's discrete state.
  Eigen::Map<Eigen::VectorXd>& discrete() { return discrete_; }

 private:
  Eigen::Map<Eigen::VectorXd> continuous_;
  Eigen::Map<Eigen::VectorXd> discrete_;
};

}  // namespace iac
