#include "plant/model/robot_parameters.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "framework/number_text.h"

namespace iac {
namespace {

[[noreturn]] void Fail(const std::string& field, const std::string& expected, double got) {
  throw std::invalid_argument("RobotParameters: " + field + " must be " + expected + ", got " +
                              NumberText(got));
}

void CheckPositive(const std::string& field, double value) {
  if (!std::isfinite(value) || !(value > 0.0)) Fail(field, "> 0", value);
}

void CheckNonNegative(const std::string& field, double value) {
  if (!std::isfinite(value) || !(value >= 0.0)) Fail(field, ">= 0", value);
}

void CheckFinite(const std::string& field, double value) {
  if (!std::isfinite(value)) Fail(field, "finite", value);
}

}  // namespace

Eigen::VectorXd RobotParameters::DefaultJointAngles() {
  Eigen::VectorXd q(2);
  q << 0.0, 2.0 * M_PI / 3.0;
  return q;
}

RobotParameters RobotParameters::Paper() { return RobotParameters{}; }

void RobotParameters::Validate() const {
  CheckPositive("base_mass", base_mass);
  CheckPositive("base_inertia", base_inertia);
  CheckPositive("base_size", base_size);
  CheckFinite("mount.x", mount.x());
  CheckFinite("mount.y", mount.y());
  if (links.empty()) {
    throw std::invalid_argument("RobotParameters: links must hold at least one link, got 0");
  }
  for (std::size_t i = 0; i < links.size(); ++i) {
    const std::string prefix = "links[" + std::to_string(i) + "].";
    CheckPositive(prefix + "length", links[i].length);
    CheckPositive(prefix + "mass", links[i].mass);
    CheckNonNegative(prefix + "com_offset", links[i].com_offset);
    CheckPositive(prefix + "inertia", links[i].inertia);
  }
  CheckNonNegative("payload_mass", payload_mass);
  CheckPositive("payload_inertia", payload_inertia);
  if (initial_joint_angles.size() != num_joints()) {
    std::ostringstream message;
    message << "RobotParameters: initial_joint_angles must have num_joints() = " << num_joints()
            << " entries, got " << initial_joint_angles.size();
    throw std::invalid_argument(message.str());
  }
  for (int i = 0; i < initial_joint_angles.size(); ++i) {
    CheckFinite("initial_joint_angles[" + std::to_string(i) + "]", initial_joint_angles[i]);
  }
}

}  // namespace iac
