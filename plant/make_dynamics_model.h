#pragma once

#include <memory>

#include "plant/dynamics_model.h"
#include "plant/model/robot_setup.h"
#include "plant/plant_engine.h"

namespace iac {

/// The model queries of plant/dynamics_model.h for `setup` on `engine`: a SimbodyModel
/// (plant/simbody/simbody_model.h, the reference) or a MujocoDynamicsModel
/// (plant/mujoco/mujoco_dynamics_model.h). Throws RobotModelError naming the field if `setup`
/// is invalid.
std::unique_ptr<DynamicsModel> MakeDynamicsModel(const RobotSetup& setup, PlantEngine engine);

}  // namespace iac
