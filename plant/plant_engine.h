#pragma once

namespace iac {

/// The multibody engine a plant block is built on: Simbody (plant/simbody/simbody_plant.h),
/// the reference, or MuJoCo (faster, for sweeps).
enum class PlantEngine { kSimbody, kMujoco };

/// "simbody", "mujoco" (for files and messages).
constexpr const char* PlantEngineName(PlantEngine engine) {
  return engine == PlantEngine::kSimbody ? "simbody" : "mujoco";
}

}  // namespace iac
