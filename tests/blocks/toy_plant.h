#pragma once

// Test helper: a double integrator with constant generalized parameters,
// qdd = M u + b, i.e. H = M^-1 and V = -H b exactly (eqs. 7-9).

#include <string>

#include <Eigen/Core>

#include "framework/leaf_block.h"

namespace iac::testing {

/// Input "u" (n); continuous state [q; v]; outputs "q", "v" (state only) and "qdd" = M u + b
/// (feedthrough). The true x of eq. (13) is x().
class ToyPlant : public LeafBlock {
 public:
  ToyPlant(std::string name, const Eigen::MatrixXd& M, const Eigen::VectorXd& b,
           const Eigen::VectorXd& q0, const Eigen::VectorXd& v0)
      : LeafBlock(std::move(name)), M_(M), b_(b), n_(static_cast<int>(b.size())) {
    u_ = &DeclareInput("u", n_);
    q_ = &DeclareContinuousState("q", q0);
    v_ = &DeclareContinuousState("v", v0);
    DeclareOutput(
        "q", n_, [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) { y = q_->Get(c); },
        Feedthrough::None());
    DeclareOutput(
        "v", n_, [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) { y = v_->Get(c); },
        Feedthrough::None());
    DeclareOutput("qdd", n_, [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
      y.noalias() = M_ * u_->Eval(c);
      y += b_;
    });
  }

  void CalcTimeDerivatives(const BlockContext& c, Eigen::Ref<Eigen::VectorXd> xdot) const override {
    q_->Derivative(xdot) = v_->Get(c);
    auto v_dot = v_->Derivative(xdot);
    v_dot.noalias() = M_ * u_->Eval(c);  // noalias: no heap temporary
    v_dot += b_;
  }

  /// [m_1; b_1; ...; m_n; b_n].
  Eigen::VectorXd x() const {
    Eigen::VectorXd x(n_ * (n_ + 1));
    for (int i = 0; i < n_; ++i) {
      x.segment(i * (n_ + 1), n_) = M_.row(i).transpose();
      x(i * (n_ + 1) + n_) = b_(i);
    }
    return x;
  }
  const Eigen::MatrixXd& M() const { return M_; }
  const Eigen::VectorXd& b() const { return b_; }

 private:
  Eigen::MatrixXd M_;
  Eigen::VectorXd b_;
  int n_;
  const InputPort* u_;
  const StateGroup* q_;
  const StateGroup* v_;
};

}  // namespace iac::testing
