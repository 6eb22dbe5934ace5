#include "plant/simbody/simbody_model.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plant/model/planar_setup.h"
#include "plant/urdf/urdf_loader.h"
#include "tests/allocation_counter.h"  // the one file of plant_tests that includes it
#include "tests/plant/all_model_queries.h"
#include "tests/plant/closed_form_planar_robot.h"
#include "tests/relative_error.h"

namespace iac {
namespace {

using testing::ClosedFormPlanarRobot;
using testing::OddRobot;

using testing::RelativeError;

struct RandomState {
  Eigen::VectorXd q, v;
};

RandomState MakeRandomState(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), pos(-3.0, 3.0), rate(-1.5, 1.5);
  RandomState s{Eigen::VectorXd(3 + n), Eigen::VectorXd(3 + n)};
  s.q[0] = angle(rng);
  s.q[1] = pos(rng);
  s.q[2] = pos(rng);
  for (int i = 0; i < n; ++i) s.q[3 + i] = angle(rng);
  for (int i = 0; i < 3 + n; ++i) s.v[i] = rate(rng);
  return s;
}

// (links, payload mass) combinations checked against the closed form.
struct Case {
  int links;
  double payload;
};
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.links << " links, payload " << c.payload << " kg";
}
class ModelVsClosedForm : public ::testing::TestWithParam<Case> {};

TEST_P(ModelVsClosedForm, FullAndReducedDynamicsMatchLagrangian) {
  const RobotParameters p = OddRobot(GetParam().links, GetParam().payload);
  const SimbodyModel model(PlanarSetup(p));
  DynamicsModelData model_data = model.MakeData();
  const ClosedFormPlanarRobot reference(p, /*with_payload=*/true);
  const int n = p.num_joints();
  ReducedDynamics d = ReducedDynamics::Sized(3, n);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 8; ++trial) {
    const RandomState s = MakeRandomState(n, rng);
    model.CalcReducedDynamics(model_data, s.q, s.v, &d);
    const Eigen::MatrixXd H = reference.H(s.q);
    const Eigen::VectorXd V = reference.V(s.q, s.v);
    EXPECT_LT(RelativeError(d.H_ss, H.topLeftCorner(3, 3)), 1e-12) << "trial " << trial;
    EXPECT_LT(RelativeError(d.H_sm, H.topRightCorner(3, n)), 1e-12);
    EXPECT_LT(RelativeError(d.H_mm, H.bottomRightCorner(n, n)), 1e-12);
    EXPECT_LT(RelativeError(d.V_s, V.head(3)), 1e-10);
    EXPECT_LT(RelativeError(d.V_mq, V.tail(n)), 1e-10);
    Eigen::MatrixXd H_m;
    Eigen::VectorXd V_m;
    reference.Reduced(s.q, s.v, &H_m, &V_m);
    EXPECT_LT(RelativeError(d.H_m, H_m), 1e-9) << "trial " << trial;
    EXPECT_LT(RelativeError(d.V_m, V_m), 1e-9) << "trial " << trial;
    // H_m is symmetric positive definite.
    EXPECT_EQ(d.H_m, d.H_m.transpose());
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(d.H_m).info(), Eigen::Success);
  }
}

