#pragma once

#include <cstdint>
#include <string>

namespace iac {

/// Why Simulator::AdvanceTo returned.
enum class SimulationOutcome {
  kReachedEnd,        ///< time reached the requested end
  kStoppedByMonitor,  ///< the monitor asked to stop (message: its reason)
  kNonFinite,         ///< a state, derivative or port value became NaN or infinite
};

/// Counters accumulated over a Simulator's life.
struct SimulatorStatistics {
  std::int64_t steps_taken = 0;
  std::int64_t steps_rejected = 0;  ///< adaptive steps retried with a smaller step
  std::int64_t derivative_evaluations = 0;
  std::int64_t events_handled = 0;  ///< handler calls, timed and per-step
};

/// The report of one AdvanceTo call.
struct SimulationResult {
  SimulationOutcome outcome = SimulationOutcome::kReachedEnd;
  double time = 0.0;    ///< s, time when it returned
  std::string message;  ///< empty when the end was reached
  bool reached_end() const { return outcome == SimulationOutcome::kReachedEnd; }
};

}  // namespace iac
