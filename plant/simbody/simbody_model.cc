#include "plant/simbody/simbody_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "plant/model/dynamics_reduction.h"
#include "plant/simbody/simbody_system.h"
#include "plant/simbody/simbody_task.h"

namespace iac {

struct SimbodyModel::Impl {
  explicit Impl(const RobotSetup& s)
      : setup(s.Validated()),
        system(setup.robot, setup.payloads, SimbodySystem::PayloadMode::kWelded),
        task(system, setup.task, setup.task_frame_name()),
        nb(system.num_robot_u() - system.num_joints()) {}

  RobotSetup setup;
  SimbodySystem system;
  SimbodyTask task;
  int nb;
};

struct SimbodyModelData::Impl {
  explicit Impl(const SimbodyModel::Impl& m)
      : model(&m),
        task_scratch(m.task.MakeScratch()),
        reduction(m.nb, m.system.num_joints()),
        reduced(ReducedDynamics::Sized(m.nb, m.system.num_joints())),
        state(m.system.default_state()) {
    const int nu = m.system.num_robot_u();
    last_q.setConstant(m.system.num_robot_q(), std::nan(""));
    last_v.setConstant(nu, std::nan(""));
    H.setZero(nu, nu);
    C.setZero(nu);
    J.setZero(m.setup.task.dimension(), nu);
    M_simbody.resize(nu, nu);
    C_simbody.resize(nu);
  }

  // Sets (q, v) and realizes to Velocity, unless they equal the previous query's.
  void SetConfiguration(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    if (q == last_q && v == last_v) return;
    SimTK::Vector& sq = state.updQ();
    SimTK::Vector& su = state.updU();
    for (int i = 0; i < q.size(); ++i) sq[i] = q[i];
    for (int i = 0; i < v.size(); ++i) su[i] = v[i];
    model->system.system().realize(state, SimTK::Stage::Velocity);
    last_q = q;
    last_v = v;
    dynamics_valid = false;
  }

  // H, C and their reduction (eq. 46) at the current configuration.
  void EnsureDynamics() {
    if (dynamics_valid) return;
    const SimbodySystem& system = model->system;
    const int nu = system.num_robot_u();
    system.matter().calcM(state, M_simbody);
    for (int j = 0; j < nu; ++j) {
      for (int i = 0; i < nu; ++i) H(i, j) = M_simbody(i, j);
    }
    // Inverse dynamics with udot = 0 and no applied force: the Coriolis/centrifugal V.
    system.matter().calcResidualForceIgnoringConstraints(state, no_forces, no_body_forces, no_udot,
                                                         C_simbody);
    for (int i = 0; i < nu; ++i) C[i] = C_simbody[i];
    reduction.Reduce(H, C, &reduced);
    dynamics_valid = true;
  }

