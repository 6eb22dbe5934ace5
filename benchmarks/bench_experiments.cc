// The cost of the framework on a whole experiment: the fig4-ext run (200 kg payload
// unknown, Integrated Adaptive Control, extended law, 10 s, 1 ms sampling, RK4 at 1 ms)
// through the block diagram, against a hand-fused loop that does the same arithmetic with
// the same Simbody calls and the same integrator but no framework. Both log nothing
// (log_period = t_end), both check divergence after every step as RunExperiment does.
// Target: BM_Fig4ExtDiagram / BM_Fig4ExtFused <= 1.15. The same for a spatial run,
// BM_Ets7IacDiagram / BM_Ets7IacFused (ETS-VII, pose task, free base, 410 kg target
// unknown, IAC with the composed extended law, 11.6 s).
//
// The cost of logging, on fig2 (10 s, 1 ms sampling) through RunExperiment, which
// streams the CSV to a temporary directory and accumulates the summary:
//   BM_Fig2LoggingOff       log_period = t_end (two rows)
//   BM_Fig2Logging100ms     a row every 100 ms
//   BM_Fig2Logging1ms       a row every 1 ms, the default (10001 rows, 7.3 MB of CSV)
//   BM_Fig2Logging1msNoCsv  a row every 1 ms to the summary only, no file
// 1ms - 1msNoCsv is the CSV's cost (formatting, buffer, write); 1msNoCsv - Off is the
// cost of evaluating the logged signals that nothing else needs (rho_G, x_true, ...)
// plus the Mux, the logger and the summary. Target: the logger's own part (the CSV, the
// Mux, the summary) at most 5% of BM_Fig2Logging1ms. BM_LogTableReadCsv reads that CSV
// back (iac plot's and the tests' path).
//
// The engines end to end, fig4-ext as `iac run` runs it on either plant:
//   BM_Fig4ExtRun/{simbody,mujoco}_log1ms      every signal group at 1 ms (as shipped:
//                                              `logging.signals: all`)
//   BM_Fig4ExtRun/{simbody,mujoco}_log10s      two rows
//   BM_Fig4ExtRunNoDiagnostics/..._log1ms      1 ms without loop_gain and true_model
//   BM_Fig4ExtRunDefaultSignals/..._log1ms     1 ms of the default groups (a scenario that
//                                              lists none, diagrams/scenario/signal_groups.h): only
//                                              what the loop computes anyway, no group that
//                                              evaluates the plant's dynamics at a row
//                                              (loop_gain, true_model, accelerations,
//                                              innovation: the estimator's z is the plant's
//                                              acceleration): the logger's own cost (the
//                                              Mux and the logged values on the
//                                              simulation's thread; the summary and the CSV
//                                              on its LogObserverThread)
// Targets: simbody / mujoco >= 3 at 1 ms; (DefaultSignals - log10s) / DefaultSignals <= 5%
// (README: Performance says what each part of the logging costs).
//
// `bench_experiments --check` runs each once and fails unless both end in the same state
// (it is a ctest test, so the fused loop cannot drift from what the diagram computes).

#include <benchmark/benchmark.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <boost/numeric/odeint.hpp>

#include "blocks/control/damped_least_squares.h"
#include "blocks/estimation/nominal_model.h"
#include "blocks/task_space.h"
#include "diagrams/experiment/experiment_diagram.h"
#include "diagrams/run/experiment_runner.h"
#include "diagrams/run/log_table.h"
#include "diagrams/scenario/scenario_path.h"
#include "diagrams/scenario/scenario_reader.h"
#include "diagrams/scenario/scenario_setup.h"
#include "diagrams/scenario/shipped_scenarios.h"
#include "framework/simulator.h"
#include "plant/model/task_kinematics.h"
#include "plant/plant_engine.h"
#include "plant/simbody/simbody_model.h"
#include "plant/simbody/simbody_system.h"

