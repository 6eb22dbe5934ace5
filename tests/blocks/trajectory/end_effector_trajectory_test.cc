#include "blocks/trajectory/end_effector_trajectory.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "blocks/task_space.h"
#include "blocks/trajectory/circular_arc.h"
#include "blocks/trajectory/dwell.h"
#include "blocks/trajectory/trapezoidal_line.h"
#include "framework/simulator.h"
#include "plant/model/coordinates.h"
#include "tests/blocks/pose_test_path.h"

namespace iac {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The paper's Fig. 2 path: a rest-to-rest line, a half circle around an obstacle flown at
// constant speed, a rest-to-rest line.
struct PaperPath {
  Eigen::Vector2d p0{3.0, 1.5}, p1{3.0, 2.5}, center{3.0, 3.0}, p2{3.0, 3.5}, p3{3.0, 4.5};
  std::shared_ptr<TrapezoidalLine> line1 =
      std::make_shared<TrapezoidalLine>(p0, p1, 2.0, 0.25, 0.25);
  std::shared_ptr<CircularArc> arc =
      std::make_shared<CircularArc>(CircularArc::FromStart(p1, center, -M_PI, 1.5));
  std::shared_ptr<TrapezoidalLine> line2 = std::make_shared<TrapezoidalLine>(p2, p3, 2.0, 0.3, 0.2);
  EndEffectorTrajectory Make(double start = 0.5) const {
    return EndEffectorTrajectory("trajectory", {line1, arc, line2}, start);
  }
};

struct Sample {
  Eigen::VectorXd X, Xd, Xdd;
};

Sample At(const EndEffectorTrajectory& trajectory, double t) {
  Sample s{Eigen::VectorXd(2), Eigen::VectorXd(2), Eigen::VectorXd(2)};
  trajectory.Evaluate(t, s.X, s.Xd, s.Xdd);
  return s;
}

TEST(EndEffectorTrajectory, BoundaryTimesAreTheConfiguredDurations) {
  PaperPath path;
  const EndEffectorTrajectory trajectory = path.Make(0.5);
  EXPECT_THAT(trajectory.boundary_times(), ::testing::ElementsAre(0.5, 2.5, 4.0, 6.0));
  EXPECT_DOUBLE_EQ(trajectory.end_time(), 6.0);
  // The boundaries are events (with no handler) so that steps end on them.
  ASSERT_EQ(trajectory.events().size(), 1u);
  EXPECT_EQ(trajectory.events()[0].trigger, EventTrigger::kTimes);
  EXPECT_THAT(trajectory.events()[0].times, ::testing::ElementsAre(0.5, 2.5, 4.0, 6.0));
  EXPECT_FALSE(static_cast<bool>(trajectory.events()[0].handler));
}

TEST(EndEffectorTrajectory, PositionContinuousEverywhereVelocityStepsOnlyAtTheArc) {
  PaperPath path;
  const EndEffectorTrajectory trajectory = path.Make(0.5);
  const double arc_speed = path.arc->speed();
  EXPECT_NEAR(arc_speed, 0.5 * M_PI / 1.5, 1e-15);
  const double delta = 1e-9;
  for (double t_k : trajectory.boundary_times()) {
    const Sample before = At(trajectory, t_k - delta), at = At(trajectory, t_k);
    EXPECT_LT((at.X - before.X).norm(), 2.0 * delta) << "t = " << t_k;
    const double step = (at.Xd - before.Xd).norm();
    if (t_k == 2.5 || t_k == 4.0) {
      // Entering / leaving the arc at its constant speed: the intended velocity steps.
      EXPECT_NEAR(step, arc_speed, 1e-6) << "t = " << t_k;
    } else {
      EXPECT_LT(step, 1e-6) << "t = " << t_k;
    }
  }
  // Between boundaries: X is the integral of Xd and Xd that of Xdd (central differences).
  const double h = 1e-5;
  for (double t = 0.0; t < 7.0; t += 0.0137) {
    const Sample a = At(trajectory, t - h), b = At(trajectory, t), c = At(trajectory, t + h);
    bool near_boundary = false;
    for (double t_k : trajectory.boundary_times()) near_boundary |= std::abs(t - t_k) < 2 * h;
    for (double t_k : {1.0, 2.0, 5.1, 5.6}) near_boundary |= std::abs(t - t_k) < 2 * h;  // kinks
    if (near_boundary) continue;
    EXPECT_LT((b.Xd - (c.X - a.X) / (2 * h)).norm(), 1e-7) << "t = " << t;
    EXPECT_LT((b.Xdd - (c.Xd - a.Xd) / (2 * h)).norm(), 1e-6) << "t = " << t;
  }
}

TEST(EndEffectorTrajectory, LineSpeedsAndPhasesAsConfigured) {
  PaperPath path;
  const EndEffectorTrajectory trajectory = path.Make(0.5);
  // Line 1: L = 1 m in 2 s with 25 % / 25 %: peak speed L / (T (1 - 0.25)) = 2/3 m/s.
  EXPECT_NEAR(path.line1->peak_speed(), 1.0 / (2.0 * 0.75), 1e-15);
  EXPECT_NEAR(At(trajectory, 0.5 + 1.0).Xd.norm(), 2.0 / 3.0, 1e-12);            // cruising
  EXPECT_NEAR(At(trajectory, 0.5 + 0.25).Xdd.norm(), (2.0 / 3.0) / 0.5, 1e-12);  // accelerating
  EXPECT_NEAR(At(trajectory, 0.5 + 1.75).Xdd.dot(Eigen::Vector2d(0, 1)), -(2.0 / 3.0) / 0.5, 1e-12);
  // Rest at both ends of the line, and it gets where it should.
  EXPECT_LT(At(trajectory, 0.5).Xd.norm(), 1e-15);
  EXPECT_LT((At(trajectory, 2.5 - 1e-12).X - path.p1).norm(), 1e-9);
  // Line 2 (30 % / 20 %): peak speed 1 / (2 (1 - 0.25)).
  EXPECT_NEAR(At(trajectory, 4.0 + 1.0).Xd.norm(), 1.0 / 1.5, 1e-12);
  // Holds the first point before the start and the last point after the end, at rest.
  const Sample before = At(trajectory, 0.1), after = At(trajectory, 100.0);
  EXPECT_LT((before.X - path.p0).norm(), 1e-15);
  EXPECT_LT((after.X - path.p3).norm(), 1e-12);
  EXPECT_EQ(after.Xd.norm() + after.Xdd.norm() + before.Xd.norm() + before.Xdd.norm(), 0.0);
}

TEST(EndEffectorTrajectory, ArcIsFlownAtConstantSpeedWithCentripetalAcceleration) {
  PaperPath path;
  const EndEffectorTrajectory trajectory = path.Make(0.5);
  const double r = 0.5, v = path.arc->speed();
  for (double t = 2.5; t < 4.0; t += 0.01) {
    const Sample s = At(trajectory, t);
    const Eigen::Vector2d radial = s.X - path.center;
    EXPECT_NEAR(radial.norm(), r, 1e-12);
    EXPECT_NEAR(s.Xd.norm(), v, 1e-12);
    EXPECT_NEAR(radial.dot(s.Xd), 0.0, 1e-12);
    // Centripetal: |Xdd| = v^2 / r, pointing at the center.
    EXPECT_NEAR(s.Xdd.norm(), v * v / r, 1e-12);
    EXPECT_LT((s.Xdd + (v * v / r) * radial.normalized()).norm(), 1e-12);
  }
  // Clockwise half circle (sweep -pi) from below the center (angle -pi/2): at mid-time it
  // is at angle -pi, i.e. left of the center.
  EXPECT_LT((At(trajectory, 3.25).X - Eigen::Vector2d(2.5, 3.0)).norm(), 1e-12);
  EXPECT_LT((At(trajectory, 4.0 - 1e-12).X - path.p2).norm(), 1e-9);
}

TEST(EndEffectorTrajectory, OutputPortsFollowTimeAndStepsLandOnBoundaries) {
  PaperPath path;
  const EndEffectorTrajectory trajectory = path.Make(0.5);
  auto context = trajectory.CreateDefaultContext();
  context->SetTime(3.0);
  const Sample s = At(trajectory, 3.0);
  EXPECT_EQ(context->Eval(trajectory.output("X_d")), s.X);
  EXPECT_EQ(context->Eval(trajectory.output("Xd_d")), s.Xd);
  EXPECT_EQ(context->Eval(trajectory.output("Xdd_d")), s.Xdd);
  EXPECT_EQ(trajectory.num_inputs(), 0);
  // A simulator with 0.3 s steps must stop exactly on 0.5, 2.5, 4.0 and 6.0.
  SimulatorConfig config;
  config.fixed_step = 0.3;
  Simulator sim(trajectory, std::move(context), config);
  sim.mutable_context().SetTime(0.0);
  std::vector<double> step_times;
  sim.set_monitor([&](const Context& c) {
    step_times.push_back(c.time());
    return MonitorVerdict{};
  });
  ASSERT_TRUE(sim.AdvanceTo(7.0).reached_end());
  EXPECT_EQ(sim.statistics().events_handled, 4);
  for (double t_k : trajectory.boundary_times()) {
    EXPECT_THAT(step_times, ::testing::Contains(t_k)) << "no step ends on " << t_k;
  }
}

TEST(EndEffectorTrajectory, GeneralDimensionLines) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 2, 2), c(1, 2, 5);
  EndEffectorTrajectory trajectory("line3",
                                   {std::make_shared<TrapezoidalLine>(a, b, 3.0),
                                    std::make_shared<TrapezoidalLine>(b, c, 1.0, 0.5, 0.5)});
  EXPECT_EQ(trajectory.dimension(), 3);
  EXPECT_EQ(trajectory.output("X_d").size(), 3);
  Eigen::VectorXd X(3), Xd(3), Xdd(3);
  trajectory.Evaluate(1.5, X, Xd, Xdd);  // mid-line, cruising at 3 / (3 * 0.75)
  EXPECT_LT((X - 0.5 * b).norm(), 1e-12);
  EXPECT_NEAR(Xd.norm(), 3.0 / 2.25, 1e-12);
  trajectory.Evaluate(3.5, X, Xd, Xdd);  // triangular profile: peak 2 L / T at mid-time
  EXPECT_NEAR(Xd.norm(), 6.0, 1e-12);
}

