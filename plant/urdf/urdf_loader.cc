#include "plant/urdf/urdf_loader.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "framework/number_text.h"
#include "plant/urdf/urdf_document.h"

namespace iac {
namespace {

// Collects urdfdom's console_bridge output while it parses, so that nothing reaches stderr.
// console_bridge's handler is process-wide: the caller holds Mutex().
class UrdfdomLog : public console_bridge::OutputHandler {
 public:
  UrdfdomLog() { console_bridge::useOutputHandler(this); }
  ~UrdfdomLog() override { console_bridge::restorePreviousOutputHandler(); }
  UrdfdomLog(const UrdfdomLog&) = delete;
  UrdfdomLog& operator=(const UrdfdomLog&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char* /*file*/,
           int /*line*/) override {
    (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR ? errors : warnings).push_back(text);
  }

  std::vector<std::string> errors;
  std::vector<std::string> warnings;
};

std::mutex& Mutex() {
  static std::mutex mutex;
  return mutex;
}

/// What to add or change for urdfdom's errors that need it said (none for the others).
std::string Hint(const std::string& errors) {
  if (errors.find("geometry") != std::string::npos ||
      errors.find("Geometry") != std::string::npos) {
    return " (a <geometry> holds exactly one of <box size=\"X Y Z\"/>, <cylinder radius=\"R\" "
           "length=\"L\"/>, <sphere radius=\"R\"/> or <mesh filename=\"...\"/>)";
  }
  return "";
}

urdf::ModelInterfaceSharedPtr Parse(const std::string& xml, const UrdfDocument& document,
                                    std::vector<std::string>& warnings) {
  const std::lock_guard<std::mutex> lock(Mutex());
  UrdfdomLog log;
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  // urdfdom keeps a link whose visual or inertial it could not parse (logging an error and
  // leaving the fields it missed at 0): any logged error rejects the file.
  if (!model || !log.errors.empty()) {
    std::string errors;
    for (const std::string& e : log.errors) errors += (errors.empty() ? "" : "; ") + e;
    throw RobotModelError(document.WhereMentioned(errors) + "urdfdom could not read it: " + errors +
                          Hint(errors));
  }
  for (const std::string& w :
       log.warnings) {  // urdfdom repeats some (link.visual and visual_array)
    if (std::find(warnings.begin(), warnings.end(), "urdfdom: " + w) == warnings.end()) {
      warnings.push_back("urdfdom: " + w);
    }
  }
  return model;
}

Eigen::Vector3d ToVector(const urdf::Vector3& v) { return Eigen::Vector3d(v.x, v.y, v.z); }

Eigen::Matrix3d ToRotation(const urdf::Rotation& r) {
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = ToRotation(pose.rotation);
  X.translation() = ToVector(pose.position);
  return X;
}

bool IsMoving(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS ||
         joint.type == urdf::Joint::PRISMATIC;
}

std::string Quoted(const std::string& name) { return "'" + name + "'"; }

std::string JointCount(int count) {
  return std::to_string(count) + (count == 1 ? " joint" : " joints");
}

// How a user names the end effector: the command line's option, a scenario's key.
constexpr const char* kEndEffectorOption =
    "the end effector (--end-effector, or robot.end_effector in a scenario)";

// Turns the urdfdom tree into the serial chain of a RobotModel, checking what needs a line.
/// A URDF geometry (box, cylinder, sphere or mesh) as a shape placed at `pose` (X_BG), grey.
VisualShape ShapeOfGeometry(const urdf::Geometry& g, const Eigen::Isometry3d& pose) {
  VisualShape shape;
  shape.pose = pose;
  if (g.type == urdf::Geometry::BOX) {
    shape.kind = VisualShape::Kind::kBox;
    shape.size = ToVector(static_cast<const urdf::Box&>(g).dim);
  } else if (g.type == urdf::Geometry::CYLINDER) {
    const auto& cylinder = static_cast<const urdf::Cylinder&>(g);
    shape.kind = VisualShape::Kind::kCylinder;
    shape.size = Eigen::Vector3d(cylinder.radius, cylinder.length, 0.0);
  } else if (g.type == urdf::Geometry::SPHERE) {
    shape.kind = VisualShape::Kind::kSphere;
    shape.size = Eigen::Vector3d(static_cast<const urdf::Sphere&>(g).radius, 0.0, 0.0);
  } else {
    const auto& mesh = static_cast<const urdf::Mesh&>(g);
    shape.kind = VisualShape::Kind::kMesh;
    shape.size = ToVector(mesh.scale);
    shape.mesh_file = mesh.filename;
  }
  return shape;
}

class ChainBuilder {
 public:
  ChainBuilder(const urdf::ModelInterface& urdf, const UrdfDocument& document,
               const std::string& source)
      : urdf_(urdf), document_(document), source_(source) {}

