#include "plant/model/robot_parameters.h"

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(RobotParameters, PaperIsTables1And2) {
  const RobotParameters p = RobotParameters::Paper();
  EXPECT_EQ(p.base_mass, 500.0);
  EXPECT_EQ(p.base_size, 1.0);
  EXPECT_EQ(p.base_inertia, 41.5);
  EXPECT_EQ(p.mount, Eigen::Vector2d(0.5, 0.0));  // the spacecraft's edge
  ASSERT_EQ(p.num_joints(), 2);
  for (const LinkParameters& l : p.links) {
    EXPECT_EQ(l.length, 2.0);
    EXPECT_EQ(l.mass, 25.0);
    EXPECT_EQ(l.inertia, 8.3);
    EXPECT_EQ(l.com_offset, 1.0);  // mid-length
  }
  EXPECT_EQ(p.payload_mass, 0.0);
  ASSERT_EQ(p.initial_joint_angles.size(), 2);
  EXPECT_EQ(p.initial_joint_angles[0], 0.0);
  EXPECT_DOUBLE_EQ(p.initial_joint_angles[1], 2.0 * M_PI / 3.0);
  EXPECT_NO_THROW(p.Validate());
}

void ExpectRejected(const std::function<void(RobotParameters&)>& corrupt,
                    const std::string& message) {
  RobotParameters p = RobotParameters::Paper();
  corrupt(p);
  EXPECT_THAT([&] { p.Validate(); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::StrEq(message)));
}

TEST(RobotParameters, RejectsBadDataNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ExpectRejected([](RobotParameters& p) { p.links[1].mass = -3; },
                 "RobotParameters: links[1].mass must be > 0, got -3");
  ExpectRejected([](RobotParameters& p) { p.base_mass = 0; },
                 "RobotParameters: base_mass must be > 0, got 0");
  ExpectRejected([&](RobotParameters& p) { p.base_inertia = nan; },
                 "RobotParameters: base_inertia must be > 0, got nan");
  ExpectRejected([](RobotParameters& p) { p.base_size = -1; },
                 "RobotParameters: base_size must be > 0, got -1");
  ExpectRejected([&](RobotParameters& p) { p.mount.y() = nan; },
                 "RobotParameters: mount.y must be finite, got nan");
  ExpectRejected([](RobotParameters& p) { p.links[0].length = 0; },
                 "RobotParameters: links[0].length must be > 0, got 0");
  ExpectRejected([](RobotParameters& p) { p.links[0].com_offset = -0.5; },
                 "RobotParameters: links[0].com_offset must be >= 0, got -0.5");
  ExpectRejected([](RobotParameters& p) { p.links[1].inertia = -8.3; },
                 "RobotParameters: links[1].inertia must be > 0, got -8.3");
  ExpectRejected([](RobotParameters& p) { p.links[1].inertia = INFINITY; },
                 "RobotParameters: links[1].inertia must be > 0, got inf");
  ExpectRejected([](RobotParameters& p) { p.payload_mass = -1; },
                 "RobotParameters: payload_mass must be >= 0, got -1");
  ExpectRejected([](RobotParameters& p) { p.payload_inertia = 0; },
                 "RobotParameters: payload_inertia must be > 0, got 0");
  ExpectRejected([](RobotParameters& p) { p.links.clear(); },
                 "RobotParameters: links must hold at least one link, got 0");
  ExpectRejected([](RobotParameters& p) { p.initial_joint_angles = Eigen::VectorXd::Zero(3); },
                 "RobotParameters: initial_joint_angles must have num_joints() = 2 entries, got 3");
  ExpectRejected([&](RobotParameters& p) { p.initial_joint_angles[1] = nan; },
                 "RobotParameters: initial_joint_angles[1] must be finite, got nan");
}

}  // namespace
}  // namespace iac
