#include "diagrams/animation/animation_bodies.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "plant/model/robot_parameters.h"
#include "plant/urdf/shipped_robots.h"
#include "plant/urdf/urdf_loader.h"

namespace iac {
namespace {

using Kind = AnimationScene::ShapeKind;

/// The half extents along the body frame's axes of a box shape placed at its offset (m).
Eigen::Vector3d BoxHalfExtents(const AnimationScene::Shape& box) {
  const AnimationScene::Quat& q = box.offset.rotation;
  const Eigen::Matrix3d R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
  return R.cwiseAbs() * Eigen::Vector3d(box.size[0], box.size[1], box.size[2]) / 2;
}

TEST(AnimationBodiesTest, DrawsTheUrdfVisualsInTheirColours) {
  const std::vector<AnimationScene::Body> bodies =
      AnimationBodies::OfRobot(LoadUrdfFile(RobotFile("paper")));
  ASSERT_EQ(bodies.size(), 3u);
  EXPECT_EQ(bodies[0].name, "spacecraft");
  ASSERT_EQ(bodies[0].shapes.size(), 1u);
  EXPECT_EQ(bodies[0].shapes[0].kind, Kind::kBox);
  EXPECT_EQ(bodies[0].shapes[0].size, (AnimationScene::Vec3{1, 1, 1}));
  ASSERT_EQ(bodies[1].shapes.size(), 1u);
  const AnimationScene::Shape& link = bodies[1].shapes[0];
  EXPECT_EQ(link.size, (AnimationScene::Vec3{2, 0.1, 0.1}));
  EXPECT_EQ(link.offset.position, (AnimationScene::Vec3{1, 0, 0}));  // <origin xyz="1 0 0"/>
  EXPECT_EQ(link.colour.size(), 7u);
  EXPECT_NE(link.colour, bodies[0].shapes[0].colour);  // arm_grey, spacecraft_gold
  EXPECT_DOUBLE_EQ(AnimationBodies::ArmThickness(bodies), 0.1);
}

TEST(AnimationBodiesTest, DrawsEts7CylindersAlongTheirAxesAndTheToolSphere) {
  const std::vector<AnimationScene::Body> bodies =
      AnimationBodies::OfRobot(LoadUrdfFile(RobotFile("ets7")));
  ASSERT_EQ(bodies.size(), 7u);
  EXPECT_EQ(bodies[0].shapes[0].size, (AnimationScene::Vec3{2, 2, 2}));
  const AnimationScene::Shape& link2 = bodies[2].shapes[0];
  EXPECT_EQ(link2.kind, Kind::kCylinder);
  EXPECT_DOUBLE_EQ(link2.size[0], 0.06);
  EXPECT_DOUBLE_EQ(link2.size[1], 0.87);
  // rpy (pi/2, 0, 0) turns the cylinder's z axis onto -y: q = (cos pi/4, sin pi/4, 0, 0).
  EXPECT_NEAR(link2.offset.rotation[0], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(link2.offset.rotation[1], std::sqrt(0.5), 1e-12);
  // The tool link is merged into link 6: its cylinder and the tool's sphere.
  ASSERT_EQ(bodies[6].shapes.size(), 2u);
  EXPECT_EQ(bodies[6].shapes[1].kind, Kind::kSphere);
  EXPECT_EQ(bodies[6].shapes[1].offset.position, (AnimationScene::Vec3{0, 0, 0.53}));
  EXPECT_DOUBLE_EQ(AnimationBodies::ArmThickness(bodies), 0.1);  // the sphere's diameter
}

TEST(AnimationBodiesTest, DrawsBodiesWithoutVisualsJointToJoint) {
  const RobotModel paper = RobotModel::FromParameters(RobotParameters::Paper());
  std::vector<RobotBody> bare = paper.bodies();
  for (RobotBody& body : bare) body.visuals.clear();
  const RobotModel robot(paper.base_kind(), paper.base_pose(), bare, paper.joints(), paper.frames(),
                         "tool");
  const std::vector<AnimationScene::Body> bodies = AnimationBodies::OfRobot(robot);
  ASSERT_EQ(bodies.size(), 3u);
  const double mount = paper.joints()[0].pose.translation().norm();  // 0.5 m
  EXPECT_EQ(bodies[0].shapes[0].size, (AnimationScene::Vec3{2 * mount, 2 * mount, 2 * mount}));
  for (int i = 1; i <= 2; ++i) {  // 2 m links, to joint 2 and to the tool
    const AnimationScene::Shape& capsule = bodies[i].shapes[0];
    EXPECT_EQ(capsule.kind, Kind::kCapsule);
    EXPECT_NEAR(capsule.size[1], 2.0, 1e-12);
    EXPECT_NEAR(capsule.size[0], 0.06, 1e-12);
    EXPECT_NEAR(capsule.offset.position[0], 1.0, 1e-12);
  }
}

TEST(AnimationBodiesTest, DrawsAPayloadAsTheBoxOfItsInertia) {
  Payload payload;
  payload.name = "crate";
  payload.mass_properties.mass = 6;
  payload.mass_properties.center_of_mass = Eigen::Vector3d(0, 0, 0.4);
  // A uniform 2 x 1 x 0.5 m box turned by 90 degrees about z: its long side along y.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).matrix();
  const Eigen::Vector3d moments(6 * (1 + 0.25) / 12, 6 * (4 + 0.25) / 12, 6 * (4.0 + 1) / 12);
  payload.mass_properties.inertia = R * moments.asDiagonal() * R.transpose();
  const AnimationScene::Body body = AnimationBodies::OfPayload(payload, 0.1);
  EXPECT_EQ(body.name, "crate");
  ASSERT_EQ(body.shapes.size(), 1u);
  EXPECT_EQ(body.shapes[0].kind, Kind::kBox);
  EXPECT_TRUE(BoxHalfExtents(body.shapes[0]).isApprox(Eigen::Vector3d(0.5, 1, 0.25), 1e-9))
      << BoxHalfExtents(body.shapes[0]).transpose();
  EXPECT_NEAR(body.shapes[0].offset.position[2], 0.4, 1e-15);
}

TEST(AnimationBodiesTest, DrawsAPointMassAsACubeOfTheSmallestEdge) {
  const AnimationScene::Body body =
      AnimationBodies::OfPayload(Payload::PointMass("payload", "tool", 505), 0.2);
  EXPECT_EQ(body.shapes[0].size, (AnimationScene::Vec3{0.2, 0.2, 0.2}));
}

}  // namespace
}  // namespace iac
