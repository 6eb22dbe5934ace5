#include "plant/simbody/simbody_system.h"

#include <stdexcept>

namespace iac {

SimTK::Transform ToSimbody(const Eigen::Isometry3d& pose) {
  SimTK::Mat33 R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R(i, j) = pose.linear()(i, j);
  }
  const Eigen::Vector3d& p = pose.translation();
  // The rotations of a RobotModel are orthonormal (checked by Validate): trusted as they are.
  return SimTK::Transform(SimTK::Rotation(R, true), SimTK::Vec3(p.x(), p.y(), p.z()));
}

SimTK::MassProperties ToSimbody(const MassProperties& mass_properties) {
  const double m = mass_properties.mass;
  const Eigen::Vector3d& c = mass_properties.center_of_mass;
  const Eigen::Matrix3d& I = mass_properties.inertia;
  const SimTK::Vec3 com(c.x(), c.y(), c.z());
  const SimTK::Inertia central(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
  return SimTK::MassProperties(m, com, central.shiftFromMassCenter(com, m));
}

namespace {

/// The rotation R_JA whose `mobility` axis (z for Pin, x for Slider) is `axis`: exactly the
/// identity when the axis already is that one.
SimTK::Rotation AxisFrame(const Eigen::Vector3d& axis, SimTK::CoordinateAxis mobility) {
  const Eigen::Vector3d mobility_axis =
      mobility == SimTK::ZAxis ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  if (axis == mobility_axis) return SimTK::Rotation();
  return SimTK::Rotation(SimTK::UnitVec3(axis.x(), axis.y(), axis.z()), mobility);
}

}  // namespace

SimbodySystem::SimbodySystem(const RobotModel& robot, const std::vector<Payload>& payloads,
                             PayloadMode mode)
    : robot_(robot),
      payloads_(payloads),
      matter_(system_),
      forces_(system_),
      torques_(forces_, matter_) {
  ValidatePayloads(payloads_, robot_);
  // No Force::Gravity: zero gravity.
  AddBase();
  AddLinks();
  AddPayloads(mode);
  system_.realizeTopology();
  default_state_ = system_.getDefaultState();
  system_.realizeModel(default_state_);
  const Eigen::VectorXd q0 = robot_.DefaultQ();
  if (robot_.base_kind() == BaseKind::kFree) {
    bodies_[0].setQToFitTransform(default_state_, ToSimbody(robot_.base_pose()));
  }
  const int base_q = NumBaseQ(robot_.base_kind());
  for (int i = 1; i <= num_joints(); ++i) bodies_[i].setOneQ(default_state_, 0, q0[base_q + i - 1]);
  CheckLayout();
}

void SimbodySystem::AddBase() {
  const SimTK::Body::Rigid body(ToSimbody(robot_.bodies()[0].mass_properties));
  switch (robot_.base_kind()) {
    case BaseKind::kFree:
      bodies_.push_back(SimTK::MobilizedBody::Free(matter_.Ground(), SimTK::Transform(), body,
                                                   SimTK::Transform()));
      break;
    case BaseKind::kPlanar:
      bodies_.push_back(SimTK::MobilizedBody::Planar(
          matter_.Ground(), ToSimbody(robot_.base_pose()), body, SimTK::Transform()));
      break;
    case BaseKind::kFixed:
      bodies_.push_back(SimTK::MobilizedBody::Weld(matter_.Ground(), ToSimbody(robot_.base_pose()),
                                                   body, SimTK::Transform()));
      break;
  }
}

void SimbodySystem::AddLinks() {
  for (int i = 1; i <= num_joints(); ++i) {
    const RobotJoint& joint = robot_.joints()[i - 1];
    const SimTK::Body::Rigid body(ToSimbody(robot_.bodies()[i].mass_properties));
    const SimTK::Transform X_PJ = ToSimbody(joint.pose);
    if (joint.type == JointType::kPrismatic) {
      const SimTK::Transform X_JA(AxisFrame(joint.axis, SimTK::XAxis));
      bodies_.push_back(SimTK::MobilizedBody::Slider(bodies_.back(), X_PJ * X_JA, body, X_JA));
    } else {
      const SimTK::Transform X_JA(AxisFrame(joint.axis, SimTK::ZAxis));
      bodies_.push_back(SimTK::MobilizedBody::Pin(bodies_.back(), X_PJ * X_JA, body, X_JA));
    }
  }
}

void SimbodySystem::AddPayloads(PayloadMode mode) {
  for (const Payload& payload : payloads_) {
    const SimTK::Body::Rigid body(ToSimbody(payload.mass_properties));
    SimTK::MobilizedBody& parent = bodies_.at(robot_.frame(payload.frame).body);
    const SimTK::Transform X_BP = frame_pose(payload.frame) * ToSimbody(payload.pose);
    if (mode == PayloadMode::kWelded) {
      payload_bodies_.push_back(SimTK::MobilizedBody::Weld(parent, X_BP, body, SimTK::Transform()));
      continue;
    }
    SimTK::MobilizedBody mobilized;
    if (robot_.base_kind() == BaseKind::kPlanar) {
      mobilized = SimTK::MobilizedBody::Planar(parent, X_BP, body, SimTK::Transform());
    } else {
      mobilized = SimTK::MobilizedBody::Free(parent, X_BP, body, SimTK::Transform());
    }
    if (!payload.grasp_time) mobilized.lockByDefault(SimTK::Motion::Position);
    payload_bodies_.push_back(mobilized);
  }
}

const SimTK::MobilizedBody& SimbodySystem::frame_body(const std::string& frame) const {
  return bodies_.at(robot_.frame(frame).body);
}

SimTK::Transform SimbodySystem::frame_pose(const std::string& frame) const {
  return ToSimbody(robot_.frame(frame).pose);
}

void SimbodySystem::CheckLayout() const {
  // The layout every user of this class relies on: the robot's q and u first, in order.
  int q = 0, u = 0;
  for (const SimTK::MobilizedBody& b : bodies_) {
    if (b.getFirstQIndex(default_state_) != q || b.getFirstUIndex(default_state_) != u) {
      throw std::logic_error("SimbodySystem: unexpected Simbody q/u layout");
    }
    q += b.getNumQ(default_state_);
    u += b.getNumU(default_state_);
  }
  if (q != num_robot_q() || u != num_robot_u()) {
    throw std::logic_error("SimbodySystem: the robot's q/u sizes differ from the model's");
  }
}

}  // namespace iac
