#include "plant/mujoco/mujoco_dynamics_model.h"

#include <cmath>
#include <stdexcept>

#include "plant/model/dynamics_reduction.h"
#include "plant/mujoco/mujoco_coordinates.h"
#include "plant/mujoco/mujoco_load.h"
#include "plant/mujoco/mujoco_mjcf.h"
#include "plant/mujoco/mujoco_task.h"

namespace iac {

struct MujocoDynamicsModel::Impl {
  explicit Impl(const RobotSetup& setup)
      : model(LoadMujocoMjcf(WriteMujocoMjcf(setup.robot, setup.payloads, {}))),
        coordinates(setup.robot.base_kind(), setup.robot.num_joints(), 0),
        task(setup, *model) {}

  MujocoModelPointer model;  // every payload held at Payload::pose
  MujocoCoordinates coordinates;
  MujocoTask task;
};

/// One caller's workspace: an mjData at the last (q, v) and the stages realized there.
struct MujocoDynamicsModel::Data : DynamicsModelData::Workspace {
  Data(const MujocoDynamicsModel::Impl& m, int nb, int n, int k)
      : model(&m),
        data(mj_makeData(m.model.get())),
        product(m.model->nv),
        full_m(m.model->nv, m.model->nv),
        H(m.model->nv, m.model->nv),
        V(m.model->nv),
        reduction(nb, n),
        reduced(ReducedDynamics::Sized(nb, n)),
        task_scratch(m.task.MakeScratch(m.model->nv)),
        J(k, m.model->nv),
        bias(k) {
    if (!data) throw std::runtime_error("MujocoDynamicsModel: MuJoCo could not make its data");
    last_q.setConstant(m.coordinates.num_q(), std::nan(""));
    last_v.setConstant(m.coordinates.num_v(), std::nan(""));
  }

  // (q, v) into qpos and qvel, then positions and velocities, unless they equal the previous
  // query's.
  void SetState(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    if (q == last_q && v == last_v) return;
    const mjModel* m = model->model.get();
    model->coordinates.QposFromQ(q, Eigen::Map<Eigen::VectorXd>(data->qpos, m->nq));
    model->coordinates.QvelFromV(q, v, Eigen::Map<Eigen::VectorXd>(data->qvel, m->nv));
    mj_kinematics(m, data.get());
    mj_comPos(m, data.get());
    mj_comVel(m, data.get());
    last_q = q;
    last_v = v;
    inertia_valid = dynamics_valid = task_valid = false;
  }

  // MuJoCo's mass matrix qM (mj_crb).
  void EnsureInertia() {
    if (inertia_valid) return;
    mj_crb(model->model.get(), data.get());
    inertia_valid = true;
  }

  // H, V in our coordinates and their reduction (eq. 46).
  void EnsureDynamics() {
    if (dynamics_valid) return;
    EnsureInertia();
    const mjModel* m = model->model.get();
    mj_rne(m, data.get(), 0, data->qfrc_bias);  // at qacc = 0: the Coriolis/centrifugal V
    mj_fullM(m, full_m.data(), data->qM);       // symmetric: either storage order
    model->coordinates.MassFromMujoco(last_q, full_m, H);
    model->coordinates.VFromQvel(last_q, Eigen::Map<const Eigen::VectorXd>(data->qfrc_bias, m->nv),
                                 V);
    reduction.Reduce(H, V, &reduced);
    dynamics_valid = true;
  }

  // The task's Jacobian J (k x nv, ours) and bias.
  void EnsureTask() {
    if (task_valid) return;
    model->task.CalcJacobianAndBias(*model->model, *data, model->coordinates, last_q, task_scratch,
                                    J, bias);
    task_valid = true;
  }

