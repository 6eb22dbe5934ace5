#include "diagrams/run/run_log_columns.h"

#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagrams/yaml/input_error.h"
#include "plant/urdf/shipped_robots.h"
#include "plant/urdf/urdf_loader.h"

namespace iac {
namespace {

using ::testing::HasSubstr;

/// The paper's robot on a planar task with one payload "box".
RobotSetup PaperSetup() {
  return RobotSetup{
      LoadUrdfFile(RobotFile("paper")), {Payload::PointMass("box", "tool", 5)}, TaskFrame{}};
}

/// One row of every column the animation reads, shuffled among others; values 1, 2, 3, ...
LogTable Log(const std::vector<std::string>& names) {
  std::vector<double> values;
  for (size_t i = 0; i < names.size(); ++i) values.push_back(static_cast<double>(i + 1));
  return LogTable(names, values);
}

const std::vector<std::string> kMotionColumns{
    "t",   "ee_x", "ee_y",   "ee_x_des", "ee_y_des", "u_1",    "q_1",   "q_2",   "theta_s",
    "x_s", "y_s",  "box_qw", "box_qx",   "box_qy",   "box_qz", "box_x", "box_y", "box_z"};

TEST(RunLogColumnsTest, ReadsTheBaseThenTheJointsAndThePositions) {
  const LogTable log = Log(kMotionColumns);
  const RunLogColumns columns(log, PaperSetup(), "run.csv");
  EXPECT_EQ(columns.Time(log, 0), 1.0);
  // q = [theta_s, x_s, y_s, q_1, q_2] (plant/model/coordinates.h).
  EXPECT_EQ(columns.RobotQ(log, 0), (Eigen::VectorXd(5) << 9, 10, 11, 7, 8).finished());
  EXPECT_EQ(columns.TaskPosition(log, 0), Eigen::Vector2d(2, 3));
  EXPECT_EQ(columns.DesiredPosition(log, 0), Eigen::Vector2d(4, 5));
  const Eigen::Isometry3d X_WP = columns.PayloadPose(log, 0, 0);
  EXPECT_TRUE(X_WP.translation().isApprox(Eigen::Vector3d(16, 17, 18)));
  const Eigen::Quaterniond unit = Eigen::Quaterniond(12, 13, 14, 15).normalized();
  EXPECT_TRUE(X_WP.linear().isApprox(unit.toRotationMatrix(), 1e-12));
  EXPECT_TRUE(columns.Finite(log, 0));
}

TEST(RunLogColumnsTest, FindsANonFiniteValue) {
  std::vector<double> values(kMotionColumns.size(), 0.5);
  values[7] = std::numeric_limits<double>::quiet_NaN();  // q_2
  const LogTable log(kMotionColumns, values);
  EXPECT_FALSE(RunLogColumns(log, PaperSetup(), "run.csv").Finite(log, 0));
}

TEST(RunLogColumnsTest, NamesEveryMissingColumnAndItsGroup) {
  const LogTable log = Log({"t", "ee_x", "ee_y", "ee_x_des", "ee_y_des", "q_1"});
  try {
    RunLogColumns(log, PaperSetup(), "out/fig8.csv");
    FAIL() << "accepted a log without the state";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "out/fig8.csv");
    EXPECT_THAT(e.message(), HasSubstr("lacks the column(s) theta_s, x_s, y_s, q_2, box_qw"));
    EXPECT_THAT(e.message(), HasSubstr("logging.signals must include \"payloads\", \"state\""));
  }
}

TEST(RunLogColumnsTest, ASpatialTaskNeedsZ) {
  RobotSetup setup{LoadUrdfFile(RobotFile("ets7")), {}, TaskFrame{}};
  setup.task.kind = TaskKind::kPosition;
  std::vector<std::string> names{"t", "ee_x", "ee_y", "ee_x_des", "ee_y_des", "ee_z_des"};
  for (const char* base : {"qw_s", "qx_s", "qy_s", "qz_s", "x_s", "y_s", "z_s"})
    names.push_back(base);
  for (int i = 1; i <= 6; ++i) names.push_back("q_" + std::to_string(i));
  try {
    RunLogColumns(Log(names), setup, "ets7.csv");
    FAIL() << "accepted a log without ee_z";
  } catch (const InputError& e) {
    EXPECT_THAT(e.message(), HasSubstr("lacks the column(s) ee_z that"));
    EXPECT_THAT(e.message(), HasSubstr("\"tracking\""));
  }
}

}  // namespace
}  // namespace iac
