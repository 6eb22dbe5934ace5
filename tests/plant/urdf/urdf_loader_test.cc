#include "plant/urdf/urdf_loader.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plant/model/robot_parameters.h"
#include "tests/file_text.h"
#include "tests/plant/diagonal.h"

namespace iac {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::StrEq;
using ::testing::ThrowsMessage;

std::string RobotFile(const std::string& name) {
  return std::string(IAC_SOURCE_DIR) + "/robots/" + name;
}

using testing::Diagonal;
using testing::FileText;

// URDF's origin: translation xyz, then R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Isometry3d Origin(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = xyz;
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return X;
}

Eigen::Isometry3d RotationZ(double angle) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

// A link with an inertial of `mass` (kg) and diagonal inertia `moments` (kg m^2), one line.
std::string Link(const std::string& name, const std::string& mass = "1",
                 const std::string& moments = "1 1 1") {
  std::istringstream in(moments);
  std::string ixx, iyy, izz;
  in >> ixx >> iyy >> izz;
  return "<link name=\"" + name + "\"><inertial><mass value=\"" + mass + "\"/><inertia ixx=\"" +
         ixx + "\" ixy=\"0\" ixz=\"0\" iyy=\"" + iyy + "\" iyz=\"0\" izz=\"" + izz +
         "\"/></inertial></link>";
}

// A joint on one line; `inside` (origin, axis, limit) follows its parent and child.
std::string Joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& inside = "") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/>" + inside + "</joint>";
}

// <robot name="r">, then each element on a line of its own: element k is on line k + 2.
std::string Robot(const std::vector<std::string>& elements) {
  std::string xml = "<robot name=\"r\">\n";
  for (const std::string& element : elements) xml += element + "\n";
  return xml + "</robot>";
}

// ---- The shipped robots ------------------------------------------------------------------

struct Shipped {
  std::string file;
  int joints;
  BaseKind base;
  double mass;  // kg
  std::vector<std::string> bodies;
};

TEST(UrdfLoader, ShippedRobotsLoad) {
  const std::vector<Shipped> robots{
      {"paper.urdf", 2, BaseKind::kPlanar, 550, {"spacecraft", "link1", "link2"}},
      {"planar3.urdf", 3, BaseKind::kPlanar, 550, {"spacecraft", "link1", "link2", "link3"}},
      {"ets7.urdf",
       6,
       BaseKind::kFree,
       2550 + 35 + 22.5 + 21.9 + 16.5 + 26 + 18.5,
       {"base", "link1", "link2", "link3", "link4", "link5", "link6"}},
  };
  for (const Shipped& robot : robots) {
    SCOPED_TRACE(robot.file);
    const RobotModel model = LoadUrdfFile(RobotFile(robot.file));
    EXPECT_EQ(model.num_joints(), robot.joints);
    EXPECT_EQ(model.base_kind(), robot.base);
    EXPECT_EQ(model.num_q(), NumBaseQ(robot.base) + robot.joints);
    EXPECT_EQ(model.num_v(), NumBaseV(robot.base) + robot.joints);
    EXPECT_NEAR(model.total_mass(), robot.mass, 1e-12);
    std::vector<std::string> bodies;
    for (const RobotBody& body : model.bodies()) bodies.push_back(body.name);
    EXPECT_EQ(bodies, robot.bodies);
    EXPECT_EQ(model.end_effector_frame().name, "tool");
    EXPECT_EQ(model.end_effector_frame().body, robot.joints);
    EXPECT_TRUE(model.warnings().empty());
  }
}

void ExpectNear(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tolerance) {
  EXPECT_LE((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), tolerance) << a.matrix() << "\n"
                                                                        << b.matrix();
}

