#pragma once

#include <stdexcept>
#include <string>

#include "framework/simulation_result.h"

namespace iac {

/// A failure inside a simulation, located: its outcome kind, where it happened (a block
/// path, "block.port", "block: event 'name'" or "integrator"), the time, and the whole
/// message. Thrown by the Context and the integrator, caught by the Simulator, which turns
/// it into a SimulationResult; callers of Simulator never see it.
class SimulationFailure : public std::runtime_error {
 public:
  SimulationFailure(SimulationOutcome outcome, std::string where, double time,
                    const std::string& message)
      : std::runtime_error(message), outcome_(outcome), where_(std::move(where)), time_(time) {}

  SimulationOutcome outcome() const { return outcome_; }
  const std::string& where() const { return where_; }
  double time() const { return time_; }

 private:
  SimulationOutcome outcome_;
  std::string where_;
  double time_;
};

}  // namespace iac
