#include "framework/port.h"

#include <gtest/gtest.h>

#include "framework/diagram_builder.h"
#include "framework/leaf_block.h"
#include "framework/primitives/constant.h"

namespace iac {
namespace {

/// y = a - b, with the inputs declared in either order. Before port handles, a block read
/// `context.input(0) - context.input(1)`, so declaring "b" first silently computed b - a.
class Difference : public LeafBlock {
 public:
  Difference(std::string name, bool a_first) : LeafBlock(std::move(name)) {
    if (a_first) {
      a_ = &DeclareInput("a", 1);
      b_ = &DeclareInput("b", 1);
    } else {
      b_ = &DeclareInput("b", 1);
      a_ = &DeclareInput("a", 1);
    }
    DeclareOutput("y", 1, &Difference::CalcY);
  }

 private:
  void CalcY(const BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) const {
    y = a_->Eval(context) - b_->Eval(context);
  }
  const InputPort* a_;
  const InputPort* b_;
};

double Evaluate(bool a_first) {
  DiagramBuilder builder("d");
  auto& a = builder.Add<Constant>("a", Eigen::VectorXd::Constant(1, 5.0));
  auto& b = builder.Add<Constant>("b", Eigen::VectorXd::Constant(1, 2.0));
  auto& difference = builder.Add<Difference>("difference", a_first);
  builder.Connect(a.output("y"), difference.input("a"));
  builder.Connect(b.output("y"), difference.input("b"));
  auto diagram = builder.Build();
  return diagram->CreateDefaultContext()->Eval(difference.output("y"))[0];
}

TEST(InputPortTest, AReorderedDeclarationReadsTheSameSignals) {
  EXPECT_EQ(Evaluate(true), 3.0);
  EXPECT_EQ(Evaluate(false), 3.0);
}

/// Reads another block's input port with its own context: a misuse that must not read
/// whatever sits at that index.
class Thief : public LeafBlock {
 public:
  Thief(std::string name, const InputPort& stolen) : LeafBlock(std::move(name)) {
    DeclareInput("u", 1);
    DeclareOutput("y", 1, [stolen = &stolen](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
      y = stolen->Eval(c);
    });
  }
};

TEST(InputPortTest, AnotherBlocksPortCannotBeReadFromThisContext) {
  Difference victim("victim", true);
  Thief thief("thief", victim.input("a"));
  auto context = thief.CreateDefaultContext();
  context->FixInput(0, Eigen::VectorXd::Constant(1, 1.0));
  try {
    context->Eval(thief.output("y"));
    FAIL() << "expected a logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "input 'victim.a' read from the context of block 'thief'");
  }
}

/// Output "M": a 2 x 3 matrix M(i, j) = 10 i + j; output "sum": the sum of row 1 of its
/// matrix input, to read the column-major layout back.
class MatrixSource : public LeafBlock {
 public:
  explicit MatrixSource(std::string name) : LeafBlock(std::move(name)) {
    DeclareMatrixOutput(
        "M", 2, 3,
        [](const BlockContext&, Eigen::Map<Eigen::MatrixXd> M) {
          for (int i = 0; i < 2; ++i) {
            for (int j = 0; j < 3; ++j) M(i, j) = 10 * i + j;
          }
        },
        Feedthrough::None());
  }
};

class MatrixReader : public LeafBlock {
 public:
  MatrixReader(std::string name, int rows, int cols) : LeafBlock(std::move(name)) {
    const InputPort& M = DeclareMatrixInput("M", rows, cols);
    DeclareOutput("row1", cols, [M = &M](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
      y = M->EvalMatrix(c).row(1).transpose();
    });
  }
};

TEST(InputPortTest, MatrixPortsCarryColumnMajorMatricesOfTheirShape) {
  DiagramBuilder builder("m");
  auto& source = builder.Add<MatrixSource>("source");
  auto& reader = builder.Add<MatrixReader>("reader", 2, 3);
  builder.Connect(source.output("M"), reader.input("M"));
  auto diagram = builder.Build();
  auto context = diagram->CreateDefaultContext();
  EXPECT_EQ(source.output("M").rows(), 2);
  EXPECT_EQ(source.output("M").cols(), 3);
  EXPECT_EQ(context->Eval(reader.output("row1")), Eigen::Vector3d(10, 11, 12));
  // Column-major: element (i, j) at i + 2 j.
  EXPECT_EQ(context->Eval(source.output("M"))[1], 10.0);
  EXPECT_EQ(context->Eval(source.output("M"))[2], 1.0);
  EXPECT_EQ(context->EvalMatrix(source.output("M"))(1, 2), 12.0);
}

TEST(InputPortTest, MatrixShapesMustMatchToConnect) {
  DiagramBuilder builder("m");
  auto& source = builder.Add<MatrixSource>("source");
  auto& reader = builder.Add<MatrixReader>("reader", 3, 2);
  try {
    builder.Connect(source.output("M"), reader.input("M"));
    FAIL() << "expected a shape mismatch";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(
        e.what(),
        "Connect: shape mismatch: output 'source.M' is 2 x 3 but input 'reader.M' is 3 x 2");
  }
}

}  // namespace
}  // namespace iac
