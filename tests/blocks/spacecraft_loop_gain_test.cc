#include "blocks/spacecraft_loop_gain.h"

#include <cmath>
#include <complex>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "plant/end_effector_kinematics.h"
#include "plant/free_floating_model.h"
#include "plant/reduced_dynamics.h"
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
  const FreeFloatingModel model(p);
  ReducedDynamics d = ReducedDynamics::Sized(2);
  EndEffectorKinematics kin = EndEffectorKinematics::Sized(2);
  model.CalcReducedDynamics(q, v, &d);
  model.CalcEndEffector(q, v, &kin);
  return ReferenceRho(d.H_ss, d.H_sm, kin.J_s, kin.J_m);
}

// [theta, x, y, q_m(0)] at rest.
Eigen::VectorXd InitialQ(const RobotParameters& p) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
  q.tail(2) = p.initial_joint_angles;
  return q;
}

double BlockRho(SpacecraftLoopGain& block, Context& context, double t, const Eigen::VectorXd& q,
                const Eigen::VectorXd& v) {
  context.SetTime(t);
  context.FixInput(block.input("q"), q);
  context.FixInput(block.input("v"), v);
  return context.Eval(block.output("rho"))(0);
}

TEST(SpacecraftLoopGain, RhoIsTheSpectralRadiusOfTheLoopGain) {
  for (double payload : {0.0, 200.0, 505.0}) {
    const RobotParameters p = PaperRobot(payload);
    SpacecraftLoopGain block("gain", p);
    auto context = block.CreateDefaultContext();
    for (const Eigen::VectorXd& q : {TestQ(), InitialQ(p), TestQ(1.0)}) {
      const double rho = BlockRho(block, *context, 0.0, q, TestV());
      EXPECT_NEAR(rho, ModelRho(p, q, TestV()), 1e-10) << "payload " << payload;
      EXPECT_NEAR(rho, ClosedFormRho(p, q), 1e-8) << "payload " << payload;
      EXPECT_NEAR(SpacecraftLoopGain::SpectralRadius(FreeFloatingModel(p), q, TestV()), rho, 1e-15);
    }
  }
}

TEST(SpacecraftLoopGain, DependsOnPositionsOnly) {
  const RobotParameters p = PaperRobot(200.0);
  SpacecraftLoopGain block("gain", p);
  auto context = block.CreateDefaultContext();
  const double moving = BlockRho(block, *context, 0.0, TestQ(), TestV());
  const double at_rest = BlockRho(block, *context, 0.0, TestQ(), Eigen::VectorXd::Zero(5));
  EXPECT_NEAR(moving, at_rest, 1e-12);
}

TEST(SpacecraftLoopGain, SwitchesToTheModelWithoutPayloadAtTheReleaseTime) {
  const RobotParameters p = PaperRobot(505.0);
  SpacecraftLoopGain block("gain", p, /*release_time=*/5.0);
  auto context = block.CreateDefaultContext();
  const double loaded = ModelRho(p, TestQ(), TestV());
  const double released = ModelRho(PaperRobot(0.0), TestQ(), TestV());
  ASSERT_GT(std::abs(loaded - released), 0.05);  // the switch is visible
  EXPECT_NEAR(BlockRho(block, *context, 0.0, TestQ(), TestV()), loaded, 1e-10);
  EXPECT_NEAR(BlockRho(block, *context, 4.999, TestQ(), TestV()), loaded, 1e-10);
  EXPECT_NEAR(BlockRho(block, *context, 5.0, TestQ(), TestV()), released, 1e-10);
  EXPECT_NEAR(BlockRho(block, *context, 7.0, TestQ(), TestV()), released, 1e-10);
  // Without a release time the payload stays on.
  SpacecraftLoopGain kept("kept", p);
  auto kept_context = kept.CreateDefaultContext();
  EXPECT_NEAR(BlockRho(kept, *kept_context, 7.0, TestQ(), TestV()), loaded, 1e-10);
}

TEST(SpacecraftLoopGain, HeavierPayloadGivesLargerRho) {
  for (const Eigen::VectorXd& q : {InitialQ(PaperRobot(0.0)), TestQ()}) {
    double previous = 0.0;
    for (double payload : {0.0, 200.0, 505.0, 2000.0}) {
      const RobotParameters p = PaperRobot(payload);
      SpacecraftLoopGain block("gain", p);
      auto context = block.CreateDefaultContext();
      const double rho = BlockRho(block, *context, 0.0, q, TestV());
      EXPECT_GT(rho, previous) << "payload " << payload << " kg";
      previous = rho;
    }
  }
}

TEST(SpacecraftLoopGain, PaperRobotWith200KgIsBelowOneAtTheInitialConfiguration) {
  const RobotParameters p = PaperRobot(200.0);
  SpacecraftLoopGain block("gain", p);
  auto context = block.CreateDefaultContext();
  const double rho = BlockRho(block, *context, 0.0, InitialQ(p), Eigen::VectorXd::Zero(5));
  EXPECT_GT(rho, 0.5);
  EXPECT_LT(rho, 1.0);
}

}  // namespace
}  // namespace iac
