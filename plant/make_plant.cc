#include "plant/make_plant.h"

#include "plant/mujoco/mujoco_plant.h"
#include "plant/simbody/simbody_plant.h"

namespace iac {

std::unique_ptr<FreeFloatingPlant> MakePlant(PlantEngine engine, std::string name,
                                             const RobotSetup& setup, Eigen::VectorXd q0,
                                             Eigen::VectorXd v0) {
  if (engine == PlantEngine::kMujoco) {
    return std::make_unique<MujocoPlant>(std::move(name), setup, std::move(q0), std::move(v0));
  }
  return std::make_unique<SimbodyPlant>(std::move(name), setup, std::move(q0), std::move(v0));
}

}  // namespace iac