  RobotModel Build(const UrdfOptions& options, std::vector<std::string> warnings);

 private:
  const urdf::Link& Link(const std::string& name) const { return *urdf_.getLink(name); }
  std::string ChooseEndEffector(const std::string& requested) const;
  /// The revolute, continuous and prismatic joints between the base and `link`.
  int MovingJointsTo(const std::string& link) const;
  void MarkChain(const std::string& end_effector);
  /// A joint off the chain, held: at 0, or a mimic joint at its mimicked value.
  double HeldPosition(const urdf::Joint& joint) const;
  Eigen::Isometry3d HeldMotion(const urdf::Joint& joint) const;
  /// Every body must have mass once its fixed links are merged in.
  void RequireMassiveBodies() const;
  void SetBase();
  /// The arm's root link bolted to `mount`'s spacecraft, body 0.
  void Mount(const UrdfMount& mount);
  void Visit(const urdf::Link& link, int body, const Eigen::Isometry3d& X_BL);
  void AddInertial(const urdf::Link& link, int body, const Eigen::Isometry3d& X_BL);
  void AddVisuals(const urdf::Link& link, int body, const Eigen::Isometry3d& X_BL);
  Eigen::Vector3d UnitAxis(const urdf::Joint& joint) const;
  RobotJoint ToJoint(const urdf::Joint& joint, const Eigen::Isometry3d& X_PJ) const;

  const urdf::ModelInterface& urdf_;
  const UrdfDocument& document_;
  const std::string& source_;
  std::string base_link_;
  std::set<std::string> chain_;  // the joints from the base to the end effector
  std::string end_effector_;
  BaseKind base_kind_ = BaseKind::kFree;
  Eigen::Isometry3d base_pose_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_B_base_link_ = Eigen::Isometry3d::Identity();
  std::vector<RobotBody> bodies_;
  std::vector<RobotJoint> joints_;
  std::vector<RobotFrame> frames_;
  std::vector<std::string> warnings_;
};

RobotModel ChainBuilder::Build(const UrdfOptions& options, std::vector<std::string> warnings) {
  warnings_ = std::move(warnings);
  SetBase();
  end_effector_ = ChooseEndEffector(options.end_effector);
  MarkChain(end_effector_);
  if (options.mount) {
    Mount(*options.mount);
  } else {
    bodies_.push_back(RobotBody{base_link_, {}, {}, {}});
  }
  Visit(Link(base_link_), 0, X_B_base_link_);
  RequireMassiveBodies();
  try {
    return RobotModel(base_kind_, base_pose_, std::move(bodies_), std::move(joints_),
                      std::move(frames_), end_effector_, std::move(warnings_));
  } catch (const RobotModelError& e) {  // what the URDF checks above did not catch
    throw RobotModelError(source_ + ": " + e.what());
  }
}

void ChainBuilder::SetBase() {
  const urdf::LinkConstSharedPtr world = urdf_.getLink("world");
  if (!world) {  // UrdfDocument: then the root is not "world", and "world" has one child
    base_link_ = urdf_.getRoot()->name;
    return;
  }
  const urdf::Joint& joint = *world->child_joints.at(0);
  base_link_ = joint.child_link_name;
  base_pose_ = ToIsometry(joint.parent_to_joint_origin_transform);  // X_WJ
  if (joint.type == urdf::Joint::FIXED) {
    base_kind_ = BaseKind::kFixed;
  } else if (joint.type == urdf::Joint::PLANAR) {
    base_kind_ = BaseKind::kPlanar;
    // P: the joint frame J turned so that its z is the normal; the base frame B moves in P
    // and coincides with it at q = 0, so the link frame L = J sits at X_BL = R_PJ.
    const Eigen::Matrix3d R_JP =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), UnitAxis(joint))
            .toRotationMatrix();
    base_pose_.linear() = base_pose_.linear() * R_JP;
    X_B_base_link_.linear() = R_JP.transpose();
  }
}

