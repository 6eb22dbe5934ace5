#pragma once

#include <string>

#include <Eigen/Geometry>

namespace iac {

/// A named frame F fixed in one body of a RobotModel: every URDF link is one.
struct RobotFrame {
  std::string name;
  int body = 0;                                            ///< index into RobotModel::bodies()
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< X_BF, F in the body frame B
};

}  // namespace iac