TEST_P(ModelVsClosedForm, EndEffectorMatchesClosedFormAndFiniteDifferences) {
  const RobotParameters p = OddRobot(GetParam().links, GetParam().payload);
  const SimbodyModel model(PlanarSetup(p));
  DynamicsModelData model_data = model.MakeData();
  const ClosedFormPlanarRobot reference(p, true);
  const int n = p.num_joints();
  TaskKinematics k = TaskKinematics::Sized(TaskKind::kPlanarPosition, 3, n);
  TaskKinematics kp = k, km = k;
  std::mt19937 rng(11);
  const double h = 1e-6;
  for (int trial = 0; trial < 6; ++trial) {
    const RandomState s = MakeRandomState(n, rng);
    model.CalcTaskKinematics(model_data, s.q, s.v, &k);
    EXPECT_LT((k.pose - reference.TipPosition(s.q)).norm(), 1e-12);
    const Eigen::MatrixXd J = reference.TipJacobian(s.q);
    EXPECT_LT(RelativeError(k.J_s, J.leftCols(3)), 1e-12);
    EXPECT_LT(RelativeError(k.J_m, J.rightCols(n)), 1e-12);
    EXPECT_LT(RelativeError(k.bias, reference.TipBias(s.q, s.v)), 1e-10);

    // Finite differences of the model's own position and velocity (central, h = 1e-6).
    Eigen::MatrixXd J_fd(2, 3 + n);
    for (int j = 0; j < 3 + n; ++j) {
      Eigen::VectorXd qp = s.q, qm = s.q;
      qp[j] += h;
      qm[j] -= h;
      model.CalcTaskKinematics(model_data, qp, s.v, &kp);
      model.CalcTaskKinematics(model_data, qm, s.v, &km);
      J_fd.col(j) = (kp.pose - km.pose) / (2 * h);
    }
    EXPECT_LT(RelativeError(k.J_s, J_fd.leftCols(3)), 1e-8);
    EXPECT_LT(RelativeError(k.J_m, J_fd.rightCols(n)), 1e-8);
    // eq. (47): xd = J_s xd_s + J_m qd_m.
    EXPECT_LT(RelativeError(k.velocity, k.J_s * s.v.head(3) + k.J_m * s.v.tail(n)), 1e-12);
    // Bias = d/dt (J) v along q(t) = q + t v with v held: d/dt of the velocity.
    model.CalcTaskKinematics(model_data, s.q + h * s.v, s.v, &kp);
    model.CalcTaskKinematics(model_data, s.q - h * s.v, s.v, &km);
    EXPECT_LT(RelativeError(k.bias, (kp.velocity - km.velocity) / (2 * h)), 1e-7);
  }
}

TEST_P(ModelVsClosedForm, GeneralizedJacobianGivesTipVelocityAtZeroMomentum) {
  const RobotParameters p = OddRobot(GetParam().links, GetParam().payload);
  const SimbodyModel model(PlanarSetup(p));
  DynamicsModelData model_data = model.MakeData();
  const ClosedFormPlanarRobot reference(p, true);
  const int n = p.num_joints();
  std::mt19937 rng(13);
  TaskKinematics k = TaskKinematics::Sized(TaskKind::kPlanarPosition, 3, n);
  for (int trial = 0; trial < 5; ++trial) {
    RandomState s = MakeRandomState(n, rng);
    // Base velocity that makes the total momentum zero (the closed-form H): eq. (46)'s
    // base rows with H_ss xd_s + H_sm qd_m = 0.
    const Eigen::MatrixXd H = reference.H(s.q);
    s.v.head(3) = -H.topLeftCorner(3, 3).ldlt().solve(H.topRightCorner(3, n) * s.v.tail(n));
    const SystemMomentum h = model.CalcMomentum(model_data, s.q, s.v);
    EXPECT_LT(h.linear.norm() + h.angular.norm(), 1e-9);
    model.CalcTaskKinematics(model_data, s.q, s.v, &k);
    Eigen::MatrixXd J_star;
    model.CalcGeneralizedJacobian(model_data, s.q, s.v, &J_star);
    EXPECT_LT(RelativeError(J_star * s.v.tail(n), k.velocity), 1e-10);
  }
}

