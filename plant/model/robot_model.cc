#include "plant/model/robot_model.h"

#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "framework/number_text.h"

namespace iac {
namespace {

// Rotations and axes are checked to this absolute tolerance (rounding in rpy or quaternion
// conversions is ~1e-16).
constexpr double kRigidTolerance = 1e-9;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

[[noreturn]] void Fail(const std::string& where, const std::string& problem) {
  throw RobotModelError("RobotModel: " + where + ": " + problem);
}

std::string Item(const std::string& list, std::size_t index, const std::string& name) {
  return list + "[" + std::to_string(index) + "] '" + name + "'";
}

std::string PoseProblem(const Eigen::Isometry3d& X) {
  if (!X.linear().allFinite() || !X.translation().allFinite()) {
    return "must be finite, got rotation rows " + VectorText(X.linear().row(0).transpose()) + ", " +
           VectorText(X.linear().row(1).transpose()) + ", " +
           VectorText(X.linear().row(2).transpose()) + " and translation " +
           VectorText(X.translation());
  }
  const Eigen::Matrix3d R = X.linear();
  const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (error > kRigidTolerance || !(R.determinant() > 0.0)) {
    return "must be a rigid transform (orthonormal rotation, det +1), got max |R^T R - 1| = " +
           NumberText(error) + ", det R = " + NumberText(R.determinant());
  }
  return "";
}

void CheckPose(const std::string& where, const std::string& field, const Eigen::Isometry3d& X) {
  if (const std::string problem = PoseProblem(X); !problem.empty()) {
    Fail(where, field + " " + problem);
  }
}

void CheckName(const std::string& where, const std::string& name, std::set<std::string>& seen) {
  if (name.empty()) Fail(where, "name must not be empty");
  if (!seen.insert(name).second) Fail(where, "name must be unique, got a second '" + name + "'");
}

std::string SizeProblem(const VisualShape& shape) {
  const Eigen::Vector3d& s = shape.size;
  const bool ok = shape.kind == VisualShape::Kind::kBox        ? (s.array() > 0.0).all()
                  : shape.kind == VisualShape::Kind::kCylinder ? s[0] > 0.0 && s[1] > 0.0
                  : shape.kind == VisualShape::Kind::kSphere   ? s[0] > 0.0
                                                               : (s.array() != 0.0).all();
  if (ok && s.allFinite()) return "";
  return "must be finite and > 0 (a mesh scale: non-zero), got " + VectorText(s);
}

void CheckVisual(const std::string& where, const VisualShape& shape) {
  CheckPose(where, "pose", shape.pose);
  if (const std::string problem = SizeProblem(shape); !problem.empty()) {
    Fail(where, "size " + problem);
  }
  if (shape.kind == VisualShape::Kind::kMesh && shape.mesh_file.empty()) {
    Fail(where, "mesh_file must name a file, got ''");
  }
  if (!((shape.rgba.array() >= 0.0).all() && (shape.rgba.array() <= 1.0).all())) {
    Fail(where, "rgba must be in [0, 1], got " + VectorText(shape.rgba));
  }
}

void CheckLimits(const std::string& where, const RobotJoint& joint) {
  const RobotJoint::Limits& l = joint.limits;
  const bool should_bound = joint.type != JointType::kContinuous;
  if (l.bounded != should_bound) {
    Fail(where, std::string("limits.bounded must be ") + (should_bound ? "true" : "false") +
                    " for a " + JointTypeName(joint.type) + " joint");
  }
  if (l.bounded && !(std::isfinite(l.lower) && std::isfinite(l.upper) && l.lower <= l.upper)) {
    Fail(where, "limits must have finite lower <= upper, got lower " + NumberText(l.lower) +
                    ", upper " + NumberText(l.upper));
  }
  if (!l.bounded && !(l.lower == -kInfinity && l.upper == kInfinity)) {
    Fail(where, "limits of an unbounded joint must be -inf and inf, got lower " +
                    NumberText(l.lower) + ", upper " + NumberText(l.upper));
  }
  if (!(l.velocity >= 0.0))
    Fail(where, "limits.velocity must be >= 0, got " + NumberText(l.velocity));
  if (!(l.effort >= 0.0)) Fail(where, "limits.effort must be >= 0, got " + NumberText(l.effort));
}

void CheckJoint(const std::string& where, const RobotJoint& joint) {
  CheckPose(where, "pose", joint.pose);
  if (!joint.axis.allFinite() || !(std::abs(joint.axis.norm() - 1.0) <= kRigidTolerance)) {
    Fail(where, "axis must be a unit vector, got " + VectorText(joint.axis));
  }
  CheckLimits(where, joint);
}

template <typename Named>
std::string NameList(const std::vector<Named>& items) {
  std::string list;
  for (const Named& item : items) list += (list.empty() ? "'" : ", '") + item.name + "'";
  return list;
}

RobotBody PlanarBody(const std::string& name, double mass, const Eigen::Vector3d& com, double izz,
                     const VisualShape& visual) {
  return RobotBody{
      name,
      MassProperties{mass, com, Eigen::Vector3d(0.5 * izz, 0.5 * izz, izz).asDiagonal()},
      {visual},
      {}};
}

// The colours of robots/paper.urdf; its 0.1 m thick link boxes.
const Eigen::Vector4d kGold(0.8, 0.65, 0.2, 1.0);
const Eigen::Vector4d kGrey(0.75, 0.75, 0.75, 1.0);

VisualShape Box(const Eigen::Vector3d& size, const Eigen::Vector3d& center,
                const Eigen::Vector4d& rgba) {
  VisualShape box;
  box.size = size;
  box.pose.translation() = center;
  box.rgba = rgba;
  return box;
}

}  // namespace

RobotModel::RobotModel(BaseKind base_kind, const Eigen::Isometry3d& base_pose,
                       std::vector<RobotBody> bodies, std::vector<RobotJoint> joints,
                       std::vector<RobotFrame> frames, std::string end_effector,
                       std::vector<std::string> warnings)
    : base_kind_(base_kind),
      base_pose_(base_pose),
      bodies_(std::move(bodies)),
      joints_(std::move(joints)),
      frames_(std::move(frames)),
      end_effector_(std::move(end_effector)),
      warnings_(std::move(warnings)) {
  Validate();
}

RobotModel RobotModel::FromParameters(const RobotParameters& parameters) {
  parameters.Validate();
  const double side = parameters.base_size;
  std::vector<RobotBody> bodies{PlanarBody(
      "spacecraft", parameters.base_mass, Eigen::Vector3d::Zero(), parameters.base_inertia,
      Box(Eigen::Vector3d(side, side, side), Eigen::Vector3d::Zero(), kGold))};
  std::vector<RobotJoint> joints;
  std::vector<RobotFrame> frames{RobotFrame{"spacecraft", 0, Eigen::Isometry3d::Identity()}};
  Eigen::Vector3d joint_position(parameters.mount.x(), parameters.mount.y(), 0.0);
  for (const LinkParameters& link : parameters.links) {
    const std::string number = std::to_string(joints.size() + 1);
    RobotJoint joint;
    joint.name = "joint" + number;
    joint.pose.translation() = joint_position;  // type kContinuous, axis z: the defaults
    joints.push_back(joint);
    bodies.push_back(PlanarBody("link" + number, link.mass, Eigen::Vector3d(link.com_offset, 0, 0),
                                link.inertia,
                                Box(Eigen::Vector3d(link.length, 0.1, 0.1),
                                    Eigen::Vector3d(0.5 * link.length, 0.0, 0.0), kGrey)));
    frames.push_back(RobotFrame{"link" + number, static_cast<int>(joints.size()),
                                Eigen::Isometry3d::Identity()});
    joint_position = Eigen::Vector3d(link.length, 0.0, 0.0);
  }
  Eigen::Isometry3d X_tool = Eigen::Isometry3d::Identity();
  X_tool.translation() = joint_position;
  frames.push_back(RobotFrame{"tool", static_cast<int>(joints.size()), X_tool});
  return RobotModel(BaseKind::kPlanar, Eigen::Isometry3d::Identity(), std::move(bodies),
                    std::move(joints), std::move(frames), "tool");
}

std::vector<std::string> RobotModel::joint_names() const {
  std::vector<std::string> names;
  for (const RobotJoint& joint : joints_) names.push_back(joint.name);
  return names;
}

const RobotFrame& RobotModel::frame(const std::string& name) const {
  for (const RobotFrame& f : frames_) {
    if (f.name == name) return f;
  }
  throw RobotModelError("RobotModel: no frame '" + name + "'; frames: " + NameList(frames_));
}

int RobotModel::BodyIndex(const std::string& name) const {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (bodies_[i].name == name) return static_cast<int>(i);
  }
  throw RobotModelError("RobotModel: no body '" + name + "'; bodies: " + NameList(bodies_));
}

