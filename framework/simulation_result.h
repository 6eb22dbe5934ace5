#pragma once

#include <cstdint>
#include <string>

namespace iac {

/// Why Simulator::AdvanceTo returned. Every way a simulation can fail numerically ends as
/// one of these (never as an exception).
enum class SimulationOutcome {
  kReachedEnd,        ///< time reached the requested end
  kStoppedByMonitor,  ///< the monitor asked to stop (message: its reason)
  kNonFinite,         ///< a state, derivative, port value or event update became NaN or infinite
  kStepTooSmall,      ///< the adaptive integrator's step fell below min_step
  kNumericalFailure,  ///< a block reported a NumericalFailure (calc, derivative or event)
  kInterrupted,       ///< the caller asked to stop (Simulator::RequestStop, e.g. on SIGINT)
};

/// A short lowercase name of an outcome: "reached_end", "non_finite", ...
const char* OutcomeName(SimulationOutcome outcome);

/// Counters accumulated over a Simulator's life.
struct SimulatorStatistics {
  std::int64_t steps_taken = 0;
  std::int64_t steps_rejected = 0;  ///< adaptive steps retried with a smaller step
  std::int64_t derivative_evaluations = 0;
  std::int64_t events_handled = 0;  ///< handler calls: initialization, timed and per-step
};

/// The report of one AdvanceTo call.
struct SimulationResult {
  SimulationOutcome outcome = SimulationOutcome::kReachedEnd;
  double time = 0.0;    ///< s, time when it returned
  std::string where;    ///< the block, port or event that failed ("estimator.xbar", "integrator")
  std::string message;  ///< the whole report, naming `where` and the time; empty at the end
  bool reached_end() const { return outcome == SimulationOutcome::kReachedEnd; }
};

}  // namespace iac
