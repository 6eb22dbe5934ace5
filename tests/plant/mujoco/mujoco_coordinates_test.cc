#include "plant/mujoco/mujoco_coordinates.h"

#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace iac {
namespace {

using ::testing::HasSubstr;

// A planar base, two joints and one free body: q = [theta x y, q1 q2, qw qx qy qz px py pz].
class MujocoCoordinatesTest : public ::testing::Test {
 protected:
  MujocoCoordinatesTest() : coordinates_(BaseKind::kPlanar, 2, 1), q_(12), rotation_(), T_(11, 11) {
    q_ << 0.3, 1.0, 2.0, -0.5, 0.7, 0.5, -0.5, 0.5, 0.5, 4.0, 5.0, 6.0;
    rotation_ = QuaternionFromWxyz(q_.segment<4>(5)).toRotationMatrix();
    // v = T qvel, written out: qvel = [x y theta, q1 q2, v_WB, w_B].
    T_.setZero();
    T_(0, 2) = T_(1, 0) = T_(2, 1) = T_(3, 3) = T_(4, 4) = 1.0;
    T_.block<3, 3>(5, 8) = rotation_;
    T_.block<3, 3>(8, 5).setIdentity();
  }
  MujocoCoordinates coordinates_;
  Eigen::VectorXd q_;
  Eigen::Matrix3d rotation_;
  Eigen::MatrixXd T_;
};

TEST_F(MujocoCoordinatesTest, ConfigurationsPermuteAndRoundTripExactly) {
  EXPECT_EQ(coordinates_.num_q(), 12);
  EXPECT_EQ(coordinates_.num_v(), 11);
  Eigen::VectorXd qpos(12), back(12);
  coordinates_.QposFromQ(q_, qpos);
  Eigen::VectorXd expected(12);
  expected << 1.0, 2.0, 0.3, -0.5, 0.7, 4.0, 5.0, 6.0, 0.5, -0.5, 0.5, 0.5;
  EXPECT_EQ(qpos, expected);
  coordinates_.QFromQpos(qpos, back);
  EXPECT_EQ(back, q_);
}

TEST_F(MujocoCoordinatesTest, VelocitiesAndMassMatrixTransformByT) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd qvel(11), v(11), back(11);
  for (int i = 0; i < 11; ++i) qvel[i] = uniform(rng);
  coordinates_.VFromQvel(q_, qvel, v);
  EXPECT_LT((v - T_ * qvel).norm(), 1e-15);
  coordinates_.QvelFromV(q_, v, back);
  EXPECT_LT((back - qvel).norm(), 1e-15);
  Eigen::MatrixXd A(11, 11), M(11, 11);
  for (int i = 0; i < 121; ++i) A(i) = uniform(rng);
  const Eigen::MatrixXd M_mujoco = A * A.transpose();
  coordinates_.MassFromMujoco(q_, M_mujoco, M);
  EXPECT_EQ(M, M.transpose());
  EXPECT_LT((M - T_ * M_mujoco * T_.transpose()).norm(), 1e-14 * M_mujoco.norm());
}

TEST_F(MujocoCoordinatesTest, ProblemsNameTheEntries) {
  EXPECT_EQ(coordinates_.QProblem(q_), "");
  EXPECT_THAT(coordinates_.QProblem(q_.head(11)), HasSubstr("q must hold 12 finite numbers"));
  Eigen::VectorXd q = q_;
  q.segment<4>(5).setZero();
  EXPECT_EQ(coordinates_.QProblem(q), "q's quaternion at q[5] must be non-zero, got (0, 0, 0, 0)");
}

}  // namespace
}  // namespace iac