TEST_P(ModelVsClosedForm, MomentumAndKineticEnergyMatchClosedForm) {
  const RobotParameters p = OddRobot(GetParam().links, GetParam().payload);
  const SimbodyModel model(PlanarSetup(p));
  DynamicsModelData model_data = model.MakeData();
  const ClosedFormPlanarRobot reference(p, true);
  std::mt19937 rng(17);
  for (int trial = 0; trial < 5; ++trial) {
    const RandomState s = MakeRandomState(p.num_joints(), rng);
    // The closed form's (p_x, p_y, L_z) about the origin; the model's angular momentum is
    // about the centre of mass c: L_c = L_o - (c x p).
    const Eigen::Vector3d expected = reference.Momentum(s.q, s.v);
    const SystemMomentum h = model.CalcMomentum(model_data, s.q, s.v);
    const Eigen::Vector3d p_world(expected.x(), expected.y(), 0.0);
    const double L_c = expected.z() - h.center_of_mass.cross(p_world).z();
    EXPECT_LT(RelativeError(h.linear, p_world), 1e-12);
    EXPECT_NEAR(h.angular.z(), L_c, 1e-12 * std::abs(expected.z()) + 1e-12);
    EXPECT_NEAR(h.angular.head<2>().norm(), 0.0, 1e-12);
    EXPECT_NEAR(model.CalcKineticEnergy(model_data, s.q, s.v), reference.KineticEnergy(s.q, s.v),
                1e-12 * reference.KineticEnergy(s.q, s.v));
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, ModelVsClosedForm,
                         ::testing::Values(Case{2, 0.0}, Case{2, 200.0}, Case{2, 505.0},
                                           Case{1, 30.0}, Case{3, 0.0}, Case{3, 80.0}));

TEST(SimbodyModel, PaperRobotStartsWithTheTipAtOnePointFiveRootThree) {
  const SimbodyModel model(PlanarSetup(RobotParameters::Paper()));
  DynamicsModelData model_data = model.MakeData();
  Eigen::VectorXd q(5), v = Eigen::VectorXd::Zero(5);
  q << 0, 0, 0, 0, 2 * M_PI / 3;
  TaskKinematics k = TaskKinematics::Sized(TaskKind::kPlanarPosition, 3, 2);
  model.CalcTaskKinematics(model_data, q, v, &k);
  EXPECT_NEAR(k.pose.x(), 1.5, 1e-14);
  EXPECT_NEAR(k.pose.y(), std::sqrt(3.0), 1e-14);
  EXPECT_EQ(k.velocity, Eigen::VectorXd(Eigen::Vector2d::Zero()));
  EXPECT_EQ(k.bias, Eigen::VectorXd(Eigen::Vector2d::Zero()));
}

TEST(SimbodyModel, PayloadChangesTheReducedModelAsAPointMassAtTheTip) {
  RobotParameters p = RobotParameters::Paper();
  const SimbodyModel bare(PlanarSetup(p));
  DynamicsModelData bare_data = bare.MakeData();
  p.payload_mass = 200.0;
  const SimbodyModel loaded(PlanarSetup(p));
  DynamicsModelData loaded_data = loaded.MakeData();
  Eigen::VectorXd q(5), v(5);
  q << 0.2, 0.1, -0.3, 0.4, 1.9;
  v << 0.1, -0.2, 0.3, 0.5, -0.7;
  ReducedDynamics a = ReducedDynamics::Sized(3, 2), b = ReducedDynamics::Sized(3, 2);
  bare.CalcReducedDynamics(bare_data, q, v, &a);
  loaded.CalcReducedDynamics(loaded_data, q, v, &b);
  // The total mass (H_ss(x, x)) grows by exactly the payload.
  EXPECT_NEAR(b.H_ss(1, 1) - a.H_ss(1, 1), 200.0, 1e-9);
  EXPECT_NEAR(a.H_ss(1, 1), 550.0, 1e-9);
  EXPECT_GT((b.H_m - a.H_m).norm(), 1.0);
}

TEST(SimbodyModel, GeneralizedParametersAreRowWiseInverseAndBias) {
  const RobotParameters p = OddRobot(3, 40.0);
  const SimbodyModel model(PlanarSetup(p));
  DynamicsModelData model_data = model.MakeData();
  const int n = 3;
  Eigen::VectorXd q(6), v(6);
  q << 0.3, 1.0, -2.0, 0.5, -1.2, 2.2;
  v << 0.2, 0.1, -0.4, 0.7, -0.3, 0.9;
  Eigen::VectorXd x;
  model.CalcGeneralizedParameters(model_data, q, v, &x);
  ASSERT_EQ(x.size(), n * (n + 1));
  ReducedDynamics d = ReducedDynamics::Sized(3, n);
  model.CalcReducedDynamics(model_data, q, v, &d);
  // x = [m_1; b_1; m_2; b_2; m_3; b_3], m_i^T = row i of H_m^-1.
  for (int i = 0; i < n; ++i) {
    const Eigen::RowVectorXd m_i = x.segment(i * (n + 1), n).transpose();
    const double b_i = x[i * (n + 1) + n];
    EXPECT_LT((m_i * d.H_m - Eigen::RowVectorXd::Unit(n, i)).norm(), 1e-12);
    EXPECT_NEAR(b_i, -(m_i * d.V_m)(0), 1e-12);
  }
  Eigen::MatrixXd M;
  Eigen::VectorXd b;
  SimbodyModel::UnpackGeneralizedParameters(x, &M, &b);
  // eq. (7): qdd = M u + b solves eq. (46) for any torque.
  const Eigen::Vector3d u(3.0, -1.0, 0.5);
  EXPECT_LT((d.H_m * (M * u + b) + d.V_m - u).norm(), 1e-12);
  Eigen::VectorXd x2;
  SimbodyModel::PackGeneralizedParameters(M, b, &x2);
  EXPECT_EQ(x2, x);
  EXPECT_THAT([&] { SimbodyModel::UnpackGeneralizedParameters(Eigen::VectorXd(5), &M, &b); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("x must have n (n + 1) entries for some n >= 1, got 5")));
}

TEST(SimbodyModel, InterleavedQueriesAtDifferentStatesAreNotStale) {
  const RobotParameters p = OddRobot(2, 60.0);
  const SimbodyModel model(PlanarSetup(p));
  DynamicsModelData model_data = model.MakeData();
  std::mt19937 rng(3);
  const RandomState s1 = MakeRandomState(2, rng), s2 = MakeRandomState(2, rng);
  ReducedDynamics d1 = ReducedDynamics::Sized(3, 2), d2 = d1, again = d1;
  TaskKinematics k1 = TaskKinematics::Sized(TaskKind::kPlanarPosition, 3, 2), k2 = k1;
  model.CalcReducedDynamics(model_data, s1.q, s1.v, &d1);
  model.CalcTaskKinematics(model_data, s2.q, s2.v, &k2);
  model.CalcReducedDynamics(model_data, s2.q, s2.v, &d2);
  model.CalcTaskKinematics(model_data, s1.q, s1.v, &k1);
  Eigen::MatrixXd J1, expected_J;
  model.CalcGeneralizedJacobian(model_data, s1.q, s1.v, &J1);
  model.CalcReducedDynamics(model_data, s1.q, s1.v, &again);
  const SimbodyModel fresh(PlanarSetup(p));
  DynamicsModelData fresh_data = fresh.MakeData();
  ReducedDynamics expected = ReducedDynamics::Sized(3, 2);
  TaskKinematics expected_k = TaskKinematics::Sized(TaskKind::kPlanarPosition, 3, 2);
  fresh.CalcReducedDynamics(fresh_data, s1.q, s1.v, &expected);
  fresh.CalcTaskKinematics(fresh_data, s1.q, s1.v, &expected_k);
  fresh.CalcGeneralizedJacobian(fresh_data, s1.q, s1.v, &expected_J);
  EXPECT_EQ(again.H_m, expected.H_m);
  EXPECT_EQ(again.V_m, expected.V_m);
  EXPECT_EQ(J1, expected_J);
  EXPECT_EQ(k1.J_m, expected_k.J_m);
  EXPECT_EQ(k1.pose, expected_k.pose);
  // Only v changes: V must follow, H must not.
  Eigen::VectorXd v = s1.v * 2.0;
  model.CalcReducedDynamics(model_data, s1.q, v, &d2);
  EXPECT_EQ(d2.H_m, d1.H_m);
  EXPECT_LT(RelativeError(d2.V_m, 4.0 * d1.V_m), 1e-12);  // V is quadratic in v
}

TEST(SimbodyModel, RejectsBadSizesAndBadParameters) {
  const SimbodyModel model(PlanarSetup(RobotParameters::Paper()));
  DynamicsModelData model_data = model.MakeData();
  ReducedDynamics d = ReducedDynamics::Sized(3, 2);
  EXPECT_THAT(
      [&] { model.CalcReducedDynamics(model_data, Eigen::VectorXd(4), Eigen::VectorXd(5), &d); },
      ::testing::ThrowsMessage<std::invalid_argument>(
          ::testing::StrEq("SimbodyModel::CalcReducedDynamics: q must hold 5 finite numbers "
                           "(plant/model/coordinates.h), got 4")));
  TaskKinematics k = TaskKinematics::Sized(TaskKind::kPlanarPosition, 3, 2);
  EXPECT_THAT(
      [&] { model.CalcTaskKinematics(model_data, Eigen::VectorXd(5), Eigen::VectorXd(2), &k); },
      ::testing::ThrowsMessage<std::invalid_argument>(
          ::testing::HasSubstr("CalcTaskKinematics: v must hold 5 finite numbers")));
  RobotParameters bad = RobotParameters::Paper();
  bad.links[1].inertia = 0.0;
  EXPECT_THAT([&] { SimbodyModel m(PlanarSetup(bad)); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::StrEq("RobotParameters: links[1].inertia must be > 0, got 0")));
}

// Pins what the header documents about heap allocation (operator new calls; the model's
// Eigen code allocates nothing either, so this is every allocation of a query).
TEST(SimbodyModel, AllocatesOnlyInsideSimbodyOperatorsAtANewState) {
  RobotParameters p = RobotParameters::Paper();
  p.payload_mass = 200.0;
  const SimbodyModel model(PlanarSetup(p));
  DynamicsModelData model_data = model.MakeData();
  ReducedDynamics d = ReducedDynamics::Sized(3, 2);
  TaskKinematics kin = TaskKinematics::Sized(TaskKind::kPlanarPosition, 3, 2);
  Eigen::VectorXd x(6);
  Eigen::VectorXd q(5), v(5);
  q << 0.1, 0.2, -0.3, 0.3, 1.9;
  v << 0.05, 0.1, -0.05, 0.2, -0.3;
  auto count = [](auto&& query) {
    const long before = testing::allocation_count().load();
    query();
    return testing::allocation_count().load() - before;
  };
  count([&] {  // warm-up: the first realization sizes Simbody's caches
    model.CalcReducedDynamics(model_data, q, v, &d);
    model.CalcTaskKinematics(model_data, q, v, &kin);
    model.CalcGeneralizedParameters(model_data, q, v, &x);
  });
  long new_state = 0, end_effector = 0;
  for (int k = 1; k <= 5; ++k) {
    q(4) = 1.9 + 0.01 * k;
    new_state += count([&] { model.CalcReducedDynamics(model_data, q, v, &d); });
    // At the same (q, v): cached, no allocation.
    EXPECT_EQ(count([&] { model.CalcReducedDynamics(model_data, q, v, &d); }), 0);
    EXPECT_EQ(count([&] { model.CalcGeneralizedParameters(model_data, q, v, &x); }), 0);
    // Simbody's station Jacobian allocates on every call.
    end_effector += count([&] { model.CalcTaskKinematics(model_data, q, v, &kin); });
    q(3) += 1e-3;  // a new state: realization itself does not allocate
    EXPECT_EQ(count([&] {
                model.CalcMomentum(model_data, q, v);
                model.CalcKineticEnergy(model_data, q, v);
              }),
              0);
  }
  EXPECT_GT(new_state, 0) << "no longer allocates: update plant/simbody/simbody_model.h";
  RecordProperty("new_state_reduced_dynamics_allocations", static_cast<int>(new_state / 5));
  RecordProperty("same_state_end_effector_allocations", static_cast<int>(end_effector / 5));
}

}  // namespace
}  // namespace iac

