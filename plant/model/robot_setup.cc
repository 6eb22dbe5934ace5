#include "plant/model/robot_setup.h"

namespace iac {

const std::string& RobotSetup::task_frame_name() const {
  return task.frame.empty() ? robot.end_effector_frame().name : task.frame;
}

void RobotSetup::Validate() const {
  ValidatePayloads(payloads, robot);
  robot.frame(task_frame_name());  // throws listing the frames
  const Eigen::Matrix3d R = task.offset.linear();
  if (!task.offset.matrix().allFinite() ||
      (R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-9 || R.determinant() < 0.0) {
    throw RobotModelError("task: offset must be a rigid transform");
  }
}

}  // namespace iac
