#include "framework/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <boost/numeric/odeint.hpp>

#include "framework/leaf_block.h"
#include "framework/number_text.h"
#include "framework/simulation_failure.h"

namespace iac {

namespace odeint = boost::numeric::odeint;

namespace {

using State = std::vector<double>;

}  // namespace

/// The Boost.Odeint steppers behind Simulator, on a std::vector<double> copy of the
/// context's continuous state (its buffers are allocated once).
class Simulator::Stepper {
 public:
  Stepper(Context& context, const SimulatorConfig& config, SimulatorStatistics& stats)
      : context_(context),
        config_(config),
        stats_(stats),
        x_(context.continuous_state().data(),
           context.continuous_state().data() + context.continuous_state().size()),
        controlled_(odeint::make_controlled(config.abs_tol, config.rel_tol, config.max_step,
                                            odeint::runge_kutta_dopri5<State>())),
        dt_(config.initial_step) {}

  /// Takes one step from the context's time toward t_stop; returns the new time.
  double Step(double t_stop) {
    const double t = context_.time();
    auto system = [this](const State& x, State& dxdt, double time) {
      context_.SetTimeAndContinuousState(time, x.data());
      context_.CalcTimeDerivatives(Eigen::Map<Eigen::VectorXd>(dxdt.data(), dxdt.size()));
      ++stats_.derivative_evaluations;
    };
    double t_new;
    if (config_.integrator == IntegrationScheme::kRungeKutta4) {
      double h = config_.fixed_step;
      // Land exactly on t_stop; never leave a sliver of a step before it.
      if (t + h >= t_stop - 1e-9 * h) h = t_stop - t;
      rk4_.do_step(system, x_, t, h);
      t_new = (h == t_stop - t) ? t_stop : t + h;
    } else {
      t_new = StepAdaptive(system, t, t_stop);
    }
    ++stats_.steps_taken;
    context_.SetTimeAndContinuousState(t_new, x_.data());
    context_.CheckContinuousStateFinite();
    return t_new;
  }

  /// The context's state changed outside the integrator (an event): take it, and forget
  /// the derivative the FSAL stepper kept.
  void Restart() {
    const auto& xc = context_.continuous_state();
    std::copy(xc.data(), xc.data() + xc.size(), x_.begin());
    controlled_.reset();
  }

 private:
  template <class System>
  double StepAdaptive(System& system, double t, double t_stop) {
    for (;;) {
      const bool to_stop = t + dt_ >= t_stop;
      double h = to_stop ? t_stop - t : dt_;
      double time = t;
      const odeint::controlled_step_result r = controlled_.try_step(system, x_, time, h);
      if (r == odeint::success) {
        // h now holds the proposed next step.
        dt_ = std::min(h, config_.max_step);
        return to_stop ? t_stop : time;
      }
      ++stats_.steps_rejected;
      dt_ = h;
      if (dt_ < config_.min_step) {
        throw SimulationFailure(SimulationOutcome::kStepTooSmall, "integrator", t,
                                "the adaptive step fell to " + NumberText(dt_) +
                                    " s at t = " + NumberText(t) +
                                    " s, below min_step = " + NumberText(config_.min_step) +
                                    " s; loosen abs_tol/rel_tol or lower min_step");
      }
    }
  }

