#include "blocks/estimation/inverse_estimate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace iac {
namespace {

Eigen::VectorXd Pack(const Eigen::MatrixXd& M, const Eigen::VectorXd& b) {
  const int n = static_cast<int>(b.size());
  Eigen::VectorXd x(n * (n + 1));
  for (int i = 0; i < n; ++i) {
    x.segment(i * (n + 1), n) = M.row(i).transpose();
    x(i * (n + 1) + n) = b(i);
  }
  return x;
}

TEST(InverseEstimate, InactiveForAWellConditionedEstimate) {
  const Eigen::Matrix3d M =
      (Eigen::Matrix3d() << 2.0, 0.3, 0.1, 0.3, 1.0, -0.2, 0.1, -0.2, 0.5).finished();
  const Eigen::Vector3d b(0.4, -1.0, 0.25);
  for (auto symmetry : {InverseSymmetry::kKeepSkew, InverseSymmetry::kSymmetrize}) {
    InverseEstimate inverse("inverse", 3, 1e-3, symmetry);
    auto context = inverse.CreateDefaultContext();
    context->FixInput(inverse.input("xbar"), Pack(M, b));
    const Eigen::MatrixXd H = Eigen::MatrixXd(context->EvalMatrix(inverse.output("H")));
    EXPECT_LT((H * M - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_LT((H - H.transpose()).norm(), 1e-12);
    // V = -H b (eq. 9), so H qdd + V = u reproduces qdd = M u + b.
    EXPECT_LT((context->Eval(inverse.output("V")) + M.inverse() * b).norm(), 1e-12);
    EXPECT_EQ(context->Eval(inverse.output("floored"))(0), 0.0);
    EXPECT_LT((Eigen::MatrixXd(context->EvalMatrix(inverse.output("M"))) - M).norm(), 1e-12);
    EXPECT_EQ(context->Eval(inverse.output("b")), Eigen::VectorXd(b));
  }
}

TEST(InverseEstimate, FloorKeepsMAboveAlpha) {
  // Symmetric part with eigenvalues 1.5, -0.5 (indefinite) plus a skew part.
  const Eigen::Matrix2d S = (Eigen::Matrix2d() << 0.5, 1.0, 1.0, 0.5).finished();
  const Eigen::Matrix2d K = (Eigen::Matrix2d() << 0.0, 0.3, -0.3, 0.0).finished();
  const Eigen::Vector2d b(1.0, 2.0);
  const double alpha = 0.01;
  for (auto symmetry : {InverseSymmetry::kKeepSkew, InverseSymmetry::kSymmetrize}) {
    InverseEstimate inverse("inverse", 2, alpha, symmetry);
    auto context = inverse.CreateDefaultContext();
    context->FixInput(inverse.input("xbar"), Pack(S + K, b));
    EXPECT_EQ(context->Eval(inverse.output("floored"))(0), 1.0);
    const Eigen::MatrixXd Mf = Eigen::MatrixXd(context->EvalMatrix(inverse.output("M")));
    const Eigen::Matrix2d Sf = 0.5 * (Mf + Mf.transpose());
    const Eigen::Vector2d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(Sf).eigenvalues();
    EXPECT_NEAR(l(0), alpha, 1e-12);  // raised to the floor
    EXPECT_NEAR(l(1), 1.5, 1e-12);    // untouched
    // Skew part kept or dropped as asked.
    const Eigen::Matrix2d skew = 0.5 * (Mf - Mf.transpose());
    EXPECT_LT(
        (skew - (symmetry == InverseSymmetry::kKeepSkew ? K : Eigen::Matrix2d::Zero())).norm(),
        1e-12);
    const Eigen::MatrixXd H = Eigen::MatrixXd(context->EvalMatrix(inverse.output("H")));
    EXPECT_LT((H * Mf - Eigen::Matrix2d::Identity()).norm(), 1e-10);
    EXPECT_LT((context->Eval(inverse.output("V")) + H * b).norm(), 1e-10);
    // x^T Mf x >= alpha |x|^2 for every x.
    for (double a = 0.0; a < M_PI; a += 0.01) {
      const Eigen::Vector2d x(std::cos(a), std::sin(a));
      EXPECT_GE(x.dot(Mf * x), alpha * (1.0 - 1e-9));
    }
  }
}

TEST(InverseEstimate, AlphaIsAContextParameter) {
  InverseEstimate inverse("inverse", 2);
  auto context = inverse.CreateDefaultContext();
  context->FixInput(inverse.input("xbar"),
                    Pack(Eigen::Matrix2d::Identity() * 0.5, Eigen::Vector2d::Zero()));
  EXPECT_EQ(context->Eval(inverse.output("floored"))(0), 0.0);
  context->SetParameter(inverse, "alpha", Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_EQ(context->Eval(inverse.output("floored"))(0), 1.0);
  EXPECT_LT((Eigen::MatrixXd(context->EvalMatrix(inverse.output("H"))) -
             0.5 * Eigen::Matrix2d::Identity())
                .norm(),
            1e-12);
  EXPECT_THAT([&] { context->SetParameter(inverse, "alpha", Eigen::VectorXd::Constant(1, 0.0)); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::StrEq("parameter 'alpha' of block 'inverse' must be > 0, got 0")));
  EXPECT_THROW(InverseEstimate("bad", 2, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace iac
