#include "plant/model/robot_model.h"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/plant/diagonal.h"

namespace iac {
namespace {

using ::testing::HasSubstr;
using ::testing::StrEq;
using ::testing::ThrowsMessage;

using testing::Diagonal;

TEST(RobotModel, FromParametersIsThePaperRobot) {
  const RobotModel model = RobotModel::FromParameters(RobotParameters::Paper());
  EXPECT_EQ(model.base_kind(), BaseKind::kPlanar);
  EXPECT_EQ(model.num_joints(), 2);
  EXPECT_EQ(model.num_q(), 5);
  EXPECT_EQ(model.num_v(), 5);
  EXPECT_EQ(model.total_mass(), 550.0);
  EXPECT_TRUE(model.base_pose().isApprox(Eigen::Isometry3d::Identity(), 0.0));
  ASSERT_EQ(model.bodies().size(), 3u);
  const MassProperties& base = model.bodies()[0].mass_properties;
  EXPECT_EQ(base.mass, 500.0);
  EXPECT_EQ(base.center_of_mass, Eigen::Vector3d::Zero());
  EXPECT_EQ(base.inertia, Diagonal(20.75, 20.75, 41.5));
  for (int i = 1; i <= 2; ++i) {
    const MassProperties& link = model.bodies()[i].mass_properties;
    EXPECT_EQ(link.mass, 25.0);
    EXPECT_EQ(link.center_of_mass, Eigen::Vector3d(1, 0, 0));
    EXPECT_EQ(link.inertia, Diagonal(4.15, 4.15, 8.3));
    const RobotJoint& joint = model.joints()[i - 1];
    EXPECT_EQ(joint.type, JointType::kContinuous);
    EXPECT_EQ(joint.axis, Eigen::Vector3d::UnitZ());
    EXPECT_FALSE(joint.limits.bounded);
    EXPECT_EQ(joint.pose.linear(), Eigen::Matrix3d::Identity());
    EXPECT_EQ(joint.pose.translation(), Eigen::Vector3d(i == 1 ? 0.5 : 2.0, 0, 0));
  }
  EXPECT_EQ(model.joint_names(), (std::vector<std::string>{"joint1", "joint2"}));
  EXPECT_EQ(model.end_effector_frame().name, "tool");
  EXPECT_EQ(model.end_effector_frame().body, 2);
  EXPECT_EQ(model.end_effector_frame().pose.translation(), Eigen::Vector3d(2, 0, 0));
  EXPECT_TRUE(model.warnings().empty());
}

TEST(RobotModel, PaperTipFollowsThePlanarArmFormula) {
  const RobotModel model = RobotModel::FromParameters(RobotParameters::Paper());
  for (const Eigen::Vector<double, 5>& q :
       {Eigen::Vector<double, 5>(0, 0, 0, 0, 0), Eigen::Vector<double, 5>(0.3, 1.5, -2, 0.7, -1.1),
        Eigen::Vector<double, 5>(-2, 0, 4, 2 * M_PI / 3, 3)}) {
    const double theta = q[0], q1 = q[3], q2 = q[4];
    const Eigen::Vector2d in_base(0.5 + 2 * std::cos(q1) + 2 * std::cos(q1 + q2),
                                  2 * std::sin(q1) + 2 * std::sin(q1 + q2));
    const Eigen::Vector2d tip = Eigen::Vector2d(q[1], q[2]) + Eigen::Rotation2Dd(theta) * in_base;
    const Eigen::Isometry3d X_WT = model.FramePose("tool", q);
    EXPECT_NEAR(X_WT.translation().x(), tip.x(), 1e-14) << q.transpose();
    EXPECT_NEAR(X_WT.translation().y(), tip.y(), 1e-14);
    EXPECT_EQ(X_WT.translation().z(), 0.0);
    EXPECT_TRUE(X_WT.linear().isApprox(
        Eigen::AngleAxisd(theta + q1 + q2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-14));
    const std::vector<Eigen::Isometry3d> X_WB = model.BodyPoses(q);
    ASSERT_EQ(X_WB.size(), 3u);
    EXPECT_TRUE(X_WB[0].translation().isApprox(Eigen::Vector3d(q[1], q[2], 0), 1e-15));
  }
}

// A free base carrying one prismatic link along x, built in code.
RobotModel FreeSlider(const Eigen::Isometry3d& base_pose) {
  RobotJoint slide;
  slide.name = "slide";
  slide.type = JointType::kPrismatic;
  slide.axis = Eigen::Vector3d::UnitX();
  slide.limits = RobotJoint::Limits{true, -1.0, 1.0, 0.5, 10.0};
  slide.pose.translation() = Eigen::Vector3d(0, 0, 1);
  const MassProperties cube{2.0, Eigen::Vector3d::Zero(), Diagonal(1, 1, 1)};
  return RobotModel(BaseKind::kFree, base_pose,
                    {RobotBody{"base", cube, {}, {}}, RobotBody{"carriage", cube, {}, {}}}, {slide},
                    {RobotFrame{"base", 0}, RobotFrame{"carriage", 1}}, "carriage");
}

TEST(RobotModel, FreeBaseNormalizesItsQuaternionAndStartsAtBasePose) {
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  start.linear() = Eigen::AngleAxisd(3.0, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  start.translation() = Eigen::Vector3d(1, 2, 3);
  const RobotModel model = FreeSlider(start);
  EXPECT_EQ(model.num_q(), 8);
  EXPECT_EQ(model.num_v(), 7);
  const Eigen::VectorXd q0 = model.DefaultQ();
  EXPECT_GE(q0[0], 0.0);  // the canonical sign
  EXPECT_NEAR(q0.head<4>().norm(), 1.0, 1e-15);
  EXPECT_TRUE(model.BodyPoses(q0)[0].isApprox(start, 1e-14));

  Eigen::VectorXd q(8);
  q << 0, 0, 0, 3, 4, 5, 6, 0.25;  // 3 * (a half turn about z), unnormalized
  const std::vector<Eigen::Isometry3d> X_WB = model.BodyPoses(q);
  EXPECT_TRUE(X_WB[0].linear().isApprox(Diagonal(-1, -1, 1), 1e-15));
  EXPECT_EQ(X_WB[0].translation(), Eigen::Vector3d(4, 5, 6));
  // Carriage: joint at (0, 0, 1) of the base, slid 0.25 along x, turned with the base.
  EXPECT_TRUE(X_WB[1].translation().isApprox(Eigen::Vector3d(4 - 0.25, 5, 7), 1e-15));
  EXPECT_TRUE(model.FramePose("carriage", q).isApprox(X_WB[1], 0.0));

  q.head<4>().setZero();
  EXPECT_THAT([&] { model.BodyPoses(q); },
              ThrowsMessage<RobotModelError>(
                  StrEq("RobotModel: q's base quaternion must be non-zero, got (0, 0, 0, 0)")));
  EXPECT_THAT([&] { model.BodyPoses(Eigen::VectorXd::Zero(3)); },
              ThrowsMessage<RobotModelError>(
                  StrEq("RobotModel: q must hold num_q() = 8 finite numbers, got (0, 0, 0)")));
}

TEST(RobotModel, FixedBaseStaysAtItsPose) {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0, 0, 2);
  RobotModel model = FreeSlider(Eigen::Isometry3d::Identity());
  model = RobotModel(BaseKind::kFixed, X_WB, model.bodies(), model.joints(), model.frames(),
                     "carriage");
  EXPECT_EQ(model.num_q(), 1);
  EXPECT_EQ(model.num_v(), 1);
  const Eigen::Vector<double, 1> q(0.5);
  EXPECT_EQ(model.FramePose("carriage", q).translation(), Eigen::Vector3d(0.5, 0, 3));
}

TEST(RobotModel, SetMassPropertiesRevalidatesAndKeepsTheModelOnError) {
  RobotModel model = RobotModel::FromParameters(RobotParameters::Paper());
  MassProperties heavier = model.bodies()[0].mass_properties;
  heavier.mass = 600.0;
  model.SetMassProperties(model.BodyIndex("spacecraft"), heavier);
  EXPECT_EQ(model.total_mass(), 650.0);
  MassProperties bad = heavier;
  bad.inertia = Diagonal(0.25, 0.25, 1.69);
  EXPECT_THAT([&] { model.SetMassProperties(1, bad); },
              ThrowsMessage<RobotModelError>(
                  HasSubstr("RobotModel: bodies[1] 'link1': mass_properties.inertia must satisfy "
                            "the triangle inequality")));
  EXPECT_EQ(model.bodies()[1].mass_properties.inertia, Diagonal(4.15, 4.15, 8.3));
  EXPECT_THAT(
      [&] { model.SetMassProperties(3, heavier); },
      ThrowsMessage<RobotModelError>(StrEq("RobotModel: body index must be in [0, 2], got 3")));
}

TEST(RobotModel, LookupsListTheNames) {
  const RobotModel model = RobotModel::FromParameters(RobotParameters::Paper());
  EXPECT_EQ(model.frame("link2").body, 2);
  EXPECT_EQ(model.BodyIndex("link1"), 1);
  EXPECT_THAT([&] { model.frame("hand"); },
              ThrowsMessage<RobotModelError>(StrEq(
                  "RobotModel: no frame 'hand'; frames: 'spacecraft', 'link1', 'link2', 'tool'")));
  EXPECT_THAT([&] { model.BodyIndex("tool"); },
              ThrowsMessage<RobotModelError>(
                  StrEq("RobotModel: no body 'tool'; bodies: 'spacecraft', 'link1', 'link2'")));
}

// The parts of the paper robot, to corrupt one at a time.
struct Parts {
  BaseKind kind = BaseKind::kPlanar;
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();
  std::vector<RobotBody> bodies;
  std::vector<RobotJoint> joints;
  std::vector<RobotFrame> frames;
  std::string end_effector = "tool";
};

void ExpectRejected(const std::function<void(Parts&)>& corrupt, const std::string& message) {
  const RobotModel paper = RobotModel::FromParameters(RobotParameters::Paper());
  Parts p{BaseKind::kPlanar, paper.base_pose(), paper.bodies(), paper.joints(), paper.frames()};
  corrupt(p);
  EXPECT_THAT(
      [&] { RobotModel(p.kind, p.base_pose, p.bodies, p.joints, p.frames, p.end_effector); },
      ThrowsMessage<RobotModelError>(StrEq(message)));
}

TEST(RobotModel, ValidateRejectsBadFieldsNamingThem) {
  ExpectRejected([](Parts& p) { p.bodies[1].mass_properties.mass = -3; },
                 "RobotModel: bodies[1] 'link1': mass_properties.mass must be > 0, got -3");
  ExpectRejected([](Parts& p) { p.bodies[0].mass_properties.inertia = Diagonal(0.25, 0.25, 1.69); },
                 "RobotModel: bodies[0] 'spacecraft': mass_properties.inertia must satisfy the "
                 "triangle inequality (principal moments I1 + I2 >= I3), got principal moments "
                 "(0.25, 0.25, 1.69): 0.25 + 0.25 < 1.69");
  ExpectRejected([](Parts& p) { p.bodies[2].name = "link1"; },
                 "RobotModel: bodies[2] 'link1': name must be unique, got a second 'link1'");
  ExpectRejected([](Parts& p) { p.joints[0].name = ""; },
                 "RobotModel: joints[0] '': name must not be empty");
  ExpectRejected([](Parts& p) { p.bodies.pop_back(); },
                 "RobotModel: bodies: must be one more than the joints (2), got 2");
  ExpectRejected([](Parts& p) { p.joints[1].axis = Eigen::Vector3d(0, 0, 2); },
                 "RobotModel: joints[1] 'joint2': axis must be a unit vector, got (0, 0, 2)");
  ExpectRejected([](Parts& p) { p.joints[0].pose.linear() = Diagonal(1, 1, -1); },
                 "RobotModel: joints[0] 'joint1': pose must be a rigid transform (orthonormal "
                 "rotation, det +1), got max |R^T R - 1| = 0, det R = -1");
  ExpectRejected([](Parts& p) { p.joints[0].pose.translation().x() = NAN; },
                 "RobotModel: joints[0] 'joint1': pose must be finite, got rotation rows (1, 0, "
                 "0), (0, 1, 0), (0, 0, 1) and translation (nan, 0, 0)");
  ExpectRejected([](Parts& p) { p.joints[0].type = JointType::kRevolute; },
                 "RobotModel: joints[0] 'joint1': limits.bounded must be true for a revolute "
                 "joint");
  ExpectRejected(
      [](Parts& p) {
        p.joints[0].type = JointType::kRevolute;
        p.joints[0].limits = RobotJoint::Limits{true, 1.0, -1.0, 1.0, 1.0};
      },
      "RobotModel: joints[0] 'joint1': limits must have finite lower <= upper, got lower 1, "
      "upper -1");
  ExpectRejected([](Parts& p) { p.joints[1].limits.effort = -1; },
                 "RobotModel: joints[1] 'joint2': limits.effort must be >= 0, got -1");
  ExpectRejected([](Parts& p) { p.frames[3].body = 3; },
                 "RobotModel: frames[3] 'tool': body must be in [0, 2], got 3");
  ExpectRejected([](Parts& p) { p.end_effector = "hand"; },
                 "RobotModel: end_effector: must name a frame ('spacecraft', 'link1', 'link2', "
                 "'tool'), got 'hand'");
  ExpectRejected([](Parts& p) { p.bodies[1].visuals[0].size.y() = 0; },
                 "RobotModel: bodies[1] 'link1'.visuals[0]: size must be finite and > 0 (a mesh "
                 "scale: non-zero), got (2, 0, 0.1)");
  ExpectRejected([](Parts& p) { p.bodies[0].visuals[0].rgba[3] = 2; },
                 "RobotModel: bodies[0] 'spacecraft'.visuals[0]: rgba must be in [0, 1], got "
                 "(0.8, 0.65, 0.2, 2)");
  ExpectRejected([](Parts& p) { p.base_pose.linear() *= 2.0; },
                 "RobotModel: base_pose must be a rigid transform (orthonormal rotation, det +1), "
                 "got max |R^T R - 1| = 3, det R = 8");
}

}  // namespace
}  // namespace iac
