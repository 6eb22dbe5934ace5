// Cost of the plant block's derivative against bare Simbody forward dynamics of the same
// system and state (target: BM_PlantDerivatives / BM_SimbodyForwardDynamics <= 1.3), for the
// paper's robot with a held 200 kg payload and for ETS-VII holding its 410 kg target (the
// lockable payload mobilizer included), from Position to Acceleration with joint torques
// applied; BM_MujocoForward, MuJoCo's forward dynamics of the same robot and state; and
// BM_MujocoPlantDerivatives, the MuJoCo plant block's derivative through a Context like
// BM_PlantDerivatives (target: at least 4x faster than BM_PlantDerivatives).
#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include "framework/context.h"
#include "plant/model/planar_setup.h"
#include "plant/mujoco/mujoco_model.h"
#include "plant/mujoco/mujoco_plant.h"
#include "plant/simbody/simbody_plant.h"
#include "plant/simbody/simbody_system.h"
#include "plant/urdf/urdf_loader.h"

namespace {

/// The benchmarked robots: the paper's planar robot with a held 200 kg point mass, or
/// ETS-VII (free base, 6 joints) holding the 410 kg target 0.5 m beyond its tool.
struct Robot {
  iac::RobotSetup setup;
  Eigen::VectorXd q, v, u;
};

Robot MakeRobot(bool ets7) {
  if (!ets7) {
    iac::RobotParameters p = iac::RobotParameters::Paper();
    p.payload_mass = 200.0;
    Robot r{iac::PlanarSetup(p), Eigen::VectorXd(5), Eigen::VectorXd(5), Eigen::VectorXd(2)};
    r.q << 0.1, 0.2, -0.3, 0.4, 1.9;
    r.v << 0.05, -0.1, 0.02, 0.3, -0.2;
    r.u << 12.0, -7.0;
    return r;
  }
  iac::Payload target = iac::Payload::PointMass("target", "tool", 410.0);
  target.pose.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  target.mass_properties.inertia = Eigen::Matrix3d::Identity() * 410.0 / 6.0;
  Robot r{{iac::LoadUrdfFile(std::string(IAC_SOURCE_DIR) + "/robots/ets7.urdf"), {target}, {}},
          Eigen::VectorXd(13),
          Eigen::VectorXd(12),
          Eigen::VectorXd(6)};
  r.setup.task.kind = iac::TaskKind::kPose;
  r.q << 0.9, 0.1, -0.3, 0.2, 0.5, -0.2, 0.1, 0.3, -0.5, 0.8, 0.2, -0.4, 0.6;
  r.q.head<4>().normalize();
  r.v << 0.01, -0.02, 0.03, 0.05, 0.0, -0.04, 0.2, -0.1, 0.3, 0.05, -0.2, 0.1;
  r.u << 12.0, -7.0, 5.0, 3.0, -2.0, 1.0;
  return r;
}

// A plant's derivative through a Context: each iteration sets time and a state other than
// the last one (as an integrator's stages do; a plant keeps what it realized at the same
// numbers) and evaluates xdot.
template <class Plant>
void PlantDerivatives(benchmark::State& bench, bool ets7) {
  const Robot robot = MakeRobot(ets7);
  const Plant plant("plant", robot.setup);
  auto context = plant.CreateDefaultContext();
  context->FixInput(0, robot.u);
  const Eigen::VectorXd x = plant.MakeContinuousState(robot.q, robot.v);
  Eigen::VectorXd moved_v = robot.v;
  moved_v[moved_v.size() - 1] += 1e-3;
  const Eigen::VectorXd moved = plant.MakeContinuousState(robot.q, moved_v);
  const Eigen::VectorXd* states[2] = {&x, &moved};
  Eigen::VectorXd xdot(x.size());
  double t = 0.0;
  int k = 0;
  for (auto _ : bench) {
    t += 1e-9;
    context->SetTimeAndContinuousState(t, states[k++ & 1]->data());
    context->CalcTimeDerivatives(xdot);
    benchmark::DoNotOptimize(xdot.data());
  }
}
void BM_PlantDerivatives(benchmark::State& bench, bool ets7) {
  PlantDerivatives<iac::SimbodyPlant>(bench, ets7);
}
BENCHMARK_CAPTURE(BM_PlantDerivatives, paper, false);
BENCHMARK_CAPTURE(BM_PlantDerivatives, ets7, true);

// The same with MujocoPlant (its own state layout, the same robot state).
void BM_MujocoPlantDerivatives(benchmark::State& bench, bool ets7) {
  PlantDerivatives<iac::MujocoPlant>(bench, ets7);
}
BENCHMARK_CAPTURE(BM_MujocoPlantDerivatives, paper, false);
BENCHMARK_CAPTURE(BM_MujocoPlantDerivatives, ets7, true);

// Bare Simbody on the plant's own system (the lockable payload included): set q, u and the
// torques, realize Acceleration, read qdot and udot.
void BM_SimbodyForwardDynamics(benchmark::State& bench, bool ets7) {
  const Robot robot = MakeRobot(ets7);
  const iac::SimbodySystem system(robot.setup.robot, robot.setup.payloads,
                                  iac::SimbodySystem::PayloadMode::kLockable);
  SimTK::State state = system.default_state();
  SimTK::Vector torques(state.getNU(), 0.0);
  const int first = system.num_robot_u() - system.num_joints();
  for (int i = 0; i < system.num_joints(); ++i) torques[first + i] = robot.u[i];
  Eigen::VectorXd xdot(state.getNQ() + state.getNU());
  for (auto _ : bench) {
    SimTK::Vector& sq = state.updQ();
    SimTK::Vector& su = state.updU();
    for (int i = 0; i < robot.q.size(); ++i) sq[i] = robot.q[i];
    for (int i = 0; i < robot.v.size(); ++i) su[i] = robot.v[i];
    system.torques().setAllMobilityForces(state, torques);
    system.system().realize(state, SimTK::Stage::Acceleration);
    const SimTK::Vector& qdot = state.getQDot();
    const SimTK::Vector& udot = state.getUDot();
    for (int i = 0; i < state.getNQ(); ++i) xdot[i] = qdot[i];
    for (int i = 0; i < state.getNU(); ++i) xdot[state.getNQ() + i] = udot[i];
    benchmark::DoNotOptimize(xdot.data());
  }
}
BENCHMARK_CAPTURE(BM_SimbodyForwardDynamics, paper, false);
BENCHMARK_CAPTURE(BM_SimbodyForwardDynamics, ets7, true);

// MuJoCo 2.2's forward dynamics (plant/mujoco/mujoco_model.h) on a fixed state: our (q, v, u) to
// qpos, qvel, qfrc_applied, mj_forward, and qacc back to vdot. "paper": the same robot, state
// and torques as above, the 200 kg payload a jointless body on the tool frame; "ets7": the
// ETS-VII free-floating base with its 6 joints (robots/ets7.urdf), each with its payload.
void BM_MujocoForward(benchmark::State& bench, bool ets7) {
  const Robot robot = MakeRobot(ets7);
  const iac::MujocoModel model(robot.setup.robot, robot.setup.payloads);
  iac::MujocoModelData model_data = model.MakeData();
  Eigen::VectorXd vdot(model.num_v());
  for (auto _ : bench) {
    model.CalcAcceleration(model_data, robot.q, robot.v, robot.u, vdot);
    benchmark::DoNotOptimize(vdot.data());
  }
}
BENCHMARK_CAPTURE(BM_MujocoForward, paper, false);
BENCHMARK_CAPTURE(BM_MujocoForward, ets7, true);

}  // namespace

BENCHMARK_MAIN();
