#pragma once

#include <vector>

#include "plant/model/payload.h"
#include "plant/model/robot_model.h"
#include "plant/model/task_frame.h"

namespace iac {

/// A robot with its payloads and its end-effector task: what a plant simulates, and what a
/// controller's model believes. Plants follow the payloads' schedules; models
/// (SimbodyModel) hold every payload of theirs rigidly, whatever its schedule.
struct RobotSetup {
  RobotModel robot;
  std::vector<Payload> payloads;
  TaskFrame task;

  /// Throws RobotModelError if a payload or the task frame does not fit the robot.
  void Validate() const;
  /// This setup after Validate() (for member initializers that copy a checked setup).
  const RobotSetup& Validated() const {
    Validate();
    return *this;
  }
  /// The task frame's parent frame name (the end effector when TaskFrame::frame is empty).
  const std::string& task_frame_name() const;
};

}  // namespace iac
