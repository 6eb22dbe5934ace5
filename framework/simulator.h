#pragma once

#include <atomic>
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
///   0. on the first call only: every initialization event fires, together (each reads
///      the initial context), before anything else.
///   loop:
///     1. timed events due at t (periodic t_k = offset + k*period, or listed) fire
///        together: each handler reads the same pre-event context, then the post-event
///        state is committed (Context::ApplyEvents); a change restarts the integrator.
///     2. per-step events fire (they see the post-event state); so do they at t0.
///     3. the monitor, if any, is called; it may stop the run. So may the interrupt flag.
///     4. if t == t_end: return. Events at t_end have fired; they do not fire again.
///     5. one integration step from t toward t_stop = min(next timed event, t_end); the
///        step is shortened to end exactly on t_stop, so no step crosses an event.
///        The step is checked for non-finite values.
/// One failure path: a NaN or infinity anywhere (state, derivative, output, event update),
/// an adaptive step below min_step, or a NumericalFailure thrown by a block ends the run
/// with its SimulationOutcome, the time, and a message naming the block, port or event;
/// AdvanceTo never throws for them. It throws only for misuse (t_end before the current
/// time, an unset root input). The same Context may be advanced again; a Context built
/// afresh from the same block runs the same simulation again.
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
  /// A flag polled after every step (e.g. set by a SIGINT handler): when true the run
  /// stops with outcome kInterrupted. nullptr (the default) for none.
  void set_interrupt_flag(const std::atomic<bool>* flag) { interrupt_ = flag; }

 private:
  class Stepper;
  void Initialize();
  double NextEventTime() const;
  void FireTimedEvents();
  void FirePerStepEvents();
  /// Steps 1-5 above until t_end or a stop; returns kReachedEnd or the stop's outcome.
  SimulationResult Loop(double t_end);

  const Block& root_;
  std::unique_ptr<Context> context_;
  SimulatorConfig config_;
  SimulatorStatistics statistics_;
  Monitor monitor_;
  const std::atomic<bool>* interrupt_ = nullptr;
  bool initialized_ = false;
  double last_per_step_time_;
  std::vector<long long> next_index_;  // per timed event: next k or list index
  std::vector<const Context::EventRef*> initialization_, timed_, per_step_, due_;
  std::unique_ptr<Stepper> stepper_;
};

}  // namespace iac
