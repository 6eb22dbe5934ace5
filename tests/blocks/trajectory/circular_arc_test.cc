#include "blocks/trajectory/circular_arc.h"

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace iac {
namespace {

TEST(CircularArc, ClosedForm) {
  // Quarter circle, counterclockwise, radius 2 about (1, 1), from angle 0, in 2 s.
  const CircularArc arc(Eigen::Vector2d(1, 1), 2.0, 0.0, M_PI / 2, 2.0);
  const double omega = M_PI / 4;
  EXPECT_DOUBLE_EQ(arc.speed(), 2.0 * omega);
  Eigen::VectorXd X(2), Xd(2), Xdd(2);
  arc.Evaluate(1.0, X, Xd, Xdd);
  const double c = std::cos(M_PI / 4), s = std::sin(M_PI / 4);
  EXPECT_LT((X - Eigen::Vector2d(1 + 2 * c, 1 + 2 * s)).norm(), 1e-14);
  EXPECT_LT((Xd - 2.0 * omega * Eigen::Vector2d(-s, c)).norm(), 1e-14);
  EXPECT_LT((Xdd + 2.0 * omega * omega * Eigen::Vector2d(c, s)).norm(), 1e-14);
  arc.Evaluate(2.0, X, Xd, Xdd);
  EXPECT_LT((X - Eigen::Vector2d(1, 3)).norm(), 1e-14);
  // FromStart recovers radius and start angle; the clockwise arc mirrors the velocity.
  const CircularArc back =
      CircularArc::FromStart(Eigen::Vector2d(1, 3), Eigen::Vector2d(1, 1), -M_PI / 2, 2.0);
  EXPECT_DOUBLE_EQ(back.radius(), 2.0);
  EXPECT_DOUBLE_EQ(back.start_angle(), M_PI / 2);
  back.Evaluate(2.0, X, Xd, Xdd);
  EXPECT_LT((X - Eigen::Vector2d(3, 1)).norm(), 1e-14);
  EXPECT_LT((Xd - Eigen::Vector2d(0, -2.0 * omega)).norm(), 1e-14);
}

TEST(CircularArc, PlanarArcIsBitIdenticalToThePlanarCode) {
  // Outputs of the planar code (commit 0e25a3d), printed with %a: X, Xd, Xdd at tau.
  const CircularArc arc(Eigen::Vector2d(1, 1), 2.0, 0.3, M_PI / 2, 2.0);
  const std::vector<std::pair<double, std::array<double, 6>>> recorded = {
      {0.0,
       {0x1.7490eea1784ddp+1, 0x1.974e6cadd5d1ap+0, -0x1.db57c895dbf3bp-2, 0x1.8029e1722384dp+0,
        -0x1.2db8ac8dca31dp+0, -0x1.75555c9836df9p-2}},
      {0.1,
       {0x1.6de0654fb053dp+1, 0x1.bd377fe77a406p+0, -0x1.2938968cac90ap-1, 0x1.75a7d5b27cdccp+0,
        -0x1.2577eabc3a716p+0, -0x1.d2dfacb765115p-2}},
      {0.25,
       {0x1.611b903ae5bep+1, 0x1.f3d2f26769b86p+0, -0x1.7eff73d6e798bp-1, 0x1.61992a3776f37p+0,
        -0x1.15b7281b64aa7p+0, -0x1.2cce4a039db67p-1}},
      {0.7,
       {0x1.28ff8cb1e07eep+1, 0x1.404a5719a621cp+1, -0x1.2e0c8deea880fp+0, 0x1.0976398b1a88dp+0,
        -0x1.a0fc87a4c6e36p-1, -0x1.da7520455f06dp-1}},
      {0.9,
       {0x1.08d63511b4dc3p+1, 0x1.585c314a0c29p+1, -0x1.53db91c31edf2p+0, 0x1.ade2a4545693p-1,
        -0x1.51a192711a606p-1, -0x1.0aec718ff518cp+0}},
      {1.3,
       {0x1.7e8fa0d6ef3d3p+0, 0x1.780e3b165bbdap+1, -0x1.85a5122678122p+0, 0x1.8d9a6f269338bp-2,
        -0x1.3846e0e31f1efp-2, -0x1.3206bcb19b4b3p+0}},
      {1.45,
       {0x1.435f4664e8afap+0, 0x1.7dc62577a5265p+1, -0x1.8ea095852e2f8p+0, 0x1.a74fd3213d16ap-3,
        -0x1.4c77e3f88975cp-3, -0x1.3914c53f8908dp+0}},
      {1.7,
       {0x1.be1eae62fb87cp-1, 0x1.7f783a70f2f3p+1, -0x1.914a7038911e7p+0, -0x1.9defec5d4b203p-4,
        0x1.451b03289094p-4, -0x1.3b2c4c30864b6p+0}},
      {1.9,
       {0x1.1f12ec1f96b0ep-1, 0x1.79bf76b305d8p+1, -0x1.884d976b75d2dp+0, -0x1.6150252f66472p-2,
        0x1.157dcea26792ap-2, -0x1.341d3779c60c4p+0}},
      {2.0,
       {0x1.a2c64d48a8b9ap-2, 0x1.7490eea1784ddp+1, -0x1.8029e1722384dp+0, -0x1.db57c895dbf3bp-2,
        0x1.75555c9836df9p-2, -0x1.2db8ac8dca31dp+0}}};
  Eigen::VectorXd X(2), Xd(2), Xdd(2);
  for (const auto& [tau, values] : recorded) {
    arc.Evaluate(tau, X, Xd, Xdd);
    EXPECT_EQ(X, Eigen::Vector2d(values[0], values[1])) << "tau = " << tau;
    EXPECT_EQ(Xd, Eigen::Vector2d(values[2], values[3])) << "tau = " << tau;
    EXPECT_EQ(Xdd, Eigen::Vector2d(values[4], values[5])) << "tau = " << tau;
  }
  EXPECT_EQ(arc.dimension(), 2);
  EXPECT_EQ(arc.normal(), Eigen::Vector3d::UnitZ());
}

// A quarter circle of radius 0.5 about (1, 2, 3) in a tilted plane, in 2 s.
struct TiltedArc {
  Eigen::Vector3d center{1, 2, 3}, normal = Eigen::Vector3d(1, 1, 1).normalized();
  Eigen::Vector3d start_direction = Eigen::Vector3d(1, -1, 0).normalized();
  CircularArc arc{center, 0.5, 2.0 * normal, 3.0 * start_direction, M_PI / 2, 2.0};
};

TEST(CircularArc, ArcInAnyPlaneLiesInItsPlaneAtItsRadius) {
  const TiltedArc t;
  const CircularArc& arc = t.arc;
  EXPECT_EQ(arc.dimension(), 3);
  EXPECT_LT((arc.normal() - t.normal).norm(), 1e-16);
  EXPECT_DOUBLE_EQ(arc.speed(), 0.5 * M_PI / 4);
  Eigen::VectorXd X(3), Xd(3), Xdd(3);
  const double v = arc.speed();
  for (double tau = 0.0; tau <= 2.0; tau += 0.001) {
    arc.Evaluate(tau, X, Xd, Xdd);
    const Eigen::Vector3d radial = X - t.center;
    EXPECT_NEAR(radial.norm(), 0.5, 1e-15) << "tau = " << tau;
    EXPECT_NEAR(radial.dot(t.normal), 0.0, 1e-15) << "tau = " << tau;
    EXPECT_NEAR(Xd.norm(), v, 1e-15);
    EXPECT_NEAR(Xd.dot(radial), 0.0, 1e-15);
    // Right-handed about the normal for sweep > 0.
    EXPECT_NEAR(radial.cross(Eigen::Vector3d(Xd)).normalized().dot(t.normal), 1.0, 1e-14);
    EXPECT_LT((Xdd + (v * v / 0.5) * radial.normalized()).norm(), 1e-15);
  }
  // It starts at center + r u and ends at the start turned by the sweep about the normal.
  EXPECT_LT((arc.start_point() - (t.center + 0.5 * t.start_direction)).norm(), 1e-15);
  const Eigen::Vector3d end =
      t.center + Eigen::AngleAxisd(M_PI / 2, t.normal) * (0.5 * t.start_direction);
  EXPECT_LT((arc.end_point() - end).norm(), 1e-15);
  // Xd and Xdd are the derivatives of X.
  const double h = 1e-6;
  Eigen::VectorXd Xa(3), Xc(3), Xda(3), Xdc(3), unused(3);
  arc.Evaluate(0.7 - h, Xa, Xda, unused);
  arc.Evaluate(0.7 + h, Xc, Xdc, unused);
  arc.Evaluate(0.7, X, Xd, Xdd);
  EXPECT_LT((Xd - (Xc - Xa) / (2 * h)).norm(), 1e-9);
  EXPECT_LT((Xdd - (Xdc - Xda) / (2 * h)).norm(), 1e-9);
}

TEST(CircularArc, SpatialFormOfAPlanarArcAgrees) {
  const CircularArc planar(Eigen::Vector2d(1, 1), 2.0, 0.3, -M_PI, 2.0);
  const CircularArc spatial(Eigen::Vector3d(1, 1, 0), 2.0, Eigen::Vector3d::UnitZ(),
                            Eigen::Vector3d(std::cos(0.3), std::sin(0.3), 0.0), -M_PI, 2.0);
  Eigen::VectorXd X2(2), Xd2(2), Xdd2(2), X3(3), Xd3(3), Xdd3(3);
  for (double tau : {0.0, 0.4, 1.1, 2.0}) {
    planar.Evaluate(tau, X2, Xd2, Xdd2);
    spatial.Evaluate(tau, X3, Xd3, Xdd3);
    EXPECT_LT((X3.head<2>() - X2).norm() + std::abs(X3.z()), 1e-14) << "tau = " << tau;
    EXPECT_LT((Xd3.head<2>() - Xd2).norm() + std::abs(Xd3.z()), 1e-14) << "tau = " << tau;
    EXPECT_LT((Xdd3.head<2>() - Xdd2).norm() + std::abs(Xdd3.z()), 1e-14) << "tau = " << tau;
  }
  // FromStart in 3-D recovers the radius; both forms progress at tau / T.
  const CircularArc from_start = CircularArc::FromStart(
      Eigen::Vector3d(3, 1, 0), Eigen::Vector3d(1, 1, 0), Eigen::Vector3d::UnitZ(), 1.0, 4.0);
  EXPECT_DOUBLE_EQ(from_start.radius(), 2.0);
  for (const CircularArc* arc : {&planar, &spatial}) {
    const SegmentProgress p = arc->Progress(0.5);
    EXPECT_EQ(p.sigma, 0.25);
    EXPECT_EQ(p.sigma_dot, 0.5);
    EXPECT_EQ(p.sigma_ddot, 0.0);
    EXPECT_EQ(arc->Progress(2.0).sigma, 1.0);
    EXPECT_EQ(arc->Progress(-1.0).sigma, 0.0);
  }
}

TEST(CircularArc, RejectsArcsOffTheirPlane) {
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  const Eigen::Vector3d c = Eigen::Vector3d::Zero(), z = Eigen::Vector3d::UnitZ();
  EXPECT_THAT([&] { CircularArc(c, 1.0, z, Eigen::Vector3d(1, 0, 0.01), 1.0, 1.0); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("CircularArc: the start radius must be perpendicular to the normal; "
                            "the cosine of the angle between them is 0.0099995")));
  EXPECT_THAT([&] { CircularArc::FromStart(Eigen::Vector3d(1, 0, 1), c, z, 1.0, 1.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("perpendicular")));
  EXPECT_THAT(
      [&] { CircularArc(c, 1.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 1.0, 1.0); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("must be nonzero")));
  EXPECT_THAT([&] { CircularArc::FromStart(c, c, z, 1.0, 1.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("zero-length arc")));
  EXPECT_THAT([&] { CircularArc(c, 1.0, z, Eigen::Vector3d::UnitX(), 0.0, 1.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("zero-length arc")));
  EXPECT_THAT([&] { CircularArc(c, 1.0, z, Eigen::Vector3d(NAN, 0, 0), 1.0, 1.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("must be finite")));
  EXPECT_THAT([&] { CircularArc(c, 1.0, z, Eigen::Vector3d::UnitX(), 1.0, 0.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("duration")));
}

}  // namespace
}  // namespace iac