void ChainBuilder::Mount(const UrdfMount& mount) {
  const std::string where = source_ + ": mount: ";
  if (const std::string problem = mount.spacecraft.Problem(); !problem.empty()) {
    throw RobotModelError(where + "spacecraft " + problem);
  }
  if (!(mount.size.minCoeff() > 0.0) || !mount.size.allFinite()) {
    throw RobotModelError(where + "spacecraft size must be 3 finite lengths > 0, got " +
                          VectorText(mount.size));
  }
  if (mount.base != BaseKind::kFree && mount.base != BaseKind::kPlanar) {
    throw RobotModelError(where + "base must be free or planar");
  }
  base_kind_ = mount.base;
  base_pose_ = Eigen::Isometry3d::Identity();
  if (mount.base == BaseKind::kPlanar) {
    if (!(mount.plane_normal.norm() > 0.0) || !mount.plane_normal.allFinite()) {
      throw RobotModelError(where + "plane_normal must be a finite non-zero vector, got " +
                            VectorText(mount.plane_normal));
    }
    base_pose_.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), mount.plane_normal)
            .toRotationMatrix();
  }
  X_B_base_link_ = mount.pose;  // the root link R in the spacecraft frame S = B
  const std::string name = urdf_.getLink("spacecraft") ? "spacecraft_mount" : "spacecraft";
  VisualShape box;
  box.size = mount.size;
  box.rgba = Eigen::Vector4d(0.85, 0.75, 0.35, 1.0);
  bodies_.push_back(RobotBody{name, mount.spacecraft, {box}, {}});
  frames_.push_back(RobotFrame{name, 0, Eigen::Isometry3d::Identity()});
}

std::string ChainBuilder::ChooseEndEffector(const std::string& requested) const {
  if (requested == "world") {
    throw RobotModelError(document_.Where("link", "world") + kEndEffectorOption +
                          " must be a link reachable from the base '" + base_link_ +
                          "', got 'world' (the inertial frame)");
  }
  if (!requested.empty() && urdf_.getLink(requested)) return requested;
  std::vector<std::string> names;  // every link if `requested` is unknown, else the leaves
  for (const auto& [name, link] : urdf_.links_) {
    if (name != "world" && (!requested.empty() || link->child_joints.empty())) {
      names.push_back(name);
    }
  }
  std::string listed;
  for (const std::string& name : names) {
    listed += (listed.empty() ? "" : ", ") + Quoted(name) + " (line " +
              std::to_string(document_.line("link", name)) +
              (requested.empty() ? ", " + JointCount(MovingJointsTo(name)) : "") + ")";
  }
  if (!requested.empty()) {
    throw RobotModelError(source_ + ": " + kEndEffectorOption + " must name a link of the file (" +
                          listed + "), got " + Quoted(requested));
  }
  if (names.size() > 1) {
    throw RobotModelError(source_ + ": the end effector is ambiguous: the tree has " +
                          std::to_string(names.size()) + " leaf links, " + listed +
                          " (the moving joints from the base to each); name one with " +
                          kEndEffectorOption);
  }
  return names.at(0);  // UrdfDocument: at least one link; a tree has a leaf
}

int ChainBuilder::MovingJointsTo(const std::string& link_name) const {
  int count = 0;
  for (const urdf::Link* link = &Link(link_name); link->name != base_link_;
       link = link->getParent().get()) {
    if (IsMoving(*link->parent_joint)) ++count;
  }
  return count;
}

void ChainBuilder::MarkChain(const std::string& end_effector) {
  for (const urdf::Link* link = &Link(end_effector); link->name != base_link_;
       link = link->getParent().get()) {
    chain_.insert(link->parent_joint->name);
  }
}

