#include "plant/model/planar_setup.h"

namespace iac {

RobotSetup PlanarSetup(const RobotParameters& parameters, std::optional<double> release_time) {
  RobotSetup setup{RobotModel::FromParameters(parameters), {}, {}};
  if (parameters.payload_mass > 0.0) {
    Payload payload =
        Payload::PointMass("payload", "tool", parameters.payload_mass, parameters.payload_inertia);
    payload.release_time = release_time;
    setup.payloads.push_back(payload);
  }
  setup.task.kind = TaskKind::kPlanarPosition;
  setup.task.frame = "tool";
  return setup;
}

Eigen::VectorXd PlanarInitialQ(const RobotParameters& parameters) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(3 + parameters.num_joints());
  q.tail(parameters.num_joints()) = parameters.initial_joint_angles;
  return q;
}

}  // namespace iac