TEST(UrdfLoader, PaperUrdfEqualsTheRobotParametersFactory) {
  const RobotModel urdf = LoadUrdfFile(RobotFile("paper.urdf"));
  const RobotModel code = RobotModel::FromParameters(RobotParameters::Paper());
  ASSERT_EQ(urdf.bodies().size(), code.bodies().size());
  ExpectNear(urdf.base_pose(), code.base_pose(), 1e-15);
  for (std::size_t i = 0; i < code.bodies().size(); ++i) {
    SCOPED_TRACE(code.bodies()[i].name);
    const RobotBody& a = urdf.bodies()[i];
    const RobotBody& b = code.bodies()[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_NEAR(a.mass_properties.mass, b.mass_properties.mass, 1e-15);
    EXPECT_LE((a.mass_properties.center_of_mass - b.mass_properties.center_of_mass).norm(), 1e-15);
    EXPECT_LE((a.mass_properties.inertia - b.mass_properties.inertia).cwiseAbs().maxCoeff(), 1e-15);
    ASSERT_EQ(a.visuals.size(), b.visuals.size());
    for (std::size_t k = 0; k < a.visuals.size(); ++k) {
      EXPECT_EQ(a.visuals[k].kind, b.visuals[k].kind);
      EXPECT_EQ(a.visuals[k].size, b.visuals[k].size);
      ExpectNear(a.visuals[k].pose, b.visuals[k].pose, 1e-15);
    }
  }
  for (std::size_t i = 0; i < code.joints().size(); ++i) {
    const RobotJoint& a = urdf.joints()[i];
    const RobotJoint& b = code.joints()[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.type, b.type);
    ExpectNear(a.pose, b.pose, 1e-15);
    EXPECT_LE((a.axis - b.axis).norm(), 1e-15);
    EXPECT_EQ(a.limits.bounded, b.limits.bounded);
    EXPECT_EQ(a.limits.velocity, b.limits.velocity);
    EXPECT_EQ(a.limits.effort, b.limits.effort);
  }
  ASSERT_EQ(urdf.frames().size(), code.frames().size());
  for (const RobotFrame& f : code.frames()) {
    EXPECT_EQ(urdf.frame(f.name).body, f.body) << f.name;
    ExpectNear(urdf.frame(f.name).pose, f.pose, 1e-15);
  }
}

TEST(UrdfLoader, Planar3IsThreeUniformBarsOfTheSameTotal) {
  const RobotModel model = LoadUrdfFile(RobotFile("planar3.urdf"));
  const double length = 4.0 / 3.0, mass = 50.0 / 3.0, izz = mass * length * length / 12.0;
  for (int i = 1; i <= 3; ++i) {
    const MassProperties& link = model.bodies()[i].mass_properties;
    EXPECT_EQ(link.mass, mass);
    EXPECT_EQ(link.center_of_mass, Eigen::Vector3d(length / 2, 0, 0));
    EXPECT_EQ(link.inertia, Diagonal(izz / 2, izz / 2, izz));
    EXPECT_EQ(model.joints()[i - 1].pose.translation(),
              Eigen::Vector3d(i == 1 ? 0.5 : length, 0, 0));
  }
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  EXPECT_TRUE(model.FramePose("tool", q).translation().isApprox(Eigen::Vector3d(4.5, 0, 0), 1e-15));
  q.tail<3>() << M_PI / 2, -M_PI / 2, M_PI / 2;  // up, along x, up
  EXPECT_TRUE(model.FramePose("tool", q).translation().isApprox(
      Eigen::Vector3d(0.5 + length, 2 * length, 0), 1e-15));
}

// ETS-VII's joint origins (parent frame) and link masses, as in robots/ets7.urdf.
struct Ets7Joint {
  Eigen::Vector3d xyz, rpy;
  double mass;
};
const std::vector<Ets7Joint>& Ets7Joints() {
  static const std::vector<Ets7Joint> joints{
      {{-0.79, -0.29, 1.0}, {0, 0, M_PI}, 35.0}, {{0, -0.275, 0.35}, {-M_PI / 2, 0, 0}, 22.5},
      {{0, -0.87, 0}, {0, 0, 0}, 21.9},          {{-0.63, 0, 0}, {0, 0, 0}, 16.5},
      {{0, 0, 0.26}, {M_PI / 2, 0, 0}, 26.0},    {{0, 0, 0.28}, {0, -M_PI / 2, 0}, 18.5},
  };
  return joints;
}
const Eigen::Vector3d kEts7Tool(0, 0, 0.53);

// A uniform solid cylinder of radius 0.06 m along `segment`, about its centre, as
// scripts/generate-robots.py computes it (same operations in the same order; the upper
// triangle, which the URDF's ixy, ixz, iyz hold, mirrored).
Eigen::Matrix3d CylinderInertia(double mass, const Eigen::Vector3d& segment) {
  const double r = 0.06, length = std::sqrt(segment.squaredNorm());
  const Eigen::Vector3d u = segment / length;
  const double axial = mass * r * r / 2.0;
  const double transverse = mass * (3.0 * r * r + length * length) / 12.0;
  Eigen::Matrix3d inertia;
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      inertia(i, j) = transverse * ((i == j ? 1.0 : 0.0) - u[i] * u[j]) + axial * u[i] * u[j];
      inertia(j, i) = inertia(i, j);
    }
  }
  return inertia;
}

TEST(UrdfLoader, Ets7LinkInertiasAreTheCylinderFormulaReadBackExactly) {
  const RobotModel model = LoadUrdfFile(RobotFile("ets7.urdf"));
  Eigen::Matrix3d base;
  base << 6200, 48.2, 78.5, 48.2, 3540, -29.2, 78.5, -29.2, 7090;
  EXPECT_EQ(model.bodies()[0].mass_properties.inertia, base);
  EXPECT_EQ(model.bodies()[0].mass_properties.center_of_mass, Eigen::Vector3d::Zero());
  for (int i = 1; i <= 6; ++i) {
    SCOPED_TRACE("link" + std::to_string(i));
    const Eigen::Vector3d segment = i < 6 ? Ets7Joints()[i].xyz : kEts7Tool;
    const MassProperties& link = model.bodies()[i].mass_properties;
    EXPECT_EQ(link.mass, Ets7Joints()[i - 1].mass);
    EXPECT_EQ(link.center_of_mass, segment / 2.0);
    EXPECT_EQ(link.inertia, CylinderInertia(link.mass, segment)) << link.inertia;
    EXPECT_TRUE(model.joints()[i - 1].limits.bounded);
    EXPECT_EQ(model.joints()[i - 1].limits.upper, M_PI);
  }
}

TEST(UrdfLoader, Ets7ToolFollowsTheHandChainedTransforms) {
  const RobotModel model = LoadUrdfFile(RobotFile("ets7.urdf"));
  Eigen::VectorXd q = model.DefaultQ();
  ASSERT_EQ(q.size(), 13);
  EXPECT_EQ(q.head<7>(), (Eigen::Vector<double, 7>() << 1, 0, 0, 0, 0, 0, 0).finished());
  // At q = 0, by hand (each step: the point in the parent frame, R p + xyz):
  // link6 (0, 0, 0.53) -> link5 Ry(-pi/2): (-0.53, 0, 0.28) -> link4 Rx(pi/2): (-0.53, -0.28,
  // 0.26) -> link3 (-1.16, -0.28, 0.26) -> link2 (-1.16, -1.15, 0.26) -> link1 Rx(-pi/2):
  // (-1.16, -0.015, 1.5) -> base Rz(pi): (0.37, -0.275, 2.5).
  EXPECT_TRUE(
      model.FramePose("tool", q).translation().isApprox(Eigen::Vector3d(0.37, -0.275, 2.5), 1e-14))
      << model.FramePose("tool", q).translation().transpose();
  // Anywhere: the same chain, composed here from the published table.
  q << 0.5, 0.5, -0.5, 0.5, 1, -2, 3, 0.1, -0.7, 1.2, 2.0, -0.4, 0.9;  // a turned base
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5).toRotationMatrix();
  X.translation() = Eigen::Vector3d(1, -2, 3);
  for (int i = 0; i < 6; ++i) {
    X = X * Origin(Ets7Joints()[i].xyz, Ets7Joints()[i].rpy) * RotationZ(q[7 + i]);
  }
  X.translation() = X * kEts7Tool;
  ExpectNear(model.FramePose("tool", q), X, 1e-13);
}

