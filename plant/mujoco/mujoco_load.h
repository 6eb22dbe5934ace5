#pragma once

#include <memory>
#include <string>

#include <mujoco/mujoco.h>

namespace iac {

/// Owners of MuJoCo's mjModel and mjData, and the MJCF loader (internal to plant/: the
/// MuJoCo model and plant include this; no public header of plant/ includes MuJoCo).
struct MujocoModelDeleter {
  void operator()(mjModel* model) const { mj_deleteModel(model); }
};
struct MujocoDataDeleter {
  void operator()(mjData* data) const { mj_deleteData(data); }
};
using MujocoModelPointer = std::unique_ptr<mjModel, MujocoModelDeleter>;
using MujocoDataPointer = std::unique_ptr<mjData, MujocoDataDeleter>;

/// The mjModel compiled from MJCF text (through MuJoCo's virtual file system). Thread-safe:
/// loads are serialized (MuJoCo's parser keeps global state). The first call also makes
/// MuJoCo's warnings silent unless the program installed its own mju_user_warning (they stay
/// counted in mjData::warning, which MujocoPlant turns into a NumericalFailure), so that
/// nothing is printed to stdout nor written to MUJOCO_LOG.TXT. Throws RobotModelError with
/// MuJoCo's message if MuJoCo rejects it.
MujocoModelPointer LoadMujocoMjcf(const std::string& mjcf);

}  // namespace iac
