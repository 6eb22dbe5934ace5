#include "plant/mujoco_load.h"

#include <cstring>
#include <stdexcept>

#include "plant/robot_model_error.h"

namespace iac {

MujocoModelPointer LoadMujocoMjcf(const std::string& mjcf) {
  // mjVFS is ~2 MB: on the heap.
  constexpr const char* kFile = "iac_model.xml";
  const auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kFile, static_cast<int>(mjcf.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot make a VFS file for the MJCF");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), kFile)], mjcf.data(), mjcf.size());
  char error[1000] = "";
  MujocoModelPointer model(mj_loadXML(kFile, vfs.get(), error, sizeof error));
  mj_deleteVFS(vfs.get());
  if (!model) {
    std::string message;  // MuJoCo's lines, joined by "; "
    for (const char* c = error; *c != '\0'; ++c) {
      if (*c != '\n') {
        message += *c;
      } else if (c[1] != '\0') {
        message += "; ";
      }
    }
    throw RobotModelError("MujocoModel: MuJoCo rejected the MJCF written for the robot: " +
                          message);
  }
  return model;
}

}  // namespace iac
