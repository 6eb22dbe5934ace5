#pragma once

#include <string>

#include "plant/model/robot_model.h"

namespace iac {

/// How to read a URDF file into a RobotModel.
struct UrdfOptions {
  /// The task (end-effector) link; empty: the URDF tree's one leaf link (an error lists the
  /// leaves if there are several).
  std::string end_effector;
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
/// Per link: <inertial> is required for a link that roots a body (mass > 0, inertia
/// positive definite and satisfying the triangle inequality); a merged link may omit it or
/// be massless (mass 0, inertia 0). The inertia is turned into the link frame by the
/// inertial origin's rpy: I = R I_urdf R^T, R = Rz(yaw) Ry(pitch) Rx(roll). Joint axes must
/// be non-zero (they are normalized); limits are kept (continuous joints unbounded).
/// Frames: every link but "world", by its name, in the body it was merged into. Visual
/// colours come from the visual's material (urdfdom reads them as float); none: grey.
/// The "world" link's own inertial and visuals, collision geometry, joint dynamics (damping,
/// friction), calibration, safety controllers, transmissions and <gazebo> extensions are ignored;
/// mimic joints are rejected.
RobotModel LoadUrdfString(const std::string& xml, const std::string& source_name,
                          const UrdfOptions& options = {});

}  // namespace iac
