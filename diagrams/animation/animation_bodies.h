#pragma once

#include <vector>

#include "diagrams/animation/animation_scene.h"
#include "diagrams/animation/mesh_library.h"
#include "plant/model/payload.h"
#include "plant/model/robot_model.h"

namespace iac {

/// What the bodies of a robot run look like in an animation (AnimationScene::Body), each
/// in its own body frame (the RobotModel's body frame B, the payload frame P).
class AnimationBodies {
 public:
  /// One body per RobotModel body, in its order. A body with URDF visuals (box, cylinder,
  /// sphere, and meshes that `meshes` can read; none without it) is drawn by them, in their
  /// colours (a mesh at its scale); one without by a capsule from its joint (B's origin) to the
  /// next joint, or on the last link to the end effector when it is on that link, of radius 3% of
  /// that length (at least 1 cm); a base without visuals by a cube twice as wide as its farthest
  /// joint mount (at least 0.2 m).
  static std::vector<AnimationScene::Body> OfRobot(const RobotModel& robot,
                                                   MeshLibrary* meshes = nullptr);

  /// The payload as the uniform box with its mass and principal moments of inertia, centred
  /// on its centre of mass along its principal axes, every edge at least `min_edge` (m): the
  /// paper's point mass is a cube of min_edge.
  static AnimationScene::Body OfPayload(const Payload& payload, double min_edge);

  /// m: how thick the robot's arm is drawn: the thinnest of the arm links' shapes in
  /// `bodies` (OfRobot's; the base, bodies[0], is not counted): a box's smallest edge, a
  /// cylinder's, capsule's or sphere's diameter; 0.1 m for a robot without arm shapes.
  static double ArmThickness(const std::vector<AnimationScene::Body>& bodies);
};

}  // namespace iac