namespace iac {
namespace {

/// The shipped scenario `name` with `sets` applied (key paths, as `--set`).
Scenario Shipped(const std::string& name, const std::vector<std::string>& sets = {}) {
  YamlOverrides overrides;
  for (const std::string& set : sets) overrides.Add(set);
  return ScenarioReader::ReadFile(ScenarioFile(name), overrides);
}

Scenario Fig4Ext() {
  // The composed form is what the fused loop writes out; no logging cost on either side.
  return Shipped("fig4-ext", {"controller.extended_form=composed", "logging.period=10"});
}

/// The task pose of a simulation at its end, the figure both sides must agree on.
struct RunEnd {
  Eigen::VectorXd ee;
  double time;
};

/// The ETS-VII run with the target unknown, IAC and the composed extended law (11.6 s).
Scenario Ets7Iac() { return Shipped("ets7-iac-composed", {"logging.period=20"}); }

/// The diagram side: the Simulator on a fresh context of a built ExperimentDiagram, with
/// RunExperiment's divergence monitor.
class DiagramRun {
 public:
  explicit DiagramRun(const Scenario& config) : config_(config), experiment_(config) {}

  RunEnd Run() const {
    const Diagram& diagram = experiment_.diagram();
    Simulator simulator(diagram, nullptr, config_.integrator);
    const OutputPort& ee = experiment_.task_pose();
    const OutputPort& ee_des = experiment_.desired_pose();
    const OutputPort& torque = experiment_.torques();
    simulator.set_monitor([&](const Context& context) {
      // Divergence on the task position (a pose's quaternion part may flip sign).
      const Eigen::VectorXd& X = context.Eval(ee);
      const int p = X.size() == 7 ? 3 : static_cast<int>(X.size());
      MonitorVerdict verdict;
      verdict.stop = (X.tail(p) - context.Eval(ee_des).tail(p)).norm() > config_.divergence.error ||
                     context.Eval(torque).cwiseAbs().maxCoeff() > config_.divergence.torque;
      return verdict;
    });
    simulator.AdvanceTo(config_.duration);
    return {simulator.context().Eval(ee), simulator.context().time()};
  }

 private:
  Scenario config_;
  ExperimentDiagram experiment_;
};

/// The fused side: one loop over the same Simbody robot (locked payload), the same nominal
/// SimbodyModel, trajectory and damped least squares, with the information-form
/// estimator (eqs. 12-22 with z = [qdd_m; xdd_s]) and the extended law written out.
class FusedRun {
 public:
  explicit FusedRun(const Scenario& config)
      : config_(config),
        model_(LoadScenarioRobot(config)),
        robot_(TrueSetup(config, model_).robot, TrueSetup(config, model_).payloads,
               SimbodySystem::PayloadMode::kLockable),
        nominal_(NominalSetup(config, model_)),
        nominal_data_(nominal_.MakeData()),
        trajectory_(MakeScenarioTrajectory(config, "trajectory")),
        n_(robot_.num_joints()),
        nb_(model_.num_v() - n_),
        nbq_(model_.num_q() - n_),
        k_(TaskDimension(config.task.kind)),
        r_(n_ + 1),
        m_(n_ + nb_),
        nq_(robot_.default_state().getNQ()),
        nu_(robot_.default_state().getNU()),
        kinematics_(TaskKinematics::Sized(config.task.kind, nb_, n_)) {
    // xbar(0) from the nominal model at the initial state, as the diagram does.
    const Eigen::VectorXd q0 = InitialQ(config, model_);
    const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(nb_ + n_);
    xbar0_ = JointAndBaseEstimate(nominal_, q0, v0);
    const RobotSetup nominal = NominalSetup(config, model_);
    if (!nominal.task.offset.isApprox(Eigen::Isometry3d::Identity(), 0.0)) {
      throw std::invalid_argument("FusedRun: the task frame must be a robot frame (no offset)");
    }
    task_frame_ = nominal.task_frame_name();
  }

