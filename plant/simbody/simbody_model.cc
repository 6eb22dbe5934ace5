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
      : setup(Validated(s)),
        system(setup.robot, setup.payloads, SimbodySystem::PayloadMode::kWelded),
        task(system, setup.task, setup.task_frame_name()),
        task_scratch(task.MakeScratch()),
        nb(system.num_robot_u() - system.num_joints()),
        reduction(nb, system.num_joints()),
        reduced(ReducedDynamics::Sized(nb, system.num_joints())) {
    const int nu = system.num_robot_u();
    state = system.default_state();
    last_q.setConstant(system.num_robot_q(), std::nan(""));
    last_v.setConstant(nu, std::nan(""));
    H.setZero(nu, nu);
    C.setZero(nu);
    J.setZero(setup.task.dimension(), nu);
    M_simbody.resize(nu, nu);
    C_simbody.resize(nu);
  }

  static const RobotSetup& Validated(const RobotSetup& s) {
    s.Validate();
    return s;
  }

  void CheckSizes(const char* query, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
    const int nq = system.num_robot_q(), nu = system.num_robot_u();
    if (q.size() != nq || v.size() != nu) {
      throw std::invalid_argument("SimbodyModel::" + std::string(query) + ": q and v must have " +
                                  std::to_string(nq) + " and " + std::to_string(nu) +
                                  " entries (plant/model/coordinates.h), got " +
                                  std::to_string(q.size()) + " and " + std::to_string(v.size()));
    }
  }

  // Sets (q, v) and realizes to Velocity, unless they equal the previous query's.
  void SetConfiguration(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    if (q == last_q && v == last_v) return;
    SimTK::Vector& sq = state.updQ();
    SimTK::Vector& su = state.updU();
    for (int i = 0; i < q.size(); ++i) sq[i] = q[i];
    for (int i = 0; i < v.size(); ++i) su[i] = v[i];
    system.system().realize(state, SimTK::Stage::Velocity);
    last_q = q;
    last_v = v;
    dynamics_valid = false;
  }

  // H, C and their reduction (eq. 46) at the current configuration.
  void EnsureDynamics() {
    if (dynamics_valid) return;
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

  RobotSetup setup;
  SimbodySystem system;
  SimbodyTask task;
  SimbodyTask::Scratch task_scratch;
  int nb;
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

SimbodyModel::SimbodyModel(const RobotSetup& setup) : impl_(std::make_unique<Impl>(setup)) {}
SimbodyModel::~SimbodyModel() = default;
SimbodyModel::SimbodyModel(SimbodyModel&&) noexcept = default;
SimbodyModel& SimbodyModel::operator=(SimbodyModel&&) noexcept = default;

const RobotSetup& SimbodyModel::setup() const { return impl_->setup; }
int SimbodyModel::num_joints() const { return impl_->system.num_joints(); }
int SimbodyModel::num_base_v() const { return impl_->nb; }
int SimbodyModel::num_q() const { return impl_->system.num_robot_q(); }
int SimbodyModel::num_v() const { return impl_->system.num_robot_u(); }

void SimbodyModel::CalcReducedDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                       ReducedDynamics* out) const {
  Impl& m = *impl_;
  m.CheckSizes("CalcReducedDynamics", q, v);
  m.SetConfiguration(q, v);
  m.EnsureDynamics();
  *out = m.reduced;
}

void SimbodyModel::CalcTaskKinematics(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                      TaskKinematics* out) const {
  Impl& m = *impl_;
  m.CheckSizes("CalcTaskKinematics", q, v);
  m.SetConfiguration(q, v);
  m.EnsureDynamics();
  const int n = num_joints(), nb = m.nb;
  m.task.CalcPose(m.state, out->pose);
  m.task.CalcVelocity(m.state, out->velocity);
  m.task.CalcJacobian(m.state, m.task_scratch, m.J);
  out->J_s = m.J.leftCols(nb);
  out->J_m = m.J.rightCols(n);
  m.task.CalcBias(m.state, m.task_scratch, out->bias);
  out->J_star = out->J_m;
  if (nb > 0) out->J_star.noalias() -= out->J_s * m.reduction.base_solve();
}

void SimbodyModel::CalcGeneralizedParameters(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                             Eigen::VectorXd* x) const {
  Impl& m = *impl_;
  m.CheckSizes("CalcGeneralizedParameters", q, v);
  m.SetConfiguration(q, v);
  m.EnsureDynamics();
  m.reduction.GeneralizedParameters(m.reduced, x);
}

SystemMomentum SimbodyModel::CalcMomentum(const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& v) const {
  Impl& m = *impl_;
  m.CheckSizes("CalcMomentum", q, v);
  m.SetConfiguration(q, v);
  const SimTK::SpatialVec h = m.system.matter().calcSystemCentralMomentum(m.state);
  const SimTK::Vec3 c = m.system.matter().calcSystemMassCenterLocationInGround(m.state);
  SystemMomentum out;
  out.angular << h[0][0], h[0][1], h[0][2];
  out.linear << h[1][0], h[1][1], h[1][2];
  out.center_of_mass << c[0], c[1], c[2];
  return out;
}

double SimbodyModel::CalcKineticEnergy(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  Impl& m = *impl_;
  m.CheckSizes("CalcKineticEnergy", q, v);
  m.SetConfiguration(q, v);
  return m.system.matter().calcKineticEnergy(m.state);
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
