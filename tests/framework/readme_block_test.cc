// The block of framework/README.md, verbatim, so the README's example keeps compiling and
// doing what it says.

#include <gtest/gtest.h>

#include "framework/leaf_block.h"
#include "framework/simulator.h"

namespace {

/// total += gain * u every `period` s; output "total" (n) and "samples" (1).
class SampleSum : public iac::LeafBlock {
 public:
  SampleSum(std::string name, int n, double period) : LeafBlock(std::move(name)) {
    u_ = &DeclareInput("u", n);  // a port handle
    gain_ = &DeclareScalarParameter("gain", 1.0, iac::ParameterSign::kPositive);
    total_ = &DeclareDiscreteState("total", Eigen::VectorXd::Zero(n));  // a state group
    samples_ = &DeclareDiscreteValue<int>("samples", 0);                // a typed value
    DeclareOutput("total", n, &SampleSum::CalcTotal, iac::Feedthrough::None());
    DeclarePeriodicEvent("sample", period, 0.0, Bind(&SampleSum::Sample));
  }
  const iac::DiscreteValue<int>& samples() const { return *samples_; }

 private:
  void CalcTotal(const iac::BlockContext& context, Eigen::Ref<Eigen::VectorXd> y) const {
    y = total_->Get(context);
  }
  void Sample(const iac::BlockContext& pre, iac::StateUpdate& next) const {
    total_->Mutable(next) += gain_->Scalar(pre) * u_->Eval(pre);
    samples_->Set(next, samples_->Get(pre) + 1);
  }

  const iac::InputPort* u_;
  const iac::Parameter* gain_;
  const iac::StateGroup* total_;
  const iac::DiscreteValue<int>* samples_;
};

TEST(ReadmeBlockTest, TheReadmesBlockSamplesAndSums) {
  SampleSum block("sum", 2, 0.5);
  auto context = block.CreateDefaultContext();
  context->FixInput(block.input("u"), Eigen::Vector2d(1.0, -2.0));
  context->SetParameter(block, "gain", Eigen::VectorXd::Constant(1, 3.0));
  iac::Simulator simulator(block, std::move(context));
  ASSERT_TRUE(simulator.AdvanceTo(2.0).reached_end());  // samples at 0, 0.5, 1, 1.5, 2
  EXPECT_EQ(simulator.context().Eval(block.output("total")), Eigen::Vector2d(15.0, -30.0));
  EXPECT_EQ(block.samples().Get(simulator.context().block_context(block)), 5);
}

}  // namespace
