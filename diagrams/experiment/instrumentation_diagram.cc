#include "diagrams/experiment/instrumentation_diagram.h"

#include <algorithm>

#include "blocks/diagnostics/measurement_residual.h"
#include "blocks/diagnostics/spacecraft_loop_gain.h"
#include "diagrams/experiment/controller_diagram.h"
#include "diagrams/scenario/signal_groups.h"
#include "framework/diagram_builder.h"
#include "framework/primitives/demux.h"
#include "framework/primitives/mux.h"

namespace iac {

namespace {

/// Columns of an estimate laid out [x_1; x_2; ...] with x_i = [row i of the matrix; bias i]:
/// M_hat_11, M_hat_12, b_hat_1, M_hat_21, ... (1-based).
std::vector<std::string> EstimateNames(const std::string& m, const std::string& b, int n,
                                       int rows) {
  std::vector<std::string> names;
  for (int i = 1; i <= rows; ++i) {
    for (int j = 1; j <= n; ++j) names.push_back(m + std::to_string(i) + std::to_string(j));
    names.push_back(b + std::to_string(i));
  }
  return names;
}

/// Gathers the logged signals: exported inputs into a Mux in front of one SignalLogger,
/// named `logger` (its Mux `logger`_signals).
class LogWiring {
 public:
  LogWiring(DiagramBuilder& builder, std::string logger)
      : builder_(builder), logger_(std::move(logger)) {}

  /// Logs the diagram input `name` (size = names.size()) under `names`.
  void Input(const std::string& name, std::vector<std::string> names) {
    inputs_.emplace_back(name, static_cast<int>(names.size()));
    names_.insert(names_.end(), names.begin(), names.end());
  }
  /// Logs an output of a block of the instrumentation.
  void Output(const OutputPort& port, std::vector<std::string> names) {
    outputs_.emplace_back(&port, static_cast<int>(inputs_.size()));
    inputs_.emplace_back("", static_cast<int>(names.size()));
    names_.insert(names_.end(), names.begin(), names.end());
  }

  const SignalLogger& Build(double period) {
    std::vector<int> sizes;
    for (const auto& input : inputs_) sizes.push_back(input.second);
    auto& mux = builder_.Add<Mux>(logger_ + "_signals", sizes);
    for (size_t k = 0; k < inputs_.size(); ++k) {
      if (!inputs_[k].first.empty()) {
        builder_.ExportInput(mux.input(static_cast<int>(k)), inputs_[k].first);
      }
    }
    for (const auto& [port, k] : outputs_) builder_.Connect(*port, mux.input(k));
    auto& logger = builder_.Add<SignalLogger>(logger_, names_, period);
    builder_.Connect(mux.output("y"), logger.input("u"));
    return logger;
  }
  const std::vector<std::string>& names() const { return names_; }

 private:
  DiagramBuilder& builder_;
  std::string logger_;
  std::vector<std::pair<std::string, int>> inputs_;  // exported name ("" for Output), size
  std::vector<std::pair<const OutputPort*, int>> outputs_;
  std::vector<std::string> names_;
};

/// Builds the instrumentation; one member function per group that needs blocks.
class InstrumentationBuild {
 public:
  InstrumentationBuild(const Scenario& scenario, const RobotSetup& truth)
      : s_(scenario),
        truth_(truth),
        b_("instrumentation"),
        log_(b_, "log"),
        summary_(b_, "summary"),
        summary_end_(b_, "summary_end"),
        n_(truth.robot.num_joints()),
        nb_(truth.robot.num_v() - n_),
        k_(TaskDimension(scenario.task.kind)),
        composed_(scenario.controller.law == ControlLaw::kExtended && !UsesDirectForm(scenario)) {}

  Instrumentation Build() {
    for (const std::string& group : s_.logging.signals) AddGroup(group, log_);
    for (const std::string& group : SummarySignalGroups(s_.logging.signals))
      AddGroup(group, summary_);
    Instrumentation out;
    out.logger = &log_.Build(s_.logging.period);
    out.column_names = log_.names();
    out.summary_logger = &summary_.Build(s_.controller.sample_period);
    out.summary_column_names = summary_.names();
    if (s_.adaptation.kind == AdaptationKind::kIntegrated && !UsesDirectForm(s_)) {
      AddGroup("estimate", summary_end_);
      AddGroup("true_model", summary_end_);
      out.summary_end_logger = &summary_end_.Build(s_.duration);
    }
    out.diagram = b_.Build();
    return out;
  }

