#include "plant/simbody/simbody_plant.h"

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
#include "plant/model/planar_setup.h"
#include "plant/model/task_kinematics.h"
#include "plant/simbody/simbody_model.h"
#include "plant/urdf/urdf_loader.h"
#include "tests/plant/arbitrary_torques.h"
#include "tests/plant/closed_form_planar_robot.h"
#include "tests/relative_error.h"

namespace iac {
namespace {

using testing::ClosedFormPlanarRobot;
using testing::OddRobot;

using testing::RelativeError;

/// Today's planar robot of `parameters` as a plant, started at its initial joint angles.
std::unique_ptr<SimbodyPlant> PlanarPlant(const RobotParameters& parameters,
                                          std::optional<double> release = std::nullopt) {
  return std::make_unique<SimbodyPlant>("plant", PlanarSetup(parameters, release),
                                        PlanarInitialQ(parameters));
}

/// The discrete flag "held_<payload>" of a plant, as its typed handle.
const DiscreteValue<bool>& HeldFlag(const SimbodyPlant& plant, const std::string& payload) {
  return static_cast<const DiscreteValue<bool>&>(plant.state_group("held_" + payload));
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

using testing::ArbitraryTorques;

// Source -> plant, plus the work meter. Returns the built diagram.
struct Rig {
  std::unique_ptr<Diagram> diagram;
  SimbodyPlant* plant;
  WorkMeter* meter;
  TimeFunctionSource* torque;
};

/// `torque_scale` scales ArbitraryTorques() (the paper's 2 m links take tens of N m; ETS-VII's
/// wrist, 0.03 kg m^2 about its axis once the payload is gone, spins up to tens of rad/s within a
/// second under them: 0.002 keeps its rates below 1 rad/s, where RK4 at 1 ms is accurate).
Rig MakeRig(const RobotSetup& setup, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
            double torque_scale = 1.0) {
  DiagramBuilder builder("rig");
  const int n = setup.robot.num_joints();
  Rig rig;
  rig.torque = &builder.Add<TimeFunctionSource>(
      "torque", n, [torque_scale](double t, Eigen::Ref<Eigen::VectorXd> u) {
        ArbitraryTorques(t, u);
        u *= torque_scale;
      });
  rig.plant = &builder.Add<SimbodyPlant>("plant", setup, q0, v0);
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

TEST(SimbodyPlant, DefaultIsThePaperRobotAtRest) {
  const auto plant_pointer = PlanarPlant(RobotParameters::Paper());
  const SimbodyPlant& plant = *plant_pointer;
  auto context = plant.CreateDefaultContext();
  context->FixInput(0, Eigen::Vector2d::Zero());
  EXPECT_EQ(plant.num_joints(), 2);
  EXPECT_EQ(plant.num_payloads(), 0);
  EXPECT_EQ(plant.num_q(), 5);
  EXPECT_EQ(plant.num_v(), 5);
  const auto eval = [&](const char* port) { return context->Eval(plant.output(port)); };
  EXPECT_EQ(eval("q_m"), Vec({0.0, 2 * M_PI / 3}));
  EXPECT_EQ(eval("qd_m"), Vec({0, 0}));
  EXPECT_EQ(eval("x_s"), Vec({0, 0, 0}));
  EXPECT_EQ(eval("xd_s"), Vec({0, 0, 0}));
  EXPECT_NEAR(eval("ee_pose")[0], 1.5, 1e-14);
  EXPECT_NEAR(eval("ee_pose")[1], std::sqrt(3.0), 1e-14);
  EXPECT_EQ(eval("ee_velocity"), Vec({0, 0}));
  EXPECT_EQ(eval("momentum"), Vec({0, 0, 0}));
  EXPECT_EQ(eval("qdd_m"), Vec({0, 0}));  // at rest, no torque
  EXPECT_EQ(context->discrete_state().size(), 0);
}

TEST(SimbodyPlant, OnlyAccelerationsAreDirectFeedthrough) {
  RobotParameters parameters = RobotParameters::Paper();
  parameters.payload_mass = 10.0;
  const auto plant_pointer = PlanarPlant(parameters);
  const SimbodyPlant& plant = *plant_pointer;
  for (int i = 0; i < plant.num_outputs(); ++i) {
    const std::string& name = plant.output(i).name();
    const bool accel = name == "qdd_m" || name == "xdd_s" || name == "ee_acceleration";
    EXPECT_EQ(plant.HasDirectFeedthrough(0, i), accel) << name;
  }
  const std::vector<std::pair<std::string, int>> sizes = {{"q", 5},
                                                          {"v", 5},
                                                          {"q_m", 2},
                                                          {"qd_m", 2},
                                                          {"qdd_m", 2},
                                                          {"x_s", 3},
                                                          {"xd_s", 3},
                                                          {"xdd_s", 3},
                                                          {"ee_pose", 2},
                                                          {"ee_velocity", 2},
                                                          {"ee_acceleration", 2},
                                                          {"momentum", 3},
                                                          {"H", 25},
                                                          {"V", 5},
                                                          {"J", 10},
                                                          {"J_bias", 2},
                                                          {"H_m", 4},
                                                          {"V_m", 2},
                                                          {"x_true", 6},
                                                          {"kinetic_energy", 1},
                                                          {"payload_poses", 7},
                                                          {"payload_velocities", 6}};
  for (const auto& [name, size] : sizes) EXPECT_EQ(plant.output(name).size(), size) << name;
  EXPECT_EQ(plant.input("u").size(), 2);
}

// qdd_m from Simbody's forward dynamics = H_m^-1 (u - V_m) of the closed-form Lagrangian, and
// the base's reaction xdd_s = -H_ss^-1 (H_sm qdd_m + V_s) (no force on the base).
class PlantAccelerations : public ::testing::TestWithParam<double> {};

TEST_P(PlantAccelerations, MatchClosedFormReducedDynamics) {
  const RobotParameters truth = OddRobot(2, GetParam());
  const auto plant_pointer = PlanarPlant(truth);
  const SimbodyPlant& plant = *plant_pointer;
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
    const SimbodyModel model(PlanarSetup(truth));
    DynamicsModelData model_data = model.MakeData();
    TaskKinematics kin = TaskKinematics::Sized(TaskKind::kPlanarPosition, 3, 2);
    model.CalcTaskKinematics(model_data, q, v, &kin);
    const Eigen::Vector2d ee_acceleration = kin.J_s * xdd_s + kin.J_m * qdd + kin.bias;
    EXPECT_LT(RelativeError(context->EvalMatrix(plant.output("J")),
                            (Eigen::MatrixXd(2, 5) << kin.J_s, kin.J_m).finished()),
              1e-14);
    EXPECT_LT(RelativeError(context->Eval(plant.output("J_bias")), kin.bias), 1e-14);
    EXPECT_LT(RelativeError(context->EvalMatrix(plant.output("H")), H), 1e-12);
    EXPECT_LT(RelativeError(context->Eval(plant.output("ee_acceleration")), ee_acceleration), 1e-9)
        << trial;
    // Diagnostics: the true H_m, V_m and x of eq. (13).
    EXPECT_LT(RelativeError(context->EvalMatrix(plant.output("H_m")), H_m), 1e-9);
    EXPECT_LT(RelativeError(context->Eval(plant.output("V_m")), V_m), 1e-9);
    Eigen::MatrixXd M;
    Eigen::VectorXd b;
    SimbodyModel::UnpackGeneralizedParameters(context->Eval(plant.output("x_true")), &M, &b);
    EXPECT_LT(RelativeError(M * u + b, qdd), 1e-9);  // eq. (7)
    // The state derivative is [qdot; udot] with qdot = u for every mobilizer.
    Eigen::VectorXd xdot(context->continuous_state().size());
    context->CalcTimeDerivatives(xdot);
    const int nq = plant.num_state_q();
    EXPECT_EQ(xdot.head(5), v);
    EXPECT_EQ(xdot.segment(nq, 3), context->Eval(plant.output("xdd_s")));
    EXPECT_EQ(xdot.segment(nq + 3, 2), context->Eval(plant.output("qdd_m")));
    if (plant.num_payloads() > 0) {  // held: the payload's relative coordinates stay at zero
      EXPECT_EQ(xdot.segment(5, 3), Eigen::Vector3d::Zero());
      EXPECT_EQ(xdot.tail(3), Eigen::Vector3d::Zero());
      EXPECT_LT((context->Eval(plant.output("payload_poses")).segment<2>(4) -
                 context->Eval(plant.output("ee_pose")))
                    .norm(),
                1e-14);
    }
    // Momentum (L_z about the centre of mass c, p_x, p_y) and energy against the closed
    // form (whose L_z is about the origin: L_c = L_o - (c x p)).
    const Eigen::Vector3d h = reference.Momentum(q, v);
    const SystemMomentum model_momentum = model.CalcMomentum(model_data, q, v);
    const Eigen::Vector3d p(h.x(), h.y(), 0.0);
    const Eigen::Vector3d expected(h.z() - model_momentum.center_of_mass.cross(p).z(), h.x(),
                                   h.y());
    EXPECT_LT(RelativeError(context->Eval(plant.output("momentum")), expected), 1e-12);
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
  // Start moving, so that the momentum is not zero.
  Eigen::VectorXd q(5), v(5);
  q << 0.1, 0.3, -0.2, 0.0, 2 * M_PI / 3;
  v << 0.05, 0.02, -0.03, 0.2, -0.3;
  Rig rig = MakeRig(PlanarSetup(truth, release), q, v);
  Simulator simulator(*rig.diagram, nullptr, SimulatorConfig{});
  const Eigen::Vector3d h0 = simulator.context().Eval(rig.plant->output("momentum"));
  const double ke0 = simulator.context().Eval(rig.plant->output("kinetic_energy"))[0];
  RunSummary run;
  simulator.set_monitor([&](const Context& c) {
    const Eigen::Vector3d h = c.Eval(rig.plant->output("momentum"));  // L_z, p_x, p_y
    run.max_linear_drift =
        std::max(run.max_linear_drift, (h.tail<2>() - h0.tail<2>()).norm() / h0.tail<2>().norm());
    run.max_angular_drift =
        std::max(run.max_angular_drift, std::abs(h[0] - h0[0]) / std::abs(h0[0]));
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

TEST(SimbodyPlant, MomentumIsConservedAndTorqueWorkEqualsKineticEnergy) {
  const RunSummary run = Simulate(RobotParameters::Paper(), std::nullopt, 10.0);
  EXPECT_LE(run.max_linear_drift, 1e-9);
  EXPECT_LE(run.max_angular_drift, 1e-9);
  EXPECT_LE(run.max_energy_error, 1e-9);
  std::printf("no payload: momentum drift linear %.3g angular %.3g, energy error %.3g\n",
              run.max_linear_drift, run.max_angular_drift, run.max_energy_error);
}

TEST(SimbodyPlant, MomentumIsConservedAcrossAPayloadRelease) {
  RobotParameters truth = RobotParameters::Paper();
  truth.payload_mass = 505.0;  // the paper's second experiment, released at 0.5 s
  const double t_release = 0.5;
  bool saw_release = false;
  const RunSummary run = Simulate(truth, t_release, 10.0, [&](const Rig& rig, const Context& c) {
    const bool released = !HeldFlag(*rig.plant, "payload").Get(c.block_context(*rig.plant));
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

TEST(SimbodyPlant, AfterReleaseThePayloadFliesStraightAndTheRobotIsUnloaded) {
  RobotParameters truth = OddRobot(2, 150.0);
  const double t_release = 0.73;
  Eigen::Vector2d p_release, v_release;
  double max_line_error = 0, max_velocity_error = 0, max_tip_gap = 0, max_separation = 0;
  bool have_release = false;
  SimbodyModel unloaded([&] {
    RobotParameters p = truth;
    p.payload_mass = 0;
    return PlanarSetup(p);
  }());
  DynamicsModelData unloaded_data = unloaded.MakeData();
  RobotParameters unloaded_parameters = truth;
  unloaded_parameters.payload_mass = 0.0;
  const ClosedFormPlanarRobot unloaded_reference(unloaded_parameters, false);
  const ClosedFormPlanarRobot loaded_reference(truth, true);
  int checked_after = 0, checked_before = 0;
  Simulate(truth, t_release, 3.0, [&](const Rig& rig, const Context& c) {
    const SimbodyPlant& plant = *rig.plant;
    const Eigen::Vector2d p = c.Eval(plant.output("payload_poses")).segment<2>(4);
    const Eigen::Vector2d pv = c.Eval(plant.output("payload_velocities")).segment<2>(3);
    const Eigen::Vector2d tip = c.Eval(plant.output("ee_pose"));
    const Eigen::VectorXd q = c.Eval(plant.output("q")), v = c.Eval(plant.output("v"));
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
      ReducedDynamics d = ReducedDynamics::Sized(3, 2);
      unloaded.CalcReducedDynamics(unloaded_data, q, v, &d);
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

TEST(SimbodyPlant, ContextsAreIndependent) {
  RobotParameters truth = RobotParameters::Paper();
  truth.payload_mass = 100;
  const auto plant_pointer = PlanarPlant(truth, 1.0);
  const SimbodyPlant& plant = *plant_pointer;
  auto a = plant.CreateDefaultContext();
  auto b = plant.CreateDefaultContext();
  a->FixInput(0, Eigen::Vector2d(10, -4));
  b->FixInput(0, Eigen::Vector2d(10, -4));
  HeldFlag(plant, "payload").Set(*b, false);  // b: released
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
  HeldFlag(plant, "payload").Set(*b, true);
  EXPECT_LT(RelativeError(b->Eval(plant.output("qdd_m")), qdd_a), 1e-14);
}

TEST(SimbodyPlant, RejectsBadConstruction) {
  const RobotSetup setup = PlanarSetup(RobotParameters::Paper());
  EXPECT_THAT([&] { SimbodyPlant plant("plant", setup, Eigen::VectorXd::Zero(4)); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::StrEq("SimbodyPlant 'plant': the initial q must be finite of "
                                   "size 5, got 4 entries")));
  RobotSetup bad_payload = setup;
  bad_payload.payloads.push_back(Payload::PointMass("rock", "tool", -3.0));
  EXPECT_THAT([&] { SimbodyPlant plant("plant", bad_payload); },
              ::testing::ThrowsMessage<RobotModelError>(
                  ::testing::StrEq("payload 'rock': mass must be > 0, got -3")));
  RobotSetup bad_frame = setup;
  bad_frame.payloads.push_back(Payload::PointMass("rock", "nowhere", 3.0));
  EXPECT_THAT([&] { SimbodyPlant plant("plant", bad_frame); },
              ::testing::ThrowsMessage<RobotModelError>(::testing::HasSubstr("nowhere")));
  const SimbodyPlant plant("plant", setup);
  EXPECT_THAT([&] { plant.MakeContinuousState(Eigen::VectorXd(4), Eigen::VectorXd(5)); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(
                  "MakeContinuousState needs q and v of sizes 5 and 5, got 4 and 5")));
}

// ---- Spatial robots: ETS-VII with a free base, payloads grasped and released. ----

RobotSetup Ets7WithPayloads() {
  RobotSetup setup{LoadUrdfFile(std::string(IAC_SOURCE_DIR) + "/robots/ets7.urdf"), {}, {}};
  setup.task.kind = TaskKind::kPose;
  // The target satellite: a 1 m cube of 410 kg held 0.5 m beyond the tool point, released.
  Payload target;
  target.name = "target";
  target.frame = "tool";
  target.pose.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  target.mass_properties.mass = 410.0;
  target.mass_properties.inertia = Eigen::Matrix3d::Identity() * 410.0 * 2.0 / 12.0;
  target.release_time = 1.5;
  // A 40 kg box floating by the tool, grasped at 3 s (it drifts until then) and released at 6 s.
  Payload box;
  box.name = "box";
  box.frame = "link6";
  box.pose.translation() = Eigen::Vector3d(0.2, 0.1, 0.3);
  box.pose.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  box.mass_properties.mass = 40.0;
  box.mass_properties.center_of_mass = Eigen::Vector3d(0.05, -0.02, 0.01);
  box.mass_properties.inertia = Eigen::Vector3d(1.2, 0.9, 0.7).asDiagonal();
  box.grasp_time = 3.0;
  box.release_time = 6.0;
  setup.payloads = {target, box};
  return setup;
}

TEST(SimbodyPlantSpatial, MomentumIsConservedThroughGraspsAndReleases) {
  const RobotSetup setup = Ets7WithPayloads();
  Eigen::VectorXd q0 = setup.robot.DefaultQ(), v0 = Eigen::VectorXd::Zero(setup.robot.num_v());
  q0.tail(6) << 0.1, -0.4, 0.6, 0.2, -0.3, 0.5;
  v0 << 0.01, -0.02, 0.015, 0.02, 0.01, -0.01, 0.05, -0.04, 0.03, 0.06, -0.05, 0.04;
  Rig rig = MakeRig(setup, q0, v0, 0.002);
  Simulator simulator(*rig.diagram);
  const SimbodyPlant& plant = *rig.plant;
  const Eigen::VectorXd h0 = simulator.context().Eval(plant.output("momentum"));
  ASSERT_EQ(h0.size(), 6);
  double ke_reference = simulator.context().Eval(plant.output("kinetic_energy"))[0];
  double work_reference = 0.0, max_drift = 0.0, max_energy_error = 0.0, ke_before_grasp = 0.0;
  double grasp_loss = -1.0;
  simulator.set_monitor([&](const Context& c) {
    const Eigen::VectorXd h = c.Eval(plant.output("momentum"));
    max_drift = std::max(max_drift, (h - h0).norm() / h0.norm());
    const double ke = c.Eval(plant.output("kinetic_energy"))[0];
    const double work = c.Eval(rig.meter->output("work"))[0];
    if (c.time() < 3.0) ke_before_grasp = ke;
    if (c.time() == 3.0 && grasp_loss < 0.0) {
      // The capture is inelastic: kinetic energy is lost at once, never gained.
      grasp_loss = ke_before_grasp - ke;
      ke_reference = ke;
      work_reference = work;
    }
    max_energy_error =
        std::max(max_energy_error, std::abs(ke - ke_reference - (work - work_reference)) /
                                       std::max(ke_reference, 1.0));
    return MonitorVerdict{};
  });
  const SimulationResult result = simulator.AdvanceTo(10.0);
  ASSERT_TRUE(result.reached_end()) << result.message;
  EXPECT_LE(max_drift, 1e-9);
  EXPECT_LE(max_energy_error, 1e-9);
  EXPECT_GT(grasp_loss, 0.0);
  const BlockContext& c = simulator.context().block_context(plant);
  EXPECT_FALSE(HeldFlag(plant, "target").Get(c));
  EXPECT_FALSE(HeldFlag(plant, "box").Get(c));
  std::printf("ETS-VII: momentum drift %.3g, energy error %.3g, grasp loss %.3g J\n", max_drift,
              max_energy_error, grasp_loss);
}

TEST(SimbodyPlantSpatial, AGraspedPayloadMovesWithItsFrameAtItsCapturePose) {
  const RobotSetup setup = Ets7WithPayloads();
  Eigen::VectorXd q0 = setup.robot.DefaultQ();
  q0.tail(6) << 0.1, -0.4, 0.6, 0.2, -0.3, 0.5;
  Rig rig = MakeRig(setup, q0, Eigen::VectorXd(), 0.002);
  Simulator simulator(*rig.diagram);
  const SimbodyPlant& plant = *rig.plant;
  // Pose of the box in link 6 (from the plant's poses and the model's kinematics).
  const auto box_in_link6 = [&](const Context& c) {
    const Eigen::VectorXd poses = c.Eval(plant.output("payload_poses"));
    Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
    X_WP.linear() = QuaternionFromWxyz(poses.segment<4>(7)).toRotationMatrix();
    X_WP.translation() = poses.segment<3>(11);
    const Eigen::Isometry3d X_WL = setup.robot.FramePose("link6", c.Eval(plant.output("q")));
    return Eigen::Isometry3d(X_WL.inverse() * X_WP);
  };
  ASSERT_TRUE(simulator.AdvanceTo(3.0).reached_end());
  const Eigen::Isometry3d at_grasp = box_in_link6(simulator.context());
  // Before the grasp it drifted away from its hold pose.
  EXPECT_GT((at_grasp.translation() - setup.payloads[1].pose.translation()).norm(), 1e-3);
  ASSERT_TRUE(simulator.AdvanceTo(5.5).reached_end());
  const Eigen::Isometry3d later = box_in_link6(simulator.context());
  EXPECT_LT((later.matrix() - at_grasp.matrix()).norm(), 1e-9);
}

TEST(SimbodyPlantSpatial, AGraspLeavesThePayloadsAlreadyHeldRigid) {
  RobotSetup setup = Ets7WithPayloads();
  setup.payloads[0].release_time.reset();  // the target is held through the box's grasp
  Eigen::VectorXd q0 = setup.robot.DefaultQ(), v0 = Eigen::VectorXd::Zero(12);
  q0.tail(6) << 0.1, -0.4, 0.6, 0.2, -0.3, 0.5;
  v0.tail(6) << 0.05, -0.04, 0.03, 0.06, -0.05, 0.04;
  Rig rig = MakeRig(setup, q0, v0, 0.002);
  Simulator simulator(*rig.diagram);
  const SimbodyPlant& plant = *rig.plant;
  const Eigen::VectorXd h0 = simulator.context().Eval(plant.output("momentum"));
  ASSERT_TRUE(simulator.AdvanceTo(3.0).reached_end());  // just after the grasp
  const Context& c = simulator.context();
  ASSERT_TRUE(HeldFlag(plant, "box").Get(c.block_context(plant)));
  // The u of both payloads' mobilizers (relative to their frames) are zero, exactly.
  const auto x = c.continuous_state(plant);
  EXPECT_EQ(x.segment(plant.num_state_q() + plant.num_v(), 12), Eigen::VectorXd::Zero(12));
  EXPECT_LE((c.Eval(plant.output("momentum")) - h0).norm(), 1e-9 * h0.norm());
}

TEST(SimbodyPlantSpatial, TheTrueModelLeavesAFreePayloadOut) {
  RobotSetup setup = Ets7WithPayloads();
  Eigen::VectorXd q = setup.robot.DefaultQ(), v = Eigen::VectorXd::Zero(setup.robot.num_v());
  q.tail(6) << 0.3, -0.2, 0.4, 0.1, 0.5, -0.6;
  v.tail(6) << 0.1, -0.1, 0.2, 0.05, -0.05, 0.1;
  const SimbodyPlant plant("plant", setup, q, v);
  auto context = plant.CreateDefaultContext();
  context->FixInput(0, Eigen::VectorXd::Zero(6));
  HeldFlag(plant, "target").Set(*context, false);  // free: not part of the robot
  HeldFlag(plant, "box").Set(*context, true);      // held at its hold pose
  RobotSetup holding_box = setup;
  holding_box.payloads = {setup.payloads[1]};
  const SimbodyModel model(holding_box);
  DynamicsModelData model_data = model.MakeData();
  ReducedDynamics d = ReducedDynamics::Sized(6, 6);
  model.CalcReducedDynamics(model_data, q, v, &d);
  EXPECT_LT(RelativeError(context->EvalMatrix(plant.output("H_m")), d.H_m), 1e-10);
  EXPECT_LT(RelativeError(context->Eval(plant.output("V_m")), d.V_m), 1e-9);
}

}  // namespace
}  // namespace iac