namespace iac {
namespace {

std::string RobotFile(const std::string& name) {
  return std::string(IAC_SOURCE_DIR) + "/robots/" + name;
}

/// A random state of `robot` (a unit quaternion for a free base).
void RandomRobotState(const RobotModel& robot, std::mt19937& rng, Eigen::VectorXd* q,
                      Eigen::VectorXd* v) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  *q = Eigen::VectorXd::NullaryExpr(robot.num_q(), [&] { return d(rng); });
  *v = Eigen::VectorXd::NullaryExpr(robot.num_v(), [&] { return 0.5 * d(rng); });
  if (robot.base_kind() == BaseKind::kFree) q->head<4>().normalize();
}

/// q advanced by dt along v (the free base's quaternion by the exact rotation of w_WB dt).
Eigen::VectorXd Advance(const RobotModel& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                        double dt) {
  Eigen::VectorXd out = q;
  const int nb = NumBaseV(robot.base_kind());
  if (robot.base_kind() == BaseKind::kFree) {
    const Eigen::Vector3d w = v.head<3>();
    const Eigen::Quaterniond dq(Eigen::AngleAxisd(w.norm() * dt, w.normalized()));
    out.head<4>() = WxyzFromQuaternion(dq * QuaternionFromWxyz(q.head<4>()));
    out.segment<3>(4) += dt * v.segment<3>(3);
  } else {
    out.head(nb) += dt * v.head(nb);
  }
  out.tail(robot.num_joints()) += dt * v.tail(robot.num_joints());
  return out;
}

/// The task's pose difference as a velocity-sized vector (an attitude difference as the
/// rotation vector of R_b R_a^T, in W).
Eigen::VectorXd PoseDifference(TaskKind kind, const Eigen::VectorXd& b, const Eigen::VectorXd& a) {
  if (kind != TaskKind::kPose) return b - a;
  const Eigen::AngleAxisd r(QuaternionFromWxyz(b.head<4>()) *
                            QuaternionFromWxyz(a.head<4>()).conjugate());
  Eigen::VectorXd out(6);
  out << r.angle() * r.axis(), b.tail<3>() - a.tail<3>();
  return out;
}

struct RobotTask {
  std::string file;
  TaskKind kind;
};
void PrintTo(const RobotTask& c, std::ostream* os) { *os << c.file << " " << TaskKindName(c.kind); }
class TaskKinematicsOfEveryRobot : public ::testing::TestWithParam<RobotTask> {};

// J v = d/dt of the task pose, and the bias = d/dt (J) v, by central differences along the
// motion q(t) with v held, for every shipped robot and task kind.
TEST_P(TaskKinematicsOfEveryRobot, JacobianAndBiasMatchFiniteDifferences) {
  RobotSetup setup{LoadUrdfFile(RobotFile(GetParam().file)), {}, {}};
  setup.task.kind = GetParam().kind;
  const SimbodyModel model(setup);
  DynamicsModelData model_data = model.MakeData();
  const RobotModel& robot = setup.robot;
  const int nb = NumBaseV(robot.base_kind()), n = robot.num_joints();
  TaskKinematics k = TaskKinematics::Sized(GetParam().kind, nb, n), kp = k, km = k;
  std::mt19937 rng(23);
  const double h = 1e-6;
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q, v;
    RandomRobotState(robot, rng, &q, &v);
    model.CalcTaskKinematics(model_data, q, v, &k);
    model.CalcTaskKinematics(model_data, Advance(robot, q, v, h), v, &kp);
    model.CalcTaskKinematics(model_data, Advance(robot, q, v, -h), v, &km);
    const Eigen::VectorXd velocity_fd = PoseDifference(GetParam().kind, kp.pose, km.pose) / (2 * h);
    const Eigen::VectorXd Jv = k.J_s * v.head(nb) + k.J_m * v.tail(n);
    EXPECT_LT(RelativeError(Jv, velocity_fd), 1e-7) << "trial " << trial;
    EXPECT_LT(RelativeError(k.velocity, Jv), 1e-12);
    EXPECT_LT(RelativeError(k.bias, (kp.velocity - km.velocity) / (2 * h)), 1e-6) << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, TaskKinematicsOfEveryRobot,
                         ::testing::Values(RobotTask{"paper.urdf", TaskKind::kPlanarPosition},
                                           RobotTask{"paper.urdf", TaskKind::kPosition},
                                           RobotTask{"paper.urdf", TaskKind::kPose},
                                           RobotTask{"planar3.urdf", TaskKind::kPlanarPosition},
                                           RobotTask{"planar3.urdf", TaskKind::kPose},
                                           RobotTask{"ets7.urdf", TaskKind::kPosition},
                                           RobotTask{"ets7.urdf", TaskKind::kPose},
                                           RobotTask{"ets7.urdf", TaskKind::kPlanarPosition}));

/// The paper's robot on a free base: the same bodies, joints and frames.
RobotModel WithFreeBase(const RobotModel& planar) {
  return RobotModel(BaseKind::kFree, Eigen::Isometry3d::Identity(), planar.bodies(),
                    planar.joints(), planar.frames(), planar.end_effector_frame().name);
}

TEST(SimbodyModelSpatial, ThePaperRobotOnAFreeBaseEqualsThePlanarModelInThePlane) {
  RobotParameters parameters = RobotParameters::Paper();
  parameters.payload_mass = 200.0;
  const RobotSetup planar = PlanarSetup(parameters);
  RobotSetup spatial = planar;
  spatial.robot = WithFreeBase(planar.robot);
  const SimbodyModel planar_model(planar), spatial_model(spatial);
  DynamicsModelData planar_model_data = planar_model.MakeData();
  DynamicsModelData spatial_model_data = spatial_model.MakeData();
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    // In the plane: attitude about z, position in x-y, rates likewise.
    Eigen::VectorXd q(5), v(5);
    for (int i = 0; i < 5; ++i) {
      q[i] = 2.0 * d(rng);
      v[i] = d(rng);
    }
    Eigen::VectorXd qs(9), vs(8);
    qs << std::cos(q[0] / 2), 0, 0, std::sin(q[0] / 2), q[1], q[2], 0, q[3], q[4];
    vs << 0, 0, v[0], v[1], v[2], 0, v[3], v[4];
    ReducedDynamics a = ReducedDynamics::Sized(3, 2), b = ReducedDynamics::Sized(6, 2);
    planar_model.CalcReducedDynamics(planar_model_data, q, v, &a);
    spatial_model.CalcReducedDynamics(spatial_model_data, qs, vs, &b);
    EXPECT_LT(RelativeError(b.H_m, a.H_m), 1e-10) << trial;
    EXPECT_LT(RelativeError(b.V_m, a.V_m), 1e-10) << trial;
    TaskKinematics ka = TaskKinematics::Sized(TaskKind::kPlanarPosition, 3, 2);
    TaskKinematics kb = TaskKinematics::Sized(TaskKind::kPlanarPosition, 6, 2);
    planar_model.CalcTaskKinematics(planar_model_data, q, v, &ka);
    spatial_model.CalcTaskKinematics(spatial_model_data, qs, vs, &kb);
    // The planar base's (theta, x, y) are the free base's (w_z, v_x, v_y).
    Eigen::MatrixXd J_s_in_plane(2, 3);
    J_s_in_plane << kb.J_s.col(2), kb.J_s.col(3), kb.J_s.col(4);
    EXPECT_LT(RelativeError(J_s_in_plane, ka.J_s), 1e-10) << trial;
    EXPECT_LT(RelativeError(kb.J_m, ka.J_m), 1e-10) << trial;
    EXPECT_LT(RelativeError(kb.pose, ka.pose), 1e-12) << trial;
    EXPECT_LT(RelativeError(kb.bias, ka.bias), 1e-10) << trial;
  }
}

}  // namespace
}  // namespace iac

