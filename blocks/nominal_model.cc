#include "blocks/nominal_model.h"

#include <cstdint>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "plant/end_effector_kinematics.h"
#include "plant/reduced_dynamics.h"

namespace iac {

class NominalModel::Scratch : public BlockScratch {
 public:
  explicit Scratch(int n)
      : dynamics(ReducedDynamics::Sized(n)),
        x(n * (n + 1)),
        x_extended((n + 3) * (n + 1)),
        HsmM(3, n + 1) {}
  std::uint64_t epoch = 0;
  ReducedDynamics dynamics;
  Eigen::VectorXd x, x_extended;
  Eigen::MatrixXd HsmM;  // H_sm [M | b], 3 x (n+1)
};

NominalModel::NominalModel(std::string name, const RobotParameters& parameters)
    : LeafBlock(std::move(name)), model_(parameters), n_(model_.num_joints()) {
  q_ = &DeclareInput("q", 3 + n_);
  v_ = &DeclareInput("v", 3 + n_);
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
  DeclareMatrixOutput("x_extended", n_ + 1, n_ + 3,
                      [this](const BlockContext& context, Eigen::Map<Eigen::MatrixXd> out) {
                        out = Eigen::Map<const Eigen::MatrixXd>(Update(context).x_extended.data(),
                                                                n_ + 1, n_ + 3);
                      });
}

std::unique_ptr<BlockScratch> NominalModel::AllocateScratch() const {
  return std::make_unique<Scratch>(n_);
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
  const Eigen::Map<const Eigen::MatrixXd> X(s.x.data(), r, n_);  // column i = row i of [M | b]
  s.HsmM.noalias() = s.dynamics.H_sm * X.transpose();
  s.HsmM.col(n_) += s.dynamics.V_s;
  const Eigen::Matrix3d H_ss = s.dynamics.H_ss;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(H_ss);
  s.x_extended.head(n_ * r) = s.x;
  for (int j = 0; j < r; ++j) {
    const Eigen::Vector3d column = -ldlt.solve(Eigen::Vector3d(s.HsmM.col(j)));
    for (int i = 0; i < 3; ++i) s.x_extended((n_ + i) * r + j) = column(i);
  }
  s.epoch = context.epoch();
  return s;
}

void NominalModel::CheckState(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  if (q.size() != 3 + n_ || v.size() != 3 + n_ || !q.allFinite() || !v.allFinite()) {
    throw std::invalid_argument("NominalModel '" + path() + "': q and v must be finite of size " +
                                std::to_string(3 + n_) + ", got sizes " + std::to_string(q.size()) +
                                " and " + std::to_string(v.size()));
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
  ReducedDynamics dyn = ReducedDynamics::Sized(n_);
  model_.CalcReducedDynamics(q, v, &dyn);
  const Eigen::MatrixXd M = dyn.H_m.inverse();
  const Eigen::VectorXd b = -M * dyn.V_m;
  const auto Hss = dyn.H_ss.ldlt();
  const Eigen::MatrixXd M_s = -Hss.solve(dyn.H_sm * M);
  const Eigen::VectorXd b_s = -Hss.solve(dyn.H_sm * b + dyn.V_s);
  const int r = n_ + 1;
  Eigen::VectorXd x((n_ + 3) * r);
  for (int i = 0; i < n_; ++i) {
    x.segment(i * r, n_) = M.row(i).transpose();
    x(i * r + n_) = b(i);
  }
  for (int i = 0; i < 3; ++i) {
    x.segment((n_ + i) * r, n_) = M_s.row(i).transpose();
    x((n_ + i) * r + n_) = b_s(i);
  }
  return x;
}

Eigen::VectorXd NominalModel::EndEffectorEstimate(const Eigen::VectorXd& q,
                                                  const Eigen::VectorXd& v) const {
  const Eigen::VectorXd xs = JointAndBaseEstimate(q, v);
  EndEffectorKinematics kin = EndEffectorKinematics::Sized(n_);
  model_.CalcEndEffector(q, v, &kin);
  const int r = n_ + 1;
  const Eigen::Map<const Eigen::MatrixXd> X(xs.data(), r, n_ + 3);  // column j = row j
  Eigen::MatrixXd J(2, n_ + 3);
  J << kin.J_m, kin.J_s;
  const Eigen::MatrixXd Ad = J * X.transpose();  // 2 x r = [A | d - bias]
  Eigen::VectorXd x(2 * r);
  for (int i = 0; i < 2; ++i) x.segment(i * r, r) = Ad.row(i).transpose();
  x(n_) += kin.bias(0);
  x(r + n_) += kin.bias(1);
  return x;
}

Eigen::VectorXd NominalModel::IdentityEstimate(int num_joints) {
  const int r = num_joints + 1;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(num_joints * r);
  for (int i = 0; i < num_joints; ++i) x(i * r + i) = 1.0;
  return x;
}

}  // namespace iac
