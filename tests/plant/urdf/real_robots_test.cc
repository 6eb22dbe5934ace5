// Other people's URDF files (tests/data/robots/, with their licences): each loads with its
// joints and its total mass, on its own base (fixed to world, or free) and mounted on a
// spacecraft. Their flight is tested with both
// engines in tests/plant/mujoco/mujoco_plant_test.cc (MountedArms...).

#include <regex>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plant/urdf/urdf_loader.h"
#include "tests/file_text.h"

namespace iac {
namespace {

using ::testing::HasSubstr;

std::string RealRobot(const std::string& file) {
  return std::string(IAC_SOURCE_DIR) + "/tests/data/robots/" + file;
}

/// The sum of every <mass value="..."/> of a URDF text, read with a regular expression
/// (independently of urdfdom and of the loader).
double MassInFile(const std::string& text) {
  static const std::regex mass(R"re(<mass\s+value\s*=\s*"([^"]+)")re");
  double total = 0.0;
  for (std::sregex_iterator it(text.begin(), text.end(), mass), end; it != end; ++it) {
    total += std::stod((*it)[1].str());
  }
  return total;
}

struct RealArm {
  std::string file, end_effector;
  BaseKind base;  // the file's own: fixed to world, or a root link of its own (free)
  std::vector<std::string> joints;
  int held;  // side joints held off the chain (fingers)
};

const std::vector<RealArm>& RealArms() {
  static const std::vector<RealArm> arms = {
      {"ur5_robot.urdf",
       "tool0",
       BaseKind::kFixed,
       {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
        "wrist_2_joint", "wrist_3_joint"},
       0},
      {"panda.urdf",
       "panda_hand_tcp",
       BaseKind::kFree,
       {"panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4", "panda_joint5",
        "panda_joint6", "panda_joint7"},
       2},
      {"kinova.urdf",
       "j2s6s200_end_effector",
       BaseKind::kFree,
       {"j2s6s200_joint_1", "j2s6s200_joint_2", "j2s6s200_joint_3", "j2s6s200_joint_4",
        "j2s6s200_joint_5", "j2s6s200_joint_6"},
       0},  // its fingers' joints are fixed in this file
  };
  return arms;
}

TEST(RealRobots, EachLoadsWithItsJointsAndTheMassOfItsFile) {
  for (const RealArm& arm : RealArms()) {
    SCOPED_TRACE(arm.file);
    const std::string text = testing::FileText(RealRobot(arm.file));
    UrdfOptions options;
    options.end_effector = arm.end_effector;
    const RobotModel own = LoadUrdfString(text, arm.file, options);
    EXPECT_EQ(own.base_kind(), arm.base);
    EXPECT_EQ(own.joint_names(), arm.joints);
    EXPECT_NEAR(own.total_mass(), MassInFile(text), 1e-12 * MassInFile(text));
    int held = 0;
    for (const std::string& warning : own.warnings()) {
      held += warning.find("is not on the chain") != std::string::npos ? 1 : 0;
    }
    EXPECT_EQ(held, arm.held);
    options.mount.emplace();
    options.mount->spacecraft.mass = 800.0;
    const RobotModel mounted = LoadUrdfString(text, arm.file, options);
    EXPECT_EQ(mounted.base_kind(), BaseKind::kFree);
    EXPECT_EQ(mounted.joint_names(), arm.joints);
    EXPECT_NEAR(mounted.total_mass(), 800.0 + MassInFile(text), 1e-12 * 800.0);
  }
}

TEST(RealRobots, TheirGrippersAndExtensionsAreNamedInWarnings) {
  UrdfOptions options;
  options.end_effector = "panda_hand_tcp";
  const RobotModel panda = LoadUrdfFile(RealRobot("panda.urdf"), options);
  EXPECT_THAT(panda.warnings(),
              ::testing::Contains(HasSubstr("joint 'panda_finger_joint2' is not on the chain from "
                                            "the base to 'panda_hand_tcp'; held at 0 (it mimics "
                                            "'panda_finger_joint1')")));
  options.end_effector = "tool0";
  const RobotModel ur5 = LoadUrdfFile(RealRobot("ur5_robot.urdf"), options);
  EXPECT_THAT(
      ur5.warnings(),
      ::testing::Contains(HasSubstr("ignored elements of <robot> that IAC does not read: gazebo")));
  // Without an end effector, the message lists the leaves with their chains' lengths.
  EXPECT_THAT([] { LoadUrdfFile(RealRobot("ur5_robot.urdf")); },
              ::testing::ThrowsMessage<RobotModelError>(
                  HasSubstr("'ee_link' (line 234, 6 joints), 'tool0' (line 340, 6 joints)")));
}

}  // namespace
}  // namespace iac
