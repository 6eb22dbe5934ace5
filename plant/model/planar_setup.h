#pragma once

#include <optional>

#include <Eigen/Core>

#include "plant/model/robot_parameters.h"
#include "plant/model/robot_setup.h"

namespace iac {

/// The planar robot of `parameters` as a RobotSetup: RobotModel::FromParameters, the
/// point-mass payload "payload" on "tool" (Payload::PointMass with payload_mass and
/// payload_inertia) when payload_mass > 0, released at `release_time` if given, and the
/// planar-position task of "tool".
RobotSetup PlanarSetup(const RobotParameters& parameters,
                       std::optional<double> release_time = std::nullopt);

/// q(0) = [0, 0, 0, initial_joint_angles] (the base at the origin).
Eigen::VectorXd PlanarInitialQ(const RobotParameters& parameters);

}  // namespace iac