// ---- Merging, rpy and base kinds, on small inline files ----------------------------------

TEST(UrdfLoader, FixedJointMergesMassCentreAndInertiaByTheParallelAxisTheorem) {
  // The child (2 kg, diag(1.5, 2, 3) about its centre (1, 0, 0)) sits at (1, 0, 0) turned by
  // 90 degrees about z: its centre at (1, 1, 0), its inertia diag(2, 1.5, 3) in the base
  // frame. With the base (2 kg, identity, at 0): centre (0.5, 0.5, 0); each body adds
  // m (|d|^2 1 - d d^T) = [[0.5, -0.5, 0], [-0.5, 0.5, 0], [0, 0, 1]] for d = +-(0.5, 0.5, 0).
  const RobotModel model = LoadUrdfString(R"(<robot name="merge">
  <link name="base">
    <inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <joint name="weld" type="fixed">
    <parent link="base"/><child link="box"/><origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="box">
    <inertial>
      <origin xyz="1 0 0"/><mass value="2"/>
      <inertia ixx="1.5" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/>
    </inertial>
    <visual><origin xyz="0.5 0 0"/><geometry><box size="1 0.2 0.2"/></geometry></visual>
  </link>
</robot>)",
                                          "merge.urdf");
  EXPECT_EQ(model.num_joints(), 0);
  EXPECT_EQ(model.base_kind(), BaseKind::kFree);
  const MassProperties& body = model.bodies()[0].mass_properties;
  EXPECT_EQ(body.mass, 4.0);
  EXPECT_TRUE(body.center_of_mass.isApprox(Eigen::Vector3d(0.5, 0.5, 0), 1e-15));
  Eigen::Matrix3d expected;
  expected << 4, -1, 0, -1, 3.5, 0, 0, 0, 6;
  EXPECT_LE((body.inertia - expected).cwiseAbs().maxCoeff(), 1e-15) << body.inertia;
  const RobotFrame& box = model.frame("box");
  EXPECT_EQ(box.body, 0);
  ExpectNear(box.pose, Origin({1, 0, 0}, {0, 0, M_PI / 2}), 1e-15);
  ASSERT_EQ(model.bodies()[0].visuals.size(), 1u);
  EXPECT_LE((model.bodies()[0].visuals[0].pose.translation() - Eigen::Vector3d(1, 0.5, 0)).norm(),
            1e-15);
  EXPECT_EQ(model.end_effector_frame().name, "box");  // the one leaf
}

TEST(UrdfLoader, InertialRpyTurnsTheInertiaIntoTheLinkFrame) {
  // A box inertia diag(1, 2, 2.5) in an inertial frame at rpy (0.3, -0.4, 1.1): in the link
  // frame it is R I R^T with R = Rz(1.1) Ry(-0.4) Rx(0.3).
  const RobotModel model = LoadUrdfString(R"(<robot name="rpy">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0" rpy="0.3 -0.4 1.1"/><mass value="5"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="2.5"/>
    </inertial>
  </link>
</robot>)",
                                          "rpy.urdf");
  const Eigen::Matrix3d R = Origin(Eigen::Vector3d::Zero(), {0.3, -0.4, 1.1}).linear();
  const Eigen::Matrix3d expected = R * Diagonal(1, 2, 2.5) * R.transpose();
  const Eigen::Matrix3d& inertia = model.bodies()[0].mass_properties.inertia;
  EXPECT_LE((inertia - expected).cwiseAbs().maxCoeff(), 1e-15) << inertia;
  EXPECT_GT(std::abs(inertia(0, 1)), 0.1);  // really turned
  // A quarter turn about z swaps ixx and iyy.
  const RobotModel quarter = LoadUrdfString(R"(<robot name="rpy">
  <link name="base">
    <inertial>
      <origin rpy="0 0 1.5707963267948966"/><mass value="5"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="2.5"/>
    </inertial>
  </link>
</robot>)",
                                            "quarter.urdf");
  EXPECT_LE(
      (quarter.bodies()[0].mass_properties.inertia - Diagonal(2, 1, 2.5)).cwiseAbs().maxCoeff(),
      1e-15);
}

// base -j1-> link1 -j2-> link2, and a side branch link1 -side_joint-> side -tip_joint-> tip.
std::string Branched() {
  const std::string z = R"(<axis xyz="0 0 1"/>)";
  return Robot({Link("base", "10"), Link("link1", "2"), Link("link2", "2"), Link("side", "3"),
                Link("tip", "1"), Joint("j1", "continuous", "base", "link1", z),
                Joint("j2", "prismatic", "link1", "link2",
                      R"(<origin xyz="1 0 0"/><axis xyz="1 0 0"/>)"
                      R"(<limit lower="0" upper="1" effort="5" velocity="0.1"/>)"),
                Joint("side_joint", "continuous", "link1", "side", R"(<origin xyz="0 2 0"/>)" + z),
                Joint("tip_joint", "continuous", "side", "tip", R"(<origin xyz="0 1 0"/>)" + z)});
}

