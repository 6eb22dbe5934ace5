#include "plant/model/mass_properties.h"

#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/plant/diagonal.h"

namespace iac {
namespace {

using ::testing::HasSubstr;

using testing::Diagonal;

TEST(MassProperties, CombinedFollowsTheParallelAxisTheoremByHand) {
  // 2 kg at the origin with inertia 1, 2 kg at (1, 1, 0) with diag(2, 1.5, 3): the centre is
  // (0.5, 0.5, 0); each offset d = +-(0.5, 0.5, 0) adds m (|d|^2 1 - d d^T) =
  // [[0.5, -0.5, 0], [-0.5, 0.5, 0], [0, 0, 1]].
  const MassProperties a{2.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()};
  const MassProperties b{2.0, Eigen::Vector3d(1, 1, 0), Diagonal(2, 1.5, 3)};
  const MassProperties sum = a.Combined(b);
  EXPECT_EQ(sum.mass, 4.0);
  EXPECT_EQ(sum.center_of_mass, Eigen::Vector3d(0.5, 0.5, 0));
  Eigen::Matrix3d expected;
  expected << 4, -1, 0, -1, 3.5, 0, 0, 0, 6;
  EXPECT_TRUE(sum.inertia.isApprox(expected, 1e-15)) << sum.inertia;
  EXPECT_EQ(sum.Problem(), "");
}

TEST(MassProperties, MasslessOperandsLeaveTheOtherExactlyUnchanged) {
  const MassProperties body{25.0, Eigen::Vector3d(1.0 / 3.0, 0, 0), Diagonal(4.15, 4.15, 8.3)};
  const MassProperties frame;
  EXPECT_TRUE(frame.IsMassless());
  for (const MassProperties& sum : {body.Combined(frame), frame.Combined(body)}) {
    EXPECT_EQ(sum.mass, body.mass);
    EXPECT_EQ(sum.center_of_mass, body.center_of_mass);
    EXPECT_EQ(sum.inertia, body.inertia);
  }
}

TEST(MassProperties, TransformedRotatesTheInertiaAndMovesTheCentre) {
  Eigen::Isometry3d X_AB = Eigen::Isometry3d::Identity();
  X_AB.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_AB.translation() = Eigen::Vector3d(1, 2, 3);
  const MassProperties in_b{3.0, Eigen::Vector3d(1, 0, 0), Diagonal(1, 2, 2.5)};
  const MassProperties in_a = in_b.Transformed(X_AB);
  EXPECT_EQ(in_a.mass, 3.0);
  EXPECT_TRUE(in_a.center_of_mass.isApprox(Eigen::Vector3d(1, 3, 3), 1e-15));
  EXPECT_TRUE(in_a.inertia.isApprox(Diagonal(2, 1, 2.5), 1e-15)) << in_a.inertia;
  EXPECT_EQ(in_a.inertia, in_a.inertia.transpose());  // exactly symmetric
}

TEST(MassProperties, AcceptsAFlatPlateAtTheTriangleInequalitysEdge) {
  EXPECT_EQ(MassProperties::InertiaProblem(Diagonal(4.15, 4.15, 8.3)), "");
  EXPECT_EQ(MassProperties::InertiaProblem(Diagonal(0.5, 0.5, 1.0)), "");
  // Rotated, so that the principal moments come out of the eigensolver with rounding.
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d plate = R * Diagonal(20.75, 20.75, 41.5) * R.transpose();
  EXPECT_EQ(MassProperties::InertiaProblem(0.5 * (plate + plate.transpose())), "");
}

TEST(MassProperties, RejectsUnphysicalDataSayingWhy) {
  EXPECT_EQ(MassProperties::MassProblem(-3), "must be > 0, got -3");
  EXPECT_EQ(MassProperties::MassProblem(0), "must be > 0, got 0");
  EXPECT_EQ(MassProperties::MassProblem(std::numeric_limits<double>::infinity()),
            "must be > 0, got inf");
  EXPECT_EQ(MassProperties::InertiaProblem(Diagonal(0.25, 0.25, 1.69)),
            "must satisfy the triangle inequality (principal moments I1 + I2 >= I3), got "
            "principal moments (0.25, 0.25, 1.69): 0.25 + 0.25 < 1.69");
  EXPECT_EQ(MassProperties::InertiaProblem(Diagonal(-1, 1, 1)),
            "must be positive definite, got principal moments (-1, 1, 1)");
  EXPECT_EQ(MassProperties::InertiaProblem(Diagonal(0, 1, 1)),
            "must be positive definite, got principal moments (0, 1, 1)");
  Eigen::Matrix3d asymmetric = Eigen::Matrix3d::Identity();
  asymmetric(0, 1) = 0.1;
  EXPECT_EQ(MassProperties::InertiaProblem(asymmetric),
            "must be symmetric, got [(1, 0.1, 0), (0, 1, 0), (0, 0, 1)]");
  EXPECT_THAT(MassProperties::InertiaProblem(Diagonal(1, NAN, 1)), HasSubstr("must be finite"));
  const MassProperties bad_com{1.0, Eigen::Vector3d(NAN, 0, 0), Eigen::Matrix3d::Identity()};
  EXPECT_EQ(bad_com.Problem(), "center_of_mass must be finite, got (nan, 0, 0)");
  EXPECT_EQ((MassProperties{0.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()}.Problem()),
            "mass must be > 0, got 0");
}

}  // namespace
}  // namespace iac