  const MujocoDynamicsModel::Impl* model;
  MujocoDataPointer data;  // qacc stays zero: mj_rnePostConstraint then gives the bias
  Eigen::VectorXd last_q, last_v;
  bool inertia_valid = false, dynamics_valid = false, task_valid = false;
  Eigen::VectorXd product;    // nv, M qvel
  Eigen::MatrixXd full_m, H;  // nv x nv: MuJoCo's, ours
  Eigen::VectorXd V;          // nv, ours
  DynamicsReduction reduction;
  ReducedDynamics reduced;  // at the current configuration
  MujocoTask::Scratch task_scratch;
  Eigen::MatrixXd J;  // k x nv, ours
  Eigen::VectorXd bias;
};

MujocoDynamicsModel::MujocoDynamicsModel(const RobotSetup& setup)
    : DynamicsModel(setup, PlantEngine::kMujoco, "MujocoDynamicsModel"),
      impl_(std::make_unique<Impl>(this->setup())) {}
MujocoDynamicsModel::~MujocoDynamicsModel() = default;

std::unique_ptr<DynamicsModelData::Workspace> MujocoDynamicsModel::MakeWorkspace() const {
  return std::make_unique<Data>(*impl_, num_base_v(), num_joints(), task_dimension());
}

MujocoDynamicsModel::Data& MujocoDynamicsModel::At(Workspace& workspace, const Eigen::VectorXd& q,
                                                   const Eigen::VectorXd& v) const {
  Data& d = static_cast<Data&>(workspace);  // DynamicsModel checked that this model made it
  d.SetState(q, v);
  return d;
}

void MujocoDynamicsModel::DoCalcReducedDynamics(Workspace& workspace, const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& v,
                                                ReducedDynamics* out) const {
  Data& d = At(workspace, q, v);
  d.EnsureDynamics();
  *out = d.reduced;
}

void MujocoDynamicsModel::DoCalcTaskKinematics(Workspace& workspace, const Eigen::VectorXd& q,
                                               const Eigen::VectorXd& v,
                                               TaskKinematics* out) const {
  Data& d = At(workspace, q, v);
  d.EnsureTask();
  const int n = num_joints(), nb = num_base_v();
  impl_->task.CalcPose(*d.data, out->pose);
  impl_->task.CalcVelocity(*impl_->model, *d.data, out->velocity);
  out->J_s = d.J.leftCols(nb);
  out->J_m = d.J.rightCols(n);
  out->bias = d.bias;
}

void MujocoDynamicsModel::DoCalcGeneralizedJacobian(Workspace& workspace, const Eigen::VectorXd& q,
                                                    const Eigen::VectorXd& v,
                                                    Eigen::MatrixXd* J_star) const {
  Data& d = At(workspace, q, v);
  d.EnsureDynamics();
  d.EnsureTask();
  const int n = num_joints(), nb = num_base_v();
  *J_star = d.J.rightCols(n);
  if (nb > 0) J_star->noalias() -= d.J.leftCols(nb) * d.reduction.base_solve();
}

void MujocoDynamicsModel::DoCalcGeneralizedParameters(Workspace& workspace,
                                                      const Eigen::VectorXd& q,
                                                      const Eigen::VectorXd& v,
                                                      Eigen::VectorXd* x) const {
  Data& d = At(workspace, q, v);
  d.EnsureDynamics();
  d.reduction.GeneralizedParameters(d.reduced, x);
}

SystemMomentum MujocoDynamicsModel::DoCalcMomentum(Workspace& workspace, const Eigen::VectorXd& q,
                                                   const Eigen::VectorXd& v) const {
  Data& d = At(workspace, q, v);
  const mjModel& m = *impl_->model;
  mj_subtreeVel(&m, d.data.get());
  // The world body's subtree is everything: its angular momentum is about the centre of mass.
  SystemMomentum out;
  out.angular = Eigen::Map<const Eigen::Vector3d>(d.data->subtree_angmom);
  out.linear = m.body_subtreemass[0] * Eigen::Map<const Eigen::Vector3d>(d.data->subtree_linvel);
  out.center_of_mass = Eigen::Map<const Eigen::Vector3d>(d.data->subtree_com);
  return out;
}

double MujocoDynamicsModel::DoCalcKineticEnergy(Workspace& workspace, const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& v) const {
  Data& d = At(workspace, q, v);
  d.EnsureInertia();
  mj_mulM(impl_->model.get(), d.data.get(), d.product.data(), d.data->qvel);
  return 0.5 * d.product.dot(Eigen::Map<const Eigen::VectorXd>(d.data->qvel, d.product.size()));
}

}  // namespace iac
