#pragma once

namespace iac {

/// The multibody engine a plant block (plant/make_plant.h) or a controller's model
/// (plant/make_dynamics_model.h) is built on: Simbody (plant/simbody/), the reference, or
/// MuJoCo (plant/mujoco/: faster, for sweeps).
enum class PlantEngine { kSimbody, kMujoco };

/// "simbody", "mujoco" (for files and messages).
constexpr const char* PlantEngineName(PlantEngine engine) {
  return engine == PlantEngine::kSimbody ? "simbody" : "mujoco";
}

}  // namespace iac