TEST(UrdfLoader, SideBranchesAreHeldAtZeroAndMergedWithAWarning) {
  const RobotModel model = LoadUrdfString(Branched(), "branched.urdf", UrdfOptions{"link2", {}});
  EXPECT_EQ(model.num_joints(), 2);
  EXPECT_EQ(model.joint_names(), (std::vector<std::string>{"j1", "j2"}));
  EXPECT_EQ(model.joints()[1].type, JointType::kPrismatic);
  EXPECT_EQ(model.joints()[1].limits.upper, 1.0);
  EXPECT_EQ(model.joints()[1].limits.velocity, 0.1);
  EXPECT_THAT(model.warnings(),
              ElementsAre("joint 'side_joint' is not on the chain from the base to 'link2'; held "
                          "at 0 and merged into 'link1'",
                          "joint 'tip_joint' is not on the chain from the base to 'link2'; held at "
                          "0 and merged into 'link1'"));
  const MassProperties& link1 = model.bodies()[1].mass_properties;
  EXPECT_EQ(link1.mass, 6.0);  // link1, side and tip
  EXPECT_TRUE(link1.center_of_mass.isApprox(Eigen::Vector3d(0, 1.5, 0), 1e-15));
  EXPECT_EQ(model.frame("tip").body, 1);
  EXPECT_EQ(model.frame("tip").pose.translation(), Eigen::Vector3d(0, 3, 0));
  // The same file with the side branch's tip as the end effector: j2 becomes the branch.
  const RobotModel other = LoadUrdfString(Branched(), "branched.urdf", UrdfOptions{"tip", {}});
  EXPECT_EQ(other.joint_names(), (std::vector<std::string>{"j1", "side_joint", "tip_joint"}));
  EXPECT_EQ(other.warnings().size(), 1u);
}

// The patterns of real robot descriptions: a massless root fixed to the first massive link
// (base -> fixed -> link0), links with a zero-mass <inertial>, a gripper whose second finger
// mimics the first, and extension elements that IAC does not read.
TEST(UrdfLoader, MasslessFramesMimicFingersAndExtensionsOfRealFiles) {
  const std::string prismatic =
      R"(<axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="10" velocity="1"/>)";
  const std::string xml = Robot({
      R"(<link name="base"/>)",
      Link("link0", "5"),
      Joint("mount", "fixed", "base", "link0"),
      Link("link1", "0", "0 0 0"),  // a frame written as an inertial of mass 0
      Joint("j1", "continuous", "link0", "link1", R"(<axis xyz="0 0 1"/>)"),
      Link("hand", "1"),
      Joint("wrist", "fixed", "link1", "hand", R"(<origin xyz="0.5 0 0"/>)"),
      Link("left", "0.1"),
      Joint("finger_l", "prismatic", "hand", "left", prismatic),
      Link("right", "0.1"),
      Joint("finger_r", "prismatic", "hand", "right",
            prismatic + R"(<mimic joint="finger_l" multiplier="2" offset="0.01"/>)"),
      R"(<link name="tool"/>)",
      Joint("tcp", "fixed", "hand", "tool", R"(<origin xyz="0.2 0 0"/>)"),
      R"(<gazebo reference="hand"><material>Gazebo/Grey</material></gazebo>)",
      R"(<transmission name="t"><type>SimpleTransmission</type></transmission>)",
      R"(<gazebo/>)",
  });
  const RobotModel model = LoadUrdfString(xml, "real.urdf", UrdfOptions{"tool", {}});
  EXPECT_EQ(model.joint_names(), std::vector<std::string>{"j1"});
  EXPECT_EQ(model.bodies()[0].mass_properties.mass, 5.0);         // the massless root took link0's
  EXPECT_DOUBLE_EQ(model.bodies()[1].mass_properties.mass, 1.2);  // hand and both fingers
  // The mimic finger is held at its mimicked value: offset + multiplier * 0 along its axis.
  EXPECT_TRUE(model.frame("right").pose.translation().isApprox(Eigen::Vector3d(0.5, 0.01, 0)))
      << model.frame("right").pose.translation().transpose();
  EXPECT_EQ(model.frame("left").pose.translation(), Eigen::Vector3d(0.5, 0, 0));
  EXPECT_THAT(model.warnings(),
              ElementsAre("ignored elements of <robot> that IAC does not read: gazebo (2), "
                          "transmission (1)",
                          "joint 'finger_l' is not on the chain from the base to 'tool'; held at "
                          "0 and merged into 'link1'",
                          "joint 'finger_r' is not on the chain from the base to 'tool'; held at "
                          "0.01 (it mimics 'finger_l') and merged into 'link1'"));
  // With a finger as the end effector, the other finger's mimic follows a coordinate: refused.
  EXPECT_THAT(
      [&] {
        LoadUrdfString(xml, "real.urdf", UrdfOptions{"left", {}});
      },
      ThrowsMessage<RobotModelError>(
          StrEq("real.urdf:12: joint 'finger_r': mimics 'finger_l', a joint of the arm's "
                "chain: a joint held off the chain cannot follow a coordinate (make the end "
                "effector a link beyond it, or remove the mimic)")));
  EXPECT_THAT([&] { LoadUrdfString(xml, "real.urdf"); },
              ThrowsMessage<RobotModelError>(HasSubstr(
                  "the end effector is ambiguous: the tree has 3 leaf links, 'left' (line 9, 2 "
                  "joints), 'right' (line 11, 2 joints), 'tool' (line 13, 1 joint)")));
}

// A sensor frame written as a mass with a zero inertia is a point mass, merged; a body made
// of point masses alone has no inertia, and its link is named.
TEST(UrdfLoader, PointMassesMergeAndABodyOfPointMassesAloneIsNamed) {
  const std::string point = R"(<link name="NAME"><inertial><origin xyz="0 0.1 0"/>)"
                            R"(<mass value="0.5"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" )"
                            R"(iyz="0" izz="0"/></inertial></link>)";
  const auto named = [&](const std::string& name) {
    std::string link = point;
    return link.replace(link.find("NAME"), 4, name);
  };
  const std::string axis = R"(<axis xyz="0 0 1"/>)";
  const RobotModel merged =
      LoadUrdfString(Robot({Link("base", "10"), Link("link1", "2"),
                            Joint("j1", "continuous", "base", "link1", axis), named("sensor"),
                            Joint("fs", "fixed", "base", "sensor")}),
                     "pm.urdf", UrdfOptions{"link1", {}});
  EXPECT_EQ(merged.bodies()[0].mass_properties.mass, 10.5);
  EXPECT_THAT(
      [&] {
        LoadUrdfString(Robot({Link("base", "10"), named("link1"),
                              Joint("j1", "continuous", "base", "link1", axis)}),
                       "pm.urdf");
      },
      ThrowsMessage<RobotModelError>(StrEq(
          "pm.urdf:3: link 'link1': the body it roots (moved by joint 'j1'): its inertia must be "
          "positive definite, got principal moments (0, 0, 0): 'link1' and the links fixed to it "
          "are point masses (an <inertial> with a zero inertia); give one of them an inertia")));
}