  RunEnd Run() const {
    using State = std::vector<double>;
    SimTK::State state = robot_.default_state();
    const Eigen::VectorXd q_true0 = InitialQ(config_, model_);
    for (int i = 0; i < q_true0.size(); ++i) state.updQ()[i] = q_true0[i];
    SimTK::Vector torques(nu_, 0.0);
    const int e = nq_ + nu_;  // the estimator's [Omega, Xi] follow the plant's [q; u]
    const int size = e + r_ * r_ + r_ * m_;
    State x(size, 0.0);
    for (int i = 0; i < nq_; ++i) x[i] = state.getQ()[i];
    for (int i = 0; i < nu_; ++i) x[nq_ + i] = state.getU()[i];
    const Eigen::MatrixXd Omega0 = Eigen::MatrixXd::Identity(r_, r_) / config_.adaptation.k0;
    Map(x, e, r_, r_) = Omega0;
    Map(x, e + r_ * r_, r_, m_) = Omega0 * Eigen::Map<const Eigen::MatrixXd>(xbar0_.data(), r_, m_);

    Eigen::VectorXd u_held = Eigen::VectorXd::Zero(n_), u_next(n_), c(r_), z(m_);
    Eigen::VectorXd q(nbq_ + n_), v(nb_ + n_), X(TaskPoseSize(config_.task.kind)), Xd(k_), Xdd(k_),
        d(k_), Xdd_c(k_);
    Eigen::MatrixXd Xbar(r_, m_), J(k_, m_), A(k_, n_);
    Eigen::LLT<Eigen::MatrixXd> llt(r_);
    auto realize_velocity = [&](const State& s) {
      for (int i = 0; i < nq_; ++i) state.updQ()[i] = s[i];
      for (int i = 0; i < nu_; ++i) state.updU()[i] = s[nq_ + i];
      robot_.system().realize(state, SimTK::Stage::Velocity);
    };
    auto system = [&](const State& s, State& dsdt, double) {
      realize_velocity(s);
      for (int i = 0; i < n_; ++i) torques[nb_ + i] = u_held[i];
      robot_.torques().setAllMobilityForces(state, torques);
      robot_.system().realize(state, SimTK::Stage::Acceleration);
      const SimTK::Vector& qdot = state.getQDot();
      const SimTK::Vector& udot = state.getUDot();
      for (int i = 0; i < nq_; ++i) dsdt[i] = qdot[i];
      for (int i = 0; i < nu_; ++i) dsdt[nq_ + i] = udot[i];
      c.head(n_) = u_held;
      c(n_) = 1.0;
      for (int i = 0; i < n_; ++i) z[i] = udot[nb_ + i];
      for (int i = 0; i < nb_; ++i) z[n_ + i] = udot[i];
      Map(dsdt, e, r_, r_).noalias() = c * c.transpose();            // Omega' = c c^T
      Map(dsdt, e + r_ * r_, r_, m_).noalias() = c * z.transpose();  // xi_i' = c z_i
    };
    auto estimate = [&](const State& s) {
      llt.compute(Map(s, e, r_, r_));
      Xbar = Map(s, e + r_ * r_, r_, m_);
      llt.solveInPlace(Xbar);
    };
    // The task point's position (the divergence monitor), from the true robot.
    const SimTK::Vec3 station = robot_.frame_pose(task_frame_).p();
    auto task_position = [&](const State& s) {
      realize_velocity(s);
      const SimTK::Vec3 a =
          robot_.frame_body(task_frame_).findStationLocationInGround(state, station);
      Eigen::VectorXd p(X.size() == 7 ? 3 : X.size());
      for (int i = 0; i < p.size(); ++i) p[i] = a[i];
      return p;
    };

    boost::numeric::odeint::runge_kutta4<State> rk4;
    const double sample = config_.controller.sample_period;
    const double reset = config_.adaptation.reset_period;
    const double h = config_.integrator.fixed_step;
    const Eigen::VectorXd& kp = config_.controller.kp;
    const Eigen::VectorXd& kv = config_.controller.kv;
    const DampedLeastSquares dls{*config_.controller.singular_threshold,
                                 *config_.controller.max_damping};
    const std::vector<double>& breakpoints = trajectory_->boundary_times();
    long long k_sample = 0, k_reset = 0;
    size_t k_break = 0;
    double t = 0.0;
    Eigen::VectorXd ee;
    for (;;) {
      // Timed events due at t, all from the pre-event state.
      const bool sample_due = k_sample * sample <= t;
      const bool reset_due = k_reset * reset <= t;
      while (k_break < breakpoints.size() && breakpoints[k_break] <= t) ++k_break;
      if (sample_due || reset_due) {
        estimate(x);
        if (sample_due) {
          // Eq. (50) and the extended law u = A^-1 (Xdd_c - d).
          for (int i = 0; i < q.size(); ++i) q[i] = x[i];
          for (int i = 0; i < v.size(); ++i) v[i] = x[nq_ + i];
          nominal_.CalcTaskKinematics(nominal_data_, q, v, &kinematics_);
          trajectory_->Evaluate(t, X, Xd, Xdd);
          PdCommand(kinematics_, X, Xd, Xdd, kp, kv, &Xdd_c);
          J.leftCols(n_) = kinematics_.J_m;
          J.rightCols(nb_) = kinematics_.J_s;
          A.noalias() = J * Xbar.topRows(n_).transpose();
          d = kinematics_.bias;
          d.noalias() += J * Xbar.row(n_).transpose();
          SolveDampedLeastSquares(A, Xdd_c - d, dls.threshold, dls.max_damping, true, u_next);
        }
        if (reset_due) {  // eq. (18): P = k0 I, xbar kept
          Map(x, e, r_, r_) = Omega0;
          Map(x, e + r_ * r_, r_, m_) = Xbar / config_.adaptation.k0;
          ++k_reset;
        }
        if (sample_due) {
          u_held = u_next;
          ++k_sample;
        }
      }
      // The divergence monitor.
      ee = task_position(x);
      trajectory_->Evaluate(t, X, Xd, Xdd);
      if ((ee - X.tail(ee.size())).norm() > config_.divergence.error ||
          u_held.cwiseAbs().maxCoeff() > config_.divergence.torque || t >= config_.duration) {
        break;
      }
      double t_stop = std::min({k_sample * sample, k_reset * reset, config_.duration});
      if (k_break < breakpoints.size()) t_stop = std::min(t_stop, breakpoints[k_break]);
      double step = h;
      if (t + step >= t_stop - 1e-9 * step) step = t_stop - t;
      rk4.do_step(system, x, t, step);
      t = (step == t_stop - t) ? t_stop : t + step;
    }
    for (int i = 0; i < q.size(); ++i) q[i] = x[i];
    for (int i = 0; i < v.size(); ++i) v[i] = x[nq_ + i];
    nominal_.CalcTaskKinematics(nominal_data_, q, v, &kinematics_);
    return {kinematics_.pose, t};
  }