TEST(EndEffectorTrajectory, RejectsInvalidPaths) {
  PaperPath path;
  // (A bare {} would be ambiguous between a position and a pose path.)
  EXPECT_THAT(
      [] { EndEffectorTrajectory("t", std::vector<std::shared_ptr<const TrajectorySegment>>{}); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("'t': the path has no segments")));
  EXPECT_THAT([] { EndEffectorTrajectory("t", std::vector<PoseSegment>{}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("'t': the path has no segments")));
  // A gap between segments.
  EXPECT_THAT(
      [&] {
        EndEffectorTrajectory("t", {path.line1, path.line2});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("segment 1 starts")));
  EXPECT_THAT([&] { EndEffectorTrajectory("t", {path.line1}, -1.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("start_time")));
  const auto line3 =
      std::make_shared<TrapezoidalLine>(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 1.0);
  EXPECT_THAT(
      [&] {
        EndEffectorTrajectory("t", {path.line1, line3});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("dimension")));
  // Zero-length arcs and bad durations are rejected by the segments themselves.
  EXPECT_THAT([] { CircularArc(Eigen::Vector2d::Zero(), 0.0, 0.0, 1.0, 1.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("radius")));
  EXPECT_THAT([] { CircularArc(Eigen::Vector2d::Zero(), 1.0, 0.0, 0.0, 1.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("zero-length arc")));
  EXPECT_THAT(
      [] { CircularArc::FromStart(Eigen::Vector2d::Ones(), Eigen::Vector2d::Ones(), 1.0, 1.0); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("zero-length arc")));
  EXPECT_THAT([] { CircularArc(Eigen::Vector2d::Zero(), 1.0, 0.0, 1.0, -2.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("duration")));
  EXPECT_THAT([] { TrapezoidalLine(Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones(), -1.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("duration")));
  EXPECT_THAT(
      [] { TrapezoidalLine(Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones(), 1.0, 0.7, 0.5); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("sum <= 1")));
}

// ---- The planar path is bit-identical to the code before 3-D paths ---------------------

// Today's planar formulas before the 3-D generalization, copied verbatim.
void LegacyLine(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double T, double fa,
                double fd, double tau, Eigen::Vector2d& X, Eigen::Vector2d& Xd,
                Eigen::Vector2d& Xdd) {
  const double length = (to - from).norm();
  const Eigen::Vector2d direction = (to - from) / length;
  const double accel_time = fa * T, decel_time = fd * T;
  const double v = length / (T * (1.0 - 0.5 * (fa + fd)));
  tau = std::clamp(tau, 0.0, T);
  double s, s_dot, s_ddot;
  if (tau < accel_time) {
    const double a = v / accel_time;
    s = 0.5 * a * tau * tau;
    s_dot = a * tau;
    s_ddot = a;
  } else if (tau <= T - decel_time || decel_time == 0.0) {
    s = 0.5 * v * accel_time + v * (tau - accel_time);
    s_dot = v;
    s_ddot = 0.0;
  } else {
    const double d = v / decel_time;
    const double r = T - tau;
    s = length - 0.5 * d * r * r;
    s_dot = d * r;
    s_ddot = -d;
  }
  X = from + s * direction;
  Xd = s_dot * direction;
  Xdd = s_ddot * direction;
}

void LegacyArc(const Eigen::Vector2d& start, const Eigen::Vector2d& center, double sweep, double T,
               double tau, Eigen::Vector2d& X, Eigen::Vector2d& Xd, Eigen::Vector2d& Xdd) {
  const Eigen::Vector2d r = start - center;
  const double radius = r.norm(), start_angle = std::atan2(r.y(), r.x());
  tau = std::clamp(tau, 0.0, T);
  const double omega = sweep / T;
  const double phi = start_angle + omega * tau;
  const double c = std::cos(phi), s = std::sin(phi);
  X << center.x() + radius * c, center.y() + radius * s;
  Xd << -radius * omega * s, radius * omega * c;
  Xdd << -radius * omega * omega * c, -radius * omega * omega * s;
}

// The old EndEffectorTrajectory::Evaluate on PaperPath with start 0.5.
void LegacyPaperPath(const PaperPath& p, double t, Eigen::Vector2d& X, Eigen::Vector2d& Xd,
                     Eigen::Vector2d& Xdd) {
  if (t < 0.5) {
    LegacyLine(p.p0, p.p1, 2.0, 0.25, 0.25, 0.0, X, Xd, Xdd);
  } else if (t < 2.5) {
    LegacyLine(p.p0, p.p1, 2.0, 0.25, 0.25, t - 0.5, X, Xd, Xdd);
  } else if (t < 4.0) {
    LegacyArc(p.p1, p.center, -M_PI, 1.5, t - 2.5, X, Xd, Xdd);
  } else {
    LegacyLine(p.p2, p.p3, 2.0, 0.3, 0.2, std::min(t, 6.0) - 4.0, X, Xd, Xdd);
  }
  if (t < 0.5 || t >= 6.0) {
    Xd.setZero();
    Xdd.setZero();
  }
}

TEST(EndEffectorTrajectory, PlanarPathIsBitIdenticalToThePlanarCode) {
  PaperPath path;
  const EndEffectorTrajectory trajectory = path.Make(0.5);
  // Outputs of the planar code (commit 0e25a3d), printed with %a: X, Xd, Xdd at t.
  const std::vector<std::pair<double, std::array<double, 6>>> recorded = {
      {0.3, {0x1.8p+1, 0x1.8p+0, 0x0p+0, 0x0p+0, 0x0p+0, 0x0p+0}},
      {0.9,
       {0x1.8p+1, 0x1.9b4e81b4e81b5p+0, 0x0p+0, 0x1.1111111111111p-1, 0x0p+0,
        0x1.5555555555555p+0}},
      {1.6, {0x1.8p+1, 0x1.0888888888888p+1, 0x0p+0, 0x1.5555555555555p-1, 0x0p+0, 0x0p+0}},
      {2.4,
       {0x1.8p+1, 0x1.3f258bf258bf2p+1, 0x0p+0, 0x1.1111111111115p-3, -0x0p+0,
        -0x1.5555555555555p+0}},
      {2.5,
       {0x1.8p+1, 0x1.4p+1, -0x1.0c152382d7365p+0, -0x1.27b651157efadp-54, -0x1.35ab47dc37f6p-53,
        0x1.18bc4418cafe1p+1}},
      {2.9,
       {0x1.507050af98828p+1, 0x1.552cf6d23be85p+1, -0x1.66c3b6e33bb11p-1, 0x1.8e72c7540ed54p-1,
        0x1.a1410f5bafed2p+0, 0x1.77b28348021fbp+0}},
      {3.25,
       {0x1.4p+1, 0x1.8p+1, -0x1.27b651157efadp-53, 0x1.0c152382d7365p+0, 0x1.18bc4418cafe1p+1,
        0x1.35ab47dc37f6p-52}},
      {3.7,
       {0x1.5a61b9f7154b4p+1, 0x1.b3c6ef372fe95p+1, 0x1.b1c447707782p-1, 0x1.3b26642790194p-1,
        0x1.4a0636b6f439ap+0, -0x1.c63d4c0f216e7p+0}},
      {4.0, {0x1.8p+1, 0x1.cp+1, 0x0p+0, 0x0p+0, 0x0p+0, 0x1.1c71c71c71c72p+0}},
      {4.4,
       {0x1.8p+1, 0x1.cb60b60b60b61p+1, 0x0p+0, 0x1.c71c71c71c724p-2, 0x0p+0,
        0x1.1c71c71c71c72p+0}},
      {5.2, {0x1.8p+1, 0x1.0666666666666p+2, 0x0p+0, 0x1.5555555555555p-1, 0x0p+0, 0x0p+0}},
      {5.9,
       {0x1.8p+1, 0x1.1f77777777778p+2, 0x0p+0, 0x1.555555555553fp-3, -0x0p+0,
        -0x1.aaaaaaaaaaaaap+0}},
      {6.5, {0x1.8p+1, 0x1.2p+2, 0x0p+0, 0x0p+0, 0x0p+0, 0x0p+0}}};
  for (const auto& [t, values] : recorded) {
    const Sample s = At(trajectory, t);
    const Eigen::Map<const Eigen::Matrix<double, 6, 1>> expected(values.data());
    EXPECT_EQ((Eigen::Matrix<double, 6, 1>() << s.X, s.Xd, s.Xdd).finished(), expected)
        << "t = " << t;
  }
  // Densely, against a copy of the planar formulas (== on doubles: equal bits up to the
  // sign of zero).
  Eigen::Vector2d X, Xd, Xdd;
  std::vector<double> times = trajectory.boundary_times();
  for (double t = 0.0; t < 7.0; t += 0.00173) times.push_back(t);
  for (double t : times) {
    LegacyPaperPath(path, t, X, Xd, Xdd);
    const Sample s = At(trajectory, t);
    ASSERT_EQ(s.X, X) << "t = " << t;
    ASSERT_EQ(s.Xd, Xd) << "t = " << t;
    ASSERT_EQ(s.Xdd, Xdd) << "t = " << t;
  }
}

// ---- Pose paths (kPose) --------------------------------------------------------------

using testing::PoseTestPath;

struct PoseSample {
  Eigen::Matrix<double, 7, 1> X;
  Eigen::Matrix<double, 6, 1> Xd, Xdd;
  Eigen::Quaterniond q() const { return QuaternionFromWxyz(X.head<4>()); }
};

PoseSample PoseAt(const EndEffectorTrajectory& trajectory, double t) {
  PoseSample s;
  trajectory.Evaluate(t, s.X, s.Xd, s.Xdd);
  return s;
}

// The times where the pose path's acceleration steps: boundaries and trapezoid phases.
std::vector<double> Kinks(const PoseTestPath& path, const EndEffectorTrajectory& trajectory) {
  std::vector<double> kinks = trajectory.boundary_times();
  const std::vector<double>& t = trajectory.boundary_times();
  for (double k : {t[0] + path.line1->accel_time(), t[1] - path.line1->decel_time(),
                   t[2] + path.line2->accel_time(), t[3] - path.line2->decel_time()}) {
    kinks.push_back(k);
  }
  return kinks;
}

TEST(EndEffectorTrajectory, PosePathSizesPortsAndEvents) {
  PoseTestPath path;
  const EndEffectorTrajectory trajectory = path.Make(0.5);
  EXPECT_TRUE(trajectory.has_attitude());
  EXPECT_EQ(trajectory.pose_size(), TaskPoseSize(TaskKind::kPose));
  EXPECT_EQ(trajectory.velocity_size(), TaskDimension(TaskKind::kPose));
  EXPECT_EQ(trajectory.output("X_d").size(), 7);
  EXPECT_EQ(trajectory.output("Xd_d").size(), 6);
  EXPECT_EQ(trajectory.output("Xdd_d").size(), 6);
  EXPECT_THAT(trajectory.boundary_times(), ::testing::ElementsAre(0.5, 2.5, 3.7, 5.2));
  ASSERT_EQ(trajectory.events().size(), 1u);
  EXPECT_THAT(trajectory.events()[0].times, ::testing::ElementsAre(0.5, 2.5, 3.7, 5.2));
  auto context = trajectory.CreateDefaultContext();
  context->SetTime(3.1);
  const PoseSample s = PoseAt(trajectory, 3.1);
  EXPECT_EQ(context->Eval(trajectory.output("X_d")), s.X);
  EXPECT_EQ(context->Eval(trajectory.output("Xd_d")), s.Xd);
  EXPECT_EQ(context->Eval(trajectory.output("Xdd_d")), s.Xdd);
  // A position path keeps its sizes.
  EXPECT_FALSE(PaperPath().Make().has_attitude());
  EXPECT_EQ(PaperPath().Make().pose_size(), 2);
}

TEST(EndEffectorTrajectory, PosePathIsContinuousAndStepsVelocityOnlyAtTheArc) {
  PoseTestPath path;
  const EndEffectorTrajectory trajectory = path.Make(0.5);
  const double arc_turn = path.q1.angularDistance(path.q2);  // rad over the arc
  const double delta = 1e-9;
  for (double t_k : trajectory.boundary_times()) {
    const PoseSample before = PoseAt(trajectory, t_k - delta), at = PoseAt(trajectory, t_k);
    EXPECT_LT((at.X.tail<3>() - before.X.tail<3>()).norm(), 2.0 * delta) << "t = " << t_k;
    EXPECT_LT(AttitudeError(at.q(), before.q()).norm(), 2.0 * delta) << "t = " << t_k;
    const double linear_step = (at.Xd.tail<3>() - before.Xd.tail<3>()).norm();
    const double angular_step = (at.Xd.head<3>() - before.Xd.head<3>()).norm();
    if (t_k == 2.5 || t_k == 3.7) {
      // Entering / leaving the arc: its constant speed and its constant turn rate.
      EXPECT_NEAR(linear_step, path.arc->speed(), 1e-6) << "t = " << t_k;
      EXPECT_NEAR(angular_step, arc_turn / 1.2, 1e-6) << "t = " << t_k;
    } else {
      EXPECT_LT(linear_step + angular_step, 1e-6) << "t = " << t_k;
    }
  }
}

TEST(EndEffectorTrajectory, PoseArcLiesInItsPlaneAtItsRadius) {
  PoseTestPath path;
  const EndEffectorTrajectory trajectory = path.Make(0.5);
  const double v = path.arc->speed();
  for (double t = 2.5; t < 3.7; t += 0.001) {
    const PoseSample s = PoseAt(trajectory, t);
    const Eigen::Vector3d radial = s.X.tail<3>() - path.center;
    EXPECT_NEAR(radial.norm(), path.radius, 1e-14) << "t = " << t;
    EXPECT_NEAR(radial.dot(path.normal), 0.0, 1e-15) << "t = " << t;
    EXPECT_NEAR(s.Xd.tail<3>().dot(path.normal), 0.0, 1e-15) << "t = " << t;
    EXPECT_NEAR(s.Xd.tail<3>().norm(), v, 1e-14) << "t = " << t;
    EXPECT_LT((s.Xdd.tail<3>() + (v * v / path.radius) * radial.normalized()).norm(), 1e-13);
  }
  // Half way round, the arc is at center + r (n x (-u)): it turns right-handedly about n.
  const Eigen::Vector3d middle = path.center + path.radius * path.normal.cross(-path.u);
  EXPECT_LT((PoseAt(trajectory, 3.1).X.tail<3>() - middle).norm(), 1e-14);
}

TEST(EndEffectorTrajectory, AttitudeStartsAndEndsEachSegmentExactly) {
  PoseTestPath path;
  const EndEffectorTrajectory trajectory = path.Make(0.5);
  const Eigen::Quaterniond starts[] = {path.q0, path.q1, path.q2};
  const Eigen::Quaterniond ends[] = {path.q1, path.q2, path.q2};
  const std::vector<double>& t = trajectory.boundary_times();
  for (int k = 0; k < 3; ++k) {
    // At its start time each segment outputs its (normalized) q_start to the bit.
    const PoseSample start = PoseAt(trajectory, t[k]);
    EXPECT_EQ(start.X.head<4>(), WxyzFromQuaternion(trajectory.attitude(k).start())) << k;
    EXPECT_LT((start.X.head<4>() - WxyzFromQuaternion(starts[k])).norm(), 1e-15) << k;
    // Its own end, and the limit from the left of its end time.
    Eigen::VectorXd q(4), w(3), w_dot(3);
    const TrajectorySegment& segment = trajectory.segment(k);
    trajectory.attitude(k).Evaluate(segment.Progress(segment.duration()), q, w, w_dot);
    EXPECT_LT(AttitudeError(QuaternionFromWxyz(q), ends[k]).norm(), 1e-15) << k;
    EXPECT_LT(AttitudeError(PoseAt(trajectory, t[k + 1] - 1e-9).q(), ends[k]).norm(), 1e-9);
  }
  // After the end it holds the last attitude exactly, at rest; before the start, the first.
  const PoseSample after = PoseAt(trajectory, 9.0), before = PoseAt(trajectory, 0.1);
  EXPECT_EQ(after.X.head<4>(), WxyzFromQuaternion(trajectory.attitude(2).end()));
  EXPECT_LT((after.X.head<4>() - WxyzFromQuaternion(path.q2)).norm(), 1e-15);
  EXPECT_EQ(before.X.head<4>(), WxyzFromQuaternion(trajectory.attitude(0).start()));
  EXPECT_EQ(after.Xd.norm() + after.Xdd.norm() + before.Xd.norm() + before.Xdd.norm(), 0.0);
  // The angular velocity points along the turn of each segment, in W.
  const Eigen::Vector3d axis = Eigen::AngleAxisd(path.q1 * path.q0.conjugate()).axis();
  const Eigen::Vector3d w = PoseAt(trajectory, 1.5).Xd.head<3>();
  EXPECT_NEAR(w.normalized().dot(axis), 1.0, 1e-14);
}

TEST(EndEffectorTrajectory, PoseVelocitiesAreTheDerivativesOfThePose) {
  PoseTestPath path;
  const EndEffectorTrajectory trajectory = path.Make(0.5);
  const std::vector<double> kinks = Kinks(path, trajectory);
  int checked = 0;
  for (double t = 0.0; t < 6.0; t += 0.0137) {
    bool near_kink = false;
    for (double t_k : kinks) near_kink |= std::abs(t - t_k) < 1e-4;
    if (near_kink) continue;
    // w from the quaternion: w = 2 (dq/dt) q^-1 (its vector part), in W.
    const double h = 1e-6;
    const PoseSample a = PoseAt(trajectory, t - h), b = PoseAt(trajectory, t),
                     c = PoseAt(trajectory, t + h);
    const Eigen::Quaterniond q_dot = QuaternionFromWxyz((c.X.head<4>() - a.X.head<4>()) / (2 * h));
    const Eigen::Vector3d w = 2.0 * (q_dot * b.q().conjugate()).vec();
    EXPECT_LT((b.Xd.head<3>() - w).norm(), 1e-8) << "t = " << t;
    EXPECT_LT((b.Xd.tail<3>() - (c.X.tail<3>() - a.X.tail<3>()) / (2 * h)).norm(), 1e-8)
        << "t = " << t;
    // Xdd_d from Xd_d.
    const double H = 1e-5;
    const PoseSample A = PoseAt(trajectory, t - H), C = PoseAt(trajectory, t + H);
    EXPECT_LT((b.Xdd - (C.Xd - A.Xd) / (2 * H)).norm(), 1e-6) << "t = " << t;
    ++checked;
  }
  EXPECT_GT(checked, 400);
}

TEST(EndEffectorTrajectory, PoseDwellTurnsAtAConstantRate) {
  PoseTestPath path;
  std::vector<PoseSegment> segments = path.Segments();
  const Eigen::Quaterniond q3 = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) * path.q2;
  segments.push_back(
      {std::make_shared<Dwell>(path.p3, 2.0), WxyzFromQuaternion(path.q2), WxyzFromQuaternion(q3)});
  const EndEffectorTrajectory trajectory("dwell", segments);
  for (double t : {4.8, 5.5, 6.4}) {
    const PoseSample s = PoseAt(trajectory, t);
    EXPECT_LT((s.X.tail<3>() - path.p3).norm(), 1e-15);
    EXPECT_LT((s.Xd.head<3>() - Eigen::Vector3d(0, 0, 0.25)).norm(), 1e-15) << "t = " << t;
    EXPECT_EQ(s.Xd.tail<3>().norm() + s.Xdd.norm(), 0.0);
  }
  EXPECT_LT(AttitudeError(PoseAt(trajectory, 5.7).q(),
                          Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitZ()) * path.q2)
                .norm(),
            1e-15);
}

TEST(EndEffectorTrajectory, RejectsInvalidPosePaths) {
  PoseTestPath path;
  const auto throws = [](const std::string& text) {
    return ThrowsMessage<std::invalid_argument>(HasSubstr(text));
  };
  std::vector<PoseSegment> segments = path.Segments();
  segments[1].q_start = Eigen::Vector4d(2, 0, 0, 0);
  EXPECT_THAT([&] { EndEffectorTrajectory("t", segments); },
              throws("'t': segment 1: AttitudeSlerp: q_start must be a unit quaternion (w, x, "
                     "y, z); its norm is 2"));
  segments = path.Segments();
  segments[2].q_start = WxyzFromQuaternion(path.q1);  // the attitude jumps by 10 deg
  EXPECT_THAT([&] { EndEffectorTrajectory("t", segments); },
              throws("'t': segment 2 starts at an attitude 0.1745"));
  // The other sign of the same attitude is continuous.
  segments = path.Segments();
  segments[2].q_start = -segments[2].q_start;
  EXPECT_NO_THROW(EndEffectorTrajectory("t", segments));
  segments = path.Segments();
  segments[2].q_end(0) = std::nan("");
  EXPECT_THAT([&] { EndEffectorTrajectory("t", segments); },
              throws("segment 2: AttitudeSlerp: q_end must be finite"));
  // Planar positions in a pose path, and a gap in the positions.
  const PaperPath planar;
  EXPECT_THAT(
      [&] {
        EndEffectorTrajectory(
            "t", {{planar.line1, WxyzFromQuaternion(path.q0), WxyzFromQuaternion(path.q0)}});
      },
      throws("segment 0 has dimension 2 but a pose path's positions have 3"));
  segments = path.Segments();
  segments.erase(segments.begin() + 1);
  segments[1].q_start = WxyzFromQuaternion(path.q1);
  EXPECT_THAT([&] { EndEffectorTrajectory("t", segments); }, throws("segment 1 starts 0."));
  segments = path.Segments();
  segments[0].path = nullptr;
  EXPECT_THAT([&] { EndEffectorTrajectory("t", segments); }, throws("segment 0 is null"));
  // An arc whose normal is not perpendicular to its start radius is rejected by the arc.
  EXPECT_THAT(
      [&] { CircularArc::FromStart(path.p1, path.center, path.u + path.normal, M_PI, 1.0); },
      throws("perpendicular to the normal"));
}

}  // namespace
}  // namespace iac
