#include "plant/make_plant.h"

#include <gtest/gtest.h>

#include "framework/context.h"
#include "plant/model/planar_setup.h"
#include "plant/mujoco/mujoco_plant.h"
#include "plant/simbody/simbody_plant.h"

namespace iac {
namespace {

TEST(MakePlant, BuildsEitherPlantAtTheSameInitialState) {
  RobotParameters parameters = RobotParameters::Paper();
  parameters.payload_mass = 200.0;
  const RobotSetup setup = PlanarSetup(parameters, 0.5);
  Eigen::VectorXd q0(5), v0(5);
  q0 << 0.1, 0.2, -0.3, 0.4, 1.9;
  v0 << 0.05, -0.1, 0.02, 0.3, -0.2;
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

}  // namespace
}  // namespace iac
