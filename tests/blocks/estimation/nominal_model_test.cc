#include "blocks/estimation/nominal_model.h"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "blocks/estimation/integrated_adaptive_estimator.h"
#include "plant/model/planar_setup.h"
#include "plant/model/reduced_dynamics.h"
#include "plant/model/task_kinematics.h"
#include "plant/simbody/simbody_model.h"
#include "tests/blocks/robot_test_state.h"

namespace iac {
namespace {

using testing::PaperRobot;
using testing::PlantOracle;
using testing::TestQ;
using testing::TestV;

// Rows of [X | y] from the xbar layout (m rows of size n + 1).
void Unpack(const Eigen::VectorXd& x, int m, int n, Eigen::MatrixXd* X, Eigen::VectorXd* y) {
  const Eigen::Map<const Eigen::MatrixXd> cols(x.data(), n + 1, m);
  *X = cols.topRows(n).transpose();
  *y = cols.row(n).transpose();
}

TEST(NominalModel, OutputsTheReducedModelOfEq46) {
  const RobotParameters p = PaperRobot(200.0);
  NominalModel model("model", PlanarSetup(p));
  auto context = model.CreateDefaultContext();
  context->FixInput(model.input("q"), TestQ());
  context->FixInput(model.input("v"), TestV());
  SimbodyModel reference(PlanarSetup(p));
  DynamicsModelData reference_data = reference.MakeData();
  ReducedDynamics d = ReducedDynamics::Sized(3, 2);
  reference.CalcReducedDynamics(reference_data, TestQ(), TestV(), &d);
  const Eigen::MatrixXd H = Eigen::MatrixXd(context->EvalMatrix(model.output("H")));
  EXPECT_LT((H - d.H_m).norm(), 1e-12 * d.H_m.norm());
  EXPECT_LT((context->Eval(model.output("V")) - d.V_m).norm(), 1e-12 * (1 + d.V_m.norm()));
  EXPECT_LT(
      (context->Eval(model.output("x")) - JointEstimate(model.model(), TestQ(), TestV())).norm(),
      1e-15);
  EXPECT_LT((context->Eval(model.output("x_extended")) -
             JointAndBaseEstimate(model.model(), TestQ(), TestV()))
                .norm(),
            1e-12);
}

TEST(NominalModel, EstimatesPredictThePlantsAccelerations) {
  // With the true parameters, every initial estimate is the exact linear map from u to the
  // measured accelerations of the (Simbody) plant: eq. (7) for the joints, and the base
  // and end-effector rows used by the extended law.
  const RobotParameters p = PaperRobot(200.0);
  NominalModel model("model", PlanarSetup(p));
  PlantOracle oracle(p, TestQ(), TestV());
  Eigen::MatrixXd M, Ms, A;
  Eigen::VectorXd b, bs, d;
  const Eigen::VectorXd xs = JointAndBaseEstimate(model.model(), TestQ(), TestV());
  Unpack(xs, 5, 2, &M, &b);
  Unpack(TaskEstimate(model.model(), TestQ(), TestV()), 2, 2, &A, &d);
  TaskKinematics kin = TaskKinematics::Sized(TaskKind::kPlanarPosition, 3, 2);
  DynamicsModelData data = model.model().MakeData();
  model.model().CalcTaskKinematics(data, TestQ(), TestV(), &kin);
  for (const Eigen::Vector2d& u :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(30.0, -12.0), Eigen::Vector2d(-5.0, 40.0)}) {
    Eigen::VectorXd qdd, xdd_s;
    oracle.Accelerations(u, &qdd, &xdd_s);
    Eigen::VectorXd z(5);
    z << qdd, xdd_s;
    EXPECT_LT((M * u + b - z).norm(), 1e-9 * (1 + z.norm()));
    const Eigen::Vector2d Xdd = kin.J_s * xdd_s + kin.J_m * qdd + kin.bias;
    EXPECT_LT((A * u + d - Xdd).norm(), 1e-9 * (1 + Xdd.norm()));
  }
}

TEST(NominalModel, IdentityEstimateAndValidation) {
  EXPECT_EQ(IntegratedAdaptiveEstimator::IdentityEstimate(2, 2),
            (Eigen::VectorXd(6) << 1, 0, 0, 0, 1, 0).finished());
  NominalModel model("model", PlanarSetup(PaperRobot(0.0)));
  EXPECT_THROW(JointEstimate(model.model(), Eigen::VectorXd::Zero(3), TestV()),
               std::invalid_argument);
  RobotParameters bad = PaperRobot(0.0);
  bad.links[0].mass = -1.0;
  EXPECT_THROW(NominalModel("model", PlanarSetup(bad)), std::invalid_argument);
}

}  // namespace
}  // namespace iac
