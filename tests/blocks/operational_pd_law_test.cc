#include "blocks/operational_pd_law.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(OperationalPdLaw, ComputesEq50WithPerCoordinateGains) {
  OperationalPdLaw law("pd");
  auto context = law.CreateDefaultContext();
  const Eigen::Vector2d X(1.0, 2.0), Xd(0.5, -0.5), X_d(1.2, 1.7), Xd_d(0.1, 0.2), Xdd_d(-0.3, 0.4);
  context->FixInput(law.input("X"), X);
  context->FixInput(law.input("Xd"), Xd);
  context->FixInput(law.input("X_d"), X_d);
  context->FixInput(law.input("Xd_d"), Xd_d);
  context->FixInput(law.input("Xdd_d"), Xdd_d);
  // Defaults k_p = k_v = 4 (Sec. VI).
  const Eigen::Vector2d expected = Xdd_d - 4.0 * (Xd - Xd_d) - 4.0 * (X - X_d);
  EXPECT_LT((context->Eval(law.output("Xdd_c")) - expected).norm(), 1e-15);
  // Per-coordinate gains through the context.
  context->SetParameter(law, "k_p", Eigen::Vector2d(1.0, 9.0));
  context->SetParameter(law, "k_v", Eigen::Vector2d(2.0, 6.0));
  const Eigen::Vector2d kp(1.0, 9.0), kv(2.0, 6.0);
  const Eigen::Vector2d expected2 = Xdd_d - kv.cwiseProduct(Xd - Xd_d) - kp.cwiseProduct(X - X_d);
  EXPECT_LT((context->Eval(law.output("Xdd_c")) - expected2).norm(), 1e-15);
}

TEST(OperationalPdLaw, DimensionAndValidation) {
  OperationalPdLaw law3("pd3", Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(law3.output("Xdd_c").size(), 3);
  EXPECT_EQ(law3.input("Xdd_d").size(), 3);
  EXPECT_THAT([] { OperationalPdLaw("pd", Eigen::Vector2d(1, 2), Eigen::Vector3d(1, 2, 3)); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("'pd'")));
  EXPECT_THROW(OperationalPdLaw("pd", 0), std::invalid_argument);
}

}  // namespace
}  // namespace iac