void ChainBuilder::Visit(const urdf::Link& link, int body, const Eigen::Isometry3d& X_BL) {
  frames_.push_back(RobotFrame{link.name, body, X_BL});
  AddInertial(link, body, X_BL);
  AddVisuals(link, body, X_BL);
  for (const urdf::JointSharedPtr& joint : link.child_joints) {
    const Eigen::Isometry3d X_BJ = X_BL * ToIsometry(joint->parent_to_joint_origin_transform);
    const urdf::Link& child = Link(joint->child_link_name);
    if (IsMoving(*joint) && chain_.count(joint->name) > 0) {
      if (joint->mimic) {
        throw RobotModelError(document_.Where("joint", joint->name, "mimic") + "mimics joint " +
                              Quoted(joint->mimic->joint_name) +
                              " but is on the chain from the base to the end effector " +
                              Quoted(end_effector_) +
                              ": every joint of the arm's chain is a coordinate of its own (a "
                              "mimic joint may only be off the chain, held at its mimicked "
                              "value)");
      }
      joints_.push_back(ToJoint(*joint, X_BJ));
      bodies_.push_back(RobotBody{child.name, {}, {}, {}});
      Visit(child, static_cast<int>(bodies_.size()) - 1, Eigen::Isometry3d::Identity());
      continue;
    }
    if (!IsMoving(*joint)) {
      Visit(child, body, X_BJ);  // a fixed joint: the child frame is the joint frame
      continue;
    }
    const double held = HeldPosition(*joint);
    warnings_.push_back(
        "joint " + Quoted(joint->name) + " is not on the chain from the base to " +
        Quoted(end_effector_) + "; held at " + NumberText(held) +
        (joint->mimic ? " (it mimics " + Quoted(joint->mimic->joint_name) + ")" : "") +
        " and merged into " + Quoted(bodies_[body].name));
    Visit(child, body, X_BJ * HeldMotion(*joint));
  }
}

double ChainBuilder::HeldPosition(const urdf::Joint& joint) const {
  if (!joint.mimic) return 0.0;
  const urdf::JointConstSharedPtr mimicked = urdf_.getJoint(joint.mimic->joint_name);
  const std::string where = document_.Where("joint", joint.name, "mimic");
  if (!mimicked) {
    throw RobotModelError(where + "mimic/joint must name a joint of the file, got " +
                          Quoted(joint.mimic->joint_name));
  }
  if (chain_.count(mimicked->name) > 0 && IsMoving(*mimicked)) {
    throw RobotModelError(where + "mimics " + Quoted(mimicked->name) +
                          ", a joint of the arm's chain: a joint held off the chain cannot "
                          "follow a coordinate (make the end effector a link beyond it, or "
                          "remove the mimic)");
  }
  if (mimicked->mimic) {
    throw RobotModelError(where + "mimics " + Quoted(mimicked->name) +
                          ", which mimics a joint itself: a mimic joint must mimic a joint "
                          "of its own coordinate");
  }
  return joint.mimic->offset;  // the mimicked joint is held at 0
}

Eigen::Isometry3d ChainBuilder::HeldMotion(const urdf::Joint& joint) const {
  const Eigen::Vector3d axis = UnitAxis(joint);  // a zero axis is an error even where held
  const double q = HeldPosition(joint);
  Eigen::Isometry3d X_JC = Eigen::Isometry3d::Identity();
  if (joint.type == urdf::Joint::PRISMATIC) {
    X_JC.translation() = q * axis;
  } else {
    X_JC.linear() = Eigen::AngleAxisd(q, axis).toRotationMatrix();
  }
  return X_JC;
}

void ChainBuilder::RequireMassiveBodies() const {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const MassProperties& body = bodies_[i].mass_properties;
    const std::string& link = bodies_[i].name;
    const std::string where =
        document_.Where("link", link) + "the body it roots (" +
        (i == 0 ? std::string("the base") : "moved by joint " + Quoted(joints_[i - 1].name)) + ")";
    if (!(body.mass > 0.0)) {
      throw RobotModelError(where + " has no mass: " + Quoted(link) +
                            " and the links fixed to it have no <inertial> with a mass > 0; "
                            "give one of them one");
    }
    if (const std::string problem = MassProperties::InertiaProblem(body.inertia);
        !problem.empty()) {
      throw RobotModelError(where + ": its inertia " + problem + ": " + Quoted(link) +
                            " and the links fixed to it are point masses (an <inertial> with a "
                            "zero inertia); give one of them an inertia");
    }
  }
}

