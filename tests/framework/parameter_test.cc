#include "framework/parameter.h"

#include <gtest/gtest.h>

#include "framework/leaf_block.h"

namespace iac {
namespace {

/// y = gain * u with a positive scalar "gain" and a non-negative vector "bias" (added).
class Scaled : public LeafBlock {
 public:
  explicit Scaled(std::string name) : LeafBlock(std::move(name)) {
    const InputPort& u = DeclareInput("u", 2);
    const Parameter& gain = DeclareScalarParameter("gain", 3.0, ParameterSign::kPositive);
    const Parameter& bias =
        DeclareParameter("bias", Eigen::Vector2d(0.0, 1.0), ParameterSign::kNonNegative);
    DeclareOutput(
        "y", 2,
        [u = &u, gain = &gain, bias = &bias](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
          y = gain->Scalar(c) * u->Eval(c) + bias->Eval(c);
        });
  }
};

std::string SetError(Context& context, const Block& block, const char* name,
                     const Eigen::VectorXd& value) {
  try {
    context.SetParameter(block, name, value);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ParameterTest, HandlesReadTheContextsValue) {
  Scaled block("s");
  auto context = block.CreateDefaultContext();
  context->FixInput(0, Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(context->Eval(block.output("y")), Eigen::Vector2d(3.0, 7.0));
  context->SetParameter(block, "gain", Eigen::VectorXd::Constant(1, 0.5));
  EXPECT_EQ(context->Eval(block.output("y")), Eigen::Vector2d(0.5, 2.0));
  EXPECT_EQ(block.parameter("gain").default_value()[0], 3.0);
}

TEST(ParameterTest, SetParameterEnforcesSizeFinitenessAndSign) {
  Scaled block("s");
  auto context = block.CreateDefaultContext();
  EXPECT_EQ(SetError(*context, block, "gain", Eigen::VectorXd::Constant(1, 0.0)),
            "parameter 'gain' of block 's' must be > 0, got 0");
  EXPECT_EQ(SetError(*context, block, "gain", Eigen::VectorXd::Constant(1, -1e-12)),
            "parameter 'gain' of block 's' must be > 0, got -1e-12");
  EXPECT_EQ(SetError(*context, block, "bias", Eigen::Vector2d(1.0, -2.5)),
            "parameter 'bias' of block 's'[1] must be >= 0, got -2.5");
  EXPECT_EQ(SetError(*context, block, "bias", Eigen::Vector2d(1.0, std::nan(""))),
            "parameter 'bias' of block 's'[1] must be finite, got nan");
  EXPECT_EQ(SetError(*context, block, "bias", Eigen::VectorXd::Zero(3)),
            "parameter 'bias' of block 's' has size 2 but the value has size 3");
  EXPECT_NE(SetError(*context, block, "nope", Eigen::VectorXd::Zero(1))
                .find("has no parameter 'nope'; its parameters are: gain, bias"),
            std::string::npos);
  // Nothing was changed by the rejected values.
  EXPECT_EQ(context->parameter(block, "gain")[0], 3.0);
}

class BadDefault : public LeafBlock {
 public:
  BadDefault() : LeafBlock("bad") { DeclareScalarParameter("k0", -1.0, ParameterSign::kPositive); }
};

TEST(ParameterTest, ABadDefaultIsRejectedWhenTheBlockIsBuilt) {
  EXPECT_THROW(BadDefault(), std::invalid_argument);
}

}  // namespace
}  // namespace iac
