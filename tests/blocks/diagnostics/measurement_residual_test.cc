#include "blocks/diagnostics/measurement_residual.h"

#include <gtest/gtest.h>

namespace iac {
namespace {

TEST(MeasurementResidualTest, IsZMinusCXbarRowByRow) {
  // Two rows, two torques: x_i = [m_i1, m_i2, b_i] (eq. 19).
  MeasurementResidual residual("r", 2, 2);
  auto context = residual.CreateDefaultContext();
  const Eigen::Vector2d u(2.0, -1.0), z(5.0, 0.5);
  Eigen::VectorXd xbar(6);
  xbar << 1.0, 0.5, 0.25, -0.5, 2.0, 1.0;
  context->FixInput(0, u);
  context->FixInput(1, z);
  context->FixInput(2, xbar);
  // Row 1: 5 - (2 - 0.5 + 0.25) = 3.25; row 2: 0.5 - (-1 - 2 + 1) = 2.5.
  EXPECT_EQ(context->Eval(residual.output("residual")), Eigen::Vector2d(3.25, 2.5));
}

TEST(MeasurementResidualTest, VanishesForTheTrueParameters) {
  MeasurementResidual residual("r", 2, 3);
  auto context = residual.CreateDefaultContext();
  Eigen::MatrixXd Mb(3, 3);  // [M | b], rows x_i
  Mb << 0.1, 0.2, 0.3, -0.4, 0.5, 0.6, 0.7, -0.8, 0.9;
  const Eigen::Vector2d u(3.0, 4.0);
  const Eigen::Vector3d z = Mb.leftCols(2) * u + Mb.col(2);
  const Eigen::MatrixXd xbar = Mb.transpose();  // column i = x_i
  context->FixInput(residual.input("u"), u);
  context->FixInput(residual.input("z"), z);
  context->FixInput(residual.input("xbar"), Eigen::VectorXd(xbar.reshaped()));
  EXPECT_LT(context->Eval(residual.output("residual")).norm(), 1e-15);
}

}  // namespace
}  // namespace iac