namespace iac {
namespace {

TEST(SimbodyModelSpatial, PaperUrdfBuildsTodaysSystem) {
  RobotSetup from_file{LoadUrdfFile(std::string(IAC_SOURCE_DIR) + "/robots/paper.urdf"), {}, {}};
  from_file.task.frame = "tool";
  const SimbodyModel urdf(from_file), parameters(PlanarSetup(RobotParameters::Paper()));
  DynamicsModelData urdf_data = urdf.MakeData();
  DynamicsModelData parameters_data = parameters.MakeData();
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> d(-2.0, 2.0);
  ReducedDynamics a = ReducedDynamics::Sized(3, 2), b = a;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = Eigen::VectorXd::NullaryExpr(5, [&] { return d(rng); });
    const Eigen::VectorXd v = Eigen::VectorXd::NullaryExpr(5, [&] { return d(rng); });
    urdf.CalcReducedDynamics(urdf_data, q, v, &a);
    parameters.CalcReducedDynamics(parameters_data, q, v, &b);
    for (const auto& [x, y] :
         {std::pair{&a.H_ss, &b.H_ss}, std::pair{&a.H_sm, &b.H_sm}, std::pair{&a.H_mm, &b.H_mm}}) {
      EXPECT_LT((*x - *y).norm(), 1e-12 * y->norm()) << trial;
    }
    EXPECT_LT((a.V_s - b.V_s).norm(), 1e-12 * std::max(1.0, b.V_s.norm())) << trial;
    EXPECT_LT((a.V_mq - b.V_mq).norm(), 1e-12 * std::max(1.0, b.V_mq.norm())) << trial;
  }
}

TEST(SimbodyModel, TwoThreadsQueryOneModelWithTwoDataObjectsAtOnce) {
  RobotSetup setup{LoadUrdfFile(RobotFile("ets7.urdf")), {}, {}};
  setup.task.kind = TaskKind::kPose;
  const SimbodyModel model(setup);
  std::mt19937 rng(11);
  std::vector<Eigen::VectorXd> qs(200), vs(200), expected(200);
  DynamicsModelData reference = model.MakeData();
  for (int i = 0; i < 200; ++i) {
    RandomRobotState(setup.robot, rng, &qs[i], &vs[i]);
    expected[i] = testing::AllModelQueries(model, reference, qs[i], vs[i]);
  }
  // Each thread walks every state with its own data, in its own order, both at once.
  std::vector<Eigen::VectorXd> forward(200), backward(200);
  std::thread one([&] {
    DynamicsModelData data = model.MakeData();
    for (int i = 0; i < 200; ++i) forward[i] = testing::AllModelQueries(model, data, qs[i], vs[i]);
  });
  std::thread two([&] {
    DynamicsModelData data = model.MakeData();
    for (int i = 199; i >= 0; --i)
      backward[i] = testing::AllModelQueries(model, data, qs[i], vs[i]);
  });
  one.join();
  two.join();
  for (int i = 0; i < 200; ++i) {
    EXPECT_EQ(forward[i], expected[i]) << i;
    EXPECT_EQ(backward[i], expected[i]) << i;
  }
}

TEST(SimbodyModel, DataOfAnotherModelIsRejected) {
  const SimbodyModel model(PlanarSetup(RobotParameters::Paper()));
  const SimbodyModel other(PlanarSetup(RobotParameters::Paper()));
  DynamicsModelData data = other.MakeData();
  ReducedDynamics d = ReducedDynamics::Sized(3, 2);
  EXPECT_THAT(
      [&] {
        model.CalcReducedDynamics(data, Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(5), &d);
      },
      ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(
          "SimbodyModel::CalcReducedDynamics: the data was made by another model")));
}

}  // namespace
}  // namespace iac
