#include "plant/free_floating_plant.h"

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/context.h"
#include "framework/diagram_builder.h"
#include "framework/primitives/time_function_source.h"
#include "framework/simulator.h"
#include "plant/end_effector_kinematics.h"
#include "plant/free_floating_model.h"
#include "tests/plant/closed_form_planar_robot.h"

namespace iac {
namespace {

using testing::ClosedFormPlanarRobot;
using testing::OddRobot;

double RelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

// W' = u . qd: the work done by the joint torques, integrated with the plant.
class WorkMeter : public LeafBlock {
 public:
  WorkMeter(std::string name, int n) : LeafBlock(std::move(name)) {
    u_ = &DeclareInput("u", n);
    qd_ = &DeclareInput("qd", n);
    work_ = &DeclareContinuousState("work", Eigen::VectorXd::Zero(1));
    DeclareOutput(
        "work", 1,
        [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) { y = work_->Get(c); },
        Feedthrough::None());
  }
  void CalcTimeDerivatives(const BlockContext& c, Eigen::Ref<Eigen::VectorXd> xdot) const override {
    work_->Derivative(xdot)[0] = u_->Eval(c).dot(qd_->Eval(c));
  }

 private:
  const InputPort* u_;
  const InputPort* qd_;
  const StateGroup* work_;
};

// Arbitrary, smooth, non-zero-mean joint torques, N m.
void Torques(double t, Eigen::Ref<Eigen::VectorXd> u) {
  for (int i = 0; i < u.size(); ++i) {
    u[i] = (20.0 - 7.0 * i) * std::sin((1.3 + 0.8 * i) * t + 0.4 * i) + 5.0 +
           8.0 * std::cos(2.9 * t) * (i % 2 ? -1.0 : 1.0);
  }
}

// Source -> plant, plus the work meter. Returns the built diagram.
struct Rig {
  std::unique_ptr<Diagram> diagram;
  FreeFloatingPlant* plant;
  WorkMeter* meter;
  TimeFunctionSource* torque;
};

Rig MakeRig(const RobotParameters& truth, std::optional<double> release) {
  DiagramBuilder builder("rig");
  const int n = truth.num_joints();
  Rig rig;
  rig.torque = &builder.Add<TimeFunctionSource>("torque", n, Torques);
  rig.plant = &builder.Add<FreeFloatingPlant>("plant", truth, release);
  rig.meter = &builder.Add<WorkMeter>("meter", n);
  builder.Connect(rig.torque->output("y"), rig.plant->input("u"));
  builder.Connect(rig.torque->output("y"), rig.meter->input("u"));
  builder.Connect(rig.plant->output("qd_m"), rig.meter->input("qd"));
  rig.diagram = builder.Build();
  return rig;
}

Eigen::VectorXd Vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(values.size());
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

TEST(FreeFloatingPlant, DefaultIsThePaperRobotAtRest) {
  const FreeFloatingPlant plant("plant", RobotParameters::Paper());
  auto context = plant.CreateDefaultContext();
  context->FixInput(0, Eigen::Vector2d::Zero());
  EXPECT_EQ(plant.num_joints(), 2);
  EXPECT_FALSE(plant.has_payload());
  EXPECT_EQ(plant.num_q(), 5);
  EXPECT_EQ(plant.num_u(), 5);
  const auto eval = [&](const char* port) { return context->Eval(plant.output(port)); };
  EXPECT_EQ(eval("q_m"), Vec({0.0, 2 * M_PI / 3}));
  EXPECT_EQ(eval("qd_m"), Eigen::Vector2d::Zero());
  EXPECT_EQ(eval("x_s"), Eigen::Vector3d::Zero());
  EXPECT_EQ(eval("xd_s"), Eigen::Vector3d::Zero());
  EXPECT_NEAR(eval("ee_position")[0], 1.5, 1e-14);
  EXPECT_NEAR(eval("ee_position")[1], std::sqrt(3.0), 1e-14);
  EXPECT_EQ(eval("ee_velocity"), Eigen::Vector2d::Zero());
  EXPECT_EQ(eval("momentum"), Eigen::Vector3d::Zero());
  EXPECT_EQ(eval("qdd_m"), Eigen::Vector2d::Zero());  // at rest, no torque
  EXPECT_EQ(eval("payload_position"), eval("ee_position"));
  EXPECT_EQ(context->discrete_state(), Eigen::VectorXd::Zero(1));
}

TEST(FreeFloatingPlant, OnlyAccelerationsAreDirectFeedthrough) {
  const FreeFloatingPlant plant("plant", RobotParameters::Paper());
  for (int i = 0; i < plant.num_outputs(); ++i) {
    const std::string& name = plant.output(i).name();
    const bool accel = name == "qdd_m" || name == "xdd_s" || name == "ee_acceleration";
    EXPECT_EQ(plant.HasDirectFeedthrough(0, i), accel) << name;
  }
  const std::vector<std::pair<std::string, int>> sizes = {{"q_m", 2},
                                                          {"qd_m", 2},
                                                          {"qdd_m", 2},
                                                          {"x_s", 3},
                                                          {"xd_s", 3},
                                                          {"xdd_s", 3},
                                                          {"ee_acceleration", 2},
                                                          {"ee_position", 2},
                                                          {"ee_velocity", 2},
                                                          {"momentum", 3},
                                                          {"H_m", 4},
                                                          {"V_m", 2},
                                                          {"x_true", 6},
                                                          {"kinetic_energy", 1},
                                                          {"payload_position", 2},
                                                          {"payload_velocity", 2}};
  for (const auto& [name, size] : sizes) EXPECT_EQ(plant.output(name).size(), size) << name;
  EXPECT_EQ(plant.input("u").size(), 2);
}

// qdd_m from Simbody's forward dynamics = H_m^-1 (u - V_m) of the closed-form Lagrangian, and
// the base's reaction xdd_s = -H_ss^-1 (H_sm qdd_m + V_s) (no force on the base).
class PlantAccelerations : public ::testing::TestWithParam<double> {};

TEST_P(PlantAccelerations, MatchClosedFormReducedDynamics) {
  const RobotParameters truth = OddRobot(2, GetParam());
  const FreeFloatingPlant plant("plant", truth);
  const ClosedFormPlanarRobot reference(truth, true);
  auto context = plant.CreateDefaultContext();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int trial = 0; trial < 6; ++trial) {
    Eigen::VectorXd q(5), v(5);
    for (int i = 0; i < 5; ++i) {
      q[i] = 3.0 * d(rng);
      v[i] = d(rng);
    }
    const Eigen::Vector2d u(80.0 * d(rng), 50.0 * d(rng));
    context->mutable_continuous_state() = plant.MakeContinuousState(q, v);
    context->FixInput(0, u);
    Eigen::MatrixXd H_m;
    Eigen::VectorXd V_m;
    reference.Reduced(q, v, &H_m, &V_m);
    const Eigen::VectorXd qdd = H_m.ldlt().solve(u - V_m);
    EXPECT_LT(RelativeError(context->Eval(plant.output("qdd_m")), qdd), 1e-9) << trial;
    const Eigen::MatrixXd H = reference.H(q);
    const Eigen::VectorXd V = reference.V(q, v);
    const Eigen::Vector3d xdd_s =
        -H.topLeftCorner(3, 3).ldlt().solve(H.topRightCorner(3, 2) * qdd + V.head(3));
    EXPECT_LT(RelativeError(context->Eval(plant.output("xdd_s")), xdd_s), 1e-9) << trial;
    // The tip's acceleration, eq. (48): J_s xdd_s + J_m qdd_m + bias.
    const FreeFloatingModel model(truth);
    EndEffectorKinematics kin = EndEffectorKinematics::Sized(2);
    model.CalcEndEffector(q, v, &kin);
    const Eigen::Vector2d ee_acceleration = kin.J_s * xdd_s + kin.J_m * qdd + kin.bias;
    EXPECT_LT(RelativeError(context->Eval(plant.output("ee_acceleration")), ee_acceleration), 1e-9)
        << trial;
    // Diagnostics: the true H_m, V_m and x of eq. (13).
    EXPECT_LT(RelativeError(context->EvalMatrix(plant.output("H_m")), H_m), 1e-9);
    EXPECT_LT(RelativeError(context->Eval(plant.output("V_m")), V_m), 1e-9);
    Eigen::MatrixXd M;
    Eigen::VectorXd b;
    FreeFloatingModel::UnpackGeneralizedParameters(context->Eval(plant.output("x_true")), &M, &b);
    EXPECT_LT(RelativeError(M * u + b, qdd), 1e-9);  // eq. (7)
    // The state derivative is [qdot; udot] with qdot = u for every mobilizer.
    Eigen::VectorXd xdot(context->continuous_state().size());
    context->CalcTimeDerivatives(xdot);
    const int nq = plant.num_q();
    EXPECT_EQ(xdot.head(5), v);
    EXPECT_EQ(xdot.segment(nq, 3), context->Eval(plant.output("xdd_s")));
    EXPECT_EQ(xdot.segment(nq + 3, 2), context->Eval(plant.output("qdd_m")));
    if (plant.has_payload()) {  // held: the payload's relative coordinates stay at zero
      EXPECT_EQ(xdot.segment(5, 3), Eigen::Vector3d::Zero());
      EXPECT_EQ(xdot.tail(3), Eigen::Vector3d::Zero());
      EXPECT_LT((context->Eval(plant.output("payload_position")) -
                 context->Eval(plant.output("ee_position")))
                    .norm(),
                1e-14);
    }
    // Momentum and energy outputs against the closed form.
    EXPECT_LT(RelativeError(context->Eval(plant.output("momentum")), reference.Momentum(q, v)),
              1e-12);
    EXPECT_NEAR(context->Eval(plant.output("kinetic_energy"))[0], reference.KineticEnergy(q, v),
                1e-12 * reference.KineticEnergy(q, v));
  }
}

INSTANTIATE_TEST_SUITE_P(Payloads, PlantAccelerations, ::testing::Values(0.0, 200.0, 505.0));

// Momentum and energy over 10 s of arbitrary torques, RK4 at 1e-3 s.
struct RunSummary {
  double max_linear_drift = 0, max_angular_drift = 0, max_energy_error = 0;
};

RunSummary Simulate(const RobotParameters& truth, std::optional<double> release, double t_end,
                    const std::function<void(const Rig&, const Context&)>& per_step = nullptr) {
  Rig rig = MakeRig(truth, release);
  auto context = rig.diagram->CreateDefaultContext();
  // Start moving, so that the momentum is not zero.
  Eigen::VectorXd q(5), v(5);
  q << 0.1, 0.3, -0.2, 0.0, 2 * M_PI / 3;
  v << 0.05, 0.02, -0.03, 0.2, -0.3;
  context->mutable_continuous_state(*rig.plant) = rig.plant->MakeContinuousState(q, v);
  Simulator simulator(*rig.diagram, std::move(context), SimulatorConfig{});
  const Eigen::Vector3d h0 = simulator.context().Eval(rig.plant->output("momentum"));
  const double ke0 = simulator.context().Eval(rig.plant->output("kinetic_energy"))[0];
  RunSummary run;
  simulator.set_monitor([&](const Context& c) {
    const Eigen::Vector3d h = c.Eval(rig.plant->output("momentum"));
    run.max_linear_drift =
        std::max(run.max_linear_drift, (h.head<2>() - h0.head<2>()).norm() / h0.head<2>().norm());
    run.max_angular_drift =
        std::max(run.max_angular_drift, std::abs(h[2] - h0[2]) / std::abs(h0[2]));
    const double ke = c.Eval(rig.plant->output("kinetic_energy"))[0];
    const double work = c.Eval(rig.meter->output("work"))[0];
    run.max_energy_error =
        std::max(run.max_energy_error, std::abs(ke - ke0 - work) / std::max(ke0, std::abs(work)));
    if (per_step) per_step(rig, c);
    return MonitorVerdict{};
  });
  const SimulationResult result = simulator.AdvanceTo(t_end);
  EXPECT_TRUE(result.reached_end()) << result.message;
  EXPECT_NEAR(simulator.context().time(), t_end, 1e-12);
  return run;
}

TEST(FreeFloatingPlant, MomentumIsConservedAndTorqueWorkEqualsKineticEnergy) {
  const RunSummary run = Simulate(RobotParameters::Paper(), std::nullopt, 10.0);
  EXPECT_LE(run.max_linear_drift, 1e-9);
  EXPECT_LE(run.max_angular_drift, 1e-9);
  EXPECT_LE(run.max_energy_error, 1e-9);
  std::printf("no payload: momentum drift linear %.3g angular %.3g, energy error %.3g\n",
              run.max_linear_drift, run.max_angular_drift, run.max_energy_error);
}

TEST(FreeFloatingPlant, MomentumIsConservedAcrossAPayloadRelease) {
  RobotParameters truth = RobotParameters::Paper();
  truth.payload_mass = 505.0;  // the paper's second experiment, released at 0.5 s
  const double t_release = 0.5;
  bool saw_release = false;
  const RunSummary run = Simulate(truth, t_release, 10.0, [&](const Rig& rig, const Context& c) {
    const bool released = c.discrete_state(*rig.plant)[0] > 0.5;
    EXPECT_EQ(released, c.time() >= t_release - 1e-12) << "t = " << c.time();
    saw_release = saw_release || released;
  });
  EXPECT_TRUE(saw_release);
  EXPECT_LE(run.max_linear_drift, 1e-9);
  EXPECT_LE(run.max_angular_drift, 1e-9);
  // Releasing a held mass does no work: the energy balance holds across the release.
  EXPECT_LE(run.max_energy_error, 1e-9);
  std::printf("release: momentum drift linear %.3g angular %.3g, energy error %.3g\n",
              run.max_linear_drift, run.max_angular_drift, run.max_energy_error);
}

TEST(FreeFloatingPlant, AfterReleaseThePayloadFliesStraightAndTheRobotIsUnloaded) {
  RobotParameters truth = OddRobot(2, 150.0);
  const double t_release = 0.73;
  Eigen::Vector2d p_release, v_release;
  double max_line_error = 0, max_velocity_error = 0, max_tip_gap = 0, max_separation = 0;
  bool have_release = false;
  FreeFloatingModel unloaded([&] {
    RobotParameters p = truth;
    p.payload_mass = 0;
    return p;
  }());
  RobotParameters unloaded_parameters = truth;
  unloaded_parameters.payload_mass = 0.0;
  const ClosedFormPlanarRobot unloaded_reference(unloaded_parameters, false);
  const ClosedFormPlanarRobot loaded_reference(truth, true);
  int checked_after = 0, checked_before = 0;
  Simulate(truth, t_release, 3.0, [&](const Rig& rig, const Context& c) {
    const FreeFloatingPlant& plant = *rig.plant;
    const Eigen::Vector2d p = c.Eval(plant.output("payload_position"));
    const Eigen::Vector2d pv = c.Eval(plant.output("payload_velocity"));
    const Eigen::Vector2d tip = c.Eval(plant.output("ee_position"));
    Eigen::VectorXd q, v;
    plant.ReadRobotState(c.continuous_state(plant), &q, &v);
    const Eigen::VectorXd u = c.Eval(rig.torque->output("y"));
    const Eigen::VectorXd qdd = c.Eval(plant.output("qdd_m"));
    Eigen::MatrixXd H_m;
    Eigen::VectorXd V_m;
    if (c.time() < t_release) {
      max_tip_gap = std::max(max_tip_gap, (p - tip).norm());
      if (++checked_before % 97 == 0) {
        loaded_reference.Reduced(q, v, &H_m, &V_m);
        EXPECT_LT(RelativeError(qdd, H_m.ldlt().solve(u - V_m)), 1e-9) << c.time();
      }
      return;
    }
    if (!have_release) {
      p_release = p;
      v_release = pv;
      have_release = true;
      EXPECT_NEAR(c.time(), t_release, 1e-12);
    }
    const double dt = c.time() - t_release;
    max_line_error = std::max(max_line_error, (p - p_release - v_release * dt).norm());
    max_velocity_error = std::max(max_velocity_error, (pv - v_release).norm());
    max_separation = std::max(max_separation, (p - tip).norm());
    if (++checked_after % 97 == 0) {
      // The robot's motion obeys the payload-free model: Simbody's qdd_m of the whole
      // system (payload free) against the closed form of the robot alone.
      unloaded_reference.Reduced(q, v, &H_m, &V_m);
      EXPECT_LT(RelativeError(qdd, H_m.ldlt().solve(u - V_m)), 1e-9) << c.time();
      ReducedDynamics d = ReducedDynamics::Sized(2);
      unloaded.CalcReducedDynamics(q, v, &d);
      EXPECT_LT(RelativeError(c.EvalMatrix(plant.output("H_m")), d.H_m), 1e-12);
      EXPECT_LT(RelativeError(c.Eval(plant.output("V_m")), d.V_m), 1e-12);
    }
  });
  ASSERT_TRUE(have_release);
  EXPECT_GT(checked_after, 1000);
  EXPECT_LT(max_tip_gap, 1e-12);        // held rigidly at the tip before the release
  EXPECT_GT(max_separation, 0.05);      // then the arm moves away from it
  EXPECT_LT(max_line_error, 1e-9);      // m, straight line
  EXPECT_LT(max_velocity_error, 1e-9);  // m/s, constant velocity
  EXPECT_GT(v_release.norm(), 0.01);
}

TEST(FreeFloatingPlant, ContextsAreIndependent) {
  RobotParameters truth = RobotParameters::Paper();
  truth.payload_mass = 100;
  const FreeFloatingPlant plant("plant", truth, 1.0);
  auto a = plant.CreateDefaultContext();
  auto b = plant.CreateDefaultContext();
  a->FixInput(0, Eigen::Vector2d(10, -4));
  b->FixInput(0, Eigen::Vector2d(10, -4));
  b->mutable_discrete_state()[0] = 1.0;  // b: released
  Eigen::VectorXd q = Vec({0, 0, 0, 0.3, 1.2}), v = Vec({0.1, 0, 0, 0.4, -0.2});
  a->mutable_continuous_state() = plant.MakeContinuousState(q, v);
  b->mutable_continuous_state() = plant.MakeContinuousState(q, v);
  const Eigen::VectorXd qdd_a = a->Eval(plant.output("qdd_m"));
  const Eigen::VectorXd qdd_b = b->Eval(plant.output("qdd_m"));
  EXPECT_GT((qdd_a - qdd_b).norm(), 1e-3);  // the held payload loads the arm
  // Re-evaluating after the other context changed gives the same numbers.
  a->SetTime(0.25);
  EXPECT_EQ(a->Eval(plant.output("qdd_m")), qdd_a);
  // And locking again (b back to held) restores the loaded dynamics.
  b->mutable_discrete_state()[0] = 0.0;
  EXPECT_LT(RelativeError(b->Eval(plant.output("qdd_m")), qdd_a), 1e-14);
}

TEST(FreeFloatingPlant, RejectsBadConstruction) {
  RobotParameters bad = RobotParameters::Paper();
  bad.links[1].mass = -3;
  EXPECT_THAT([&] { FreeFloatingPlant plant("plant", bad); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::StrEq("RobotParameters: links[1].mass must be > 0, got -3")));
  EXPECT_THAT([&] { FreeFloatingPlant plant("plant", RobotParameters::Paper(), -0.5); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::StrEq(
                  "FreeFloatingPlant 'plant': release_time must be finite and >= 0 s, got -0.5")));
  const FreeFloatingPlant plant("plant", RobotParameters::Paper());
  EXPECT_THAT([&] { plant.MakeContinuousState(Eigen::VectorXd(4), Eigen::VectorXd(5)); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(
                  "MakeContinuousState needs q and v of size 3 + num_joints() = 5, got 4 and 5")));
}

}  // namespace
}  // namespace iac
