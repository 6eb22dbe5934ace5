#include "plant/make_dynamics_model.h"

#include "plant/mujoco/mujoco_dynamics_model.h"
#include "plant/simbody/simbody_model.h"

namespace iac {

std::unique_ptr<DynamicsModel> MakeDynamicsModel(const RobotSetup& setup, PlantEngine engine) {
  if (engine == PlantEngine::kMujoco) return std::make_unique<MujocoDynamicsModel>(setup);
  return std::make_unique<SimbodyModel>(setup);
}

}  // namespace iac
