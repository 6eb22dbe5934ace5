#pragma once

#include <functional>
#include <string>
#include <vector>

namespace iac {

class BlockContext;
class StateUpdate;

/// Called when an event fires: reads the pre-event context, writes the post-event state.
using EventHandler = std::function<void(const BlockContext& pre, StateUpdate& next)>;

/// When an event fires.
enum class EventTrigger {
  kInitialization,  ///< once, when a simulation starts, before anything else
  kPeriodic,        ///< at t_k = offset + k * period, k = 0, 1, ... (computed, never accumulated)
  kTimes,           ///< at each time of an explicit list (e.g. covariance resets t_r, a release)
  kPerStep,         ///< after every integration step (and once at the initial time)
};

/// An event declared by a leaf block. The simulator never integrates across a timed event:
/// a step ends exactly on it (so an event with an empty handler marks a discontinuity).
struct Event {
  std::string name;  ///< names the event in messages, e.g. "reset", "release"
  EventTrigger trigger = EventTrigger::kPerStep;
  double period = 0.0;        ///< s, kPeriodic only
  double offset = 0.0;        ///< s, kPeriodic only
  std::vector<double> times;  ///< s, sorted ascending, kTimes only
  EventHandler handler;       ///< may be empty: the event only marks a step boundary
};

}  // namespace iac
