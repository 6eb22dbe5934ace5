#include "framework/simulation_result.h"

namespace iac {

const char* OutcomeName(SimulationOutcome outcome) {
  switch (outcome) {
    case SimulationOutcome::kReachedEnd:
      return "reached_end";
    case SimulationOutcome::kStoppedByMonitor:
      return "stopped_by_monitor";
    case SimulationOutcome::kNonFinite:
      return "non_finite";
    case SimulationOutcome::kStepTooSmall:
      return "step_too_small";
    case SimulationOutcome::kNumericalFailure:
      return "numerical_failure";
    case SimulationOutcome::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

}  // namespace iac