TEST(UrdfLoader, AnArmFixedToWorldMountsOnASpacecraft) {
  const std::string file = std::string(IAC_SOURCE_DIR) + "/tests/data/world_fixed_arm.urdf";
  const RobotModel fixed = LoadUrdfFile(file);
  EXPECT_EQ(fixed.base_kind(), BaseKind::kFixed);
  UrdfOptions options;
  options.mount.emplace();
  options.mount->spacecraft =
      MassProperties{500.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(80, 90, 100).asDiagonal()};
  options.mount->pose.translation() = Eigen::Vector3d(0, 0, 0.5);
  const RobotModel mounted = LoadUrdfFile(file, options);
  EXPECT_EQ(mounted.base_kind(), BaseKind::kFree);
  EXPECT_EQ(mounted.joint_names(), (std::vector<std::string>{"shoulder", "elbow", "wrist"}));
  EXPECT_EQ(mounted.bodies()[0].name, "spacecraft");
  // The spacecraft and the arm's root link (4 kg at 0.5 m up) are one body.
  const MassProperties& base = mounted.bodies()[0].mass_properties;
  EXPECT_EQ(base.mass, 504.0);
  EXPECT_TRUE(base.center_of_mass.isApprox(Eigen::Vector3d(0, 0, 4 * 0.5 / 504), 1e-15));
  EXPECT_EQ(mounted.frame("base_link").body, 0);
  EXPECT_EQ(mounted.frame("base_link").pose.translation(), Eigen::Vector3d(0, 0, 0.5));
  EXPECT_EQ(mounted.bodies()[0].visuals.size(), 1u);  // the spacecraft's box
  // The tool at q = 0: the mount's 0.5 m, then the arm's own 0.1 + 0.1 + 0.4 + 0.4 + 0.1 m
  // (the world joint's 0.1 m is the fixed base's, not the mounted arm's).
  EXPECT_TRUE(mounted.FramePose("tool", mounted.DefaultQ())
                  .translation()
                  .isApprox(Eigen::Vector3d(0, 0, 0.5 + 1.0), 1e-15));
  options.mount->base = BaseKind::kPlanar;
  options.mount->plane_normal = Eigen::Vector3d(0, 1, 0);
  const RobotModel planar = LoadUrdfFile(file, options);
  EXPECT_EQ(planar.base_kind(), BaseKind::kPlanar);
  EXPECT_TRUE((planar.base_pose().linear() * Eigen::Vector3d::UnitZ())
                  .isApprox(Eigen::Vector3d::UnitY(), 1e-15));
  options.mount->spacecraft.mass = -1.0;
  EXPECT_THAT([&] { LoadUrdfFile(file, options); },
              ThrowsMessage<RobotModelError>(HasSubstr("world_fixed_arm.urdf: mount: spacecraft "
                                                       "mass must be > 0, got -1")));
}

TEST(UrdfLoader, WorldJointSetsTheBaseKindAndPose) {
  const std::string base = Link("base");
  const auto with_world = [&](const std::string& joint) {
    return LoadUrdfString(R"(<robot name="w"><link name="world"/>)" + base + joint + "</robot>",
                          "w.urdf");
  };
  const std::string origin = R"(<origin xyz="1 2 3" rpy="0.1 0.2 0.3"/>)";
  const Eigen::Isometry3d X_WJ = Origin({1, 2, 3}, {0.1, 0.2, 0.3});

  const RobotModel fixed = with_world(R"(<joint name="w" type="fixed"><parent link="world"/>
      <child link="base"/>)" + origin +
                                      "</joint>");
  EXPECT_EQ(fixed.base_kind(), BaseKind::kFixed);
  EXPECT_EQ(fixed.num_q(), 0);
  ExpectNear(fixed.base_pose(), X_WJ, 1e-15);

  const RobotModel free = with_world(R"(<joint name="w" type="floating"><parent link="world"/>
      <child link="base"/>)" + origin +
                                     "</joint>");
  EXPECT_EQ(free.base_kind(), BaseKind::kFree);
  ExpectNear(free.BodyPoses(free.DefaultQ())[0], X_WJ, 1e-15);

  const RobotModel no_world = LoadUrdfString(R"(<robot name="w">)" + base + "</robot>", "n.urdf");
  EXPECT_EQ(no_world.base_kind(), BaseKind::kFree);
  ExpectNear(no_world.base_pose(), Eigen::Isometry3d::Identity(), 0.0);

  const RobotModel planar = with_world(R"(<joint name="w" type="planar"><parent link="world"/>
      <child link="base"/>)" + origin + R"(<axis xyz="0 0 1"/></joint>)");
  EXPECT_EQ(planar.base_kind(), BaseKind::kPlanar);
  ExpectNear(planar.base_pose(), X_WJ, 1e-15);  // axis z: P is the joint frame

  // A plane normal along x: the base link turns about the world's x axis, and moves in the
  // world's y-z plane; the body frame B is turned so that its z is the normal.
  const RobotModel tilted = with_world(R"(<joint name="w" type="planar"><parent link="world"/>
      <child link="base"/><axis xyz="2 0 0"/></joint>)");
  EXPECT_LE(
      (tilted.base_pose().linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm(),
      1e-15);
  const Eigen::Vector3d q(0.4, 0.3, -0.2);
  const Eigen::Isometry3d X_WL = tilted.FramePose("base", q);
  EXPECT_LE((X_WL.linear() - Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()).toRotationMatrix())
                .cwiseAbs()
                .maxCoeff(),
            1e-15);
  EXPECT_NEAR(X_WL.translation().x(), 0.0, 1e-15);
  EXPECT_NEAR(X_WL.translation().norm(), std::hypot(0.3, 0.2), 1e-15);
  EXPECT_TRUE(
      tilted.frame("base").pose.linear().isApprox(tilted.base_pose().linear().transpose(), 1e-15));
}

