#include "diagrams/experiment_config.h"

#include <gtest/gtest.h>

#include "diagrams/experiment_catalog.h"

namespace iac {
namespace {

TEST(ExperimentConfigTest, SetAndGetEveryKey) {
  ExperimentConfig c;
  c.Set("payload_mass", "200");
  EXPECT_EQ(c.payload_mass, 200.0);
  c.Set("law", "extended");
  EXPECT_EQ(c.law, ControlLaw::kExtended);
  c.Set("integrator", "dopri5");
  EXPECT_EQ(c.simulator.integrator, IntegrationScheme::kDormandPrince54);
  c.Set("fixed_step", "5e-4");
  EXPECT_EQ(c.simulator.fixed_step, 5e-4);
  for (const auto& [key, description] : ExperimentConfig::Keys()) {
    EXPECT_FALSE(description.empty()) << key;
    ExperimentConfig d;
    d.Set(key, d.Get(key));  // every key round-trips through its text
    EXPECT_EQ(d.Get(key), ExperimentConfig().Get(key)) << key;
  }
}

TEST(ExperimentConfigTest, BadKeysAndValuesNameWhatIsValid) {
  ExperimentConfig c;
  try {
    c.Set("payload", "1");
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown key 'payload'"), std::string::npos) << what;
    EXPECT_NE(what.find("payload_mass"), std::string::npos) << what;
  }
  EXPECT_THROW(c.Set("k0", "fifty"), std::invalid_argument);
  EXPECT_THROW(c.Set("k0", "50x"), std::invalid_argument);
  EXPECT_THROW(c.Set("k0", "nan"), std::invalid_argument);
  try {
    c.Set("law", "magic");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--set law: expected one of paper, extended, got 'magic'");
  }
}

TEST(ExperimentConfigTest, ValidateRejectsOutOfRangeValues) {
  ExperimentConfig c;
  c.Set("sample_period", "1e-4");  // smaller than the 1e-3 s RK4 step
  EXPECT_THROW(c.Validate(), std::invalid_argument);
  ExperimentConfig d;
  d.Set("payload_mass", "-1");
  EXPECT_THROW(d.Validate(), std::invalid_argument);
}

TEST(ExperimentConfigTest, CatalogHasThePapersExperiments) {
  for (const std::string name : {"fig2", "fig3", "fig4", "fig4b", "fig7", "fig8", "fig4-ext",
                                 "fig4b-ext", "fig7-ext", "fig8-ext"}) {
    EXPECT_EQ(FindExperiment(name).name, name);
  }
  EXPECT_EQ(FindExperiment("fig8").release_time, 0.5);
  EXPECT_EQ(FindExperiment("fig8").payload_mass, 505.0);
  EXPECT_EQ(FindExperiment("fig4b").initial_estimate, InitialEstimate::kIdentity);
  EXPECT_THROW(FindExperiment("fig5"), std::invalid_argument);
}

}  // namespace
}  // namespace iac
