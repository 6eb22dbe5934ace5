#include "plant/robot_report.h"

#include <iomanip>
#include <ostream>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "plant/simbody/simbody_model.h"

namespace iac {

namespace {

/// Six significant digits: a summary for reading (the files keep every digit).
std::string Short(double value) {
  std::ostringstream text;
  text << std::setprecision(6) << value;
  return text.str();
}

std::string Vector(const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::string text = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) text += (i > 0 ? ", " : "") + Short(v[i]);
  return text + ")";
}

std::string Limits(const RobotJoint& joint) {
  const RobotJoint::Limits& l = joint.limits;
  const std::string unit = joint.type == JointType::kPrismatic ? " m" : " rad";
  std::string text =
      l.bounded ? "[" + Short(l.lower) + ", " + Short(l.upper) + "]" + unit : "unbounded";
  text += ", velocity " + Short(l.velocity) + ", effort " + Short(l.effort);
  return text;
}

void WriteBodies(const RobotModel& robot, std::ostream& out) {
  out << "bodies (mass kg; centre of mass m and principal central inertia kg m^2, body frame):\n";
  for (size_t i = 0; i < robot.bodies().size(); ++i) {
    const RobotBody& body = robot.bodies()[i];
    const MassProperties& m = body.mass_properties;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(m.inertia);
    out << "  " << i << " " << body.name << ": mass " << Short(m.mass) << ", com "
        << Vector(m.center_of_mass) << ", inertia " << Vector(principal.eigenvalues()) << "\n";
    if (i == 0) continue;
    const RobotJoint& joint = robot.joints()[i - 1];
    out << "    joint '" << joint.name << "' " << JointTypeName(joint.type) << ", axis "
        << Vector(joint.axis) << ", limits " << Limits(joint) << "\n";
  }
}

void WriteAtConfiguration(const RobotSetup& setup, const Eigen::VectorXd& q0, std::ostream& out) {
  const RobotModel& robot = setup.robot;
  const std::vector<Eigen::Isometry3d> poses = robot.BodyPoses(q0);
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < poses.size(); ++i) {
    const MassProperties& m = robot.bodies()[i].mass_properties;
    weighted += m.mass * (poses[i] * m.center_of_mass);
  }
  out << "at q0 = " << Vector(q0) << ":\n";
  out << "  centre of mass " << Vector(weighted / robot.total_mass()) << " m (world)\n";
  const Eigen::Isometry3d X_WT = robot.FramePose(setup.task_frame_name(), q0) * setup.task.offset;
  out << "  task frame origin " << Vector(X_WT.translation()) << " m (world)\n";
  const SimbodyModel model(setup);
  DynamicsModelData model_data = model.MakeData();
  ReducedDynamics reduced = ReducedDynamics::Sized(model.num_base_v(), model.num_joints());
  model.CalcReducedDynamics(model_data, q0, Eigen::VectorXd::Zero(robot.num_v()), &reduced);
  const Eigen::VectorXd eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(reduced.H_m).eigenvalues();
  out << "  reduced inertia H_m (eq. 46): eigenvalues " << Vector(eigenvalues)
      << ", condition number " << Short(eigenvalues.maxCoeff() / eigenvalues.minCoeff()) << "\n";
}

}  // namespace

void WriteRobotReport(const RobotSetup& setup, const Eigen::VectorXd& q0, std::ostream& out) {
  const RobotModel& robot = setup.robot;
  out << "base: " << BaseKindName(robot.base_kind()) << " (" << NumBaseV(robot.base_kind())
      << " dofs), arm: " << robot.num_joints() << " joints; q has " << robot.num_q()
      << " entries, v " << robot.num_v() << "\n";
  out << "total mass " << Short(robot.total_mass()) << " kg\n";
  WriteBodies(robot, out);
  out << "task: " << TaskKindName(setup.task.kind) << " of frame '" << setup.task_frame_name()
      << "' (body " << robot.frame(setup.task_frame_name()).body << ")\n";
  WriteAtConfiguration(setup, q0, out);
  out << "warnings: " << (robot.warnings().empty() ? "none" : "") << "\n";
  for (const std::string& warning : robot.warnings()) out << "  " << warning << "\n";
}

}  // namespace iac
