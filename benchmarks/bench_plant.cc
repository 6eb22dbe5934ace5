// Cost of the plant block's derivative against bare Simbody forward dynamics of the same
// system and state (issue 3: the ratio BM_PlantDerivatives / BM_SimbodyForwardDynamics must
// be <= 1.3). Both realize the paper's robot with a held 200 kg payload (the releasable
// payload mobilizer included) from Position to Acceleration with joint torques applied.
// BM_MujocoForward: MuJoCo's forward dynamics of the same robot and state, and of ETS-VII.
#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include "framework/context.h"
#include "plant/free_floating_plant.h"
#include "plant/mujoco_model.h"
#include "plant/simbody_robot.h"
#include "plant/urdf_loader.h"

namespace {

iac::RobotParameters Truth() {
  iac::RobotParameters p = iac::RobotParameters::Paper();
  p.payload_mass = 200.0;
  return p;
}

Eigen::VectorXd RobotQ() {
  Eigen::VectorXd q(5);
  q << 0.1, 0.2, -0.3, 0.4, 1.9;
  return q;
}
Eigen::VectorXd RobotV() {
  Eigen::VectorXd v(5);
  v << 0.05, -0.1, 0.02, 0.3, -0.2;
  return v;
}

// The plant's derivative through a Context: each iteration sets time and state (a new
// epoch, as an integrator stage does) and evaluates xdot.
void BM_PlantDerivatives(benchmark::State& bench) {
  const iac::FreeFloatingPlant plant("plant", Truth(), 5.0);
  auto context = plant.CreateDefaultContext();
  context->FixInput(0, Eigen::Vector2d(12.0, -7.0));
  Eigen::VectorXd x = plant.MakeContinuousState(RobotQ(), RobotV());
  Eigen::VectorXd xdot(x.size());
  double t = 0.0;
  for (auto _ : bench) {
    t += 1e-9;
    context->SetTimeAndContinuousState(t, x.data());
    context->CalcTimeDerivatives(xdot);
    benchmark::DoNotOptimize(xdot.data());
  }
}
BENCHMARK(BM_PlantDerivatives);

// Bare Simbody: set q, u and the torques, realize Acceleration, read qdot and udot.
void BM_SimbodyForwardDynamics(benchmark::State& bench) {
  const iac::SimbodyRobot robot(Truth(), iac::SimbodyRobot::Payload::kReleasable);
  SimTK::State state = robot.default_state();
  const Eigen::VectorXd q = RobotQ(), v = RobotV();
  SimTK::Vector torques(state.getNU(), 0.0);
  torques[3] = 12.0;
  torques[4] = -7.0;
  Eigen::VectorXd xdot(state.getNQ() + state.getNU());
  for (auto _ : bench) {
    SimTK::Vector& sq = state.updQ();
    SimTK::Vector& su = state.updU();
    for (int i = 0; i < q.size(); ++i) {
      sq[i] = q[i];
      su[i] = v[i];
    }
    robot.torques().setAllMobilityForces(state, torques);
    robot.system().realize(state, SimTK::Stage::Acceleration);
    const SimTK::Vector& qdot = state.getQDot();
    const SimTK::Vector& udot = state.getUDot();
    for (int i = 0; i < state.getNQ(); ++i) xdot[i] = qdot[i];
    for (int i = 0; i < state.getNU(); ++i) xdot[state.getNQ() + i] = udot[i];
    benchmark::DoNotOptimize(xdot.data());
  }
}
BENCHMARK(BM_SimbodyForwardDynamics);

// MuJoCo 2.2's forward dynamics (plant/mujoco_model.h) on a fixed state: our (q, v, u) to
// qpos, qvel, qfrc_applied, mj_forward, and qacc back to vdot. "paper": the same robot, state
// and torques as above, the 200 kg payload a jointless body on the tool frame; "ets7": the
// ETS-VII free-floating base with its 6 joints (robots/ets7.urdf).
void BM_MujocoForward(benchmark::State& bench, bool ets7) {
  const iac::MujocoModel model =
      ets7 ? iac::MujocoModel(iac::LoadUrdfFile(std::string(IAC_SOURCE_DIR) + "/robots/ets7.urdf"))
           : iac::MujocoModel(iac::RobotModel::FromParameters(iac::RobotParameters::Paper()),
                              {iac::Payload::PointMass("payload", "tool", 200.0)});
  Eigen::VectorXd q(model.num_q()), v(model.num_v()), u(model.num_joints());
  if (ets7) {
    q << 0.9, 0.1, -0.3, 0.2, 0.5, -0.2, 0.1, 0.3, -0.5, 0.8, 0.2, -0.4, 0.6;
    v << 0.01, -0.02, 0.03, 0.05, 0.0, -0.04, 0.2, -0.1, 0.3, 0.05, -0.2, 0.1;
    u << 12.0, -7.0, 5.0, 3.0, -2.0, 1.0;
  } else {
    q = RobotQ();
    v = RobotV();
    u << 12.0, -7.0;
  }
  Eigen::VectorXd vdot(model.num_v());
  for (auto _ : bench) {
    model.CalcAcceleration(q, v, u, vdot);
    benchmark::DoNotOptimize(vdot.data());
  }
}
BENCHMARK_CAPTURE(BM_MujocoForward, paper, false);
BENCHMARK_CAPTURE(BM_MujocoForward, ets7, true);

}  // namespace

BENCHMARK_MAIN();
