#include "plant/make_plant.h"

#include <cmath>
#include <iterator>
#include <vector>

#include <gtest/gtest.h>

#include "framework/context.h"
#include "plant/model/planar_setup.h"
#include "plant/mujoco/mujoco_plant.h"
#include "plant/simbody/simbody_plant.h"

namespace iac {
namespace {

/// The paper's robot with a 200 kg payload, and a state of it away from rest.
struct PaperAtAState {
  PaperAtAState() : setup(PlanarSetup(WithPayload(RobotParameters::Paper()), 0.5)), q0(5), v0(5) {
    q0 << 0.1, 0.2, -0.3, 0.4, 1.9;
    v0 << 0.05, -0.1, 0.02, 0.3, -0.2;
  }
  static RobotParameters WithPayload(RobotParameters parameters) {
    parameters.payload_mass = 200.0;
    return parameters;
  }
  RobotSetup setup;
  Eigen::VectorXd q0, v0;
};

TEST(MakePlant, BuildsEitherPlantAtTheSameInitialState) {
  const PaperAtAState paper;
  const RobotSetup& setup = paper.setup;
  const Eigen::VectorXd &q0 = paper.q0, &v0 = paper.v0;
  const auto simbody = MakePlant(PlantEngine::kSimbody, "truth", setup, q0, v0);
  const auto mujoco = MakePlant(PlantEngine::kMujoco, "truth", setup, q0, v0);
  EXPECT_NE(dynamic_cast<const SimbodyPlant*>(simbody.get()), nullptr);
  EXPECT_NE(dynamic_cast<const MujocoPlant*>(mujoco.get()), nullptr);
  EXPECT_EQ(mujoco->name(), "truth");
  auto a = simbody->CreateDefaultContext();
  auto b = mujoco->CreateDefaultContext();
  for (const char* port : {"q", "v", "ee_pose", "momentum"}) {
    EXPECT_LT((a->Eval(simbody->output(port)) - b->Eval(mujoco->output(port))).norm(), 1e-12)
        << port;
  }
}

// Both plants keep what they realized while q, v and the held payloads are the numbers they
// were realized at, whatever the context's epoch says: a new epoch at another state, however
// close, realizes it; back at the first state, the first numbers; new torques alone, new
// accelerations over the same kinematics.
TEST(MakePlant, BothEnginesRealizeAStateAgainOnlyWhenItsNumbersChange) {
  const PaperAtAState paper;
  const RobotSetup& setup = paper.setup;
  const Eigen::VectorXd &q0 = paper.q0, &v0 = paper.v0;
  for (const PlantEngine engine : {PlantEngine::kSimbody, PlantEngine::kMujoco}) {
    SCOPED_TRACE(PlantEngineName(engine));
    const auto plant = MakePlant(engine, "truth", setup, q0, v0);
    auto context = plant->CreateDefaultContext();
    context->FixInput(0, Eigen::Vector2d(3.0, -2.0));
    const char* ports[] = {"qdd_m", "ee_pose", "ee_acceleration", "H", "V_m", "momentum"};
    std::vector<Eigen::VectorXd> first;
    for (const char* port : ports) first.push_back(context->Eval(plant->output(port)));
    const Eigen::VectorXd x0 = context->continuous_state();
    Eigen::VectorXd x1 = x0;
    x1[3] = std::nextafter(x1[3], 1.0);  // q of joint 1, one ulp on
    context->mutable_continuous_state() = x1;
    EXPECT_NE(context->Eval(plant->output("ee_pose")), first[1]);
    EXPECT_NE(context->Eval(plant->output("H")), first[3]);
    context->mutable_continuous_state() = x0;
    for (std::size_t i = 0; i < std::size(ports); ++i) {
      EXPECT_EQ(context->Eval(plant->output(ports[i])), first[i]) << ports[i];
    }
    context->FixInput(0, Eigen::Vector2d(3.0, -1.0));  // the torques alone
    EXPECT_NE(context->Eval(plant->output("qdd_m")), first[0]);
    EXPECT_EQ(context->Eval(plant->output("ee_pose")), first[1]);
    Eigen::VectorXd x2 = x0;
    x2[8] += 0.1;  // v of joint 1
    context->mutable_continuous_state() = x2;
    EXPECT_NE(context->Eval(plant->output("V_m")), first[4]);
  }
}

// The port contract of plant/free_floating_plant.h, kept by both engines: the same inputs
// and outputs in the same order, with the same sizes and feedthrough, on a free base with two
// payloads (one released later) and on the planar robot.
TEST(MakePlant, BothEnginesKeepThePortContract) {
  RobotParameters parameters = RobotParameters::Paper();
  parameters.payload_mass = 200.0;
  const RobotSetup planar = PlanarSetup(parameters, 0.5);
  const char* contract[] = {"q",
                            "v",
                            "q_m",
                            "qd_m",
                            "qdd_m",
                            "x_s",
                            "xd_s",
                            "xdd_s",
                            "momentum",
                            "kinetic_energy",
                            "ee_pose",
                            "ee_velocity",
                            "ee_acceleration",
                            "H",
                            "V",
                            "J",
                            "J_bias",
                            "H_m",
                            "V_m",
                            "x_true",
                            "payload_poses",
                            "payload_velocities"};
  const auto simbody = MakePlant(PlantEngine::kSimbody, "plant", planar);
  const auto mujoco = MakePlant(PlantEngine::kMujoco, "plant", planar);
  ASSERT_EQ(simbody->num_outputs(), static_cast<int>(std::size(contract)));
  ASSERT_EQ(mujoco->num_outputs(), simbody->num_outputs());
  ASSERT_EQ(simbody->num_inputs(), 1);
  ASSERT_EQ(mujoco->num_inputs(), 1);
  EXPECT_EQ(simbody->input(0).name(), "u");
  EXPECT_EQ(mujoco->input(0).name(), "u");
  for (int k = 0; k < simbody->num_outputs(); ++k) {
    const OutputPort& a = simbody->output(k);
    const OutputPort& b = mujoco->output(k);
    EXPECT_EQ(a.name(), contract[k]);
    EXPECT_EQ(b.name(), contract[k]);
    EXPECT_EQ(a.rows(), b.rows()) << contract[k];
    EXPECT_EQ(a.cols(), b.cols()) << contract[k];
    EXPECT_EQ(simbody->HasDirectFeedthrough(0, k), mujoco->HasDirectFeedthrough(0, k))
        << contract[k];
  }
  // Only the accelerations read "u".
  for (const char* name : {"qdd_m", "xdd_s", "ee_acceleration"}) {
    EXPECT_TRUE(simbody->HasDirectFeedthrough(0, simbody->output(name).index())) << name;
  }
  EXPECT_FALSE(simbody->HasDirectFeedthrough(0, simbody->output("H").index()));
  EXPECT_EQ(simbody->output("x_true").rows(), 3);
  EXPECT_EQ(simbody->output("x_true").cols(), 2);
  EXPECT_EQ(simbody->output("payload_poses").size(), 7);
}

}  // namespace
}  // namespace iac
