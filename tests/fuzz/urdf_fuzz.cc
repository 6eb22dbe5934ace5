// Fuzz target: URDF text through the loader (plant/urdf/urdf_loader.h), and a model it accepts
// through the MJCF writer (which validates it again). An input that mentions a link "tool"
// names it as the end effector, so that trees with side branches (several leaves) get past
// the end-effector choice. Rejections: RobotModelError only.

#include <string>

#include "plant/model/robot_model_error.h"
#include "plant/mujoco/mujoco_mjcf.h"
#include "plant/urdf/urdf_loader.h"
#include "tests/fuzz/fuzz_target.h"

IAC_FUZZ_TARGET(text, iac::RobotModelError) {
  iac::UrdfOptions options;
  if (text.find("\"tool\"") != std::string::npos) options.end_effector = "tool";
  const iac::RobotModel model = iac::LoadUrdfString(text, "fuzz.urdf", options);
  iac::WriteMujocoMjcf(model, {}, {});
}
