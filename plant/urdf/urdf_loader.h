#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "plant/model/mass_properties.h"
#include "plant/model/robot_model.h"

namespace iac {

/// A spacecraft of the caller's that an arm's root link is bolted to: the arm of any URDF
/// (rooted at `world` by a fixed joint, at a link of its own, or on a free base of its own)
/// flown on this spacecraft instead. The spacecraft is the robot's base body
/// ("spacecraft"; "spacecraft_mount" if the file has a link of that name), its frame S the
/// base frame; the arm's root link and every link fixed to it are merged into it.
struct UrdfMount {
  /// Mass (kg), centre of mass (m, in S) and central inertia (kg m^2, S's axes).
  MassProperties spacecraft{500.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity() * 83.3};
  /// Side lengths of the box the animation draws for it (m), centred on S.
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  /// X_SR: the arm's root link frame R in S.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  /// kFree (6 dofs) or kPlanar (S moves in the plane through W's origin normal to
  /// `plane_normal`, in W).
  BaseKind base = BaseKind::kFree;
  Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitZ();
};

/// How to read a URDF file into a RobotModel.
struct UrdfOptions {
  /// The task (end-effector) link; empty: the URDF tree's one leaf link (an error lists the
  /// leaves if there are several).
  std::string end_effector;
  /// Bolts the arm to a spacecraft (UrdfMount); none: the file's own base.
  std::optional<UrdfMount> mount;
};

/// Reads the URDF file at `path` (see LoadUrdfString); a file that cannot be read throws
/// RobotModelError("path: cannot read the file: <reason>").
RobotModel LoadUrdfFile(const std::string& path, const UrdfOptions& options = {});

/// Reads URDF 1.0 text with urdfdom into a RobotModel; `source_name` (a file name) starts
/// every message. Throws RobotModelError("source:line: link 'name': <field> must be ...,
/// got ...") for anything it cannot represent faithfully; never writes to the console
/// (urdfdom's console_bridge output is captured: errors join the message, warnings the
/// model's warnings()).
///
/// The base: a root link "world" joined to the spacecraft link by a `floating` joint ->
/// kFree, by a `planar` joint -> kPlanar, by a `fixed` joint -> kFixed, with base_pose() the
/// joint's origin (for kPlanar, turned so that the plane frame's z is the joint axis, the
/// plane normal); a URDF without a "world" link -> kFree with the root as base, at identity.
///
/// The serial chain is the path from the base to the end-effector link: each moving joint
/// on it (revolute, continuous, prismatic) starts a new body. Every other link is merged
/// into the body it hangs from (mass, centre of mass and inertia combined by the
/// parallel-axis theorem, visuals carried over): links behind fixed joints, and whole side
/// branches, whose moving joints are held at q = 0 with one warning each.
///
/// Per link: an <inertial> has mass > 0 and an inertia positive definite and satisfying the
/// triangle inequality, or a zero inertia (a point mass), or is massless (mass 0, inertia 0);
/// a link without one is massless too. Massless links are frames, merged like fixed links;
/// each body needs mass, and a positive definite inertia, from the links merged into it (an
/// error names the link that roots a body without). The inertia is turned
/// into the link frame by the inertial origin's rpy: I = R I_urdf R^T, R = Rz(yaw) Ry(pitch)
/// Rx(roll). Joint axes must be non-zero (they are normalized); limits are kept (continuous joints
/// unbounded). Frames: every link but "world", by its name, in the body it was merged into. Visual
/// colours come from the visual's material (urdfdom reads them as float); none: grey.
/// Collision geometry is kept as shapes for animations only (RobotBody::collisions).
/// The "world" link's own inertial and visuals, contact, joint dynamics (damping,
/// friction), calibration, safety controllers, transmissions, <gazebo>, <frame> and namespaced
/// extensions are ignored (the elements of <robot> counted in a warning). A <mimic> joint off
/// the chain is held at its mimicked value; on the chain, or mimicking a joint of it, it is an
/// error.
RobotModel LoadUrdfString(const std::string& xml, const std::string& source_name,
                          const UrdfOptions& options = {});

}  // namespace iac
