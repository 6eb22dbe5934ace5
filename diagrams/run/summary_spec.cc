#include "diagrams/run/summary_spec.h"

namespace iac {

SummarySpec SummarySpec::Of(const Scenario& scenario, const RobotSetup& truth) {
  SummarySpec spec;
  spec.adaptive = scenario.adaptation.kind == AdaptationKind::kIntegrated;
  spec.total_mass = truth.robot.total_mass();
  for (const Payload& p : truth.payloads) spec.total_mass += p.mass_properties.mass;
  spec.reach = 0.0;
  const std::vector<RobotJoint>& joints = truth.robot.joints();
  for (size_t i = 1; i < joints.size(); ++i) spec.reach += joints[i].pose.translation().norm();
  spec.reach +=
      (truth.robot.frame(truth.task_frame_name()).pose * truth.task.offset).translation().norm();
  spec.obstacles = scenario.path.obstacles;
  return spec;
}

}  // namespace iac
