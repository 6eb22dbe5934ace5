#include "plant/dynamics_model.h"

#include <limits>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plant/make_dynamics_model.h"
#include "plant/model/planar_setup.h"
#include "plant/urdf/urdf_loader.h"

// A named namespace: this file shares a unity batch with the other tests of the folder.
namespace iac::dynamics_model_test {

using ::testing::HasSubstr;
using ::testing::StrEq;
using ::testing::ThrowsMessage;

RobotSetup Ets7Setup() {
  RobotSetup setup{LoadUrdfFile(std::string(IAC_SOURCE_DIR) + "/robots/ets7.urdf"), {}, {}};
  setup.task.kind = TaskKind::kPose;
  return setup;
}

class DynamicsModelContract : public ::testing::TestWithParam<PlantEngine> {
 protected:
  std::string Prefix(const char* query) const {
    return std::string(GetParam() == PlantEngine::kSimbody ? "SimbodyModel"
                                                           : "MujocoDynamicsModel") +
           "::" + query + ": ";
  }
};

TEST_P(DynamicsModelContract, TheFactoryBuildsTheEngineItNames) {
  const auto model = MakeDynamicsModel(PlanarSetup(RobotParameters::Paper()), GetParam());
  EXPECT_EQ(model->engine(), GetParam());
  EXPECT_EQ(model->num_joints(), 2);
  EXPECT_EQ(model->num_base_v(), 3);
  EXPECT_EQ(model->num_q(), 5);
  EXPECT_EQ(model->num_v(), 5);
  EXPECT_EQ(model->task_dimension(), 2);
  EXPECT_EQ(model->robot().num_joints(), 2);
}

TEST_P(DynamicsModelContract, WrongSizesAndNonFiniteNumbersAreNamed) {
  const auto model = MakeDynamicsModel(PlanarSetup(RobotParameters::Paper()), GetParam());
  DynamicsModelData data = model->MakeData();
  ReducedDynamics d;
  const Eigen::VectorXd five = Eigen::VectorXd::Zero(5);
  EXPECT_THAT([&] { model->CalcReducedDynamics(data, Eigen::VectorXd(4), five, &d); },
              ThrowsMessage<std::invalid_argument>(
                  StrEq(Prefix("CalcReducedDynamics") +
                        "q must hold 5 finite numbers (plant/model/coordinates.h), got 4")));
  TaskKinematics k;
  EXPECT_THAT([&] { model->CalcTaskKinematics(data, five, Eigen::VectorXd(2), &k); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr(Prefix("CalcTaskKinematics") + "v must hold 5 finite numbers")));
  Eigen::VectorXd v = five;
  v[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([&] { model->CalcKineticEnergy(data, five, v); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  Prefix("CalcKineticEnergy") + "v must hold 5 finite numbers "
                                                "(plant/model/coordinates.h), got v[2] = ")));
  Eigen::VectorXd q = five;
  q[4] = std::numeric_limits<double>::infinity();
  EXPECT_THAT([&] { model->CalcMomentum(data, q, five); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("got q[4] = ")));
  EXPECT_THAT([&] { model->CalcGeneralizedParameters(data, five, five, nullptr); },
              ThrowsMessage<std::invalid_argument>(
                  StrEq(Prefix("CalcGeneralizedParameters") + "the output is null")));
}

TEST_P(DynamicsModelContract, AZeroBaseQuaternionIsNamed) {
  const auto model = MakeDynamicsModel(Ets7Setup(), GetParam());
  DynamicsModelData data = model->MakeData();
  TaskKinematics k;
  EXPECT_THAT(
      [&] {
        model->CalcTaskKinematics(data, Eigen::VectorXd::Zero(13), Eigen::VectorXd::Zero(12), &k);
      },
      ThrowsMessage<std::invalid_argument>(
          StrEq(Prefix("CalcTaskKinematics") + "q's base quaternion q[0..3] is zero")));
}

// Data of a model of the other engine, of another model of the same engine, or moved from.
TEST_P(DynamicsModelContract, DataOfAnotherModelIsRejected) {
  const RobotSetup setup = PlanarSetup(RobotParameters::Paper());
  const auto model = MakeDynamicsModel(setup, GetParam());
  const auto same_engine = MakeDynamicsModel(setup, GetParam());
  const auto other_engine = MakeDynamicsModel(
      setup, GetParam() == PlantEngine::kSimbody ? PlantEngine::kMujoco : PlantEngine::kSimbody);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(5);
  ReducedDynamics d;
  const std::string message = Prefix("CalcReducedDynamics") +
                              "the data was made by another model (or moved from); make it with "
                              "this model's MakeData()";
  for (const DynamicsModel* other : {same_engine.get(), other_engine.get()}) {
    DynamicsModelData data = other->MakeData();
    EXPECT_THAT([&] { model->CalcReducedDynamics(data, zero, zero, &d); },
                ThrowsMessage<std::invalid_argument>(StrEq(message)));
  }
  DynamicsModelData data = model->MakeData();
  DynamicsModelData moved = std::move(data);
  model->CalcReducedDynamics(moved, zero, zero, &d);
  EXPECT_THAT(
      [&] { model->CalcReducedDynamics(data, zero, zero, &d); },  // NOLINT(bugprone-use-after-move)
      ThrowsMessage<std::invalid_argument>(StrEq(message)));
}

// Outputs of any size (here: empty) are resized to the robot's.
TEST_P(DynamicsModelContract, OutputsAreSizedForTheRobot) {
  const auto model = MakeDynamicsModel(Ets7Setup(), GetParam());
  DynamicsModelData data = model->MakeData();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(13), v = Eigen::VectorXd::Constant(12, 0.1);
  q[0] = 1.0;
  ReducedDynamics d;
  TaskKinematics k;
  Eigen::VectorXd x;
  model->CalcReducedDynamics(data, q, v, &d);
  model->CalcTaskKinematics(data, q, v, &k);
  model->CalcGeneralizedParameters(data, q, v, &x);
  Eigen::MatrixXd J_star;
  model->CalcGeneralizedJacobian(data, q, v, &J_star);
  EXPECT_EQ(d.H_ss.rows(), 6);
  EXPECT_EQ(d.H_sm.cols(), 6);
  EXPECT_EQ(d.V_m.size(), 6);
  EXPECT_EQ(k.pose.size(), 7);
  EXPECT_EQ(k.J_s.cols(), 6);
  EXPECT_EQ(J_star.rows(), 6);
  EXPECT_EQ(J_star.cols(), 6);
  EXPECT_EQ(x.size(), 42);
  EXPECT_GT(model->CalcKineticEnergy(data, q, v), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Engines, DynamicsModelContract,
                         ::testing::Values(PlantEngine::kSimbody, PlantEngine::kMujoco),
                         [](const ::testing::TestParamInfo<PlantEngine>& engine) {
                           return std::string(PlantEngineName(engine.param));
                         });

TEST(DynamicsModel, GeneralizedParametersPackAndUnpack) {
  Eigen::MatrixXd M(2, 2), M2;
  M << 1, 2, 3, 4;
  const Eigen::Vector2d b(5, 6);
  Eigen::VectorXd x, b2;
  DynamicsModel::PackGeneralizedParameters(M, b, &x);
  EXPECT_EQ(x, (Eigen::VectorXd(6) << 1, 2, 5, 3, 4, 6).finished());
  DynamicsModel::UnpackGeneralizedParameters(x, &M2, &b2);
  EXPECT_EQ(M2, M);
  EXPECT_EQ(b2, b);
  EXPECT_THAT([&] { DynamicsModel::PackGeneralizedParameters(M, Eigen::VectorXd(3), &x); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("M must be 3 x 3")));
}

}  // namespace iac::dynamics_model_test
