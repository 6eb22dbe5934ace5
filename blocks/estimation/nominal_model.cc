#include "blocks/estimation/nominal_model.h"

#include <cstdint>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "plant/model/reduced_dynamics.h"
#include "plant/model/task_kinematics.h"

namespace iac {

class NominalModel::Scratch : public BlockScratch {
 public:
  Scratch(int nb, int n)
      : dynamics(ReducedDynamics::Sized(nb, n)),
        x(n * (n + 1)),
        x_extended((n + nb) * (n + 1)),
        HsmM(nb, n + 1),
        ldlt(nb) {}
  std::uint64_t epoch = 0;
  ReducedDynamics dynamics;
  Eigen::VectorXd x, x_extended;
  Eigen::MatrixXd HsmM;  // H_sm [M | b], nb x (n+1)
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
};

NominalModel::NominalModel(std::string name, const RobotSetup& setup)
    : LeafBlock(std::move(name)), model_(setup), n_(model_.num_joints()), nb_(model_.num_base_v()) {
  q_ = &DeclareInput("q", model_.num_q());
  v_ = &DeclareInput("v", model_.num_v());
  DeclareMatrixOutput("H", n_, n_,
                      [this](const BlockContext& context, Eigen::Map<Eigen::MatrixXd> out) {
                        out = Update(context).dynamics.H_m;
                      });
  DeclareOutput("V", n_, [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> out) {
    out = Update(context).dynamics.V_m;
  });
  DeclareMatrixOutput(
      "x", n_ + 1, n_, [this](const BlockContext& context, Eigen::Map<Eigen::MatrixXd> out) {
        out = Eigen::Map<const Eigen::MatrixXd>(Update(context).x.data(), n_ + 1, n_);
      });
  DeclareMatrixOutput("x_extended", n_ + 1, n_ + nb_,
                      [this](const BlockContext& context, Eigen::Map<Eigen::MatrixXd> out) {
                        out = Eigen::Map<const Eigen::MatrixXd>(Update(context).x_extended.data(),
                                                                n_ + 1, n_ + nb_);
                      });
}

std::unique_ptr<BlockScratch> NominalModel::AllocateScratch() const {
  return std::make_unique<Scratch>(nb_, n_);
}

const NominalModel::Scratch& NominalModel::Update(const BlockContext& context) const {
  auto& s = context.scratch<Scratch>();
  if (s.epoch == context.epoch()) return s;
  const Eigen::VectorXd& q = q_->Eval(context);
  const Eigen::VectorXd& v = v_->Eval(context);
  model_.CalcReducedDynamics(q, v, &s.dynamics);
  model_.CalcGeneralizedParameters(q, v, &s.x);
  // The base rows: [M_s | b_s] = -H_ss^-1 (H_sm [M | b] + [0 | V_s]).
  const int r = n_ + 1;
  s.x_extended.head(n_ * r) = s.x;
  if (nb_ > 0) {
    const Eigen::Map<const Eigen::MatrixXd> X(s.x.data(), r, n_);  // column i = row i of [M | b]
    s.HsmM.noalias() = s.dynamics.H_sm * X.transpose();
    s.HsmM.col(n_) += s.dynamics.V_s;
    s.ldlt.compute(s.dynamics.H_ss);
    s.ldlt.solveInPlace(s.HsmM);
    for (int j = 0; j < r; ++j) {
      for (int i = 0; i < nb_; ++i) s.x_extended((n_ + i) * r + j) = -s.HsmM(i, j);
    }
  }
  s.epoch = context.epoch();
  return s;
}

void NominalModel::CheckState(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  if (q.size() != model_.num_q() || v.size() != model_.num_v() || !q.allFinite() ||
      !v.allFinite()) {
    throw std::invalid_argument("NominalModel '" + path() + "': q and v must be finite of sizes " +
                                std::to_string(model_.num_q()) + " and " +
                                std::to_string(model_.num_v()) + ", got sizes " +
                                std::to_string(q.size()) + " and " + std::to_string(v.size()));
  }
}

Eigen::VectorXd NominalModel::JointEstimate(const Eigen::VectorXd& q,
                                            const Eigen::VectorXd& v) const {
  CheckState(q, v);
  Eigen::VectorXd x;
  model_.CalcGeneralizedParameters(q, v, &x);
  return x;
}

Eigen::VectorXd NominalModel::JointAndBaseEstimate(const Eigen::VectorXd& q,
                                                   const Eigen::VectorXd& v) const {
  CheckState(q, v);
  ReducedDynamics dyn = ReducedDynamics::Sized(nb_, n_);
  model_.CalcReducedDynamics(q, v, &dyn);
  const Eigen::MatrixXd M = dyn.H_m.inverse();
  const Eigen::VectorXd b = -M * dyn.V_m;
  Eigen::MatrixXd M_s = Eigen::MatrixXd::Zero(nb_, n_);
  Eigen::VectorXd b_s = Eigen::VectorXd::Zero(nb_);
  if (nb_ > 0) {
    const auto Hss = dyn.H_ss.ldlt();
    M_s = -Hss.solve(dyn.H_sm * M);
    b_s = -Hss.solve(dyn.H_sm * b + dyn.V_s);
  }
  const int r = n_ + 1;
  Eigen::VectorXd x((n_ + nb_) * r);
  for (int i = 0; i < n_; ++i) {
    x.segment(i * r, n_) = M.row(i).transpose();
    x(i * r + n_) = b(i);
  }
  for (int i = 0; i < nb_; ++i) {
    x.segment((n_ + i) * r, n_) = M_s.row(i).transpose();
    x((n_ + i) * r + n_) = b_s(i);
  }
  return x;
}

Eigen::VectorXd NominalModel::TaskEstimate(const Eigen::VectorXd& q,
                                           const Eigen::VectorXd& v) const {
  const Eigen::VectorXd xs = JointAndBaseEstimate(q, v);
  TaskKinematics kin = TaskKinematics::Sized(model_.task_kind(), nb_, n_);
  model_.CalcTaskKinematics(q, v, &kin);
  const int r = n_ + 1, k = model_.task_dimension();
  const Eigen::Map<const Eigen::MatrixXd> X(xs.data(), r, n_ + nb_);  // column j = row j
  Eigen::MatrixXd J(k, n_ + nb_);
  J << kin.J_m, kin.J_s;
  const Eigen::MatrixXd Ad = J * X.transpose();  // k x r = [A | d - bias]
  Eigen::VectorXd x(k * r);
  for (int i = 0; i < k; ++i) {
    x.segment(i * r, r) = Ad.row(i).transpose();
    x(i * r + n_) += kin.bias(i);
  }
  return x;
}

Eigen::VectorXd NominalModel::IdentityEstimate(int num_joints) {
  const int r = num_joints + 1;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(num_joints * r);
  for (int i = 0; i < num_joints; ++i) x(i * r + i) = 1.0;
  return x;
}

}  // namespace iac
