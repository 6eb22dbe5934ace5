#include "diagrams/animation/animation_scene.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/diagrams/animation/animation_test_scene.h"

namespace iac {
namespace {

using ::testing::HasSubstr;

/// The message of the std::invalid_argument that scene.Validate() throws ("" if none).
std::string ValidationError(const AnimationScene& scene) {
  try {
    scene.Validate();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(AnimationSceneTest, TestSceneIsValid) { EXPECT_EQ(ValidationError(TestScene(5, 0.1)), ""); }

TEST(AnimationSceneTest, NamesTheFrameWithTheWrongNumberOfPoses) {
  AnimationScene scene = TestScene(5, 0.1);
  scene.frames[2].poses.pop_back();
  EXPECT_THAT(ValidationError(scene),
              HasSubstr("'test scene': frame 2 (t = 0.2 s) has 1 poses for 2 bodies"));
}

TEST(AnimationSceneTest, NamesTheFrameWithTheWrongNumberOfVisibilityFlags) {
  AnimationScene scene = TestScene(5, 0.1);
  scene.frames[1].visible.push_back(true);
  EXPECT_THAT(ValidationError(scene), HasSubstr("frame 1 (t = 0.1 s) has 3 visibility flags"));
}

TEST(AnimationSceneTest, NamesNonFiniteNumbers) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  AnimationScene scene = TestScene(3, 0.1);
  scene.frames[1].poses[1].position[2] = nan;
  EXPECT_THAT(ValidationError(scene),
              HasSubstr("frame 1 (t = 0.1 s) the pose of body 'link' has a non-finite position"));
  scene = TestScene(3, 0.1);
  scene.frames[2].tracking_error = std::numeric_limits<double>::infinity();
  EXPECT_THAT(ValidationError(scene), HasSubstr("frame 2 (t = 0.2 s) has a non-finite tracking"));
  scene = TestScene(3, 0.1);
  scene.frames[0].desired[0] = nan;
  EXPECT_THAT(ValidationError(scene), HasSubstr("non-finite desired point"));
}

TEST(AnimationSceneTest, TimesMustAscendStrictly) {
  AnimationScene scene = TestScene(4, 0.1);
  scene.frames[3].t = scene.frames[2].t;
  EXPECT_THAT(ValidationError(scene),
              HasSubstr("frame 3 (t = 0.2 s) is not after frame 2 (t = 0.2 s): times must ascend"));
}

TEST(AnimationSceneTest, QuaternionsMustBeUnit) {
  AnimationScene scene = TestScene(2, 0.1);
  scene.frames[1].poses[0].rotation = {1, 1, 0, 0};
  EXPECT_THAT(ValidationError(scene), HasSubstr("body 'base' has a quaternion of norm 1.414"));
}

TEST(AnimationSceneTest, ShapesNeedSizesAndColours) {
  AnimationScene scene = TestScene(2, 0.1);
  scene.bodies[0].shapes[0].size[1] = 0;
  EXPECT_THAT(ValidationError(scene),
              HasSubstr("body 'base' shape 0 has a box edge that is not positive"));
  scene = TestScene(2, 0.1);
  scene.bodies[1].shapes[0].colour = "red";
  EXPECT_THAT(ValidationError(scene), HasSubstr("colour 'red', not #rrggbb"));
}

TEST(AnimationSceneTest, NeedsFramesAndPositiveObstacleRadii) {
  AnimationScene scene = TestScene(2, 0.1);
  scene.frames.clear();
  EXPECT_THAT(ValidationError(scene), HasSubstr("'test scene': has no frames"));
  scene = TestScene(2, 0.1);
  scene.obstacles[0].radius = -1;
  EXPECT_THAT(ValidationError(scene), HasSubstr("obstacle 0 has radius -1, not a positive"));
}

/// Rotates v by the unit quaternion q = (w, x, y, z).
AnimationScene::Vec3 Rotate(const AnimationScene::Quat& q, const AnimationScene::Vec3& v) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {
      (1 - 2 * (y * y + z * z)) * v[0] + 2 * (x * y - w * z) * v[1] + 2 * (x * z + w * y) * v[2],
      2 * (x * y + w * z) * v[0] + (1 - 2 * (x * x + z * z)) * v[1] + 2 * (y * z - w * x) * v[2],
      2 * (x * z - w * y) * v[0] + 2 * (y * z + w * x) * v[1] + (1 - 2 * (x * x + y * y)) * v[2]};
}

TEST(AnimationSceneTest, SegmentRunsItsAxisFromJointToJoint) {
  for (const AnimationScene::Vec3& to :
       {AnimationScene::Vec3{2, 0, 0}, {0, 0, 3}, {0, 0, -1}, {1, -2, 2}}) {
    const AnimationScene::Shape s =
        AnimationScene::Shape::Segment(AnimationScene::ShapeKind::kCylinder, {1, 1, 1},
                                       {1 + to[0], 1 + to[1], 1 + to[2]}, 0.1, "#102030");
    const double length = std::sqrt(to[0] * to[0] + to[1] * to[1] + to[2] * to[2]);
    EXPECT_EQ(s.size[0], 0.1);
    EXPECT_NEAR(s.size[1], length, 1e-15);
    const AnimationScene::Vec3 axis = Rotate(s.offset.rotation, {0, 0, length});
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(axis[i], to[i], 1e-12)
          << "to (" << to[0] << ", " << to[1] << ", " << to[2] << ")";
      EXPECT_NEAR(s.offset.position[i], 1 + to[i] / 2, 1e-15);
    }
  }
}

}  // namespace
}  // namespace iac
