#include "plant/simbody_robot.h"

#include <stdexcept>

namespace iac {
namespace {

// A planar body's 3-D central inertia: `izz` about the plane's normal, half of it about the
// in-plane axes (a flat plate: the triangle inequality holds; only izz enters planar motion).
SimTK::Inertia PlanarCentralInertia(double izz) {
  return SimTK::Inertia(0.5 * izz, 0.5 * izz, izz);
}

// Mass properties about the body origin of a body whose centre of mass is at `com` (body
// frame, m) and whose inertia about that centre is `izz` (kg m^2).
SimTK::MassProperties MassAboutOrigin(double mass, const SimTK::Vec3& com, double izz) {
  return SimTK::MassProperties(mass, com, PlanarCentralInertia(izz).shiftFromMassCenter(com, mass));
}

}  // namespace

SimbodyRobot::SimbodyRobot(const RobotParameters& parameters, Payload payload)
    : payload_mode_(payload), matter_(system_), forces_(system_), torques_(forces_, matter_) {
  parameters.Validate();
  // No Force::Gravity: zero gravity.
  SimTK::Body::Rigid base_body(
      MassAboutOrigin(parameters.base_mass, SimTK::Vec3(0), parameters.base_inertia));
  base_ = SimTK::MobilizedBody::Planar(matter_.Ground(), SimTK::Transform(), base_body,
                                       SimTK::Transform());

  SimTK::MobilizedBody parent = base_;
  SimTK::Vec3 joint(parameters.mount.x(), parameters.mount.y(), 0.0);
  for (const LinkParameters& link : parameters.links) {
    SimTK::Body::Rigid body(
        MassAboutOrigin(link.mass, SimTK::Vec3(link.com_offset, 0.0, 0.0), link.inertia));
    SimTK::MobilizedBody::Pin pin(parent, SimTK::Transform(joint), body, SimTK::Transform());
    links_.push_back(pin);
    parent = pin;
    joint = SimTK::Vec3(link.length, 0.0, 0.0);
  }
  tip_ = joint;

  has_payload_ = payload != Payload::kNone && parameters.payload_mass > 0.0;
  if (has_payload_) {
    SimTK::Body::Rigid body(
        MassAboutOrigin(parameters.payload_mass, SimTK::Vec3(0), parameters.payload_inertia));
    if (payload == Payload::kWelded) {
      payload_ =
          SimTK::MobilizedBody::Weld(parent, SimTK::Transform(tip_), body, SimTK::Transform());
    } else {
      payload_ =
          SimTK::MobilizedBody::Planar(parent, SimTK::Transform(tip_), body, SimTK::Transform());
      payload_.lockByDefault(SimTK::Motion::Position);
    }
  }

  system_.realizeTopology();
  default_state_ = system_.getDefaultState();
  system_.realizeModel(default_state_);
  for (int i = 0; i < num_joints(); ++i) {
    links_[i].setOneQ(default_state_, 0, parameters.initial_joint_angles[i]);
  }
  // The layout every user of this class relies on: base q/u first, then joints.
  if (base_.getFirstQIndex(default_state_) != 0 || base_.getFirstUIndex(default_state_) != 0 ||
      links_.back().getFirstQIndex(default_state_) != num_joints() + 2 ||
      links_.back().getFirstUIndex(default_state_) != num_joints() + 2) {
    throw std::logic_error("SimbodyRobot: unexpected Simbody q/u layout");
  }
}

}  // namespace iac
