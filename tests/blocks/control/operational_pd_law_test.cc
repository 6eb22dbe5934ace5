#include "blocks/control/operational_pd_law.h"

#include <cmath>
#include <memory>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "blocks/task_space.h"
#include "plant/model/coordinates.h"

namespace iac {
namespace {

TEST(OperationalPdLaw, ComputesEq50WithPerCoordinateGains) {
  OperationalPdLaw law("pd");
  auto context = law.CreateDefaultContext();
  const Eigen::Vector2d X(1.0, 2.0), Xd(0.5, -0.5), X_d(1.2, 1.7), Xd_d(0.1, 0.2), Xdd_d(-0.3, 0.4);
  context->FixInput(law.input("X"), X);
  context->FixInput(law.input("Xd"), Xd);
  context->FixInput(law.input("X_d"), X_d);
  context->FixInput(law.input("Xd_d"), Xd_d);
  context->FixInput(law.input("Xdd_d"), Xdd_d);
  // Defaults k_p = k_v = 4 (Sec. VI).
  const Eigen::Vector2d expected = Xdd_d - 4.0 * (Xd - Xd_d) - 4.0 * (X - X_d);
  EXPECT_LT((context->Eval(law.output("Xdd_c")) - expected).norm(), 1e-15);
  // Per-coordinate gains through the context.
  context->SetParameter(law, "k_p", Eigen::Vector2d(1.0, 9.0));
  context->SetParameter(law, "k_v", Eigen::Vector2d(2.0, 6.0));
  const Eigen::Vector2d kp(1.0, 9.0), kv(2.0, 6.0);
  const Eigen::Vector2d expected2 = Xdd_d - kv.cwiseProduct(Xd - Xd_d) - kp.cwiseProduct(X - X_d);
  EXPECT_LT((context->Eval(law.output("Xdd_c")) - expected2).norm(), 1e-15);
  // The vector law is today's arithmetic to the bit, whichever constructor built it.
  const Eigen::VectorXd exact = Eigen::VectorXd(Xdd_d) - kv.cwiseProduct(Xd - Xd_d) -
                                kp.cwiseProduct(Eigen::VectorXd(X) - X_d);
  EXPECT_EQ(context->Eval(law.output("Xdd_c")), exact);
  OperationalPdLaw planar("planar", TaskKind::kPlanarPosition, kp, kv);
  auto planar_context = planar.CreateDefaultContext();
  planar_context->FixInput(planar.input("X"), X);
  planar_context->FixInput(planar.input("Xd"), Xd);
  planar_context->FixInput(planar.input("X_d"), X_d);
  planar_context->FixInput(planar.input("Xd_d"), Xd_d);
  planar_context->FixInput(planar.input("Xdd_d"), Xdd_d);
  EXPECT_EQ(planar_context->Eval(planar.output("Xdd_c")), exact);
}

TEST(OperationalPdLaw, DimensionAndValidation) {
  OperationalPdLaw law3("pd3", Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(law3.output("Xdd_c").size(), 3);
  EXPECT_EQ(law3.input("Xdd_d").size(), 3);
  EXPECT_THAT([] { OperationalPdLaw("pd", Eigen::Vector2d(1, 2), Eigen::Vector3d(1, 2, 3)); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("'pd'")));
  EXPECT_THROW(OperationalPdLaw("pd", 0), std::invalid_argument);
}

TEST(OperationalPdLaw, SizesFollowTheTaskKind) {
  for (TaskKind kind : {TaskKind::kPlanarPosition, TaskKind::kPosition, TaskKind::kPose}) {
    OperationalPdLaw law("pd", kind);
    EXPECT_EQ(law.dimension(), TaskDimension(kind));
    EXPECT_EQ(law.is_pose(), kind == TaskKind::kPose);
    EXPECT_EQ(law.input("X").size(), TaskPoseSize(kind));
    EXPECT_EQ(law.input("X_d").size(), TaskPoseSize(kind));
    for (const char* port : {"Xd", "Xd_d", "Xdd_d"}) {
      EXPECT_EQ(law.input(port).size(), TaskDimension(kind)) << port;
    }
    EXPECT_EQ(law.output("Xdd_c").size(), TaskDimension(kind));
    EXPECT_EQ(law.parameter("k_p").default_value(), Eigen::VectorXd::Constant(law.dimension(), 4));
  }
  EXPECT_THAT(
      [] {
        OperationalPdLaw("pd", TaskKind::kPose, Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones());
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          ::testing::HasSubstr("'pd': a pose task has 6 coordinates but k_p and k_v have 3")));
  EXPECT_THAT(
      [] {
        OperationalPdLaw("pd", TaskKind::kPosition, Eigen::Vector2d::Ones(),
                         Eigen::Vector2d::Ones());
      },
      ::testing::ThrowsMessage<std::invalid_argument>(
          ::testing::HasSubstr("'pd': the task has 3 coordinates but k_p and k_v have 2")));
}

// A pose task's PD law with its inputs fixed.
struct PoseLaw {
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  using Vector7d = Eigen::Matrix<double, 7, 1>;
  OperationalPdLaw law{"pd", TaskKind::kPose, (Vector6d() << 1, 2, 3, 4, 5, 6).finished(),
                       (Vector6d() << 0.5, 1, 1.5, 2, 2.5, 3).finished()};
  std::unique_ptr<Context> context = law.CreateDefaultContext();
  Vector6d k_p = law.parameter("k_p").default_value(), k_v = law.parameter("k_v").default_value();

  static Vector7d Pose(const Eigen::Quaterniond& q, const Eigen::Vector3d& p) {
    return (Vector7d() << WxyzFromQuaternion(q), p).finished();
  }
  Vector6d Command(const Vector7d& X, const Vector6d& Xd, const Vector7d& X_d, const Vector6d& Xd_d,
                   const Vector6d& Xdd_d) {
    context->FixInput(law.input("X"), X);
    context->FixInput(law.input("Xd"), Xd);
    context->FixInput(law.input("X_d"), X_d);
    context->FixInput(law.input("Xd_d"), Xd_d);
    context->FixInput(law.input("Xdd_d"), Xdd_d);
    return context->Eval(law.output("Xdd_c"));
  }
  // The command with a pure attitude error R = Rot(axis, angle) R_d, at rest.
  Vector6d RotationCommand(double angle, const Eigen::Vector3d& axis,
                           const Eigen::Quaterniond& q_d) {
    const Eigen::Quaterniond q = Eigen::AngleAxisd(angle, axis) * q_d;
    const Eigen::Vector3d p(0.3, -0.2, 1.0);
    return Command(Pose(q, p), Vector6d::Zero(), Pose(q_d, p), Vector6d::Zero(), Vector6d::Zero());
  }
};

const Eigen::Quaterniond kDesired(Eigen::AngleAxisd(1.1, Eigen::Vector3d(2, -1, 0.5).normalized()));

TEST(OperationalPdLaw, PoseZeroErrorCommandsTheFeedforwardExactly) {
  PoseLaw pose;
  const PoseLaw::Vector7d X = PoseLaw::Pose(kDesired, Eigen::Vector3d(0.1, 0.2, 0.3));
  const PoseLaw::Vector6d Xd = (PoseLaw::Vector6d() << 0.1, -0.2, 0.3, 0.4, 0.5, -0.6).finished();
  const PoseLaw::Vector6d Xdd_d = (PoseLaw::Vector6d() << 1, -2, 3, -4, 5, -6).finished();
  EXPECT_EQ(pose.Command(X, Xd, X, Xd, Xdd_d), Xdd_d);
  // The other sign of the same attitude is no error either.
  PoseLaw::Vector7d flipped = X;
  flipped.head<4>() = -flipped.head<4>();
  EXPECT_EQ(pose.Command(flipped, Xd, X, Xd, Xdd_d), Xdd_d);
}

TEST(OperationalPdLaw, PoseRotationErrorCommandsNegativeFeedbackAboutItsAxis) {
  PoseLaw pose;
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -2) / 3.0;
  const double angle = 0.3;
  const PoseLaw::Vector6d command = pose.RotationCommand(angle, axis, kDesired);
  // e_R = angle * axis in W; Xdd_c = -k_p e (rest, no feedforward): turn back about -axis.
  const Eigen::Vector3d expected = -pose.k_p.head<3>().cwiseProduct(angle * axis);
  EXPECT_LT((command.head<3>() - expected).norm(), 1e-14);
  EXPECT_LT(command.head<3>().dot(axis), 0.0);
  EXPECT_EQ(command.tail<3>(), Eigen::Vector3d::Zero());  // no position error, no command
  // With equal gains the command is exactly along -axis.
  pose.context->SetParameter(pose.law, "k_p", PoseLaw::Vector6d::Constant(2.0));
  const PoseLaw::Vector6d equal = pose.RotationCommand(angle, axis, kDesired);
  EXPECT_LT((equal.head<3>() + 2.0 * angle * axis).norm(), 1e-14);
  // A velocity error damps through k_v: e_dot = [w - w_d; v - v_d].
  const PoseLaw::Vector6d w = (PoseLaw::Vector6d() << 0.1, 0.2, 0.3, 0, 0, 0).finished();
  const PoseLaw::Vector7d X = PoseLaw::Pose(kDesired, Eigen::Vector3d::Zero());
  const PoseLaw::Vector6d damped =
      pose.Command(X, w, X, PoseLaw::Vector6d::Zero(), PoseLaw::Vector6d::Zero());
  EXPECT_LT((damped + pose.k_v.cwiseProduct(w)).norm(), 1e-15);
}

TEST(OperationalPdLaw, PoseCommandIsTheSameForEitherQuaternionSign) {
  PoseLaw pose;
  const Eigen::Quaterniond q = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()) * kDesired;
  const PoseLaw::Vector6d Xd = (PoseLaw::Vector6d() << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6).finished();
  const PoseLaw::Vector6d zero = PoseLaw::Vector6d::Zero();
  const PoseLaw::Vector7d X = PoseLaw::Pose(q, Eigen::Vector3d(1, 2, 3));
  const PoseLaw::Vector7d X_d = PoseLaw::Pose(kDesired, Eigen::Vector3d(1.5, 2, 2));
  PoseLaw::Vector7d X_flipped = X, X_d_flipped = X_d;
  X_flipped.head<4>() *= -1.0;
  X_d_flipped.head<4>() *= -1.0;
  const PoseLaw::Vector6d reference = pose.Command(X, Xd, X_d, zero, zero);
  // k_p = 2 about y, the error of 0.7 rad; k_v damps the angular velocity.
  const Eigen::Vector3d angular = -pose.k_v.head<3>().cwiseProduct(Xd.head<3>()) -
                                  pose.k_p.head<3>().cwiseProduct(0.7 * Eigen::Vector3d::UnitY());
  EXPECT_LT((reference.head<3>() - angular).norm(), 1e-14);
  EXPECT_LT((pose.Command(X_flipped, Xd, X_d, zero, zero) - reference).norm(), 1e-15);
  EXPECT_LT((pose.Command(X, Xd, X_d_flipped, zero, zero) - reference).norm(), 1e-15);
  EXPECT_LT((pose.Command(X_flipped, Xd, X_d_flipped, zero, zero) - reference).norm(), 1e-15);
}

TEST(OperationalPdLaw, PoseRotationErrorTakesTheShortWay) {
  PoseLaw pose;
  pose.context->SetParameter(pose.law, "k_p", PoseLaw::Vector6d::Constant(1.0));
  const Eigen::Vector3d axis = Eigen::Vector3d(0, 3, 4) / 5.0;
  const double deg = M_PI / 180.0;
  const PoseLaw::Vector6d c179 = pose.RotationCommand(179.0 * deg, axis, kDesired);
  const PoseLaw::Vector6d c181 = pose.RotationCommand(181.0 * deg, axis, kDesired);
  // 179 deg about axis: turn back 179 deg about -axis. 181 deg about axis is 179 deg about
  // -axis: turn on 179 deg about +axis, never 181 deg back.
  EXPECT_LT((c179.head<3>() + 179.0 * deg * axis).norm(), 1e-12);
  EXPECT_LT((c181.head<3>() - 179.0 * deg * axis).norm(), 1e-12);
  // Past 180 deg the error never exceeds pi.
  for (double a = 0.0; a < 360.0; a += 7.0) {
    EXPECT_LE(pose.RotationCommand(a * deg, axis, kDesired).head<3>().norm(), M_PI + 1e-12);
  }
}

TEST(OperationalPdLaw, PosePositionPartIsTheVectorLaw) {
  PoseLaw pose;
  const Eigen::Quaterniond q = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()) * kDesired;
  const PoseLaw::Vector7d X = PoseLaw::Pose(q, Eigen::Vector3d(1.0, 2.0, 3.0));
  const PoseLaw::Vector7d X_d = PoseLaw::Pose(kDesired, Eigen::Vector3d(1.2, 1.7, 3.5));
  const PoseLaw::Vector6d Xd = (PoseLaw::Vector6d() << 0.3, 0, 0, 0.5, -0.5, 0.1).finished();
  const PoseLaw::Vector6d Xd_d = (PoseLaw::Vector6d() << 0, 0.1, 0, 0.1, 0.2, 0.3).finished();
  const PoseLaw::Vector6d Xdd_d = (PoseLaw::Vector6d() << 1, 1, 1, -0.3, 0.4, 0.5).finished();
  const PoseLaw::Vector6d command = pose.Command(X, Xd, X_d, Xd_d, Xdd_d);
  const Eigen::Vector3d linear = Xdd_d.tail<3>() -
                                 pose.k_v.tail<3>().cwiseProduct(Xd.tail<3>() - Xd_d.tail<3>()) -
                                 pose.k_p.tail<3>().cwiseProduct(X.tail<3>() - X_d.tail<3>());
  EXPECT_EQ(command.tail<3>(), linear);
  const Eigen::Vector3d angular = Xdd_d.head<3>() -
                                  pose.k_v.head<3>().cwiseProduct(Xd.head<3>() - Xd_d.head<3>()) -
                                  pose.k_p.head<3>().cwiseProduct(0.4 * Eigen::Vector3d::UnitX());
  EXPECT_LT((command.head<3>() - angular).norm(), 1e-14);
}

}  // namespace
}  // namespace iac
