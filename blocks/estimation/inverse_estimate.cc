#include "blocks/estimation/inverse_estimate.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "framework/numerical_failure.h"

namespace iac {

class InverseEstimate::Scratch : public BlockScratch {
 public:
  explicit Scratch(int n)
      : eig(n),
        llt(n),
        lu(n),
        M(n, n),
        H(n, n),
        Q(n, n),
        Mf(n, n),
        shifted(n, n),
        l(n),
        V(n),
        b(n) {}
  std::uint64_t epoch = 0;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig;
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::MatrixXd M, H, Q, Mf, shifted;
  Eigen::VectorXd l, V, b;
  bool floored = false;
};

InverseEstimate::InverseEstimate(std::string name, int num_joints, double alpha, Symmetry symmetry)
    : LeafBlock(std::move(name)), n_(num_joints), symmetry_(symmetry) {
  if (n_ < 1) {
    throw std::invalid_argument("InverseEstimate '" + path() + "': num_joints must be >= 1, got " +
                                std::to_string(n_));
  }
  xbar_ = &DeclareMatrixInput("xbar", n_ + 1, n_);
  alpha_ = &DeclareScalarParameter("alpha", alpha, ParameterSign::kPositive);
  DeclareMatrixOutput("H", n_, n_,
                      [this](const BlockContext& context, Eigen::Map<Eigen::MatrixXd> out) {
                        out = Update(context).H;
                      });
  DeclareOutput("V", n_, [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> out) {
    out = Update(context).V;
  });
  DeclareMatrixOutput("M", n_, n_,
                      [this](const BlockContext& context, Eigen::Map<Eigen::MatrixXd> out) {
                        out = Update(context).Mf;
                      });
  DeclareOutput("b", n_, [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> out) {
    out = Update(context).b;
  });
  DeclareOutput("floored", 1, [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> out) {
    out(0) = Update(context).floored ? 1.0 : 0.0;
  });
}

std::unique_ptr<BlockScratch> InverseEstimate::AllocateScratch() const {
  return std::make_unique<Scratch>(n_);
}

const InverseEstimate::Scratch& InverseEstimate::Update(const BlockContext& context) const {
  auto& s = context.scratch<Scratch>();
  if (s.epoch == context.epoch()) return s;
  const double alpha = alpha_->Scalar(context);
  const auto xbar = xbar_->EvalMatrix(context);  // column i = [m_i; b_i]
  s.M = xbar.topRows(n_).transpose();
  s.b = xbar.row(n_).transpose();
  // The symmetric part S of Mbar, into Mf.
  s.Mf = s.M;
  s.Mf += s.M.transpose();
  s.Mf *= 0.5;
  // The floor acts iff S - alpha I is not positive definite (S = Mf, the symmetric part).
  // Checking that with a Cholesky factorization keeps the usual case allocation-free;
  // only when the floor acts is S diagonalized (Eigen's eigensolver allocates).
  s.shifted = s.Mf;
  s.shifted.diagonal().array() -= alpha;
  s.llt.compute(s.shifted);
  s.floored = s.llt.info() != Eigen::Success;
  if (s.floored) FloorEigenvalues(alpha, &s);
  if (symmetry_ == Symmetry::kKeepSkew) {
    // Mf = S_f + K with K = (Mbar - Mbar^T) / 2; its symmetric part is >= alpha I, so it
    // is nonsingular.
    s.Mf += 0.5 * s.M;
    s.Mf -= 0.5 * s.M.transpose();
  }
  s.lu.compute(s.Mf);
  s.Q.setIdentity();
  s.H = s.lu.solve(s.Q);
  s.V.noalias() = -s.H * s.b;
  s.epoch = context.epoch();
  return s;
}

void InverseEstimate::FloorEigenvalues(double alpha, Scratch* s) const {
  s->eig.compute(s->Mf);
  if (s->eig.info() != Eigen::Success) {
    throw NumericalFailure("the eigen-decomposition of the symmetric part of Mbar failed");
  }
  s->l = s->eig.eigenvalues().cwiseMax(alpha);
  const auto& Q = s->eig.eigenvectors();
  s->Q = Q * s->l.asDiagonal();
  s->Mf.noalias() = s->Q * Q.transpose();
}

}  // namespace iac
