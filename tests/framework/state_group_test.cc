#include "framework/state_group.h"

#include <gtest/gtest.h>

#include "framework/leaf_block.h"
#include "framework/simulator.h"

namespace iac {
namespace {

/// A discrete block with three groups: a vector "v" (2), a matrix "P" (2 x 2), a flag
/// "armed" and a counter "ticks". Each tick: v += (1, 2), P = 2 P, ticks += 1, and armed
/// flips once ticks reaches 3.
class Groups : public LeafBlock {
 public:
  explicit Groups(std::string name) : LeafBlock(std::move(name)) {
    v_ = &DeclareDiscreteState("v", Eigen::Vector2d(0.5, -1.0));
    P_ = &DeclareDiscreteMatrixState("P", (Eigen::Matrix2d() << 1, 2, 3, 4).finished());
    armed_ = &DeclareDiscreteValue<bool>("armed", false);
    ticks_ = &DeclareDiscreteValue<int>("ticks", 0);
    DeclarePeriodicEvent("tick", 1.0, 1.0, Bind(&Groups::Tick));
  }
  const StateGroup& v() const { return *v_; }
  const StateGroup& P() const { return *P_; }
  const DiscreteValue<bool>& armed() const { return *armed_; }
  const DiscreteValue<int>& ticks() const { return *ticks_; }

 private:
  void Tick(const BlockContext& pre, StateUpdate& next) const {
    v_->Mutable(next) += Eigen::Vector2d(1.0, 2.0);
    P_->MutableMatrix(next) = 2.0 * P_->GetMatrix(pre);
    ticks_->Set(next, ticks_->Get(pre) + 1);
    if (ticks_->Get(pre) + 1 >= 3) armed_->Set(next, true);
  }
  const StateGroup* v_;
  const StateGroup* P_;
  const DiscreteValue<bool>* armed_;
  const DiscreteValue<int>* ticks_;
};

TEST(StateGroupTest, GroupsAreLaidOutInDeclarationOrderWithTheirInitialValues) {
  Groups block("g");
  EXPECT_EQ(block.num_discrete_states(), 2 + 4 + 1 + 1);
  EXPECT_EQ(block.v().offset(), 0);
  EXPECT_EQ(block.P().offset(), 2);
  EXPECT_EQ(block.armed().offset(), 6);
  EXPECT_EQ(block.ticks().offset(), 7);
  Eigen::VectorXd expected(8);
  expected << 0.5, -1.0, 1, 3, 2, 4, 0, 0;  // P column-major
  EXPECT_EQ(block.initial_discrete_state(), expected);
  EXPECT_EQ(&block.state_group("P"), &block.P());
  EXPECT_THROW(block.state_group("Q"), std::invalid_argument);
}

TEST(StateGroupTest, EventsUpdateEachGroupThroughItsHandle) {
  Groups block("g");
  Simulator simulator(block);
  ASSERT_TRUE(simulator.AdvanceTo(2.0).reached_end());
  const BlockContext& c = simulator.context().block_context(block);
  EXPECT_EQ(Eigen::Vector2d(block.v().Get(c)), Eigen::Vector2d(2.5, 3.0));
  EXPECT_EQ(Eigen::Matrix2d(block.P().GetMatrix(c)),
            (Eigen::Matrix2d() << 4, 8, 12, 16).finished());
  EXPECT_EQ(block.ticks().Get(c), 2);
  EXPECT_FALSE(block.armed().Get(c));
  ASSERT_TRUE(simulator.AdvanceTo(3.0).reached_end());
  EXPECT_EQ(block.ticks().Get(c), 3);
  EXPECT_TRUE(block.armed().Get(c));
}

TEST(StateGroupTest, AContextCanBeSetUpThroughTheHandles) {
  Groups block("g");
  auto context = block.CreateDefaultContext();
  const std::uint64_t epoch = context->epoch();
  block.P().MutableMatrix (*context)(0, 1) = 7.0;
  block.ticks().Set(*context, 41);
  EXPECT_GT(context->epoch(), epoch);  // caches invalidated
  const BlockContext& c = context->block_context(block);
  EXPECT_EQ(block.P().GetMatrix(c)(0, 1), 7.0);
  EXPECT_EQ(block.ticks().Get(c), 41);
}

TEST(StateGroupTest, AHandleRejectsAnotherBlocksContext) {
  Groups mine("mine"), other("other");
  auto context = other.CreateDefaultContext();
  try {
    mine.v().Get(context->block_context(other));
    FAIL() << "expected a logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(),
                 "discrete state 'v' of block 'mine' read from the context of block 'other'");
  }
}

class ContinuousGroups : public LeafBlock {
 public:
  explicit ContinuousGroups(std::string name) : LeafBlock(std::move(name)) {
    x_ = &DeclareContinuousState("x", Eigen::Vector2d(1.0, 2.0));
    A_ = &DeclareContinuousMatrixState("A", Eigen::Matrix2d::Identity());
  }
  void CalcTimeDerivatives(const BlockContext& c, Eigen::Ref<Eigen::VectorXd> xdot) const override {
    x_->Derivative(xdot) = -x_->Get(c);                    // x' = -x
    A_->DerivativeMatrix(xdot) = Eigen::Matrix2d::Ones();  // A' = ones
  }
  const StateGroup* x_;
  const StateGroup* A_;
};

TEST(StateGroupTest, DerivativesAreWrittenPerGroup) {
  ContinuousGroups block("c");
  SimulatorConfig config;
  config.fixed_step = 1e-3;
  Simulator simulator(block, nullptr, config);
  ASSERT_TRUE(simulator.AdvanceTo(1.0).reached_end());
  const BlockContext& c = simulator.context().block_context(block);
  EXPECT_NEAR(block.x_->Get(c)[1], 2.0 * std::exp(-1.0), 1e-12);
  EXPECT_NEAR(block.A_->GetMatrix(c)(1, 0), 1.0, 1e-12);
  EXPECT_NEAR(block.A_->GetMatrix(c)(1, 1), 2.0, 1e-12);
  Groups discrete("d");
  Eigen::VectorXd xdot = Eigen::VectorXd::Zero(8);
  EXPECT_THROW(discrete.v().Derivative(xdot), std::logic_error);
}

}  // namespace
}  // namespace iac
