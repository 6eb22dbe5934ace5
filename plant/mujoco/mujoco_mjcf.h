#pragma once

#include <string>
#include <vector>

#include "plant/model/payload.h"
#include "plant/model/robot_model.h"

namespace iac {

/// The MJCF text (MuJoCo 2.2) of `robot` holding `held_payloads`, with `free_bodies` (released
/// payloads) flying on their own; MujocoModel loads it. Validates its inputs first (throws
/// RobotModelError naming the payload and field; a free body uses only its name and mass
/// properties, its frame P being the free body's frame).
///
/// The model: zero gravity, no geoms, contacts, constraints or passive forces (flags
/// disabled), so that mj_forward gives exactly qacc = M^-1 (qfrc_applied - qfrc_bias); sized
/// for that (`<size njmax="0" nconmax="0" nstack="50000"/>`: an mjData of about 0.4 MB
/// instead of MuJoCo's default 13 MB). Every number is written with NumberText, so it reads
/// back exactly.
///  - Bodies: the robot's bodies nested as its chain (named as RobotModel::bodies()), each at
///    `pos`/`quat` = X_PJ of its inboard joint (the base: see below), with one joint in its
///    frame: a hinge (revolute, continuous) or slide (prismatic) along the joint's axis, named
///    as the joint, with no limit (limited="false"), armature, damping or friction.
///  - The base: kFree -> a freejoint; kPlanar -> the body at X_WP with a slide along x, a slide
///    along y, then a hinge about z, in that order, so that X_PB = [Rz(theta), (x, y, 0)]
///    (MuJoCo applies a body's joints in order, each in the frame the previous ones moved);
///    kFixed -> the body at X_WB, no joint.
///  - Mass: `<inertial pos quat mass diaginertia>` per body: the centre of mass in the body
///    frame, and the central inertia's principal moments and axes computed here (not with
///    MuJoCo's `fullinertia`, whose Jacobi iteration stops early: it moved ETS-VII's base
///    inertia by 3e-3 kg m^2, a relative 5e-7). A largest moment above the sum of the other
///    two by rounding (MassProperties accepts 1e-12 relative) is lowered to that sum, since
///    MuJoCo's triangle check has no tolerance.
///  - A held payload: a child body WITHOUT a joint of the body that carries its frame, at
///    X_BP = X_BF X_FP, with its own inertial. MuJoCo then moves it rigidly with that body
///    (its composite-inertia recursion sums it exactly), its mass properties stay as given and
///    checkable, and its pose stays available under its own name.
///  - A free body: a child of the world after the robot, with a freejoint (its dofs come
///    after the robot's, see plant/mujoco/mujoco_coordinates.h).
std::string WriteMujocoMjcf(const RobotModel& robot, const std::vector<Payload>& held_payloads,
                            const std::vector<Payload>& free_bodies);

}  // namespace iac
