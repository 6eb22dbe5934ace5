// Cost of the plant block's derivative against bare Simbody forward dynamics of the same
// system and state (issue 3: the ratio BM_PlantDerivatives / BM_SimbodyForwardDynamics must
// be <= 1.3). Both realize the paper's robot with a held 200 kg payload (the releasable
// payload mobilizer included) from Position to Acceleration with joint torques applied.
#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include "framework/context.h"
#include "plant/free_floating_plant.h"
#include "plant/simbody_robot.h"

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

}  // namespace

BENCHMARK_MAIN();