double RobotModel::total_mass() const {
  double mass = 0.0;
  for (const RobotBody& body : bodies_) mass += body.mass_properties.mass;
  return mass;
}

void RobotModel::SetMassProperties(int body, const MassProperties& mass_properties) {
  if (body < 0 || body >= static_cast<int>(bodies_.size())) {
    throw RobotModelError("RobotModel: body index must be in [0, " +
                          std::to_string(bodies_.size() - 1) + "], got " + std::to_string(body));
  }
  if (const std::string problem = mass_properties.Problem(); !problem.empty()) {
    Fail(Item("bodies", body, bodies_[body].name), "mass_properties." + problem);
  }
  bodies_[body].mass_properties = mass_properties;
}

void RobotModel::Validate() const {
  if (const std::string problem = PoseProblem(base_pose_); !problem.empty()) {
    throw RobotModelError("RobotModel: base_pose " + problem);
  }
  if (bodies_.size() != joints_.size() + 1) {
    Fail("bodies", "must be one more than the joints (" + std::to_string(joints_.size()) +
                       "), got " + std::to_string(bodies_.size()));
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const std::string where = Item("bodies", i, bodies_[i].name);
    CheckName(where, bodies_[i].name, names);
    if (const std::string problem = bodies_[i].mass_properties.Problem(); !problem.empty()) {
      Fail(where, "mass_properties." + problem);
    }
    for (std::size_t k = 0; k < bodies_[i].visuals.size(); ++k) {
      CheckVisual(where + ".visuals[" + std::to_string(k) + "]", bodies_[i].visuals[k]);
    }
    for (std::size_t k = 0; k < bodies_[i].collisions.size(); ++k) {
      CheckVisual(where + ".collisions[" + std::to_string(k) + "]", bodies_[i].collisions[k]);
    }
  }
  names.clear();
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const std::string where = Item("joints", i, joints_[i].name);
    CheckName(where, joints_[i].name, names);
    CheckJoint(where, joints_[i]);
  }
  names.clear();
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const std::string where = Item("frames", i, frames_[i].name);
    CheckName(where, frames_[i].name, names);
    if (frames_[i].body < 0 || frames_[i].body >= static_cast<int>(bodies_.size())) {
      Fail(where, "body must be in [0, " + std::to_string(bodies_.size() - 1) + "], got " +
                      std::to_string(frames_[i].body));
    }
    CheckPose(where, "pose", frames_[i].pose);
  }
  if (names.count(end_effector_) == 0) {  // names: the frames'
    Fail("end_effector",
         "must name a frame (" + NameList(frames_) + "), got '" + end_effector_ + "'");
  }
}

