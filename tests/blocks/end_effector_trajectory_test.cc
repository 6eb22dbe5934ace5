#include "blocks/end_effector_trajectory.h"

#include <cmath>
#include <memory>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "blocks/circular_arc.h"
#include "blocks/trapezoidal_line.h"
#include "framework/simulator.h"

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
  EXPECT_THAT([] { EndEffectorTrajectory("t", {}); },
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

}  // namespace
}  // namespace iac
