#include "plant/mujoco/mujoco_load.h"

#include <cstring>
#include <mutex>
#include <stdexcept>

#include "plant/model/robot_model_error.h"

namespace iac {

namespace {

// MuJoCo's warnings are counted in mjData::warning, where the plant and the model read them;
// its default handler would also print them to stdout and append them to MUJOCO_LOG.TXT in
// the working directory.
void IgnoreWarning(const char* /*message*/) {}

// MuJoCo 2.2's XML parser and compiler keep global state (the last model, for
// mj_saveLastXML): one load at a time in the process.
std::mutex& LoadMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

MujocoModelPointer LoadMujocoMjcf(const std::string& mjcf) {
  static std::once_flag quiet;
  std::call_once(quiet, [] {
    if (mju_user_warning == nullptr) mju_user_warning = IgnoreWarning;
  });
  // mjVFS is ~2 MB: on the heap.
  constexpr const char* kFile = "iac_model.xml";
  const auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kFile, static_cast<int>(mjcf.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot make a VFS file for the MJCF");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), kFile)], mjcf.data(), mjcf.size());
  char error[1000] = "";
  MujocoModelPointer model;
  {
    const std::lock_guard<std::mutex> lock(LoadMutex());
    model.reset(mj_loadXML(kFile, vfs.get(), error, sizeof error));
  }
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