Eigen::VectorXd RobotModel::DefaultQ() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(num_q());
  if (base_kind_ == BaseKind::kFree) {
    q.head<4>() = WxyzFromQuaternion(CanonicalQuaternion(Eigen::Quaterniond(base_pose_.linear())));
    q.segment<3>(4) = base_pose_.translation();
  }
  return q;
}

Eigen::Isometry3d RobotModel::BasePose(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (base_kind_ == BaseKind::kFixed) return base_pose_;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (base_kind_ == BaseKind::kPlanar) {
    X.linear() = Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()).toRotationMatrix();
    X.translation() = Eigen::Vector3d(q[1], q[2], 0.0);
    return base_pose_ * X;  // X_WP X_PB
  }
  const Eigen::Quaterniond quaternion = QuaternionFromWxyz(q.head<4>());
  if (!(quaternion.norm() > 0.0)) {
    throw RobotModelError("RobotModel: q's base quaternion must be non-zero, got " +
                          VectorText(q.head<4>()));
  }
  X.linear() = quaternion.normalized().toRotationMatrix();
  X.translation() = q.segment<3>(4);
  return X;
}

std::vector<Eigen::Isometry3d> RobotModel::BodyPoses(
    const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (q.size() != num_q() || !q.allFinite()) {
    throw RobotModelError("RobotModel: q must hold num_q() = " + std::to_string(num_q()) +
                          " finite numbers, got " + VectorText(q));
  }
  std::vector<Eigen::Isometry3d> X_WB{BasePose(q)};
  const int first = NumBaseQ(base_kind_);
  for (int i = 0; i < num_joints(); ++i) {
    X_WB.push_back(X_WB.back() * joints_[i].pose * joints_[i].Motion(q[first + i]));
  }
  return X_WB;
}

Eigen::Isometry3d RobotModel::FramePose(const std::string& name,
                                        const Eigen::Ref<const Eigen::VectorXd>& q) const {
  const RobotFrame& f = frame(name);
  return BodyPoses(q)[f.body] * f.pose;
}

}  // namespace iac
