#include "blocks/estimation/nominal_model.h"

#include <cstdint>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "plant/make_dynamics_model.h"
#include "plant/model/reduced_dynamics.h"
#include "plant/model/task_kinematics.h"

namespace iac {

class NominalModel::Scratch : public BlockScratch {
 public:
  Scratch(const DynamicsModel& model, int nb, int n)
      : data(model.MakeData()),
        dynamics(ReducedDynamics::Sized(nb, n)),
        x(n * (n + 1)),
        x_extended((n + nb) * (n + 1)),
        HsmM(nb, n + 1),
        ldlt(nb) {}
  std::uint64_t epoch = 0;
  DynamicsModelData data;
  ReducedDynamics dynamics;
  Eigen::VectorXd x, x_extended;
  Eigen::MatrixXd HsmM;  // H_sm [M | b], nb x (n+1)
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
};

NominalModel::NominalModel(std::string name, const RobotSetup& setup)
    : NominalModel(std::move(name), MakeDynamicsModel(setup, PlantEngine::kSimbody)) {}

NominalModel::NominalModel(std::string name, std::shared_ptr<const DynamicsModel> model)
    : LeafBlock(std::move(name)),
      model_(std::move(model)),
      n_(model_->num_joints()),
      nb_(model_->num_base_v()) {
  q_ = &DeclareInput("q", model_->num_q());
  v_ = &DeclareInput("v", model_->num_v());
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
  return std::make_unique<Scratch>(*model_, nb_, n_);
}

const NominalModel::Scratch& NominalModel::Update(const BlockContext& context) const {
  auto& s = context.scratch<Scratch>();
  if (s.epoch == context.epoch()) return s;
  const Eigen::VectorXd& q = q_->Eval(context);
  const Eigen::VectorXd& v = v_->Eval(context);
  model_->CalcReducedDynamics(s.data, q, v, &s.dynamics);
  model_->CalcGeneralizedParameters(s.data, q, v, &s.x);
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

namespace {

void CheckState(const DynamicsModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  if (q.size() != model.num_q() || v.size() != model.num_v() || !q.allFinite() || !v.allFinite()) {
    throw std::invalid_argument("initial estimate: q and v must be finite of sizes " +
                                std::to_string(model.num_q()) + " and " +
                                std::to_string(model.num_v()) + ", got sizes " +
                                std::to_string(q.size()) + " and " + std::to_string(v.size()));
  }
}

}  // namespace

Eigen::VectorXd JointEstimate(const DynamicsModel& model, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& v) {
  CheckState(model, q, v);
  Eigen::VectorXd x;
  DynamicsModelData data = model.MakeData();
  model.CalcGeneralizedParameters(data, q, v, &x);
  return x;
}

Eigen::VectorXd JointAndBaseEstimate(const DynamicsModel& model, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& v) {
  CheckState(model, q, v);
  const int n = model.num_joints(), nb = model.num_base_v();
  ReducedDynamics dyn = ReducedDynamics::Sized(nb, n);
  DynamicsModelData data = model.MakeData();
  model.CalcReducedDynamics(data, q, v, &dyn);
  const Eigen::MatrixXd M = dyn.H_m.inverse();
  const Eigen::VectorXd b = -M * dyn.V_m;
  Eigen::MatrixXd M_s = Eigen::MatrixXd::Zero(nb, n);
  Eigen::VectorXd b_s = Eigen::VectorXd::Zero(nb);
  if (nb > 0) {
    const auto Hss = dyn.H_ss.ldlt();
    M_s = -Hss.solve(dyn.H_sm * M);
    b_s = -Hss.solve(dyn.H_sm * b + dyn.V_s);
  }
  const int r = n + 1;
  Eigen::VectorXd x((n + nb) * r);
  for (int i = 0; i < n; ++i) {
    x.segment(i * r, n) = M.row(i).transpose();
    x(i * r + n) = b(i);
  }
  for (int i = 0; i < nb; ++i) {
    x.segment((n + i) * r, n) = M_s.row(i).transpose();
    x((n + i) * r + n) = b_s(i);
  }
  return x;
}

Eigen::VectorXd TaskEstimate(const DynamicsModel& model, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& v) {
  const Eigen::VectorXd xs = JointAndBaseEstimate(model, q, v);
  const int n = model.num_joints(), nb = model.num_base_v();
  TaskKinematics kin = TaskKinematics::Sized(model.task_kind(), nb, n);
  DynamicsModelData data = model.MakeData();
  model.CalcTaskKinematics(data, q, v, &kin);
  const int r = n + 1, k = model.task_dimension();
  const Eigen::Map<const Eigen::MatrixXd> X(xs.data(), r, n + nb);  // column j = row j
  Eigen::MatrixXd J(k, n + nb);
  J << kin.J_m, kin.J_s;
  const Eigen::MatrixXd Ad = J * X.transpose();  // k x r = [A | d - bias]
  Eigen::VectorXd x(k * r);
  for (int i = 0; i < k; ++i) {
    x.segment(i * r, r) = Ad.row(i).transpose();
    x(i * r + n) += kin.bias(i);
  }
  return x;
}

}  // namespace iac
