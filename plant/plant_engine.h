#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/leaf_block.h"
#include "plant/robot_setup.h"

namespace iac {

/// The engine that simulates the true robot. Both plants are the same block to a diagram
/// (ports, sizes, feedthrough, flags, events: plant/free_floating_plant.h); only their
/// continuous state layouts differ (plant/mujoco_plant.h).
enum class PlantEngine {
  kSimbody,  ///< FreeFloatingPlant
  kMujoco,   ///< MujocoPlant
};

/// "simbody", "mujoco" (the value of a scenario's `plant` key).
const char* PlantEngineName(PlantEngine engine);

/// Every engine's name, in enum order.
std::vector<std::string> PlantEngineNames();

/// The engine called `name`; throws std::invalid_argument listing the names otherwise.
PlantEngine ParsePlantEngine(const std::string& name);

/// The plant block of `engine` named `name` for `setup`, starting at (q0, v0) (robot nq, nv;
/// empty: the default configuration, at rest), as the plants' constructors.
std::unique_ptr<LeafBlock> MakePlant(PlantEngine engine, std::string name, const RobotSetup& setup,
                                     Eigen::VectorXd q0 = {}, Eigen::VectorXd v0 = {});

}  // namespace iac