TEST(UrdfLoader, MergedLinksMayBeMasslessFrames) {
  const RobotModel model =
      LoadUrdfString(Robot({Link("base"), Link("marker", "0", "0 0 0"),
                            Joint("m", "fixed", "base", "marker", R"(<origin xyz="0 0 1"/>)")}),
                     "m.urdf");
  EXPECT_EQ(model.total_mass(), 1.0);
  EXPECT_EQ(model.bodies()[0].mass_properties.center_of_mass, Eigen::Vector3d::Zero());
}

// ---- Bad input: every message names the file, the line, the link or joint and the field ----

// One revolute link on a base; lines: 2 base, 5 joint j1, 6 parent, 7 origin and axis,
// 8 limit, 10 link1, 12 its mass, 13 its inertia.
const char kArm[] = R"(<robot name="r">
  <link name="base">
  <inertial><mass value="10"/><inertia ixx="2" ixy="0" ixz="0" iyy="2" iyz="0" izz="2"/></inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="link1"/>
    <origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="link1">
    <inertial>
      <mass value="2"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
</robot>)";

struct BadArm {
  std::string from, to;  // kArm with every `from` replaced by `to`
  std::string message;
};

std::string Edited(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

void ExpectArmEditsRejected(const std::vector<BadArm>& cases) {
  for (const BadArm& bad : cases) {
    const std::string xml = Edited(kArm, bad.from, bad.to);
    ASSERT_NE(xml, kArm) << bad.from;
    EXPECT_THAT([&] { LoadUrdfString(xml, "arm.urdf"); },
                ThrowsMessage<RobotModelError>(StrEq(bad.message)))
        << xml;
  }
}

TEST(UrdfErrors, InertialEditsNameFileLineLinkAndField) {
  const std::string ixx1 = R"(ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1")";
  ExpectArmEditsRejected({
      {R"(<mass value="2"/>)", R"(<mass value="-3"/>)",
       "arm.urdf:12: link 'link1': inertial/mass must be > 0, got -3 (or 0 with a zero inertia: "
       "a massless frame)"},
      {R"(<mass value="10"/>)", R"(<mass value="0"/>)",
       "arm.urdf:3: link 'base': inertial/mass must be > 0, got 0 (or 0 with a zero inertia: a "
       "massless frame)"},
      {R"(<mass value="2"/>)", R"(<mass value="nan"/>)",
       "arm.urdf:12: link 'link1': inertial/mass/value must be 1 finite number, got 'nan'"},
      {R"(<mass value="2"/>)", R"(<mass value="1e400"/>)",
       "arm.urdf:12: link 'link1': inertial/mass/value must be 1 finite number, got '1e400'"},
      {ixx1, R"(ixx="-1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1")",
       "arm.urdf:13: link 'link1': inertial/inertia must be positive definite, got principal "
       "moments (-1, 1, 1)"},
      {ixx1, R"(ixx="0.25" ixy="0" ixz="0" iyy="0.25" iyz="0" izz="1.69")",
       "arm.urdf:13: link 'link1': inertial/inertia must satisfy the triangle inequality "
       "(principal moments I1 + I2 >= I3), got principal moments (0.25, 0.25, 1.69): 0.25 + "
       "0.25 < 1.69"},
      {ixx1, R"(ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="-inf")",
       "arm.urdf:13: link 'link1': inertial/inertia/izz must be 1 finite number, got '-inf'"},
      {"<inertial>\n      <mass value=\"2\"/>\n      <inertia " + ixx1 + "/>\n    </inertial>", "",
       "arm.urdf:10: link 'link1': the body it roots (moved by joint 'j1') has no mass: 'link1' "
       "and the links fixed to it have no <inertial> with a mass > 0; give one of them one"},
      {R"(<inertial><mass value="10"/>)"
       R"(<inertia ixx="2" ixy="0" ixz="0" iyy="2" iyz="0" izz="2"/></inertial>)",
       "",
       "arm.urdf:2: link 'base': the body it roots (the base) has no mass: 'base' and the links "
       "fixed to it have no <inertial> with a mass > 0; give one of them one"},
      {R"(ixy="0" ixz="0" iyy="1" iyz="0" izz="1")", R"(ixz="0" iyy="1" iyz="0" izz="1")",
       "arm.urdf:10: link 'link1': urdfdom could not read it: Inertial: inertia element missing "
       "ixy attribute; Could not parse inertial element for Link [link1]"},
  });
}

