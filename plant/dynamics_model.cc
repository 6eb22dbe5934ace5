#include "plant/dynamics_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "framework/number_text.h"

namespace iac {

DynamicsModelData::DynamicsModelData(const DynamicsModel* owner,
                                     std::unique_ptr<Workspace> workspace)
    : owner_(owner), workspace_(std::move(workspace)) {}
DynamicsModelData::~DynamicsModelData() = default;
DynamicsModelData::DynamicsModelData(DynamicsModelData&& other) noexcept
    : owner_(other.owner_), workspace_(std::move(other.workspace_)) {
  other.owner_ = nullptr;
}
DynamicsModelData& DynamicsModelData::operator=(DynamicsModelData&& other) noexcept {
  owner_ = other.owner_;
  workspace_ = std::move(other.workspace_);
  if (&other != this) other.owner_ = nullptr;
  return *this;
}

DynamicsModel::DynamicsModel(const RobotSetup& setup, PlantEngine engine, const char* class_name)
    : setup_(setup.Validated()),
      engine_(engine),
      class_name_(class_name),
      num_joints_(setup_.robot.num_joints()),
      num_base_v_(NumBaseV(setup_.robot.base_kind())),
      num_q_(setup_.robot.num_q()),
      num_v_(setup_.robot.num_v()) {}

DynamicsModel::~DynamicsModel() = default;

DynamicsModelData DynamicsModel::MakeData() const {
  return DynamicsModelData(this, MakeWorkspace());
}

namespace {

/// "" if `x` has `size` finite entries, else what is wrong with it (named `name`).
std::string VectorProblem(const char* name, const Eigen::VectorXd& x, int size) {
  const std::string expected = std::string(name) + " must hold " + std::to_string(size) +
                               " finite numbers (plant/model/coordinates.h), got ";
  if (x.size() != size) return expected + std::to_string(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      return expected + name + "[" + std::to_string(i) + "] = " + NumberText(x[i]);
    }
  }
  return "";
}

}  // namespace

DynamicsModel::Workspace& DynamicsModel::Checked(DynamicsModelData& data, const char* query,
                                                 const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& v) const {
  const auto fail = [&](const std::string& problem) {
    throw std::invalid_argument(std::string(class_name_) + "::" + query + ": " + problem);
  };
  if (data.owner_ != this || data.workspace_ == nullptr) {
    fail(
        "the data was made by another model (or moved from); make it with this model's "
        "MakeData()");
  }
  if (q.size() != num_q_ || !q.allFinite()) fail(VectorProblem("q", q, num_q_));
  if (v.size() != num_v_ || !v.allFinite()) fail(VectorProblem("v", v, num_v_));
  if (setup_.robot.base_kind() == BaseKind::kFree && q.head<4>().squaredNorm() == 0.0) {
    fail("q's base quaternion q[0..3] is zero");
  }
  return *data.workspace_;
}

void DynamicsModel::CheckOutput(const void* out, const char* query) const {
  if (out == nullptr) {
    throw std::invalid_argument(std::string(class_name_) + "::" + query + ": the output is null");
  }
}

void DynamicsModel::CalcReducedDynamics(DynamicsModelData& data, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& v, ReducedDynamics* out) const {
  Workspace& w = Checked(data, "CalcReducedDynamics", q, v);
  CheckOutput(out, "CalcReducedDynamics");
  const int nb = num_base_v_, n = num_joints_;
  out->H_ss.resize(nb, nb);
  out->H_sm.resize(nb, n);
  out->H_mm.resize(n, n);
  out->V_s.resize(nb);
  out->V_mq.resize(n);
  out->H_m.resize(n, n);
  out->V_m.resize(n);
  DoCalcReducedDynamics(w, q, v, out);
}

void DynamicsModel::CalcTaskKinematics(DynamicsModelData& data, const Eigen::VectorXd& q,
                                       const Eigen::VectorXd& v, TaskKinematics* out) const {
  Workspace& w = Checked(data, "CalcTaskKinematics", q, v);
  CheckOutput(out, "CalcTaskKinematics");
  const int nb = num_base_v_, n = num_joints_, k = task_dimension();
  out->pose.resize(TaskPoseSize(task_kind()));
  out->velocity.resize(k);
  out->J_s.resize(k, nb);
  out->J_m.resize(k, n);
  out->bias.resize(k);
  DoCalcTaskKinematics(w, q, v, out);
}

void DynamicsModel::CalcGeneralizedJacobian(DynamicsModelData& data, const Eigen::VectorXd& q,
                                            const Eigen::VectorXd& v,
                                            Eigen::MatrixXd* J_star) const {
  Workspace& w = Checked(data, "CalcGeneralizedJacobian", q, v);
  CheckOutput(J_star, "CalcGeneralizedJacobian");
  J_star->resize(task_dimension(), num_joints_);
  DoCalcGeneralizedJacobian(w, q, v, J_star);
}

void DynamicsModel::CalcGeneralizedParameters(DynamicsModelData& data, const Eigen::VectorXd& q,
                                              const Eigen::VectorXd& v, Eigen::VectorXd* x) const {
  Workspace& w = Checked(data, "CalcGeneralizedParameters", q, v);
  CheckOutput(x, "CalcGeneralizedParameters");
  x->resize(num_joints_ * (num_joints_ + 1));
  DoCalcGeneralizedParameters(w, q, v, x);
}

SystemMomentum DynamicsModel::CalcMomentum(DynamicsModelData& data, const Eigen::VectorXd& q,
                                           const Eigen::VectorXd& v) const {
  return DoCalcMomentum(Checked(data, "CalcMomentum", q, v), q, v);
}

double DynamicsModel::CalcKineticEnergy(DynamicsModelData& data, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& v) const {
  return DoCalcKineticEnergy(Checked(data, "CalcKineticEnergy", q, v), q, v);
}

void DynamicsModel::PackGeneralizedParameters(const Eigen::MatrixXd& M, const Eigen::VectorXd& b,
                                              Eigen::VectorXd* x) {
  const int n = static_cast<int>(b.size());
  if (M.rows() != n || M.cols() != n) {
    throw std::invalid_argument("DynamicsModel::PackGeneralizedParameters: M must be " +
                                std::to_string(n) + " x " + std::to_string(n) +
                                " (the size of b), got " + std::to_string(M.rows()) + " x " +
                                std::to_string(M.cols()));
  }
  x->resize(n * (n + 1));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) (*x)[i * (n + 1) + j] = M(i, j);
    (*x)[i * (n + 1) + n] = b[i];
  }
}

void DynamicsModel::UnpackGeneralizedParameters(const Eigen::VectorXd& x, Eigen::MatrixXd* M,
                                                Eigen::VectorXd* b) {
  const int size = static_cast<int>(x.size());
  int n = static_cast<int>(std::lround((std::sqrt(1.0 + 4.0 * size) - 1.0) / 2.0));
  if (n < 1 || n * (n + 1) != size) {
    throw std::invalid_argument(
        "DynamicsModel::UnpackGeneralizedParameters: x must have n (n + 1) entries for some "
        "n >= 1, got " +
        std::to_string(size));
  }
  M->resize(n, n);
  b->resize(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) (*M)(i, j) = x[i * (n + 1) + j];
    (*b)[i] = x[i * (n + 1) + n];
  }
}

}  // namespace iac
