#include "plant/simbody/simbody_model.h"

#include <cmath>

#include "plant/model/dynamics_reduction.h"
#include "plant/simbody/simbody_system.h"
#include "plant/simbody/simbody_task.h"

namespace iac {

struct SimbodyModel::Impl {
  explicit Impl(const RobotSetup& setup)
      : system(setup.robot, setup.payloads, SimbodySystem::PayloadMode::kWelded),
        task(system, setup.task, setup.task_frame_name()),
        nb(system.num_robot_u() - system.num_joints()) {}

  SimbodySystem system;
  SimbodyTask task;
  int nb;
};

/// One caller's workspace: a Simbody State at the last (q, v), H, C and their reduction.
struct SimbodyModel::Data : DynamicsModelData::Workspace {
  explicit Data(const SimbodyModel::Impl& m, int k)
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
    J.setZero(k, nu);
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

  const SimbodyModel::Impl* model;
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

SimbodyModel::SimbodyModel(const RobotSetup& setup)
    : DynamicsModel(setup, PlantEngine::kSimbody, "SimbodyModel"),
      impl_(std::make_unique<Impl>(this->setup())) {}
SimbodyModel::~SimbodyModel() = default;

std::unique_ptr<DynamicsModelData::Workspace> SimbodyModel::MakeWorkspace() const {
  return std::make_unique<Data>(*impl_, task_dimension());
}

SimbodyModel::Data& SimbodyModel::At(Workspace& workspace, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& v) const {
  Data& d = static_cast<Data&>(workspace);  // DynamicsModel checked that this model made it
  d.SetConfiguration(q, v);
  return d;
}

void SimbodyModel::DoCalcReducedDynamics(Workspace& workspace, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& v, ReducedDynamics* out) const {
  Data& d = At(workspace, q, v);
  d.EnsureDynamics();
  *out = d.reduced;
}

void SimbodyModel::DoCalcTaskKinematics(Workspace& workspace, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& v, TaskKinematics* out) const {
  Data& d = At(workspace, q, v);
  const SimbodyTask& task = impl_->task;
  const int n = num_joints(), nb = impl_->nb;
  task.CalcPose(d.state, out->pose);
  task.CalcVelocity(d.state, out->velocity);
  task.CalcJacobian(d.state, d.task_scratch, d.J);
  out->J_s = d.J.leftCols(nb);
  out->J_m = d.J.rightCols(n);
  task.CalcBias(d.state, d.task_scratch, out->bias);
}

void SimbodyModel::DoCalcGeneralizedJacobian(Workspace& workspace, const Eigen::VectorXd& q,
                                             const Eigen::VectorXd& v,
                                             Eigen::MatrixXd* J_star) const {
  Data& d = At(workspace, q, v);
  d.EnsureDynamics();
  const int n = num_joints(), nb = impl_->nb;
  impl_->task.CalcJacobian(d.state, d.task_scratch, d.J);
  *J_star = d.J.rightCols(n);
  if (nb > 0) J_star->noalias() -= d.J.leftCols(nb) * d.reduction.base_solve();
}

void SimbodyModel::DoCalcGeneralizedParameters(Workspace& workspace, const Eigen::VectorXd& q,
                                               const Eigen::VectorXd& v, Eigen::VectorXd* x) const {
  Data& d = At(workspace, q, v);
  d.EnsureDynamics();
  d.reduction.GeneralizedParameters(d.reduced, x);
}

SystemMomentum SimbodyModel::DoCalcMomentum(Workspace& workspace, const Eigen::VectorXd& q,
                                            const Eigen::VectorXd& v) const {
  const Data& d = At(workspace, q, v);
  const SimTK::SpatialVec h = impl_->system.matter().calcSystemCentralMomentum(d.state);
  const SimTK::Vec3 c = impl_->system.matter().calcSystemMassCenterLocationInGround(d.state);
  SystemMomentum out;
  out.angular << h[0][0], h[0][1], h[0][2];
  out.linear << h[1][0], h[1][1], h[1][2];
  out.center_of_mass << c[0], c[1], c[2];
  return out;
}

double SimbodyModel::DoCalcKineticEnergy(Workspace& workspace, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& v) const {
  const Data& d = At(workspace, q, v);
  return impl_->system.matter().calcKineticEnergy(d.state);
}

}  // namespace iac
