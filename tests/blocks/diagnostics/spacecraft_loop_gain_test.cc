#include "blocks/diagnostics/spacecraft_loop_gain.h"

#include <cmath>
#include <complex>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "plant/model/planar_setup.h"
#include "plant/model/reduced_dynamics.h"
#include "plant/model/task_kinematics.h"
#include "plant/simbody/simbody_model.h"
#include "plant/simbody/simbody_plant.h"
#include "tests/blocks/robot_test_state.h"
#include "tests/plant/closed_form_planar_robot.h"

namespace iac {
namespace {

using testing::PaperRobot;
using testing::TestQ;
using testing::TestV;

// Spectral radius of a 2 x 2 matrix from its characteristic polynomial
// lambda^2 - tr lambda + det (no iterative eigen-solver).
double SpectralRadius2(const Eigen::Matrix2d& G) {
  const double tr = G.trace(), det = G.determinant();
  const std::complex<double> root = std::sqrt(std::complex<double>(tr * tr / 4.0 - det));
  return std::max(std::abs(tr / 2.0 + root), std::abs(tr / 2.0 - root));
}

// G = J_m^-1 J_s H_ss^-1 H_sm with LU for J_m and a Cholesky factorization for H_ss.
double ReferenceRho(const Eigen::MatrixXd& H_ss, const Eigen::MatrixXd& H_sm,
                    const Eigen::MatrixXd& J_s, const Eigen::MatrixXd& J_m) {
  const Eigen::Matrix2d G = J_m.partialPivLu().solve(J_s * H_ss.llt().solve(H_sm));
  return SpectralRadius2(G);
}

// rho(G) from the independent closed-form Lagrangian model (no Simbody).
double ClosedFormRho(const RobotParameters& p, const Eigen::VectorXd& q) {
  const testing::ClosedFormPlanarRobot robot(p, /*with_payload=*/true);
  const Eigen::MatrixXd H = robot.H(q);
  const Eigen::MatrixXd J = robot.TipJacobian(q);
  return ReferenceRho(H.topLeftCorner(3, 3), H.topRightCorner(3, 2), J.leftCols(3), J.rightCols(2));
}

// rho(G) from the model's own queries, by another factorization and eigen-solver path.
double ModelRho(const RobotParameters& p, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  const SimbodyModel model(PlanarSetup(p));
  DynamicsModelData model_data = model.MakeData();
  ReducedDynamics d = ReducedDynamics::Sized(3, 2);
  TaskKinematics kin = TaskKinematics::Sized(TaskKind::kPlanarPosition, 3, 2);
  model.CalcReducedDynamics(model_data, q, v, &d);
  model.CalcTaskKinematics(model_data, q, v, &kin);
  return ReferenceRho(d.H_ss, d.H_sm, kin.J_s, kin.J_m);
}

// [theta, x, y, q_m(0)] at rest.
Eigen::VectorXd InitialQ(const RobotParameters& p) { return PlanarInitialQ(p); }

/// The true H (5 x 5) and J (2 x 5) of `p` at (q, v), as the plant's "H" and "J" give them.
void TrueHJ(const RobotParameters& p, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
            Eigen::MatrixXd* H, Eigen::MatrixXd* J) {
  const SimbodyModel model(PlanarSetup(p));
  DynamicsModelData model_data = model.MakeData();
  ReducedDynamics d = ReducedDynamics::Sized(3, 2);
  TaskKinematics kin = TaskKinematics::Sized(TaskKind::kPlanarPosition, 3, 2);
  model.CalcReducedDynamics(model_data, q, v, &d);
  model.CalcTaskKinematics(model_data, q, v, &kin);
  H->resize(5, 5);
  *H << d.H_ss, d.H_sm, d.H_sm.transpose(), d.H_mm;
  J->resize(2, 5);
  *J << kin.J_s, kin.J_m;
}

double BlockRho(const RobotParameters& p, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  SpacecraftLoopGain block("gain", 3, 2, 2);
  auto context = block.CreateDefaultContext();
  Eigen::MatrixXd H, J;
  TrueHJ(p, q, v, &H, &J);
  context->FixInput(block.input("H"), H.reshaped());
  context->FixInput(block.input("J"), J.reshaped());
  return context->Eval(block.output("rho"))(0);
}

TEST(SpacecraftLoopGain, RhoIsTheSpectralRadiusOfTheLoopGain) {
  for (double payload : {0.0, 200.0, 505.0}) {
    const RobotParameters p = PaperRobot(payload);
    for (const Eigen::VectorXd& q : {TestQ(), InitialQ(p), TestQ(1.0)}) {
      const double rho = BlockRho(p, q, TestV());
      EXPECT_NEAR(rho, ModelRho(p, q, TestV()), 1e-10) << "payload " << payload;
      EXPECT_NEAR(rho, ClosedFormRho(p, q), 1e-8) << "payload " << payload;
    }
  }
}

TEST(SpacecraftLoopGain, DependsOnPositionsOnly) {
  const RobotParameters p = PaperRobot(200.0);
  EXPECT_NEAR(BlockRho(p, TestQ(), TestV()), BlockRho(p, TestQ(), Eigen::VectorXd::Zero(5)), 1e-12);
}

TEST(SpacecraftLoopGain, FromThePlantItFollowsThePayloadRelease) {
  const RobotParameters p = PaperRobot(505.0);
  const SimbodyPlant plant("plant", PlanarSetup(p, 5.0), TestQ(), TestV());
  SpacecraftLoopGain block("gain", 3, 2, 2);
  auto plant_context = plant.CreateDefaultContext();
  auto context = block.CreateDefaultContext();
  const auto rho_of_plant = [&] {
    context->FixInput(block.input("H"), plant_context->Eval(plant.output("H")));
    context->FixInput(block.input("J"), plant_context->Eval(plant.output("J")));
    return context->Eval(block.output("rho"))(0);
  };
  const double loaded = ModelRho(p, TestQ(), TestV());
  const double released = ModelRho(PaperRobot(0.0), TestQ(), TestV());
  ASSERT_GT(std::abs(loaded - released), 0.05);  // the switch is visible
  EXPECT_NEAR(rho_of_plant(), loaded, 1e-10);
  static_cast<const DiscreteValue<bool>&>(plant.state_group("held_payload"))
      .Set(*plant_context, false);
  EXPECT_NEAR(rho_of_plant(), released, 1e-10);
}

TEST(SpacecraftLoopGain, HeavierPayloadGivesLargerRho) {
  for (const Eigen::VectorXd& q : {InitialQ(PaperRobot(0.0)), TestQ()}) {
    double previous = 0.0;
    for (double payload : {0.0, 200.0, 505.0, 2000.0}) {
      const double rho = BlockRho(PaperRobot(payload), q, TestV());
      EXPECT_GT(rho, previous) << "payload " << payload << " kg";
      previous = rho;
    }
  }
}

TEST(SpacecraftLoopGain, PaperRobotWith200KgIsBelowOneAtTheInitialConfiguration) {
  const RobotParameters p = PaperRobot(200.0);
  const double rho = BlockRho(p, InitialQ(p), Eigen::VectorXd::Zero(5));
  EXPECT_GT(rho, 0.5);
  EXPECT_LT(rho, 1.0);
}

TEST(SpacecraftLoopGain, AFixedBaseHasNoLoop) {
  EXPECT_EQ(SpacecraftLoopGain::SpectralRadius(Eigen::MatrixXd::Identity(2, 2),
                                               Eigen::MatrixXd::Identity(2, 2), 0),
            0.0);
}

}  // namespace
}  // namespace iac