 private:
  /// Eq. (50), as OperationalPdLaw: e = X - X_d, or for a pose [log(q q_d^-1); p - p_d].
  static void PdCommand(const TaskKinematics& actual, const Eigen::VectorXd& X_d,
                        const Eigen::VectorXd& Xd_d, const Eigen::VectorXd& Xdd_d,
                        const Eigen::VectorXd& kp, const Eigen::VectorXd& kv,
                        Eigen::VectorXd* Xdd_c) {
    Eigen::VectorXd e = actual.pose - X_d;
    if (X_d.size() == 7) {
      e.resize(6);
      e.head<3>() = AttitudeError(QuaternionFromWxyz(actual.pose.head<4>()),
                                  QuaternionFromWxyz(X_d.head<4>()));
      e.tail<3>() = actual.pose.tail<3>() - X_d.tail<3>();
    }
    *Xdd_c = Xdd_d - kv.cwiseProduct(actual.velocity - Xd_d) - kp.cwiseProduct(e);
  }

  static Eigen::Map<Eigen::MatrixXd> Map(std::vector<double>& s, int offset, int rows, int cols) {
    return Eigen::Map<Eigen::MatrixXd>(s.data() + offset, rows, cols);
  }
  static Eigen::Map<const Eigen::MatrixXd> Map(const std::vector<double>& s, int offset, int rows,
                                               int cols) {
    return Eigen::Map<const Eigen::MatrixXd>(s.data() + offset, rows, cols);
  }

