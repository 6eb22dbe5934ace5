#pragma once

#include <limits>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace iac {

/// The kinds of arm joint; each has one coordinate (plant/model/coordinates.h).
enum class JointType {
  kRevolute,    ///< rotation about `axis` by q (rad), with bounds
  kContinuous,  ///< rotation about `axis` by q (rad), unbounded
  kPrismatic,   ///< translation along `axis` by q (m), with bounds
};

/// One arm joint of a RobotModel's serial chain: it joins a parent body P to its child body C.
/// Frames: the joint frame J is fixed in P at `pose` = X_PJ; the child frame C coincides with
/// J at q = 0 (as in URDF) and moves relative to J by Motion(q).
struct RobotJoint {
  /// Kept and reported, never enforced. Angles in rad, lengths in m.
  struct Limits {
    bool bounded = false;  ///< false for continuous joints: lower = -inf, upper = +inf
    double lower = -std::numeric_limits<double>::infinity();    ///< rad or m
    double upper = std::numeric_limits<double>::infinity();     ///< rad or m
    double velocity = std::numeric_limits<double>::infinity();  ///< rad/s or m/s, >= 0
    double effort = std::numeric_limits<double>::infinity();    ///< N m or N, >= 0
  };

  std::string name;  ///< the URDF joint's name
  JointType type = JointType::kContinuous;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< X_PJ, J in the parent body frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         ///< unit, in J (and in C)
  Limits limits;

  /// X_JC(q): the child frame in the joint frame at coordinate `q` (rad or m): a rotation
  /// by q about `axis`, or a translation by q along it.
  Eigen::Isometry3d Motion(double q) const {
    Eigen::Isometry3d X_JC = Eigen::Isometry3d::Identity();
    if (type == JointType::kPrismatic) {
      X_JC.translation() = q * axis;
    } else {
      X_JC.linear() = Eigen::AngleAxisd(q, axis).toRotationMatrix();
    }
    return X_JC;
  }
};

/// "revolute", "continuous", "prismatic" (the URDF names, for messages).
constexpr const char* JointTypeName(JointType type) {
  return type == JointType::kRevolute     ? "revolute"
         : type == JointType::kContinuous ? "continuous"
                                          : "prismatic";
}

}  // namespace iac
