#pragma once

#include <iosfwd>

#include <Eigen/Core>

#include "plant/model/robot_setup.h"

namespace iac {

/// The summary `iac robot FILE.urdf` prints, for a user to check a robot before flying it:
/// degrees of freedom and base kind; total mass and centre of mass at q0; each body's mass,
/// centre of mass and central inertia (principal moments) and each joint's type, axis and
/// limits; the task frame and its pose at q0; the condition number of the reduced inertia
/// H_m of eq. (46) at q0; and every warning of the model. SI units, frames as
/// plant/model/coordinates.h. q0 must have the model's num_q() entries.
void WriteRobotReport(const RobotSetup& setup, const Eigen::VectorXd& q0, std::ostream& out);

}  // namespace iac