  Context& context_;
  const SimulatorConfig& config_;
  SimulatorStatistics& stats_;
  State x_;
  odeint::runge_kutta4<State> rk4_;
  odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<State>> controlled_;
  double dt_;
};

Simulator::Simulator(const Block& root, std::unique_ptr<Context> context, SimulatorConfig config)
    : root_(root), context_(std::move(context)), config_(config) {
  if (!context_) context_ = root_.CreateDefaultContext();
  if (&context_->root() != &root_) {
    throw std::invalid_argument("Simulator: the context was created for '" +
                                context_->root().name() + "', not for '" + root_.name() + "'");
  }
  const bool rk4 = config_.integrator == IntegrationScheme::kRungeKutta4;
  if (rk4 && !(config_.fixed_step > 0.0)) {
    throw std::invalid_argument("SimulatorConfig: fixed_step must be > 0 s");
  }
  if (!rk4 && !(config_.abs_tol > 0.0 && config_.rel_tol >= 0.0 && config_.min_step > 0.0 &&
                config_.max_step >= config_.min_step && config_.initial_step > 0.0)) {
    throw std::invalid_argument(
        "SimulatorConfig: the adaptive integrator needs abs_tol > 0, rel_tol >= 0, "
        "initial_step > 0 and max_step >= min_step > 0");
  }
}

Simulator::~Simulator() = default;

void Simulator::Initialize() {
  const double t0 = context_->time();
  for (const Context::EventRef& e : context_->events()) {
    if (e.event->trigger == EventTrigger::kInitialization) {
      initialization_.push_back(&e);
      continue;
    }
    if (e.event->trigger == EventTrigger::kPerStep) {
      per_step_.push_back(&e);
      continue;
    }
    timed_.push_back(&e);
    if (e.event->trigger == EventTrigger::kPeriodic) {
      // First k with offset + k * period >= t0.
      long long k = std::max(
          0LL, static_cast<long long>(std::ceil((t0 - e.event->offset) / e.event->period)));
      while (k > 0 && e.event->offset + (k - 1) * e.event->period >= t0) --k;  // rounding
      while (e.event->offset + k * e.event->period < t0) ++k;
      next_index_.push_back(k);
    } else {
      const auto& times = e.event->times;
      next_index_.push_back(std::lower_bound(times.begin(), times.end(), t0) - times.begin());
    }
  }
  due_.reserve(timed_.size() + per_step_.size());
  stepper_ = std::make_unique<Stepper>(*context_, config_, statistics_);
  last_per_step_time_ = -std::numeric_limits<double>::infinity();
  initialized_ = true;
}

double Simulator::NextEventTime() const {
  double next = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < timed_.size(); ++i) {
    const Event& e = *timed_[i]->event;
    if (e.trigger == EventTrigger::kPeriodic) {
      next = std::min(next, e.offset + next_index_[i] * e.period);
    } else if (next_index_[i] < static_cast<long long>(e.times.size())) {
      next = std::min(next, e.times[next_index_[i]]);
    }
  }
  return next;
}

void Simulator::FireTimedEvents() {
  const double t = context_->time();
  due_.clear();
  for (size_t i = 0; i < timed_.size(); ++i) {
    const Event& e = *timed_[i]->event;
    const double t_k = e.trigger == EventTrigger::kPeriodic
                           ? e.offset + next_index_[i] * e.period
                           : (next_index_[i] < static_cast<long long>(e.times.size())
                                  ? e.times[next_index_[i]]
                                  : std::numeric_limits<double>::infinity());
    if (t_k <= t) {
      due_.push_back(timed_[i]);
      ++next_index_[i];
    }
  }
  if (due_.empty()) return;
  context_->ApplyEvents(due_);
  statistics_.events_handled += static_cast<std::int64_t>(due_.size());
  // A timed event marks a discontinuity even when it changes no state (a trajectory
  // breakpoint): the integrator restarts there.
  stepper_->Restart();
}

void Simulator::FirePerStepEvents() {
  const double t = context_->time();
  if (per_step_.empty() || t == last_per_step_time_) return;
  last_per_step_time_ = t;
  const bool changed = context_->ApplyEvents(per_step_);
  statistics_.events_handled += static_cast<std::int64_t>(per_step_.size());
  if (changed) stepper_->Restart();
}

SimulationResult Simulator::Loop(double t_end) {
  SimulationResult result;
  for (;;) {
    FireTimedEvents();
    FirePerStepEvents();
    if (monitor_) {
      MonitorVerdict verdict = monitor_(*context_);
      if (verdict.stop) {
        result.outcome = SimulationOutcome::kStoppedByMonitor;
        result.where = "monitor";
        result.message = verdict.reason;
        return result;
      }
    }
    if (interrupt_ != nullptr && interrupt_->load(std::memory_order_relaxed)) {
      result.outcome = SimulationOutcome::kInterrupted;
      result.where = "interrupt";
      result.message = "interrupted at t = " + NumberText(context_->time()) + " s";
      return result;
    }
    if (context_->time() >= t_end) return result;
    stepper_->Step(std::min(NextEventTime(), t_end));
  }
}

SimulationResult Simulator::AdvanceTo(double t_end) {
  if (!(t_end >= context_->time())) {
    throw std::invalid_argument("Simulator::AdvanceTo: t_end = " + NumberText(t_end) +
                                " s is before the current time " + NumberText(context_->time()) +
                                " s");
  }
  SimulationResult result;
  try {
    if (!initialized_) {
      Initialize();
      if (!initialization_.empty()) {
        context_->ApplyEvents(initialization_);
        statistics_.events_handled += static_cast<std::int64_t>(initialization_.size());
      }
    }
    stepper_->Restart();  // the caller or the initialization may have changed the state
    result = Loop(t_end);
  } catch (const SimulationFailure& failure) {
    result.outcome = failure.outcome();
    result.where = failure.where();
    result.message = failure.what();
  }
  result.time = context_->time();
  return result;
}

}  // namespace iac
