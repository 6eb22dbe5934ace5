#include "diagrams/experiment/experiment_diagram.h"

#include <algorithm>
#include <stdexcept>

#include "diagrams/experiment/controller_diagram.h"
#include "diagrams/experiment/instrumentation_diagram.h"
#include "diagrams/scenario/scenario_path.h"
#include "framework/diagram_builder.h"
#include "plant/make_plant.h"

namespace iac {

namespace {

/// The root diagram's name: the scenario's, each '.' (allowed in a scenario's name, a file
/// name, but a block name's separator of ports in a path) written '_'.
std::string DiagramName(std::string scenario_name) {
  std::replace(scenario_name.begin(), scenario_name.end(), '.', '_');
  return scenario_name;
}

/// Connects every exported input of `consumer` to the signal of the same name.
void ConnectByName(DiagramBuilder& builder, const Block& consumer,
                   const std::map<std::string, const OutputPort*>& signals) {
  for (int i = 0; i < consumer.num_inputs(); ++i) {
    const InputPort& input = consumer.input(i);
    const auto it = signals.find(input.name());
    if (it == signals.end()) {
      throw std::logic_error("ExperimentDiagram: no signal '" + input.name() + "' for '" +
                             input.path() + "'");
    }
    builder.Connect(*it->second, input);
  }
}

}  // namespace

const std::map<std::string, std::string>& ExperimentDiagram::SignalSymbols() {
  static const std::map<std::string, std::string> symbols{
      {"trajectory.X_d", "X_d"},
      {"trajectory.Xd_d", "Xd_d"},
      {"trajectory.Xdd_d", "Xdd_d"},
      {"plant.ee_pose", "X"},
      {"plant.ee_velocity", "Xd"},
      {"plant.ee_acceleration", "Xdd"},
      {"plant.q", "q"},
      {"plant.v", "qd"},
      {"plant.qd_m", "qd_m"},
      {"plant.qdd_m", "qdd"},
      {"plant.xd_s", "xd_s"},
      {"plant.xdd_s", "xdd_s"},
      {"controller.u", "u"},
      {"controller/pd.Xdd_c", "Xdd_c"},
      {"controller/estimator.xbar", "xbar"},
      {"controller/model.x", "xbar"},
      {"controller/model.x_extended", "xbar"},
      {"controller/inverse.H", "H"},
      {"controller/inverse.V", "V"},
      {"controller/model.H", "H"},
      {"controller/model.V", "V"},
      {"controller/hold.y", "u"},
      {"controller/law.u", "u_c"},
  };
  return symbols;
}

ExperimentDiagram::ExperimentDiagram(const Scenario& scenario, const PathPolicy& policy)
    : scenario_(scenario), robot_(ScenarioRobot(scenario, policy)) {
  const RobotSetup truth = TrueSetup(scenario_, *robot_);
  const RobotSetup nominal = NominalSetup(scenario_, *robot_);
  const Eigen::VectorXd q0 = InitialQ(scenario_, *robot_), v0 = InitialV(scenario_, *robot_);

  DiagramBuilder b(DiagramName(scenario_.name));
  auto& trajectory = b.AddBlock(MakeScenarioTrajectory(scenario_, "trajectory"));
  auto& controller = b.AddBlock(MakeControllerDiagram(scenario_, nominal, q0, v0));
  auto& plant = b.AddBlock(MakePlant(scenario_.plant, "plant", truth, q0, v0));
  Instrumentation instrumentation = MakeInstrumentation(scenario_, truth);
  auto& instruments = b.AddBlock(std::move(instrumentation.diagram));
  logger_ = instrumentation.logger;
  column_names_ = instrumentation.column_names;
  summary_logger_ = instrumentation.summary_logger;
  summary_end_logger_ = instrumentation.summary_end_logger;
  summary_column_names_ = instrumentation.summary_column_names;

  const std::map<std::string, const OutputPort*> signals{
      {"X_d", &trajectory.output("X_d")},
      {"Xd_d", &trajectory.output("Xd_d")},
      {"Xdd_d", &trajectory.output("Xdd_d")},
      {"X", &plant.output("ee_pose")},
      {"Xd", &plant.output("ee_velocity")},
      {"Xdd", &plant.output("ee_acceleration")},
      {"q", &plant.output("q")},
      {"v", &plant.output("v")},
      {"q_m", &plant.output("q_m")},
      {"qd_m", &plant.output("qd_m")},
      {"qd", &plant.output("qd_m")},
      {"qdd", &plant.output("qdd_m")},
      {"x_s", &plant.output("x_s")},
      {"xd_s", &plant.output("xd_s")},
      {"xdd_s", &plant.output("xdd_s")},
      {"momentum", &plant.output("momentum")},
      {"payload_poses", &plant.output("payload_poses")},
      {"H", &plant.output("H")},
      {"J", &plant.output("J")},
      {"x_true", &plant.output("x_true")},
      {"u", &controller.output("u")},
      {"singular", &controller.output("singular")},
      {"xbar", &controller.output("xbar")},
  };
  ConnectByName(b, controller, signals);
  b.Connect(controller.output("u"), plant.input("u"));
  std::map<std::string, const OutputPort*> all = signals;
  if (scenario_.adaptation.kind == AdaptationKind::kIntegrated) {
    all["innovation"] = &controller.output("innovation");
  }
  ConnectByName(b, instruments, all);
  diagram_ = b.Build();
}

const OutputPort& ExperimentDiagram::task_pose() const {
  return diagram_->child("plant").output("ee_pose");
}
const OutputPort& ExperimentDiagram::desired_pose() const {
  return diagram_->child("trajectory").output("X_d");
}
const OutputPort& ExperimentDiagram::torques() const {
  return diagram_->child("controller").output("u");
}
const OutputPort& ExperimentDiagram::estimate() const {
  return diagram_->child("controller").output("xbar");
}
const OutputPort& ExperimentDiagram::true_parameters() const {
  return diagram_->child("plant").output("x_true");
}

}  // namespace iac
