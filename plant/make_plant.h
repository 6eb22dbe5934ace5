#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "plant/free_floating_plant.h"
#include "plant/model/robot_setup.h"
#include "plant/plant_engine.h"

namespace iac {

/// The plant block of `engine` named `name` for `setup`, starting at (q0, v0) (robot nq, nv;
/// empty: the default configuration, at rest), as the plants' constructors. Both plants are
/// the same block to a diagram (the port contract of plant/free_floating_plant.h); only their
/// continuous state layouts differ (plant/mujoco/mujoco_plant.h).
std::unique_ptr<FreeFloatingPlant> MakePlant(PlantEngine engine, std::string name,
                                             const RobotSetup& setup, Eigen::VectorXd q0 = {},
                                             Eigen::VectorXd v0 = {});

}  // namespace iac
