#include "framework/diagram_builder.h"

#include <gtest/gtest.h>

#include "framework/primitives/adder.h"
#include "framework/primitives/constant.h"
#include "framework/primitives/gain.h"
#include "framework/primitives/integrator.h"
#include "framework/primitives/pass_through.h"
#include "framework/primitives/zero_order_hold.h"

namespace iac {
namespace {

template <class F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(DiagramBuilderTest, SizeMismatchNamesBothPortsAndSizes) {
  DiagramBuilder builder("d");
  auto& a = builder.Add<PassThrough>("a", 2);
  auto& b = builder.Add<PassThrough>("b", 3);
  EXPECT_EQ(ErrorOf([&] { builder.Connect(a.output("y"), b.input("u")); }),
            "Connect: size mismatch: output 'a.y' has size 2 but input 'b.u' has size 3");
}

TEST(DiagramBuilderTest, DuplicateAndEmptyNamesAreRejected) {
  DiagramBuilder builder("d");
  builder.Add<PassThrough>("a", 1);
  EXPECT_EQ(ErrorOf([&] { builder.Add<PassThrough>("a", 1); }),
            "DiagramBuilder 'd': a block named 'a' already exists; block names must be unique");
  EXPECT_EQ(ErrorOf([&] { builder.Add<PassThrough>("", 1); }), "Block: the name must not be empty");
}

TEST(DiagramBuilderTest, UnconnectedInputIsNamedAtBuild) {
  DiagramBuilder builder("d");
  builder.Add<PassThrough>("a", 4);
  EXPECT_EQ(ErrorOf([&] { builder.Build(); }),
            "input port 'a.u' (size 4) is not connected; connect it, export it, or fix it with "
            "FixInput");
}

TEST(DiagramBuilderTest, FixedInputNeedsNoConnection) {
  DiagramBuilder builder("d");
  auto& a = builder.Add<PassThrough>("a", 2);
  builder.FixInput(a.input("u"), Eigen::Vector2d(1, 2));
  EXPECT_EQ(ErrorOf([&] { builder.FixInput(a.input("u"), Eigen::Vector2d(1, 2)); }),
            "input port 'a.u' is already fixed; an input has exactly one source");
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  EXPECT_EQ(context->Eval(a.output("y")), Eigen::Vector2d(1, 2));
}

TEST(DiagramBuilderTest, InputConnectedTwiceIsRejected) {
  DiagramBuilder builder("d");
  auto& a = builder.Add<PassThrough>("a", 1);
  auto& b = builder.Add<PassThrough>("b", 1);
  auto& c = builder.Add<PassThrough>("c", 1);
  builder.Connect(a.output("y"), c.input("u"));
  EXPECT_EQ(ErrorOf([&] { builder.Connect(b.output("y"), c.input("u")); }),
            "input port 'c.u' is already connected to 'a.y'; an input has exactly one source");
}

TEST(DiagramBuilderTest, AlgebraicLoopPrintsTheWholeCycle) {
  DiagramBuilder builder("d");
  auto& sum = builder.Add<Adder>("sum", 2, 1);
  auto& gain = builder.Add<Gain>("k", Eigen::MatrixXd::Identity(1, 1));
  auto& pass = builder.Add<PassThrough>("p", 1);
  builder.FixInput(sum.input("u0"), Eigen::VectorXd::Zero(1));
  builder.Connect(sum.output("y"), gain.input("u"));
  builder.Connect(gain.output("y"), pass.input("u"));
  builder.Connect(pass.output("y"), sum.input("u1"));
  const std::string message = ErrorOf([&] { builder.Build(); });
  EXPECT_EQ(message,
            "algebraic loop: sum.y -> k.u -> k.y -> p.u -> p.y -> sum.u1 -> sum.y (break it with "
            "a block that has no direct feedthrough, e.g. a ZeroOrderHold)");
}

TEST(DiagramBuilderTest, ZeroOrderHoldBreaksTheLoop) {
  DiagramBuilder builder("d");
  auto& sum = builder.Add<Adder>("sum", 2, 1);
  auto& hold = builder.Add<ZeroOrderHold>("hold", 0.1, Eigen::VectorXd::Zero(1));
  builder.FixInput(sum.input("u0"), Eigen::VectorXd::Ones(1));
  builder.Connect(sum.output("y"), hold.input("u"));
  builder.Connect(hold.output("y"), sum.input("u1"));
  auto diagram = builder.Build();
  // The hold's output comes before the adder's in the evaluation order.
  const auto& order = diagram->evaluation_order();
  auto position = [&](const OutputPort& p) {
    return std::find(order.begin(), order.end(), &p) - order.begin();
  };
  EXPECT_LT(position(hold.output("y")), position(sum.output("y")));
}

TEST(DiagramBuilderTest, LoopThroughASubdiagramIsFound) {
  DiagramBuilder inner_builder("inner");
  auto& p = inner_builder.Add<PassThrough>("p", 1);
  auto& integ = inner_builder.Add<Integrator>("i", Eigen::VectorXd::Zero(1));
  inner_builder.ExportInput(p.input("u"), "in");
  inner_builder.ExportInput(integ.input("u"), "in_state");
  inner_builder.ExportOutput(p.output("y"), "direct");
  inner_builder.ExportOutput(integ.output("y"), "state");
  auto inner = inner_builder.Build();
  EXPECT_TRUE(inner->HasDirectFeedthrough(0, 0));
  EXPECT_FALSE(inner->HasDirectFeedthrough(0, 1));
  EXPECT_FALSE(inner->HasDirectFeedthrough(1, 1));

  DiagramBuilder builder("outer");
  auto& sub = builder.AddBlock(std::move(inner));
  auto& gain = builder.Add<Gain>("k", Eigen::MatrixXd::Identity(1, 1));
  builder.Connect(sub.output("direct"), gain.input("u"));
  builder.Connect(gain.output("y"), sub.input("in"));
  builder.Connect(sub.output("state"), sub.input("in_state"));
  EXPECT_EQ(ErrorOf([&] { builder.Build(); }),
            "algebraic loop: inner.direct -> k.u -> k.y -> inner.in -> inner.direct (break it "
            "with a block that has no direct feedthrough, e.g. a ZeroOrderHold)");
}

TEST(DiagramBuilderTest, ExportedInputFansOut) {
  DiagramBuilder builder("d");
  auto& a = builder.Add<Gain>("a", Eigen::MatrixXd::Constant(1, 1, 2.0));
  auto& b = builder.Add<Gain>("b", Eigen::MatrixXd::Constant(1, 1, 3.0));
  EXPECT_EQ(builder.ExportInput(a.input("u"), "u"), 0);
  EXPECT_EQ(builder.ExportInput(b.input("u"), "u"), 0);
  builder.ExportOutput(a.output("y"), "ya");
  builder.ExportOutput(b.output("y"), "yb");
  EXPECT_EQ(ErrorOf([&] { builder.ExportOutput(b.output("y"), "yb"); }),
            "ExportOutput: diagram 'd' already has an output named 'yb'");
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  context->FixInput(0, Eigen::VectorXd::Constant(1, 1.5));
  EXPECT_DOUBLE_EQ(context->Eval(diagram->output("ya"))[0], 3.0);
  EXPECT_DOUBLE_EQ(context->Eval(diagram->output("yb"))[0], 4.5);
}

TEST(DiagramBuilderTest, PortsOfOtherBuildersAndReuseAfterBuildAreRejected) {
  DiagramBuilder one("one"), two("two");
  auto& a = one.Add<PassThrough>("a", 1);
  auto& b = two.Add<PassThrough>("b", 1);
  EXPECT_EQ(ErrorOf([&] { two.Connect(a.output("y"), b.input("u")); }),
            "Connect: port 'a.y' does not belong to a block of diagram 'two'");
  one.FixInput(a.input("u"), Eigen::VectorXd::Zero(1));
  one.Build();
  EXPECT_EQ(ErrorOf([&] { one.Build(); }), "DiagramBuilder: Build() was already called");
}

TEST(DiagramBuilderTest, UnknownPortNamesListTheBlocksPorts) {
  Adder adder("sum", 2, 3);
  EXPECT_EQ(ErrorOf([&] { adder.input("x"); }),
            "block 'sum' has no input port 'x'; its inputs are: u0, u1");
}

}  // namespace
}  // namespace iac
