#include "blocks/control/extended_operational_space_computed_torque.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>

#include "plant/make_dynamics_model.h"
#include "plant/model/task_kinematics.h"

namespace iac {

class ExtendedOperationalSpaceComputedTorque::Scratch : public BlockScratch, public Torques {
 public:
  Scratch(const DynamicsModel* model, int n, int k, int nb)
      : Torques(n),
        kin(TaskKinematics::Sized(model ? model->task_kind() : TaskKind::kPosition, nb, n)),
        J(k, n + nb),
        A(k, n),
        d(k),
        r(k),
        pull(n) {
    if (model != nullptr) data.emplace(model->MakeData());
  }
  std::uint64_t epoch = 0;
  std::optional<DynamicsModelData> data;  // the composed form's queries of the model
  TaskKinematics kin;
  Eigen::MatrixXd J;  // [J_m, J_s]: the columns of xbar are joints first, then the base
  Eigen::MatrixXd A;
  Eigen::VectorXd d, r, pull;
};

ExtendedOperationalSpaceComputedTorque::ExtendedOperationalSpaceComputedTorque(
    std::string name, const RobotSetup& nominal, DampedLeastSquares dls,
    const NullSpacePosture::Defaults& posture)
    : ExtendedOperationalSpaceComputedTorque(
          std::move(name), MakeDynamicsModel(nominal, PlantEngine::kSimbody), dls, posture) {}

ExtendedOperationalSpaceComputedTorque::ExtendedOperationalSpaceComputedTorque(
    std::string name, std::shared_ptr<const DynamicsModel> nominal, DampedLeastSquares dls,
    const NullSpacePosture::Defaults& posture)
    : ExtendedOperationalSpaceComputedTorque(std::move(name), nominal, nominal->num_joints(),
                                             nominal->task_dimension(), dls, posture) {}

ExtendedOperationalSpaceComputedTorque::ExtendedOperationalSpaceComputedTorque(
    std::string name, int num_joints, int task_dimension, DampedLeastSquares dls,
    const NullSpacePosture::Defaults& posture)
    : ExtendedOperationalSpaceComputedTorque(std::move(name), nullptr, num_joints, task_dimension,
                                             dls, posture) {}

ExtendedOperationalSpaceComputedTorque::ExtendedOperationalSpaceComputedTorque(
    std::string name, std::shared_ptr<const DynamicsModel> model, int num_joints,
    int task_dimension, DampedLeastSquares dls, const NullSpacePosture::Defaults& posture)
    : OperationalSpaceLaw(std::move(name), "ExtendedOperationalSpaceComputedTorque", num_joints,
                          task_dimension),
      model_(std::move(model)),
      nb_(model_ ? model_->num_base_v() : 0) {
  Xdd_c_ = &DeclareInput("Xdd_c", k_);
  xbar_ = &DeclareMatrixInput("xbar", n_ + 1, is_direct() ? k_ : n_ + nb_);
  if (!is_direct()) {
    q_ = &DeclareInput("q", model_->num_q());
    v_ = &DeclareInput("v", model_->num_v());
  } else if (n_ > k_) {
    q_m_ = &DeclareInput("q_m", n_);
    qd_m_ = &DeclareInput("qd_m", n_);
  }
  DeclareSettingsAndOutputs(dls, posture);
}

const DynamicsModel& ExtendedOperationalSpaceComputedTorque::model() const {
  if (is_direct()) {
    throw std::logic_error("ExtendedOperationalSpaceComputedTorque '" + path() +
                           "': the direct form has no model");
  }
  return *model_;
}

std::unique_ptr<BlockScratch> ExtendedOperationalSpaceComputedTorque::AllocateScratch() const {
  return std::make_unique<Scratch>(model_.get(), n_, k_, nb_);
}

void ExtendedOperationalSpaceComputedTorque::TaskModel(const Eigen::VectorXd& xbar,
                                                       const Eigen::VectorXd* q,
                                                       const Eigen::VectorXd* v, Scratch* s) const {
  const int r = n_ + 1;
  if (is_direct()) {
    // Column i of this r x k map is row i of [A | d].
    const Eigen::Map<const Eigen::MatrixXd> X(xbar.data(), r, k_);
    s->A = X.topRows(n_).transpose();
    s->d = X.row(n_).transpose();
    return;
  }
  // Column j of this r x (n+nb) map is row j of [M | b; M_s | b_s].
  const Eigen::Map<const Eigen::MatrixXd> X(xbar.data(), r, n_ + nb_);
  model_->CalcTaskKinematics(*s->data, *q, *v, &s->kin);
  s->J.leftCols(n_) = s->kin.J_m;
  s->J.rightCols(nb_) = s->kin.J_s;
  s->A.noalias() = s->J * X.topRows(n_).transpose();  // J_m M + J_s M_s
  s->d = s->kin.bias;
  s->d.noalias() += s->J * X.row(n_).transpose();  // + J_m b + J_s b_s
}

void ExtendedOperationalSpaceComputedTorque::CalcTaskModel(const Eigen::VectorXd& xbar,
                                                           const Eigen::VectorXd& q,
                                                           const Eigen::VectorXd& v,
                                                           Eigen::MatrixXd* A,
                                                           Eigen::VectorXd* d) const {
  if (xbar.size() != xbar_->size() ||
      (!is_direct() && (q.size() != model_->num_q() || v.size() != model_->num_v()))) {
    throw std::invalid_argument("ExtendedOperationalSpaceComputedTorque '" + path() +
                                "'::CalcTaskModel: xbar must have size " +
                                std::to_string(xbar_->size()) + " (and q, v the model's sizes)");
  }
  Scratch s(model_.get(), n_, k_, nb_);
  TaskModel(xbar, &q, &v, &s);
  *A = s.A;
  *d = s.d;
}

const OperationalSpaceLaw::Torques& ExtendedOperationalSpaceComputedTorque::Solve(
    const BlockContext& context) const {
  auto& s = context.scratch<Scratch>();
  if (s.epoch == context.epoch()) return s;
  const Eigen::VectorXd& xbar = xbar_->Eval(context);
  if (is_direct()) {
    TaskModel(xbar, nullptr, nullptr, &s);
  } else {
    TaskModel(xbar, &q_->Eval(context), &v_->Eval(context), &s);
  }
  s.r = Xdd_c_->Eval(context) - s.d;
  if (posture_.Active(context)) {
    // u = z + A^# (r - A z): the posture torque z only in the task's null space.
    const int first = is_direct() ? 0 : model_->num_q() - n_;
    const Eigen::VectorXd& q = is_direct() ? q_m_->Eval(context) : q_->Eval(context);
    const Eigen::VectorXd& v = is_direct() ? qd_m_->Eval(context) : v_->Eval(context);
    posture_.CalcPull(context, q.segment(first, n_), v.tail(n_), s.pull);
    s.r.noalias() -= s.A * s.pull;
    s.singular = dls_.Solve(context, s.A, s.r, /*relative=*/true, s.u);
    s.u += s.pull;
  } else {
    s.singular = dls_.Solve(context, s.A, s.r, /*relative=*/true, s.u);
  }
  s.epoch = context.epoch();
  return s;
}

}  // namespace iac
