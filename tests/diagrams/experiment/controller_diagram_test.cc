#include "diagrams/experiment/controller_diagram.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "blocks/control/extended_operational_space_computed_torque.h"
#include "blocks/control/operational_space_computed_torque.h"
#include "blocks/estimation/nominal_model.h"
#include "diagrams/scenario/scenario_setup.h"
#include "tests/diagrams/shipped_scenario.h"

namespace iac {
namespace {

std::unique_ptr<Diagram> ControllerOf(const Scenario& s) {
  const auto robot = ScenarioRobot(s);
  return MakeControllerDiagram(s, NominalSetup(s, *robot), InitialQ(s, *robot),
                               InitialV(s, *robot));
}

// The model's engine: controller.model.engine, else the plant's; one model for the nominal
// model block and the law.
TEST(ControllerDiagram, TheModelRunsOnTheEngineTheScenarioChooses) {
  struct Expected {
    std::vector<std::string> sets;
    PlantEngine engine;
  };
  const std::vector<Expected> cases = {
      {{}, PlantEngine::kSimbody},
      {{"plant.engine=mujoco"}, PlantEngine::kMujoco},
      {{"plant.engine=mujoco", "controller.model.engine=simbody"}, PlantEngine::kSimbody},
      {{"controller.model.engine=mujoco"}, PlantEngine::kMujoco},
  };
  for (const Expected& c : cases) {
    const auto controller = ControllerOf(testing::ShippedScenario("fig3", c.sets));
    const auto& model = dynamic_cast<const NominalModel&>(controller->child("model"));
    const auto& law = dynamic_cast<const OperationalSpaceComputedTorque&>(controller->child("law"));
    EXPECT_EQ(model.model().engine(), c.engine) << ::testing::PrintToString(c.sets);
    EXPECT_EQ(&law.model(), &model.model()) << "one model for the controller";
  }
}

TEST(ControllerDiagram, TheComposedExtendedLawQueriesTheChosenEngine) {
  const auto controller =
      ControllerOf(testing::ShippedScenario("planar3-iac-composed", {"plant.engine=mujoco"}));
  const auto& law =
      dynamic_cast<const ExtendedOperationalSpaceComputedTorque&>(controller->child("law"));
  ASSERT_FALSE(law.is_direct());
  EXPECT_EQ(law.model().engine(), PlantEngine::kMujoco);
}

}  // namespace
}  // namespace iac
