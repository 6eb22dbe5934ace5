#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "plant/model/coordinates.h"
#include "plant/model/mass_properties.h"
#include "plant/model/robot_body.h"
#include "plant/model/robot_frame.h"
#include "plant/model/robot_joint.h"
#include "plant/model/robot_model_error.h"
#include "plant/model/robot_parameters.h"

namespace iac {

/// The engine-free description of a free-floating space robot: a base body carrying a
/// SERIAL arm, for the Simbody and MuJoCo plants to build from. Validated on construction.
///
/// Structure: bodies()[0] is the base; bodies()[i] (i = 1..n, n = num_joints()) is arm link
/// i, whose parent is bodies()[i-1] and whose inboard joint is joints()[i-1]. URDF links
/// that do not move on their own are merged into a body (see plant/urdf/urdf_loader.h).
///
/// The base is joined to the world frame W by base_kind(); base_pose() is:
///  - kFree: X_WB at DefaultQ() (the base may move anywhere from there);
///  - kPlanar: X_WP, the plane frame P (z = the plane normal); B moves in P by q_base;
///  - kFixed: X_WB, constant.
/// q and v are laid out as in plant/model/coordinates.h: base coordinates, then joint i at
/// NumBaseQ(base_kind()) + i - 1.
class RobotModel {
 public:
  /// Throws RobotModelError naming the first bad field (see Validate()).
  RobotModel(BaseKind base_kind, const Eigen::Isometry3d& base_pose, std::vector<RobotBody> bodies,
             std::vector<RobotJoint> joints, std::vector<RobotFrame> frames,
             std::string end_effector, std::vector<std::string> warnings = {});

  /// Today's planar robot (the point-mass payload is not part of the model): a planar base on
  /// W's x-y plane ("spacecraft", centre of mass at its origin, inertia (I/2, I/2, I)); link
  /// i ("link<i>", continuous joint "joint<i>" about z) along its body x axis, its joint at
  /// `mount` on the base or at (length_{i-1}, 0, 0) on link i-1, inertia (I/2, I/2, I) about
  /// its centre of mass (com_offset, 0, 0); the end effector
  /// "tool" at (length_n, 0, 0) of link n. Validates `parameters` first.
  static RobotModel FromParameters(const RobotParameters& parameters);

  int num_joints() const { return static_cast<int>(joints_.size()); }
  int num_q() const { return NumBaseQ(base_kind_) + num_joints(); }
  int num_v() const { return NumBaseV(base_kind_) + num_joints(); }
  BaseKind base_kind() const { return base_kind_; }
  const Eigen::Isometry3d& base_pose() const { return base_pose_; }
  const std::vector<RobotBody>& bodies() const { return bodies_; }
  const std::vector<RobotJoint>& joints() const { return joints_; }
  /// In arm order.
  std::vector<std::string> joint_names() const;
  const std::vector<RobotFrame>& frames() const { return frames_; }
  /// Throws RobotModelError listing the frame names if there is no frame `name`.
  const RobotFrame& frame(const std::string& name) const;
  /// The task frame.
  const RobotFrame& end_effector_frame() const { return frame(end_effector_); }
  /// Index into bodies() of the body rooted by link `name`; throws listing the names.
  int BodyIndex(const std::string& name) const;
  /// kg, of every body.
  double total_mass() const;
  /// What was simplified on the way (e.g. side branches held at q = 0).
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// Replaces one body's mass properties (a scenario override such as "spacecraft mass =
  /// 600 kg"); throws RobotModelError, leaving the model unchanged, if they are unphysical.
  void SetMassProperties(int body, const MassProperties& mass_properties);

  /// Re-checks everything; throws RobotModelError("RobotModel: <where>: <field> must be ...,
  /// got ..."). Checks: one more body than joints; body, joint and frame names non-empty and
  /// unique (within their kind); mass properties physical (MassProperties::Problem()); poses
  /// rigid (finite, orthonormal rotation with det +1, to 1e-9); joint axes unit (to 1e-9);
  /// limits: bounded exactly for revolute and prismatic, lower <= upper finite when bounded,
  /// velocity and effort >= 0 (inf allowed); visuals finite, sizes > 0, rgba in [0, 1];
  /// frames on existing bodies; the end effector an existing frame.
  void Validate() const;

  /// q with the base at base_pose() (kFree; a planar base at q_base = 0) and every joint at 0.
  Eigen::VectorXd DefaultQ() const;

  /// X_WB of every body at `q` (size num_q(), finite; a free base's quaternion is
  /// normalized, and must not be zero); indexed as bodies().
  std::vector<Eigen::Isometry3d> BodyPoses(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// X_WF of frame `name` at `q`.
  Eigen::Isometry3d FramePose(const std::string& name,
                              const Eigen::Ref<const Eigen::VectorXd>& q) const;

 private:
  Eigen::Isometry3d BasePose(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  BaseKind base_kind_;
  Eigen::Isometry3d base_pose_;
  std::vector<RobotBody> bodies_;
  std::vector<RobotJoint> joints_;
  std::vector<RobotFrame> frames_;
  std::string end_effector_;
  std::vector<std::string> warnings_;
};

}  // namespace iac