TEST(UrdfErrors, JointEditsNameFileLineJointAndField) {
  ExpectArmEditsRejected({
      {R"(type="revolute")", R"(type="unknown")",
       "arm.urdf:5: joint 'j1': type must be revolute, continuous, prismatic or fixed (floating "
       "or planar only from link 'world' to the base), got 'unknown'"},
      {R"(type="revolute")", R"(type="floating")",
       "arm.urdf:5: joint 'j1': type 'floating' is supported only from link 'world' to the base, "
       "got parent link 'base'"},
      {R"(type="revolute")", R"(type="planar")",
       "arm.urdf:5: joint 'j1': type 'planar' is supported only from link 'world' to the base, "
       "got parent link 'base'"},
      {R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="0 0 0"/>)",
       "arm.urdf:7: joint 'j1': axis/xyz must be a non-zero vector, got (0, 0, 0)"},
      {R"(<origin xyz="1 0 0"/>)", R"(<origin xyz="1 inf 0"/>)",
       "arm.urdf:7: joint 'j1': origin/xyz must be 3 finite numbers, got '1 inf 0'"},
      {R"(<origin xyz="1 0 0"/>)", R"(<origin xyz="1 0 0" rpy="0 0"/>)",
       "arm.urdf:7: joint 'j1': origin/rpy must be 3 finite numbers, got '0 0'"},
      {R"(<limit lower="-1" upper="1" effort="10" velocity="1"/>)", "",
       "arm.urdf:5: joint 'j1': limit is required for a revolute joint, none found (add <limit "
       "lower=\"...\" upper=\"...\" effort=\"...\" velocity=\"...\"/>, or make it a continuous "
       "joint)"},
      {R"(effort="10" )", "", "arm.urdf:8: joint 'j1': limit/effort is required, none found"},
      {R"(lower="-1")", R"(lower="2")",
       "arm.urdf:8: joint 'j1': limit/lower must be <= limit/upper, got lower 2, upper 1"},
      {R"(velocity="1")", R"(velocity="-1")",
       "arm.urdf:8: joint 'j1': limit/velocity must be >= 0, got -1"},
      {R"(<parent link="base"/>)", R"(<parent link="bass"/>)",
       "arm.urdf:6: joint 'j1': parent/link must name a link of this file, got 'bass'"},
      {R"(<child link="link1"/>)", "",
       "arm.urdf:5: joint 'j1': child/link is required, none found"},
      {R"(<link name="link1">)", R"(<link name="base">)",
       "arm.urdf:10: link 'base': name must be unique, got a second 'base' (the first at line 2)"},
      {R"(velocity="1"/>)", R"(velocity="1"/><mimic joint="j0"/>)",
       "arm.urdf:8: joint 'j1': mimics joint 'j0' but is on the chain from the base to the end "
       "effector 'link1': every joint of the arm's chain is a coordinate of its own (a mimic "
       "joint may only be off the chain, held at its mimicked value)"},
  });
}

TEST(UrdfErrors, DocumentEditsNameFileAndLine) {
  ExpectArmEditsRejected({
      {"robot", "robt", "arm.urdf:1: the root element must be <robot>, got <robt>"},
      {R"(<robot name="r">)", "<robot>", "arm.urdf:1: robot: name is required, none found"},
      {"</joint>", "", "arm.urdf:16: XML syntax error: Error reading end tag."},
      {R"(<link name="link1">)", R"(<link name="link1"><visual><geometry/></visual>)",
       "arm.urdf:10: link 'link1': urdfdom could not read it: Geometry tag contains no child "
       "element.; Could not parse visual element for Link [link1] (a <geometry> holds exactly "
       "one of <box size=\"X Y Z\"/>, <cylinder radius=\"R\" length=\"L\"/>, <sphere "
       "radius=\"R\"/> or <mesh filename=\"...\"/>)"},
  });
}

// TinyXML steps over a UTF-8 character's bytes at once: a character cut short at the end made
// it read past the text (a fuzzer's finding, tests/corpus/urdf/crash-578c2dc...).
TEST(UrdfErrors, TextThatIsNotUtf8NamesLineAndByte) {
  const std::string prefix = "arm.urdf:10: the text must be UTF-8 without NUL bytes, got ";
  ExpectArmEditsRejected({
      {"</robot>", "</robot>\n<\xCE",
       "arm.urdf:17: the text must be UTF-8 without NUL bytes, got byte 0xCE at byte 2 of the "
       "line, which begins a character the text ends inside"},
      {R"(<link name="link1">)", "<link name=\"link\xFF\">",
       prefix + "byte 0xFF at byte 19 of the line, which begins no UTF-8 character"},
      {R"(<link name="link1">)", "<link name=\"\xCE\xCE\">",
       prefix + "byte 0xCE at byte 15 of the line, which begins no UTF-8 character"},
      {R"(<link name="link1">)", "<link name=\"\xC0\xAF\">",  // '/' written in two bytes
       prefix + "byte 0xC0 at byte 15 of the line, which begins no UTF-8 character"},
      {R"(<link name="link1">)", "<link name=\"\xED\xA0\x80\">",  // a UTF-16 surrogate
       prefix + "byte 0xED at byte 15 of the line, which begins no UTF-8 character"},
      {R"(<link name="link1">)", std::string("<link name=\"link1\0\">", 20),
       prefix + "a NUL byte at byte 20 of the line"},
  });
}

// The fuzzer's input: not UTF-8 from line 40 on, and it ends inside a character (0xCE), which
// makes Debian's TinyXML 2.6.2 read past the text (placed by hand against an unreadable page, it
// faulted). The loader rejects it before the parser sees it.
TEST(UrdfErrors, TheFuzzersInputIsRejectedBeforeTheXmlParser) {
  const std::string xml =
      FileText(std::string(IAC_SOURCE_DIR) +
               "/tests/corpus/urdf/crash-578c2dc9ff80daf1afcc72f27c1aad5df7c31d8c");
  EXPECT_THAT([&] { LoadUrdfString(xml, "fuzz.urdf"); },
              ThrowsMessage<RobotModelError>(
                  StrEq("fuzz.urdf:40: the text must be UTF-8 without NUL bytes, got byte 0x80 at "
                        "byte 8 of the line, which begins no UTF-8 character")));
}

TEST(UrdfLoader, Utf8CommentsAndNamesAreRead) {
  const std::string xml = Edited(
      Edited(kArm, "<robot name=\"r\">", "<robot name=\"r\"><!-- \xC2\xB5, \xE2\x80\x94 -->"),
      "link1", "link_\xC3\xA9");
  const RobotModel model = LoadUrdfString(xml, "arm.urdf");
  EXPECT_EQ(model.total_mass(), LoadUrdfString(kArm, "arm.urdf").total_mass());
  EXPECT_EQ(model.BodyIndex("link_\xC3\xA9"), 1);
}