  const SimbodyModel::Impl* model;  // the model that made this data
  SimbodyTask::Scratch task_scratch;
  DynamicsReduction reduction;
  ReducedDynamics reduced;  // at the current configuration
  SimTK::State state;
  Eigen::VectorXd last_q, last_v;
  bool dynamics_valid = false;
  SimTK::Matrix M_simbody;
  SimTK::Vector C_simbody;
  const SimTK::Vector no_forces, no_udot;
  const SimTK::Vector_<SimTK::SpatialVec> no_body_forces;
  Eigen::MatrixXd H;  // nu x nu
  Eigen::VectorXd C;  // nu
  Eigen::MatrixXd J;  // k x nu
};

SimbodyModelData::SimbodyModelData(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SimbodyModelData::~SimbodyModelData() = default;
SimbodyModelData::SimbodyModelData(SimbodyModelData&&) noexcept = default;
SimbodyModelData& SimbodyModelData::operator=(SimbodyModelData&&) noexcept = default;

SimbodyModel::SimbodyModel(const RobotSetup& setup) : impl_(std::make_unique<Impl>(setup)) {}
SimbodyModel::~SimbodyModel() = default;
SimbodyModel::SimbodyModel(SimbodyModel&&) noexcept = default;
SimbodyModel& SimbodyModel::operator=(SimbodyModel&&) noexcept = default;

const RobotSetup& SimbodyModel::setup() const { return impl_->setup; }
int SimbodyModel::num_joints() const { return impl_->system.num_joints(); }
int SimbodyModel::num_base_v() const { return impl_->nb; }
int SimbodyModel::num_q() const { return impl_->system.num_robot_q(); }
int SimbodyModel::num_v() const { return impl_->system.num_robot_u(); }

SimbodyModelData SimbodyModel::MakeData() const {
  return SimbodyModelData(std::make_unique<SimbodyModelData::Impl>(*impl_));
}

SimbodyModelData::Impl& SimbodyModel::At(SimbodyModelData& data, const char* query,
                                         const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  if (data.impl_ == nullptr || data.impl_->model != impl_.get()) {
    throw std::invalid_argument("SimbodyModel::" + std::string(query) +
                                ": the data was made by another model (or moved from); make it "
                                "with this model's MakeData()");
  }
  const int nq = num_q(), nu = num_v();
  if (q.size() != nq || v.size() != nu) {
    throw std::invalid_argument("SimbodyModel::" + std::string(query) + ": q and v must have " +
                                std::to_string(nq) + " and " + std::to_string(nu) +
                                " entries (plant/model/coordinates.h), got " +
                                std::to_string(q.size()) + " and " + std::to_string(v.size()));
  }
  data.impl_->SetConfiguration(q, v);
  return *data.impl_;
}

void SimbodyModel::CalcReducedDynamics(SimbodyModelData& data, const Eigen::VectorXd& q,
                                       const Eigen::VectorXd& v, ReducedDynamics* out) const {
  SimbodyModelData::Impl& d = At(data, "CalcReducedDynamics", q, v);
  d.EnsureDynamics();
  *out = d.reduced;
}

void SimbodyModel::CalcTaskKinematics(SimbodyModelData& data, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& v, TaskKinematics* out) const {
  SimbodyModelData::Impl& d = At(data, "CalcTaskKinematics", q, v);
  d.EnsureDynamics();
  const SimbodyTask& task = impl_->task;
  const int n = num_joints(), nb = impl_->nb;
  task.CalcPose(d.state, out->pose);
  task.CalcVelocity(d.state, out->velocity);
  task.CalcJacobian(d.state, d.task_scratch, d.J);
  out->J_s = d.J.leftCols(nb);
  out->J_m = d.J.rightCols(n);
  task.CalcBias(d.state, d.task_scratch, out->bias);
  out->J_star = out->J_m;
  if (nb > 0) out->J_star.noalias() -= out->J_s * d.reduction.base_solve();
}

void SimbodyModel::CalcGeneralizedParameters(SimbodyModelData& data, const Eigen::VectorXd& q,
                                             const Eigen::VectorXd& v, Eigen::VectorXd* x) const {
  SimbodyModelData::Impl& d = At(data, "CalcGeneralizedParameters", q, v);
  d.EnsureDynamics();
  d.reduction.GeneralizedParameters(d.reduced, x);
}

SystemMomentum SimbodyModel::CalcMomentum(SimbodyModelData& data, const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& v) const {
  const SimbodyModelData::Impl& d = At(data, "CalcMomentum", q, v);
  const SimTK::SpatialVec h = impl_->system.matter().calcSystemCentralMomentum(d.state);
  const SimTK::Vec3 c = impl_->system.matter().calcSystemMassCenterLocationInGround(d.state);
  SystemMomentum out;
  out.angular << h[0][0], h[0][1], h[0][2];
  out.linear << h[1][0], h[1][1], h[1][2];
  out.center_of_mass << c[0], c[1], c[2];
  return out;
}

double SimbodyModel::CalcKineticEnergy(SimbodyModelData& data, const Eigen::VectorXd& q,
                                       const Eigen::VectorXd& v) const {
  const SimbodyModelData::Impl& d = At(data, "CalcKineticEnergy", q, v);
  return impl_->system.matter().calcKineticEnergy(d.state);
}

void SimbodyModel::PackGeneralizedParameters(const Eigen::MatrixXd& M, const Eigen::VectorXd& b,
                                             Eigen::VectorXd* x) {
  const int n = static_cast<int>(b.size());
  if (M.rows() != n || M.cols() != n) {
    throw std::invalid_argument("SimbodyModel::PackGeneralizedParameters: M must be " +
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

void SimbodyModel::UnpackGeneralizedParameters(const Eigen::VectorXd& x, Eigen::MatrixXd* M,
                                               Eigen::VectorXd* b) {
  const int size = static_cast<int>(x.size());
  int n = static_cast<int>(std::lround((std::sqrt(1.0 + 4.0 * size) - 1.0) / 2.0));
  if (n < 1 || n * (n + 1) != size) {
    throw std::invalid_argument(
        "SimbodyModel::UnpackGeneralizedParameters: x must have n (n + 1) entries for some "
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
