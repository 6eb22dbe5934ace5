#include "plant/mujoco/mujoco_mjcf.h"

#include <algorithm>

#include <Eigen/Eigenvalues>

#include "framework/number_text.h"

namespace iac {
namespace {

// MuJoCo applies no compiler heuristics to what we give it: angles in radians (only quat is
// written, but say so), no inertia from geoms, no inertia balancing, no fusing of jointless
// bodies into their parents (the payload bodies stay separate). Sizes: no constraint rows
// nor contacts, and a stack of 50000 mjtNum (400 KB): MuJoCo's defaults (500 constraint
// rows, a 10 MB stack) make an mjData of 13 MB, which MuJoCo allocates and zeroes at every
// load (its compiler test-runs the model) and for every context, 30 ms each here.
constexpr const char* kHeader =
    "<mujoco model=\"iac\">\n"
    "  <compiler angle=\"radian\" inertiafromgeom=\"false\" balanceinertia=\"false\""
    " fusestatic=\"false\"/>\n"
    "  <size njmax=\"0\" nconmax=\"0\" nstack=\"50000\"/>\n"
    "  <option gravity=\"0 0 0\" integrator=\"Euler\">\n"
    "    <flag constraint=\"disable\" contact=\"disable\" passive=\"disable\""
    " gravity=\"disable\"/>\n"
    "  </option>\n"
    "  <worldbody>\n";
constexpr const char* kFooter = "  </worldbody>\n</mujoco>\n";

void AppendNumbers(std::string& out, const Eigen::Ref<const Eigen::VectorXd>& numbers) {
  for (Eigen::Index i = 0; i < numbers.size(); ++i) {
    if (i > 0) out += ' ';
    AppendNumber(out, numbers[i]);
  }
}

// The XML attribute value of `text`.
std::string Escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    out += c == '&'    ? "&amp;"
           : c == '<'  ? "&lt;"
           : c == '>'  ? "&gt;"
           : c == '"'  ? "&quot;"
           : c == '\'' ? "&apos;"
                       : std::string(1, c);
  }
  return out;
}

// ` pos="x y z" quat="w x y z"` of the pose X (MuJoCo's quaternion order).
void AppendPose(std::string& out, const Eigen::Isometry3d& X) {
  out += " pos=\"";
  AppendNumbers(out, X.translation());
  out += "\" quat=\"";
  AppendNumbers(out, WxyzFromQuaternion(Eigen::Quaterniond(X.linear())));
  out += '"';
}

void AppendIndent(std::string& out, int depth) { out.append(2 * depth + 4, ' '); }

void OpenBody(std::string& out, int depth, const std::string& name, const Eigen::Isometry3d& X) {
  AppendIndent(out, depth);
  out += "<body name=\"" + Escaped(name) + '"';
  AppendPose(out, X);
  out += ">\n";
}

void CloseBody(std::string& out, int depth) {
  AppendIndent(out, depth);
  out += "</body>\n";
}

// The inertial element: centre of mass, principal moments and axes R_BI (see the header).
void AppendInertial(std::string& out, int depth, const MassProperties& mass_properties) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(mass_properties.inertia);
  Eigen::Matrix3d axes = solver.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  Eigen::Vector3d moments = solver.eigenvalues();  // ascending
  moments[2] = std::min(moments[2], moments[0] + moments[1]);
  Eigen::Isometry3d X_BI = Eigen::Isometry3d::Identity();
  X_BI.linear() = axes;
  X_BI.translation() = mass_properties.center_of_mass;
  AppendIndent(out, depth + 1);
  out += "<inertial";
  AppendPose(out, X_BI);
  out += " mass=\"";
  AppendNumber(out, mass_properties.mass);
  out += "\" diaginertia=\"";
  AppendNumbers(out, moments);
  out += "\"/>\n";
}

void AppendJoint(std::string& out, int depth, const std::string& name, const char* type,
                 const Eigen::Vector3d& axis) {
  AppendIndent(out, depth + 1);
  out += "<joint";
  if (!name.empty()) out += " name=\"" + Escaped(name) + '"';
  out += std::string(" type=\"") + type + "\" axis=\"";
  AppendNumbers(out, axis);
  out += "\" limited=\"false\"/>\n";
}

void AppendFreeJoint(std::string& out, int depth) {
  AppendIndent(out, depth + 1);
  out += "<freejoint/>\n";
}

// The base body (open) with its joints, at depth 0.
void OpenBase(std::string& out, const RobotModel& robot) {
  OpenBody(out, 0, robot.bodies()[0].name, robot.base_pose());
  if (robot.base_kind() == BaseKind::kFree) AppendFreeJoint(out, 0);
  if (robot.base_kind() == BaseKind::kPlanar) {
    AppendJoint(out, 0, "", "slide", Eigen::Vector3d::UnitX());
    AppendJoint(out, 0, "", "slide", Eigen::Vector3d::UnitY());
    AppendJoint(out, 0, "", "hinge", Eigen::Vector3d::UnitZ());
  }
}

// The held payloads whose frame is on body `body`, as jointless children at depth + 1.
void AppendHeldPayloads(std::string& out, int depth, const RobotModel& robot, int body,
                        const std::vector<Payload>& held_payloads) {
  for (const Payload& payload : held_payloads) {
    const RobotFrame& frame = robot.frame(payload.frame);
    if (frame.body != body) continue;
    OpenBody(out, depth + 1, payload.name, frame.pose * payload.pose);
    AppendInertial(out, depth + 1, payload.mass_properties);
    CloseBody(out, depth + 1);
  }
}

void ValidateFreeBodies(const std::vector<Payload>& free_bodies) {
  for (const Payload& body : free_bodies) {
    if (body.name.empty()) throw RobotModelError("free body: name must not be empty");
    if (const std::string problem = body.mass_properties.Problem(); !problem.empty()) {
      throw RobotModelError("free body '" + body.name + "': mass_properties." + problem);
    }
  }
}

}  // namespace

std::string WriteMujocoMjcf(const RobotModel& robot, const std::vector<Payload>& held_payloads,
                            const std::vector<Payload>& free_bodies) {
  ValidatePayloads(held_payloads, robot);
  ValidateFreeBodies(free_bodies);
  std::string out = kHeader;
  OpenBase(out, robot);
  const int n = robot.num_joints();
  for (int i = 0; i <= n; ++i) {
    if (i > 0) {
      const RobotJoint& joint = robot.joints()[i - 1];
      OpenBody(out, i, robot.bodies()[i].name, joint.pose);
      const bool slide = joint.type == JointType::kPrismatic;
      AppendJoint(out, i, joint.name, slide ? "slide" : "hinge", joint.axis);
    }
    AppendInertial(out, i, robot.bodies()[i].mass_properties);
    AppendHeldPayloads(out, i, robot, i, held_payloads);
  }
  for (int i = n; i >= 0; --i) CloseBody(out, i);
  for (const Payload& body : free_bodies) {
    OpenBody(out, 0, body.name, Eigen::Isometry3d::Identity());
    AppendFreeJoint(out, 0);
    AppendInertial(out, 0, body.mass_properties);
    CloseBody(out, 0);
  }
  return out + kFooter;
}

}  // namespace iac