TEST(UrdfErrors, RejectsTheEts7PublishedLinkInertia) {
  // ETS-VII's published link 1 inertia, about the link frame, read as a central inertia.
  EXPECT_THAT(
      [] { LoadUrdfString(Robot({Link("link1", "35", "0.25 0.25 1.69")}), "published.urdf"); },
      ThrowsMessage<RobotModelError>(
          ::testing::AllOf(HasSubstr("published.urdf:2: link 'link1': inertial/inertia"),
                           HasSubstr("triangle inequality"))));
}

struct BadFile {
  std::string name, xml;
  UrdfOptions options;
  std::string message;
};

void ExpectFilesRejected(const std::vector<BadFile>& cases) {
  for (const BadFile& bad : cases) {
    EXPECT_THAT([&] { LoadUrdfString(bad.xml, "t.urdf", bad.options); },
                ThrowsMessage<RobotModelError>(StrEq(bad.message)))
        << bad.name << "\n"
        << bad.xml;
  }
}

TEST(UrdfErrors, TreeProblemsNameFileLineAndLinks) {
  const std::string a = Link("a"), b = Link("b"), c = Link("c");
  ExpectFilesRejected({
      {"two parents",
       Robot({a, b, c, Joint("ab", "continuous", "a", "b"), Joint("bc", "continuous", "b", "c"),
              Joint("cb", "continuous", "c", "b")}),
       {},
       "t.urdf:7: joint 'cb': child link 'b' already has parent joint 'ab' (line 5); a link has "
       "one parent only (URDF is a tree: no kinematic loops)"},
      {"loop without a root",
       Robot({a, b, c, Joint("ab", "continuous", "a", "b"), Joint("bc", "continuous", "b", "c"),
              Joint("ca", "continuous", "c", "a")}),
       {},
       "t.urdf:7: joint 'ca': closes the kinematic loop 'a' -> 'b' -> 'c' -> 'a'; URDF is a tree: "
       "loops are not supported"},
      {"two roots",
       Robot({a, b}),
       {},
       "t.urdf:3: link 'b': has no parent joint, nor has link 'a' (line 2); a URDF must be one "
       "tree with one root"},
      {"massive merged link",
       Robot({a, Link("b", "-1"), Joint("ab", "fixed", "a", "b")}),
       {},
       "t.urdf:3: link 'b': inertial/mass must be > 0, got -1 (or 0 with a zero inertia: a "
       "massless frame)"},
  });
}

TEST(UrdfErrors, EndEffectorAndWorldProblemsNameFileLineAndLinks) {
  const std::string a = Link("a"), b = Link("b"), c = Link("c"), world = R"(<link name="world"/>)";
  ExpectFilesRejected({
      {"two leaves",
       Robot({a, b, c, Joint("ab", "continuous", "a", "b"), Joint("ac", "continuous", "a", "c")}),
       {},
       "t.urdf: the end effector is ambiguous: the tree has 2 leaf links, 'b' (line 3, 1 joint), "
       "'c' (line 4, 1 joint) (the moving joints from the base to each); name one with the end "
       "effector (--end-effector, or robot.end_effector in a scenario)"},
      {"unknown end effector",
       Robot({a, b, Joint("ab", "continuous", "a", "b")}),
       {"hand", {}},
       "t.urdf: the end effector (--end-effector, or robot.end_effector in a scenario) must name a "
       "link of the file ('a' (line 2), 'b' (line 3)), got 'hand'"},
      {"world as end effector",
       Robot({world, a, Joint("w", "floating", "world", "a")}),
       {"world", {}},
       "t.urdf:2: link 'world': the end effector (--end-effector, or robot.end_effector in a "
       "scenario) must be a link reachable from the base 'a', got 'world' (the inertial frame)"},
      {"world joint revolute",
       Robot({world, a, Joint("w", "continuous", "world", "a")}),
       {},
       "t.urdf:4: joint 'w': type must be floating, planar or fixed from link 'world' to the "
       "base, got 'continuous'"},
      {"world with two children",
       Robot({world, a, b, Joint("wa", "floating", "world", "a"),
              Joint("wb", "fixed", "world", "b")}),
       {},
       "t.urdf:2: link 'world': must have exactly one child joint (to the base), got 2: 'wa', "
       "'wb'"},
      {"world as a child",
       Robot({world, a, Joint("aw", "fixed", "a", "world")}),
       {},
       "t.urdf:4: joint 'aw': child/link must not be 'world': 'world' is the inertial frame, the "
       "root"},
  });
}

TEST(UrdfErrors, MissingFileNamesIt) {
  EXPECT_THAT([] { LoadUrdfFile("/nonexistent/robot.urdf"); },
              ThrowsMessage<RobotModelError>(StrEq(
                  "/nonexistent/robot.urdf: cannot read the file: No such file or directory")));
}

TEST(UrdfLoader, NeverWritesToTheConsole) {
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  // urdfdom logs an error for the empty geometry, and a warning (twice) for the material.
  EXPECT_THROW(LoadUrdfString(Edited(kArm, R"(<link name="link1">)",
                                     R"(<link name="link1"><visual><geometry/></visual>)"),
                              "quiet.urdf"),
               RobotModelError);
  const RobotModel model =
      LoadUrdfString(Edited(Robot({Link("a")}), "</inertial>",
                            R"(</inertial><visual><geometry><sphere radius="1"/></geometry>)"
                            R"(<material name="undefined_here"/></visual>)"),
                     "quiet.urdf");
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_THAT(model.warnings(),
              ElementsAre("urdfdom: link 'a' material 'undefined_here' undefined."));
}

}  // namespace
}  // namespace iac