  Scenario config_;
  RobotModel model_;
  SimbodySystem robot_;
  SimbodyModel nominal_;
  mutable DynamicsModelData nominal_data_;
  std::unique_ptr<EndEffectorTrajectory> trajectory_;
  int n_, nb_, nbq_, k_, r_, m_, nq_, nu_;
  std::string task_frame_;
  mutable TaskKinematics kinematics_;
  Eigen::VectorXd xbar0_;
};

void BM_Fig4ExtDiagram(benchmark::State& state) {
  const DiagramRun run(Fig4Ext());
  for (auto _ : state) benchmark::DoNotOptimize(run.Run().ee.data());
}
BENCHMARK(BM_Fig4ExtDiagram)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Fig4ExtFused(benchmark::State& state) {
  const FusedRun run(Fig4Ext());
  for (auto _ : state) benchmark::DoNotOptimize(run.Run().ee.data());
}
BENCHMARK(BM_Fig4ExtFused)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Ets7IacDiagram(benchmark::State& state) {
  const DiagramRun run(Ets7Iac());
  for (auto _ : state) benchmark::DoNotOptimize(run.Run().ee.data());
}
BENCHMARK(BM_Ets7IacDiagram)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Ets7IacFused(benchmark::State& state) {
  const FusedRun run(Ets7Iac());
  for (auto _ : state) benchmark::DoNotOptimize(run.Run().ee.data());
}
BENCHMARK(BM_Ets7IacFused)->Unit(benchmark::kMillisecond)->Iterations(3);

/// fig2 through RunExperiment with rows every `log_period` s, the CSV written to a
/// temporary directory (removed afterwards) unless `csv` is false.
void Fig2Logging(benchmark::State& state, double log_period, bool csv) {
  const Scenario config = Shipped("fig2", {"logging.period=" + std::to_string(log_period)});
  const std::string dir = std::filesystem::temp_directory_path().string() + "/bench_experiments_" +
                          std::to_string(getpid());
  double bytes = 0.0;
  for (auto _ : state) {
    const ExperimentRun run = RunExperiment(config, RunOptions::WritingTo(csv ? dir : ""));
    if (csv) bytes = static_cast<double>(std::filesystem::file_size(run.csv_path));
  }
  state.counters["csv_MB"] = bytes / 1e6;
  std::filesystem::remove_all(dir);
}

void BM_Fig2LoggingOff(benchmark::State& state) { Fig2Logging(state, 10.0, true); }
void BM_Fig2Logging100ms(benchmark::State& state) { Fig2Logging(state, 0.1, true); }
void BM_Fig2Logging1ms(benchmark::State& state) { Fig2Logging(state, 1e-3, true); }
void BM_Fig2Logging1msNoCsv(benchmark::State& state) { Fig2Logging(state, 1e-3, false); }
/// One run per repetition, ten repetitions, reported with their minimum (the machine's
/// other load only adds time): compare the _min rows, or run with
/// --benchmark_enable_random_interleaving=true to spread the load over all four.
void LoggingRuns(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(10);
  b->ComputeStatistics(
      "min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}
BENCHMARK(BM_Fig2LoggingOff)->Apply(LoggingRuns);
BENCHMARK(BM_Fig2Logging100ms)->Apply(LoggingRuns);
BENCHMARK(BM_Fig2Logging1ms)->Apply(LoggingRuns);
BENCHMARK(BM_Fig2Logging1msNoCsv)->Apply(LoggingRuns);

/// Which signal groups a fig4-ext benchmark run logs.
enum class LoggedSignals {
  kAll,            ///< every group (as shipped)
  kNoDiagnostics,  ///< all but loop_gain and true_model (the plant's H, J and [M | b])
  kDefault,        ///< the default groups: no plant dynamics evaluated at a row
};

/// fig4-ext end to end as `iac run fig4-ext --set plant=ENGINE --set log_period=P` runs it
/// (RunExperiment: the diagram built, 10 s simulated, the CSV streamed to a temporary
/// directory, the summary accumulated), logging the groups `signals` says; with rows every
/// 10 s (two rows) there is no logging to speak of. Simbody / MuJoCo at the same logging is
/// the engines' end-to-end ratio (target >= 3 at 1 ms); 1 ms / 10 s on one engine is the
/// cost of logging.
void Fig4ExtRun(benchmark::State& state, PlantEngine engine, double log_period,
                LoggedSignals signals) {
  std::vector<std::string> sets = {std::string("plant.engine=") + PlantEngineName(engine),
                                   "logging.period=" + std::to_string(log_period)};
  if (signals == LoggedSignals::kNoDiagnostics) {
    sets.push_back(
        "logging.signals=[tracking, torques, accelerations, momentum, state, "
        "payloads, singular, estimate, innovation]");
  } else if (signals == LoggedSignals::kDefault) {
    sets.push_back("logging.signals=default");
  }
  const Scenario config = Shipped("fig4-ext", sets);
  const std::string dir = std::filesystem::temp_directory_path().string() + "/bench_fig4ext_" +
                          std::to_string(getpid());
  for (auto _ : state) {
    const ExperimentRun run = RunExperiment(config, RunOptions::WritingTo(dir));
    if (run.summary.diverged) state.SkipWithError("fig4-ext diverged");
  }
  std::filesystem::remove_all(dir);
}
void BM_Fig4ExtRun(benchmark::State& state, PlantEngine engine, double log_period) {
  Fig4ExtRun(state, engine, log_period, LoggedSignals::kAll);
}
void BM_Fig4ExtRunNoDiagnostics(benchmark::State& state, PlantEngine engine) {
  Fig4ExtRun(state, engine, 1e-3, LoggedSignals::kNoDiagnostics);
}
void BM_Fig4ExtRunDefaultSignals(benchmark::State& state, PlantEngine engine) {
  Fig4ExtRun(state, engine, 1e-3, LoggedSignals::kDefault);
}
BENCHMARK_CAPTURE(BM_Fig4ExtRun, simbody_log1ms, PlantEngine::kSimbody, 1e-3)->Apply(LoggingRuns);
BENCHMARK_CAPTURE(BM_Fig4ExtRun, simbody_log10s, PlantEngine::kSimbody, 10.0)->Apply(LoggingRuns);
BENCHMARK_CAPTURE(BM_Fig4ExtRun, mujoco_log1ms, PlantEngine::kMujoco, 1e-3)->Apply(LoggingRuns);
BENCHMARK_CAPTURE(BM_Fig4ExtRun, mujoco_log10s, PlantEngine::kMujoco, 10.0)->Apply(LoggingRuns);
BENCHMARK_CAPTURE(BM_Fig4ExtRunNoDiagnostics, simbody_log1ms, PlantEngine::kSimbody)
    ->Apply(LoggingRuns);
BENCHMARK_CAPTURE(BM_Fig4ExtRunNoDiagnostics, mujoco_log1ms, PlantEngine::kMujoco)
    ->Apply(LoggingRuns);
BENCHMARK_CAPTURE(BM_Fig4ExtRunDefaultSignals, simbody_log1ms, PlantEngine::kSimbody)
    ->Apply(LoggingRuns);
BENCHMARK_CAPTURE(BM_Fig4ExtRunDefaultSignals, mujoco_log1ms, PlantEngine::kMujoco)
    ->Apply(LoggingRuns);

/// LogTable::ReadCsv on fig2's CSV (10001 rows x 37 columns, 7.3 MB), written once.
void BM_LogTableReadCsv(benchmark::State& state) {
  const std::string dir =
      std::filesystem::temp_directory_path().string() + "/bench_read_" + std::to_string(getpid());
  const std::string path = RunExperiment(Shipped("fig2"), RunOptions::WritingTo(dir)).csv_path;
  for (auto _ : state) benchmark::DoNotOptimize(LogTable::ReadCsv(path).num_rows());
  state.SetBytesProcessed(state.iterations() *
                          static_cast<int64_t>(std::filesystem::file_size(path)));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_LogTableReadCsv)->Unit(benchmark::kMillisecond);

/// Both sides of `scenario` once: same end time, task poses within 1e-9.
bool Agree(const std::string& name, const Scenario& scenario) {
  const RunEnd a = DiagramRun(scenario).Run();
  const RunEnd b = FusedRun(scenario).Run();
  const double gap = (a.ee - b.ee).norm();
  const Eigen::IOFormat row(12, Eigen::DontAlignCols, ", ", ", ", "", "", "(", ")");
  std::printf("%s diagram: t = %.6f s, ee = ", name.c_str(), a.time);
  std::cout << a.ee.transpose().format(row) << "\n";
  std::printf("%s fused:   t = %.6f s, ee = ", name.c_str(), b.time);
  std::cout << b.ee.transpose().format(row) << "\n";
  const bool same = a.time == b.time && gap < 1e-9;
  std::printf("%s: %s, task pose gap %.3g\n", name.c_str(), same ? "agree" : "DIFFER", gap);
  return same;
}

int Check() {
  const bool fig4 = Agree("fig4-ext", Fig4Ext());
  const bool ets7 = Agree("ets7-iac-composed", Ets7Iac());
  return fig4 && ets7 ? 0 : 1;
}

}  // namespace
}  // namespace iac

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--check") == 0) return iac::Check();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