 private:
  /// Adds the signals of `group` to the logger `log`.
  void AddGroup(const std::string& group, LogWiring& log) {
    const TaskKind kind = s_.task.kind;
    if (group == "tracking") {
      log.Input("X", TaskPoseColumns(kind));
      log.Input("X_d", SuffixedColumns(TaskPoseColumns(kind), "_des"));
      log.Input("Xd", TaskVelocityColumns(kind));
      log.Input("Xd_d", SuffixedColumns(TaskVelocityColumns(kind), "_des"));
    } else if (group == "torques") {
      log.Input("u", IndexedColumns("u_", n_));
    } else if (group == "accelerations") {
      log.Input("qdd", IndexedColumns("qdd_", n_));
    } else if (group == "momentum") {
      log.Input("momentum",
                truth_.robot.base_kind() == BaseKind::kPlanar
                    ? std::vector<std::string>{"L_z", "p_x", "p_y"}
                    : std::vector<std::string>{"L_x", "L_y", "L_z", "p_x", "p_y", "p_z"});
    } else if (group == "state") {
      log.Input("q_m", IndexedColumns("q_", n_));
      if (nb_ > 0) log.Input("x_s", BaseColumns(truth_.robot.base_kind()));
    } else if (group == "payloads") {
      AddPayloads(log);
    } else if (group == "loop_gain") {
      log.Output(LoopGain(), {"rho_G"});
    } else if (group == "singular") {
      log.Input("singular", {"singular"});
    } else if (group == "estimate") {
      AddEstimate(log);
    } else if (group == "true_model") {
      log.Input("x_true", EstimateNames("M_", "b_", n_, n_));
    } else if (group == "innovation") {
      AddInnovation(log);
    }
  }

  /// The loop gain's block, added on first use (the CSV and the summary may both log it).
  const OutputPort& LoopGain() {
    if (loop_gain_ == nullptr) {
      auto& gain = b_.Add<SpacecraftLoopGain>("loop_gain", nb_, n_, k_);
      b_.ExportInput(gain.input("H"), "H");
      b_.ExportInput(gain.input("J"), "J");
      loop_gain_ = &gain.output("rho");
    }
    return *loop_gain_;
  }

  void AddPayloads(LogWiring& log) {
    std::vector<std::string> names;
    for (const Payload& p : truth_.payloads) {
      const std::vector<std::string> pose = PayloadPoseColumns(p.name);
      names.insert(names.end(), pose.begin(), pose.end());
    }
    if (!names.empty()) log.Input("payload_poses", names);
  }

  void AddEstimate(LogWiring& log) {
    if (UsesDirectForm(s_)) {
      log.Input("xbar", EstimateNames("A_hat_", "d_hat_", n_, k_));
    } else if (composed_) {  // the joint rows only
      if (xbar_joint_ == nullptr) {
        auto& split = b_.Add<Demux>("xbar_joint", std::vector<int>{n_ * (n_ + 1), nb_ * (n_ + 1)});
        b_.ExportInput(split.input("u"), "xbar");
        xbar_joint_ = &split.output("y0");
      }
      log.Output(*xbar_joint_, EstimateNames("M_hat_", "b_hat_", n_, n_));
    } else {
      log.Input("xbar", EstimateNames("M_hat_", "b_hat_", n_, n_));
    }
  }

  void AddInnovation(LogWiring& log) {
    const bool adaptive = s_.adaptation.kind == AdaptationKind::kIntegrated;
    const OutputPort* innovation = nullptr;
    if (adaptive && !composed_) {
      log.Input("innovation", IndexedColumns("innov_", UsesDirectForm(s_) ? k_ : n_));
      return;
    }
    const int m = composed_ ? n_ + nb_ : n_;
    if (adaptive) {
      auto& split = b_.Add<Demux>("innovation_joint", std::vector<int>{n_, nb_});
      b_.ExportInput(split.input("u"), "innovation");
      innovation = &split.output("y0");
    } else {  // the nominal model's residual of eq. (12)
      auto& residual = b_.Add<MeasurementResidual>("residual", n_, m);
      b_.ExportInput(residual.input("u"), "u");
      b_.ExportInput(residual.input("xbar"), "xbar");
      if (composed_) {
        auto& z = b_.Add<Mux>("z", std::vector<int>{n_, nb_});
        b_.ExportInput(z.input("u0"), "qdd");
        b_.ExportInput(z.input("u1"), "xdd_s");
        b_.Connect(z.output("y"), residual.input("z"));
        auto& split = b_.Add<Demux>("innovation_joint", std::vector<int>{n_, nb_});
        b_.Connect(residual.output("residual"), split.input("u"));
        innovation = &split.output("y0");
      } else {
        b_.ExportInput(residual.input("z"), "qdd");
        innovation = &residual.output("residual");
      }
    }
    log.Output(*innovation, IndexedColumns("innov_", n_));
  }

  const Scenario& s_;
  const RobotSetup& truth_;
  DiagramBuilder b_;
  LogWiring log_, summary_, summary_end_;
  int n_, nb_, k_;
  bool composed_;
  const OutputPort* loop_gain_ = nullptr;
  const OutputPort* xbar_joint_ = nullptr;  // the composed estimate's joint rows
};

}  // namespace

Instrumentation MakeInstrumentation(const Scenario& scenario, const RobotSetup& truth) {
  return InstrumentationBuild(scenario, truth).Build();
}

}  // namespace iac
