#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/block.h"
#include "framework/context.h"
#include "framework/simulation_result.h"
#include "framework/simulator_config.h"

namespace iac {

/// What a monitor tells the simulator after each step.
struct MonitorVerdict {
  bool stop = false;
  std::string reason;
};
using Monitor = std::function<MonitorVerdict(const Context&)>;

/// Integrates a block's continuous state and handles its discrete events.
///
/// AdvanceTo(t_end), with t the context's time:
///   loop:
///     1. timed events due at t (periodic t_k = offset + k*period, or listed) fire
///        together: each handler reads the same pre-event context, then the post-event
///        state is committed (Context::ApplyEvents); a change restarts the integrator.
///     2. per-step events fire (they see the post-event state); so do they at t0.
///     3. the monitor, if any, is called; it may stop the run.
///     4. if t == t_end: return. Events at t_end have fired; they do not fire again.
///     5. one integration step from t toward t_stop = min(next timed event, t_end); the
///        step is shortened to end exactly on t_stop, so no step crosses an event.
///        The step is checked for non-finite values.
/// Any NaN or infinity (state, derivative, output, event) ends the run with outcome
/// kNonFinite and a message naming the block and port. The same Context may be advanced
/// again; a Context built afresh from the same block runs the same simulation again.
class Simulator {
 public:
  /// Simulates `root` from `context` (by default, its default context).
  explicit Simulator(const Block& root, std::unique_ptr<Context> context = nullptr,
                     SimulatorConfig config = {});
  ~Simulator();

  SimulationResult AdvanceTo(double t_end);

  const Context& context() const { return *context_; }
  Context& mutable_context() { return *context_; }
  const SimulatorConfig& config() const { return config_; }
  const SimulatorStatistics& statistics() const { return statistics_; }
  /// Called after every step (and at the initial time); may stop the run.
  void set_monitor(Monitor monitor) { monitor_ = std::move(monitor); }

 private:
  class Stepper;
  void Initialize();
  double NextEventTime() const;
  void FireTimedEvents();
  void FirePerStepEvents();
  double Step(double t_stop);

  const Block& root_;
  std::unique_ptr<Context> context_;
  SimulatorConfig config_;
  SimulatorStatistics statistics_;
  Monitor monitor_;
  bool initialized_ = false;
  double last_per_step_time_;
  std::vector<long long> next_index_;  // per timed event: next k or list index
  std::vector<const Context::EventRef*> timed_, per_step_, due_;
  std::unique_ptr<Stepper> stepper_;
};

}  // namespace iac
