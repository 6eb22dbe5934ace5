#include "framework/context.h"

#include <gtest/gtest.h>

#include "framework/diagram_builder.h"
#include "framework/primitives/constant.h"
#include "framework/primitives/gain.h"
#include "framework/primitives/pass_through.h"
#include "tests/framework/test_blocks.h"

namespace iac {
namespace {

/// Counts how often its output is computed.
class CountingPassThrough : public LeafBlock {
 public:
  explicit CountingPassThrough(std::string name) : LeafBlock(std::move(name)) {
    const InputPort& u = DeclareInput("u", 1);
    DeclareOutput("y", 1, [this, &u](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
      ++calls;
      y = u.Eval(c);
    });
  }
  mutable int calls = 0;
};

TEST(ContextTest, OutputsAreCachedUntilSomethingChanges) {
  CountingPassThrough block("p");
  auto context = block.CreateDefaultContext();
  context->FixInput(0, Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_EQ(context->Eval(block.output("y"))[0], 2.0);
  EXPECT_EQ(context->Eval(block.output("y"))[0], 2.0);
  EXPECT_EQ(block.calls, 1);
  context->FixInput(0, Eigen::VectorXd::Constant(1, 3.0));
  EXPECT_EQ(context->Eval(block.output("y"))[0], 3.0);
  EXPECT_EQ(block.calls, 2);
  context->SetTime(1.0);
  context->Eval(block.output("y"));
  EXPECT_EQ(block.calls, 3);
}

TEST(ContextTest, UnfixedRootInputIsANamedError) {
  PassThrough block("p", 2);
  auto context = block.CreateDefaultContext();
  try {
    context->Eval(block.output("y"));
    FAIL() << "expected an error";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(),
                 "input 'p.u' (feeding 'p.u') has no value; call Context::FixInput first");
  }
  EXPECT_THROW(context->FixInput(0, Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

TEST(ContextTest, NestedDiagramsResolveThroughExportedPorts) {
  DiagramBuilder inner_builder("inner");
  auto& gain = inner_builder.Add<Gain>("k", Eigen::MatrixXd::Constant(1, 1, 3.0));
  inner_builder.ExportInput(gain.input("u"), "in");
  inner_builder.ExportOutput(gain.output("y"), "out");
  auto inner = inner_builder.Build();
  EXPECT_TRUE(inner->HasDirectFeedthrough(0, 0));

  DiagramBuilder outer_builder("outer");
  auto& source = outer_builder.Add<Constant>("c", Eigen::VectorXd::Constant(1, 2.0));
  auto& sub = outer_builder.AddBlock(std::move(inner));
  auto& last = outer_builder.Add<Gain>("k", Eigen::MatrixXd::Constant(1, 1, 5.0));
  outer_builder.Connect(source.output("y"), sub.input("in"));
  outer_builder.Connect(sub.output("out"), last.input("u"));
  outer_builder.ExportOutput(last.output("y"), "y");
  auto outer = outer_builder.Build();

  auto context = outer->CreateDefaultContext();
  EXPECT_DOUBLE_EQ(context->Eval(outer->output("y"))[0], 30.0);
  EXPECT_DOUBLE_EQ(context->Eval(sub.output("out"))[0], 6.0);
  EXPECT_EQ(gain.path(), "inner/k");
  EXPECT_EQ(gain.output("y").path(), "inner/k.y");

  // Parameters live in the context: change the constant without rebuilding.
  context->SetParameter(source, "value", Eigen::VectorXd::Constant(1, -1.0));
  EXPECT_DOUBLE_EQ(context->Eval(outer->output("y"))[0], -15.0);
  EXPECT_THROW(context->SetParameter(source, "value", Eigen::VectorXd::Zero(2)),
               std::invalid_argument);
  try {
    context->SetParameter(source, "gain", Eigen::VectorXd::Zero(1));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "block 'c' has no parameter 'gain'; its parameters are: value");
  }
}

TEST(ContextTest, StateViewsAreTheLeavesSegments) {
  DiagramBuilder builder("two");
  auto& a = builder.Add<testing::HarmonicOscillator>("a", 1.0, 1.0, 2.0);
  auto& b = builder.Add<testing::HarmonicOscillator>("b", 1.0, 3.0, 4.0);
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  EXPECT_EQ(context->continuous_state(), Eigen::Vector4d(1, 2, 3, 4));
  context->mutable_continuous_state(b) = Eigen::Vector2d(7, 8);
  EXPECT_EQ(context->continuous_state(a), Eigen::Vector2d(1, 2));
  EXPECT_EQ(context->Eval(b.output("x")), Eigen::Vector2d(7, 8));
  Eigen::VectorXd xdot(4);
  context->CalcTimeDerivatives(xdot);
  EXPECT_EQ(xdot, Eigen::Vector4d(2, -1, 8, -7));
}

TEST(ContextTest, BlocksOutsideTheTreeAreRejected) {
  PassThrough inside("inside", 1), outside("outside", 1);
  auto context = inside.CreateDefaultContext();
  EXPECT_THROW(context->Eval(outside.output("y")), std::invalid_argument);
}

}  // namespace
}  // namespace iac