void ChainBuilder::AddInertial(const urdf::Link& link, int body, const Eigen::Isometry3d& X_BL) {
  if (!link.inertial) return;  // a massless frame, merged (its body needs mass from others)
  const urdf::Inertial& in = *link.inertial;
  Eigen::Matrix3d inertia;
  inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const MassProperties in_link =
      MassProperties{in.mass, ToVector(in.origin.position), inertia}.Transformed(
          Eigen::Isometry3d(ToRotation(in.origin.rotation)));  // inertial frame -> link frame
  if (!in_link.IsMassless()) {
    const std::string massless = " (or 0 with a zero inertia: a massless frame)";
    if (const std::string problem = MassProperties::MassProblem(in.mass); !problem.empty()) {
      throw RobotModelError(document_.Where("link", link.name, "inertial/mass") + "inertial/mass " +
                            problem + massless);
    }
    // A zero inertia with a mass is a point mass (common for sensor frames): only the
    // body's combined inertia must be positive definite (RobotModel checks it).
    const std::string problem =
        inertia.isZero(0.0) ? std::string() : MassProperties::InertiaProblem(inertia);
    if (!problem.empty()) {
      throw RobotModelError(document_.Where("link", link.name, "inertial/inertia") +
                            "inertial/inertia " + problem);
    }
  }
  MassProperties& total = bodies_[body].mass_properties;
  total = total.Combined(in_link.Transformed(X_BL));
}

void ChainBuilder::AddVisuals(const urdf::Link& link, int body, const Eigen::Isometry3d& X_BL) {
  for (const urdf::VisualSharedPtr& visual : link.visual_array) {
    if (!visual || !visual->geometry) continue;
    VisualShape shape = ShapeOfGeometry(*visual->geometry, X_BL * ToIsometry(visual->origin));
    shape.link = link.name;
    if (visual->material) {
      const urdf::Color& c = visual->material->color;
      shape.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
    }
    bodies_[body].visuals.push_back(shape);
  }
  for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
    if (!collision || !collision->geometry) continue;
    VisualShape shape = ShapeOfGeometry(*collision->geometry, X_BL * ToIsometry(collision->origin));
    shape.link = link.name;
    bodies_[body].collisions.push_back(shape);
  }
}

Eigen::Vector3d ChainBuilder::UnitAxis(const urdf::Joint& joint) const {
  const Eigen::Vector3d axis = ToVector(joint.axis);
  if (!(axis.norm() > 0.0)) {
    throw RobotModelError(document_.Where("joint", joint.name, "axis") +
                          "axis/xyz must be a non-zero vector, got " + VectorText(axis));
  }
  return axis.normalized();
}

RobotJoint ChainBuilder::ToJoint(const urdf::Joint& joint, const Eigen::Isometry3d& X_PJ) const {
  RobotJoint result;
  result.name = joint.name;
  result.type = joint.type == urdf::Joint::REVOLUTE    ? JointType::kRevolute
                : joint.type == urdf::Joint::PRISMATIC ? JointType::kPrismatic
                                                       : JointType::kContinuous;
  result.pose = X_PJ;
  result.axis = UnitAxis(joint);
  if (!joint.limits) return result;  // continuous without <limit>: unbounded, no limits
  const urdf::JointLimits& l = *joint.limits;
  const std::string where = document_.Where("joint", joint.name, "limit");
  if (result.type != JointType::kContinuous) {
    if (!(l.lower <= l.upper)) {
      throw RobotModelError(where + "limit/lower must be <= limit/upper, got lower " +
                            NumberText(l.lower) + ", upper " + NumberText(l.upper));
    }
    result.limits.bounded = true;
    result.limits.lower = l.lower;
    result.limits.upper = l.upper;
  }
  for (const auto& [field, value] : {std::pair<const char*, double>{"velocity", l.velocity},
                                     std::pair<const char*, double>{"effort", l.effort}}) {
    if (!(value >= 0.0)) {
      throw RobotModelError(where + "limit/" + field + " must be >= 0, got " + NumberText(value));
    }
  }
  result.limits.velocity = l.velocity;
  result.limits.effort = l.effort;
  return result;
}

}  // namespace

RobotModel LoadUrdfFile(const std::string& path, const UrdfOptions& options) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw RobotModelError(path + ": cannot read the file: " + std::strerror(errno));
  }
  std::ostringstream text;
  text << file.rdbuf();
  return LoadUrdfString(text.str(), path, options);
}

RobotModel LoadUrdfString(const std::string& xml, const std::string& source_name,
                          const UrdfOptions& options) {
  const UrdfDocument document(xml, source_name);
  std::vector<std::string> warnings;
  const urdf::ModelInterfaceSharedPtr urdf = Parse(xml, document, warnings);
  if (const std::string ignored = document.IgnoredElements(); !ignored.empty()) {
    warnings.push_back("ignored elements of <robot> that IAC does not read: " + ignored);
  }
  return ChainBuilder(*urdf, document, source_name).Build(options, std::move(warnings));
}

}  // namespace iac
