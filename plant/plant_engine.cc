#include "plant/plant_engine.h"

#include <stdexcept>

#include "plant/free_floating_plant.h"
#include "plant/mujoco_plant.h"

namespace iac {

const char* PlantEngineName(PlantEngine engine) {
  return engine == PlantEngine::kSimbody ? "simbody" : "mujoco";
}

std::vector<std::string> PlantEngineNames() {
  return {PlantEngineName(PlantEngine::kSimbody), PlantEngineName(PlantEngine::kMujoco)};
}

PlantEngine ParsePlantEngine(const std::string& name) {
  for (const PlantEngine engine : {PlantEngine::kSimbody, PlantEngine::kMujoco}) {
    if (name == PlantEngineName(engine)) return engine;
  }
  throw std::invalid_argument("plant engine '" + name + "' is none of 'simbody', 'mujoco'");
}

std::unique_ptr<LeafBlock> MakePlant(PlantEngine engine, std::string name, const RobotSetup& setup,
                                     Eigen::VectorXd q0, Eigen::VectorXd v0) {
  if (engine == PlantEngine::kMujoco) {
    return std::make_unique<MujocoPlant>(std::move(name), setup, std::move(q0), std::move(v0));
  }
  return std::make_unique<FreeFloatingPlant>(std::move(name), setup, std::move(q0), std::move(v0));
}

}  // namespace iac
