#include "plant/mujoco/mujoco_plant.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "framework/block_scratch.h"
#include "framework/number_text.h"
#include "framework/numerical_failure.h"
#include "framework/state_update.h"
#include "plant/model/dynamics_reduction.h"
#include "plant/model/free_rigid_body.h"
#include "plant/model/realized_state.h"
#include "plant/mujoco/mujoco_coordinates.h"
#include "plant/mujoco/mujoco_load.h"
#include "plant/mujoco/mujoco_mjcf.h"
#include "plant/mujoco/mujoco_task.h"

namespace iac {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Vector7d = Eigen::Matrix<double, 7, 1>;
using RowJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;

/// The pose [qw qx qy qz; p] (7) as a transform (the quaternion normalized).
Eigen::Isometry3d PoseFromVector(const Eigen::Ref<const Eigen::VectorXd>& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = QuaternionFromWxyz(pose.head<4>()).normalized().toRotationMatrix();
  X.translation() = pose.tail<3>();
  return X;
}

/// The transform as [qw qx qy qz; p] with w >= 0.
Vector7d VectorFromPose(const Eigen::Isometry3d& X) {
  Vector7d pose;
  pose << WxyzFromQuaternion(CanonicalQuaternion(Eigen::Quaterniond(X.linear()))), X.translation();
  return pose;
}

/// body_subtreemass from body_mass (as mj_setConst computes it).
void UpdateSubtreeMass(mjModel& model) {
  for (int i = 0; i < model.nbody; ++i) model.body_subtreemass[i] = model.body_mass[i];
  for (int i = model.nbody - 1; i > 0; --i) {
    model.body_subtreemass[model.body_parentid[i]] += model.body_subtreemass[i];
  }
}

int BodyId(const mjModel& model, const std::string& name) {
  const int id = mj_name2id(&model, mjOBJ_BODY, name.c_str());
  if (id < 0) throw std::logic_error("MujocoPlant: the MJCF has no body '" + name + "'");
  return id;
}

bool Parallel(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.cross(b).norm() < 1e-9;
}

/// On a planar base, what must hold for a payload that may fly free (see the header), else
/// "" if it holds.
std::string PlanarPayloadProblem(const RobotSetup& setup) {
  const RobotModel& robot = setup.robot;
  if (robot.base_kind() != BaseKind::kPlanar) return "";
  const Eigen::Vector3d normal = robot.base_pose().linear().col(2);
  const Eigen::VectorXd q = robot.DefaultQ();
  const std::vector<Eigen::Isometry3d> X_WB = robot.BodyPoses(q);
  for (const Payload& p : setup.payloads) {
    if (!p.grasp_time && !p.release_time) continue;
    const Eigen::Vector3d z = (robot.FramePose(p.frame, q) * p.pose).linear().col(2);
    if (!Parallel(z, normal)) return "payload '" + p.name + "': its z axis";
    for (int i = 0; i < robot.num_joints(); ++i) {
      const RobotJoint& joint = robot.joints()[i];
      const Eigen::Vector3d axis = X_WB[i].linear() * joint.pose.linear() * joint.axis;
      const bool prismatic = joint.type == JointType::kPrismatic;
      if (prismatic ? std::abs(axis.dot(normal)) > 1e-9 : !Parallel(axis, normal)) {
        return "payload '" + p.name + "': joint '" + joint.name + "''s axis";
      }
    }
  }
  return "";
}

}  // namespace

// Not in the anonymous namespace: MujocoPlant::Impl (external linkage) holds these, and in a
// unity build GCC warns of such a member (-Wsubobject-linkage).
namespace mujoco_plant_internal {

/// One payload in the MuJoCo model.
struct PayloadSlot {
  int body;                 // its jointless MuJoCo body (frame P)
  int frame_body;           // the MuJoCo body carrying its frame F
  Eigen::Isometry3d X_BF;   // F in that body's frame
  double mass;              // kg, as compiled
  Eigen::Vector3d inertia;  // body_inertia as compiled (principal moments, kg m^2)
  FreeRigidBody free;       // its motion while free
};

}  // namespace mujoco_plant_internal

using mujoco_plant_internal::PayloadSlot;

struct MujocoPlant::Impl {
  explicit Impl(const RobotSetup& s)
      : setup(s.Validated()),
        model(LoadMujocoMjcf(WriteMujocoMjcf(setup.robot, setup.payloads, {}))),
        coordinates(setup.robot.base_kind(), setup.robot.num_joints(), 0),
        n(setup.robot.num_joints()),
        nq(setup.robot.num_q()),
        nv(setup.robot.num_v()),
        nbq(nq - n),
        nbv(nv - n),
        kind(setup.task.kind),
        planar_base(setup.robot.base_kind() == BaseKind::kPlanar),
        task(setup, *model) {
    const RobotModel& robot = setup.robot;
    for (const Payload& p : setup.payloads) {
      const RobotFrame& f = robot.frame(p.frame);
      const int body = BodyId(*model, p.name);
      payloads.push_back(PayloadSlot{
          body, BodyId(*model, robot.bodies()[f.body].name), f.pose, model->body_mass[body],
          Eigen::Map<const Eigen::Vector3d>(model->body_inertia + 3 * body),
          FreeRigidBody(p.mass_properties, planar_base)});
    }
  }

  RobotSetup setup;
  MujocoModelPointer model;  // every payload held at Payload::pose; copied per context
  MujocoCoordinates coordinates;
  int n, nq, nv, nbq, nbv;
  TaskKind kind;
  bool planar_base;
  MujocoTask task;
  std::vector<PayloadSlot> payloads;
};

/// Per-context MuJoCo model and data, realized lazily, and the workspaces of every query.
/// The stages that depend on (q, v) and the held payloads alone are keyed by the stamp of
/// `realized`, which changes only when those do (an event that changes something else, or a context
/// set to the state it had, keeps them); the accelerations by the context's epoch.
class MujocoPlant::Scratch : public BlockScratch {
 public:
  explicit Scratch(const Impl& impl)
      : model(mj_copyModel(nullptr, impl.model.get())),
        data(mj_makeData(model.get())),
        held(impl.payloads.size(), true),
        qfrc(impl.nv),
        qacc(impl.nv),
        product(impl.nv),
        vdot(impl.nv),
        task_scratch(impl.task.MakeScratch(impl.nv)),
        jacp(3, impl.nv),
        jacr(3, impl.nv),
        J(TaskDimension(impl.kind), impl.nv),
        bias(TaskDimension(impl.kind)),
        full_m(impl.nv, impl.nv),
        H(impl.nv, impl.nv),
        V(impl.nv),
        reduction(impl.nbv, impl.n),
        reduced(ReducedDynamics::Sized(impl.nbv, impl.n)),
        x(impl.n * (impl.n + 1)) {
    if (!model || !data) throw std::runtime_error("MujocoPlant: MuJoCo could not copy its model");
    for (const Payload& p : impl.setup.payloads) hold.push_back(VectorFromPose(p.pose));
  }
  /// Payload k (its `slot`) held at `hold` (X_FP, 7) with its mass, or massless (the caller
  /// then updates body_subtreemass).
  void SetPayload(const PayloadSlot& slot, int k, bool is_held,
                  const Eigen::Ref<const Eigen::VectorXd>& X_FP) {
    const int b = slot.body;
    if (is_held) {
      const Eigen::Isometry3d X_BP = slot.X_BF * PoseFromVector(X_FP);
      Eigen::Map<Eigen::Vector3d>(model->body_pos + 3 * b) = X_BP.translation();
      Eigen::Map<Eigen::Vector4d>(model->body_quat + 4 * b) =
          WxyzFromQuaternion(Eigen::Quaterniond(X_BP.linear()).normalized());
    }
    model->body_mass[b] = is_held ? slot.mass : 0.0;
    Eigen::Map<Eigen::Vector3d>(model->body_inertia + 3 * b) =
        is_held ? slot.inertia : Eigen::Vector3d::Zero();
    held[k] = is_held;
    hold[k] = X_FP;
  }
  /// Forgets every realized stage.
  void Invalidate() {
    checked_epoch = acceleration_epoch = 0;
    realized.Forget();
  }

  MujocoModelPointer model;
  MujocoDataPointer data;           // qacc stays zero: mj_rnePostConstraint then gives the bias
  std::vector<bool> held;           // payloads held in `model`
  std::vector<Vector7d> hold;       // and their X_FP there
  std::uint64_t checked_epoch = 0;  // the context epoch whose (q, v) `realized` keeps
  RealizedState realized;           // the (q, v) the stages below were realized at
  std::uint64_t kinematics_stamp = 0, dynamics_stamp = 0, task_stamp = 0, model_stamp = 0;
  std::uint64_t acceleration_epoch = 0;
  Eigen::VectorXd qfrc, qacc, product;  // MuJoCo's order (product: M qvel)
  Eigen::VectorXd vdot;                 // ours
  MujocoTask::Scratch task_scratch;
  RowJacobian jacp, jacr;  // mj_jac's at a payload (Grasp), MuJoCo's order
  Eigen::MatrixXd J;       // the task's, ours
  Eigen::VectorXd bias;
  Eigen::MatrixXd full_m, H;
  Eigen::VectorXd V;
  DynamicsReduction reduction;
  ReducedDynamics reduced;
  Eigen::VectorXd x;
};

MujocoPlant::MujocoPlant(std::string name, const RobotSetup& setup, Eigen::VectorXd q0,
                         Eigen::VectorXd v0)
    : FreeFloatingPlant(std::move(name), "MujocoPlant", setup) {
  impl_ = std::make_unique<Impl>(setup);
  if (const std::string problem = PlanarPayloadProblem(impl_->setup); !problem.empty()) {
    throw std::invalid_argument("MujocoPlant '" + path() + "': on a planar base, " + problem +
                                " must be along the plane normal (it may fly free)");
  }
  u_ = &DeclareInput("u", impl_->n);
  DeclareState(q0, v0);
  DeclareOutputs(*q_, *v_);
  DeclarePayloadEvents(impl_->setup.payloads);
}

MujocoPlant::~MujocoPlant() = default;

const RobotSetup& MujocoPlant::setup() const { return impl_->setup; }

std::unique_ptr<BlockScratch> MujocoPlant::AllocateScratch() const {
  return std::make_unique<Scratch>(*impl_);
}

void MujocoPlant::DeclareState(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) {
  const Impl& m = *impl_;
  CheckInitialState(q0, v0);
  const Eigen::VectorXd q = q0.size() != 0 ? q0 : m.setup.robot.DefaultQ();
  const Eigen::VectorXd v = v0.size() != 0 ? v0 : Eigen::VectorXd::Zero(m.nv);
  if (const std::string problem = m.coordinates.QProblem(q); !problem.empty()) {
    throw std::invalid_argument("MujocoPlant '" + path() + "': the initial " + problem);
  }
  Scratch s(m);
  RunKinematics(s, q, v);
  q_ = &DeclareContinuousState("q", q);
  v_ = &DeclareContinuousState("u", v);
  for (int k = 0; k < num_payloads(); ++k) {
    const Payload& p = m.setup.payloads[k];
    Vector7d pose;
    Vector6d twist;
    HeldPayloadState(s, k, pose, twist);
    pose_.push_back(&DeclareContinuousState("pose_" + p.name, pose));
    twist_.push_back(&DeclareContinuousState("twist_" + p.name, twist));
    hold_.push_back(&DeclareDiscreteState("hold_" + p.name, VectorFromPose(p.pose)));
    held_.push_back(&DeclareDiscreteValue<bool>("held_" + p.name, !p.grasp_time.has_value()));
  }
}

Eigen::VectorXd MujocoPlant::MakeContinuousState(const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& v) const {
  const Impl& m = *impl_;
  if (q.size() != m.nq || v.size() != m.nv) {
    throw std::invalid_argument("MujocoPlant '" + path() +
                                "': MakeContinuousState needs q and v of sizes " +
                                std::to_string(m.nq) + " and " + std::to_string(m.nv) + ", got " +
                                std::to_string(q.size()) + " and " + std::to_string(v.size()));
  }
  if (const std::string problem = m.coordinates.QProblem(q); !problem.empty()) {
    throw std::invalid_argument("MujocoPlant '" + path() + "': MakeContinuousState: " + problem);
  }
  Scratch s(m);
  RunKinematics(s, q, v);
  Eigen::VectorXd x(num_continuous_states());
  q_->Derivative(x) = q;  // the group's part of a state-sized vector
  v_->Derivative(x) = v;
  for (int k = 0; k < num_payloads(); ++k) {
    HeldPayloadState(s, k, pose_[k]->Derivative(x), twist_[k]->Derivative(x));
  }
  return x;
}

// ---------------------------------------------------------------- realizing MuJoCo

bool MujocoPlant::SyncPayloads(const BlockContext& context, Scratch& s) const {
  bool changed = false;
  for (int k = 0; k < num_payloads(); ++k) {
    const bool held = held_[k]->Get(context);
    const auto hold = hold_[k]->Get(context);
    if (held == s.held[k] && (!held || hold == s.hold[k])) continue;
    s.SetPayload(impl_->payloads[k], k, held, hold);
    changed = true;
  }
  if (changed) UpdateSubtreeMass(*s.model);
  return changed;
}

namespace {

// A MuJoCo warning since the last check (counters reset) as a NumericalFailure.
void ThrowOnWarning(mjData& data) {
  for (int i = 0; i < mjNWARNING; ++i) {
    if (data.warning[i].number == 0) continue;
    const std::string text = mju_warningText(i, data.warning[i].lastinfo);
    for (mjWarningStat& w : data.warning) w = mjWarningStat{};
    throw NumericalFailure("MuJoCo: " + text);
  }
}

}  // namespace

void MujocoPlant::RunKinematics(Scratch& s, const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& v) const {
  const Impl& m = *impl_;
  if (m.setup.robot.base_kind() == BaseKind::kFree && q.head<4>().squaredNorm() == 0.0) {
    throw NumericalFailure("the base quaternion is zero");
  }
  const mjModel* model = s.model.get();
  mjData* data = s.data.get();
  m.coordinates.QposFromQ(q, Eigen::Map<Eigen::VectorXd>(data->qpos, model->nq));
  m.coordinates.QvelFromV(q, v, Eigen::Map<Eigen::VectorXd>(data->qvel, model->nv));
  mj_kinematics(model, data);
  mj_comPos(model, data);
  mj_comVel(model, data);
}

MujocoPlant::Scratch& MujocoPlant::Kinematics(const BlockContext& context) const {
  Scratch& s = context.scratch<Scratch>();
  if (s.checked_epoch != context.epoch()) {
    // The same numbers give the same results: a new epoch at the same q, v and payloads
    // (the monitor after a step, the events there, then the next step's first stage)
    // realizes nothing again.
    const bool payloads = SyncPayloads(context, s);
    const auto q = q_->Get(context);
    const auto v = v_->Get(context);
    if (payloads || s.realized.Differs(q, v)) s.realized.Keep(q, v);
    s.checked_epoch = context.epoch();
  }
  if (s.kinematics_stamp != s.realized.stamp()) {
    RunKinematics(s, s.realized.q(), s.realized.v());
    s.kinematics_stamp = s.realized.stamp();
  }
  return s;
}

MujocoPlant::Scratch& MujocoPlant::Dynamics(const BlockContext& context) const {
  Scratch& s = Kinematics(context);
  if (s.dynamics_stamp == s.realized.stamp()) return s;
  const mjModel* model = s.model.get();
  mjData* data = s.data.get();
  mj_crb(model, data);
  mj_factorM(model, data);
  mj_rne(model, data, 0, data->qfrc_bias);
  ThrowOnWarning(*data);
  s.dynamics_stamp = s.realized.stamp();
  return s;
}

MujocoPlant::Scratch& MujocoPlant::Acceleration(const BlockContext& context) const {
  Scratch& s = Dynamics(context);
  if (s.acceleration_epoch == context.epoch()) return s;
  const Impl& m = *impl_;
  const mjModel* model = s.model.get();
  mjData* data = s.data.get();
  // qacc = M^-1 (qfrc_applied - qfrc_bias): the torques act on the joints' dofs only.
  s.qfrc = -Eigen::Map<const Eigen::VectorXd>(data->qfrc_bias, m.nv);
  s.qfrc.segment(m.nbv, m.n) += u_->Eval(context);
  mj_solveM(model, data, s.qacc.data(), s.qfrc.data(), 1);
  for (int i = 0; i < m.nv; ++i) {
    if (std::isfinite(s.qacc[i]) && std::abs(s.qacc[i]) > mjMAXVAL) {
      throw NumericalFailure("MuJoCo's acceleration of dof " + std::to_string(i) + " is " +
                             NumberText(s.qacc[i]) + ", beyond mjMAXVAL = 1e10 (unstable)");
    }
  }
  m.coordinates.VFromQvel(q_->Get(context), s.qacc, s.vdot);
  s.acceleration_epoch = context.epoch();
  return s;
}

MujocoPlant::Scratch& MujocoPlant::Task(const BlockContext& context) const {
  Scratch& s = Kinematics(context);
  if (s.task_stamp == s.realized.stamp()) return s;
  const Impl& m = *impl_;
  m.task.CalcJacobianAndBias(*s.model, *s.data, m.coordinates, q_->Get(context), s.task_scratch,
                             s.J, s.bias);
  s.task_stamp = s.realized.stamp();
  return s;
}

MujocoPlant::Scratch& MujocoPlant::TrueModel(const BlockContext& context) const {
  Scratch& s = Dynamics(context);
  if (s.model_stamp == s.realized.stamp()) return s;
  Task(context);
  const Impl& m = *impl_;
  const auto q = q_->Get(context);
  mj_fullM(s.model.get(), s.full_m.data(), s.data->qM);  // symmetric: either storage order
  m.coordinates.MassFromMujoco(q, s.full_m, s.H);
  m.coordinates.VFromQvel(q, Eigen::Map<const Eigen::VectorXd>(s.data->qfrc_bias, m.nv), s.V);
  s.reduction.Reduce(s.H, s.V, &s.reduced);
  s.reduction.GeneralizedParameters(s.reduced, &s.x);
  s.model_stamp = s.realized.stamp();
  return s;
}

void MujocoPlant::HeldPayloadState(const Scratch& s, int k, VectorRef pose, VectorRef twist) const {
  const int b = impl_->payloads[k].body;
  const Eigen::Isometry3d X_WP = MujocoBodyPose(*s.data, b);
  pose = VectorFromPose(X_WP);
  twist = MujocoAtPoint(*s.model, *s.data, s.data->cvel + 6 * b, b, X_WP.translation());
}

// ---------------------------------------------------------------- derivatives and outputs

void MujocoPlant::CalcTimeDerivatives(const BlockContext& context, VectorRef xdot) const {
  const Impl& m = *impl_;
  const Scratch& s = Acceleration(context);
  const auto q = q_->Get(context);
  const auto v = v_->Get(context);
  auto q_dot = q_->Derivative(xdot);
  if (m.setup.robot.base_kind() == BaseKind::kFree) {
    q_dot.head<4>() = QuaternionRate(q.head<4>(), v.head<3>());
    q_dot.segment<3>(4) = v.segment<3>(3);
  } else {
    q_dot.head(m.nbq) = v.head(m.nbv);  // planar: [theta, x, y] rates; fixed: none
  }
  q_dot.tail(m.n) = v.tail(m.n);
  v_->Derivative(xdot) = s.vdot;
  for (int k = 0; k < num_payloads(); ++k) {
    auto pose_dot = pose_[k]->Derivative(xdot);
    auto twist_dot = twist_[k]->Derivative(xdot);
    if (held_[k]->Get(context)) {
      pose_dot.setZero();
      twist_dot.setZero();
    } else {
      m.payloads[k].free.CalcDerivatives(pose_[k]->Get(context), twist_[k]->Get(context), pose_dot,
                                         twist_dot);
    }
  }
}

void MujocoPlant::CalcQddM(const BlockContext& context, VectorRef y) const {
  y = Acceleration(context).vdot.segment(impl_->nbv, impl_->n);
}

void MujocoPlant::CalcXddS(const BlockContext& context, VectorRef y) const {
  y = Acceleration(context).vdot.head(impl_->nbv);
}

void MujocoPlant::CalcMomentum(const BlockContext& context, VectorRef y) const {
  Scratch& s = Kinematics(context);
  const mjModel& model = *s.model;
  mjData& data = *s.data;
  mj_subtreeVel(&model, &data);
  // The robot with its held payloads (the world body's subtree: angular momentum about its
  // centre of mass), then each free payload, summed about W's origin, then about the
  // centre of mass c of everything: L_c = L_O - c x p.
  double mass = model.body_subtreemass[0];
  const Eigen::Vector3d c_robot = Eigen::Map<const Eigen::Vector3d>(data.subtree_com);
  Eigen::Vector3d p = mass * Eigen::Map<const Eigen::Vector3d>(data.subtree_linvel);
  Eigen::Vector3d L_O = Eigen::Map<const Eigen::Vector3d>(data.subtree_angmom) + c_robot.cross(p);
  Eigen::Vector3d mc = mass * c_robot;
  for (int k = 0; k < num_payloads(); ++k) {
    if (held_[k]->Get(context)) continue;
    const FreeRigidBody& body = impl_->payloads[k].free;
    const SystemMomentum h = body.CalcMomentum(pose_[k]->Get(context), twist_[k]->Get(context));
    mass += body.mass();
    mc += body.mass() * h.center_of_mass;
    p += h.linear;
    L_O += h.angular + h.center_of_mass.cross(h.linear);
  }
  const Eigen::Vector3d L = L_O - (mc / mass).cross(p);
  if (impl_->planar_base) {
    y << L.z(), p.x(), p.y();
  } else {
    y << L, p;
  }
}

void MujocoPlant::CalcKineticEnergy(const BlockContext& context, VectorRef y) const {
  Scratch& s = Dynamics(context);
  mj_mulM(s.model.get(), s.data.get(), s.product.data(), s.data->qvel);
  double energy = 0.5 * s.product.dot(Eigen::Map<const Eigen::VectorXd>(s.data->qvel, impl_->nv));
  for (int k = 0; k < num_payloads(); ++k) {
    if (held_[k]->Get(context)) continue;
    energy +=
        impl_->payloads[k].free.CalcKineticEnergy(pose_[k]->Get(context), twist_[k]->Get(context));
  }
  y[0] = energy;
}

void MujocoPlant::CalcEePose(const BlockContext& context, VectorRef y) const {
  impl_->task.CalcPose(*Kinematics(context).data, y);
}

void MujocoPlant::CalcEeVelocity(const BlockContext& context, VectorRef y) const {
  const Scratch& s = Kinematics(context);
  impl_->task.CalcVelocity(*s.model, *s.data, y);
}

void MujocoPlant::CalcEeAcceleration(const BlockContext& context, VectorRef y) const {
  // Eq. (48): J vdot + J_dot v.
  const Scratch& s = Acceleration(context);
  Task(context);
  y.noalias() = s.J * s.vdot;
  y += s.bias;
}

void MujocoPlant::CalcPayloadPoses(const BlockContext& context, VectorRef y) const {
  const Scratch& s = Kinematics(context);
  for (int k = 0; k < num_payloads(); ++k) {
    if (held_[k]->Get(context)) {
      y.segment<7>(7 * k) = VectorFromPose(MujocoBodyPose(*s.data, impl_->payloads[k].body));
    } else {
      y.segment<7>(7 * k) = VectorFromPose(PoseFromVector(pose_[k]->Get(context)));
    }
  }
}

void MujocoPlant::CalcPayloadVelocities(const BlockContext& context, VectorRef y) const {
  const Scratch& s = Kinematics(context);
  for (int k = 0; k < num_payloads(); ++k) {
    const int b = impl_->payloads[k].body;
    if (held_[k]->Get(context)) {
      const Eigen::Vector3d origin = Eigen::Map<const Eigen::Vector3d>(s.data->xpos + 3 * b);
      y.segment<6>(6 * k) = MujocoAtPoint(*s.model, *s.data, s.data->cvel + 6 * b, b, origin);
    } else {
      y.segment<6>(6 * k) = twist_[k]->Get(context);
    }
  }
}

void MujocoPlant::CalcH(const BlockContext& context, MatrixMap y) const {
  y = TrueModel(context).H;
}
void MujocoPlant::CalcV(const BlockContext& context, VectorRef y) const {
  y = TrueModel(context).V;
}
void MujocoPlant::CalcJ(const BlockContext& context, MatrixMap y) const {
  y = TrueModel(context).J;
}
void MujocoPlant::CalcJBias(const BlockContext& context, VectorRef y) const {
  y = TrueModel(context).bias;
}
void MujocoPlant::CalcHm(const BlockContext& context, MatrixMap y) const {
  y = TrueModel(context).reduced.H_m;
}
void MujocoPlant::CalcVm(const BlockContext& context, VectorRef y) const {
  y = TrueModel(context).reduced.V_m;
}
void MujocoPlant::CalcXTrue(const BlockContext& context, MatrixMap y) const {
  y = Eigen::Map<const Eigen::MatrixXd>(TrueModel(context).x.data(), impl_->n + 1, impl_->n);
}

// ---------------------------------------------------------------- events

void MujocoPlant::Release(int k, const BlockContext& pre, StateUpdate& next) const {
  if (!held_[k]->Get(pre)) return;
  const Scratch& s = Kinematics(pre);
  HeldPayloadState(s, k, pose_[k]->Mutable(next), twist_[k]->Mutable(next));
  held_[k]->Set(next, false);
}

void MujocoPlant::Grasp(int k, const BlockContext& pre, StateUpdate& next) const {
  if (held_[k]->Get(pre)) return;
  const Impl& m = *impl_;
  const PayloadSlot& slot = m.payloads[k];
  Scratch& s = Kinematics(pre);
  // Caught where it is: X_FP = X_WF^-1 X_WP.
  const auto pose = pose_[k]->Get(pre);
  const Eigen::Isometry3d X_WP = PoseFromVector(pose);
  const Eigen::Isometry3d X_WF = MujocoBodyPose(*s.data, slot.frame_body) * slot.X_BF;
  const Vector7d X_FP = VectorFromPose(X_WF.inverse() * X_WP);
  // The robot holding it there (the scratch's model until the next sync), at the same q, v.
  s.SetPayload(slot, k, true, X_FP);
  UpdateSubtreeMass(*s.model);
  s.Invalidate();
  const auto q = q_->Get(pre);
  const auto v = v_->Get(pre);
  RunKinematics(s, q, v);
  const mjModel* model = s.model.get();
  mjData* data = s.data.get();
  mj_crb(model, data);
  mj_factorM(model, data);
  ThrowOnWarning(*data);
  // Its momentum relative to its frame's motion, h = M_P (V_P - J_P v-): [L about P; p] in W.
  const Eigen::Vector3d o = X_WP.translation();
  const Vector6d relative =
      twist_[k]->Get(pre) - MujocoAtPoint(*model, *data, data->cvel + 6 * slot.body, slot.body, o);
  const SystemMomentum h = slot.free.CalcMomentum(pose, relative);
  const Eigen::Vector3d L_P = h.angular + (h.center_of_mass - o).cross(h.linear);
  // The impulse J_P^T h on the robot: v+ = v- + M^-1 J_P^T h, solved in MuJoCo's coordinates.
  mj_jac(model, data, s.jacp.data(), s.jacr.data(), o.data(), slot.body);
  s.qfrc.noalias() = s.jacr.transpose() * L_P;
  s.qfrc.noalias() += s.jacp.transpose() * h.linear;
  mj_solveM(model, data, s.qacc.data(), s.qfrc.data(), 1);
  m.coordinates.VFromQvel(q, s.qacc, s.vdot);
  v_->Mutable(next) = v + s.vdot;
  hold_[k]->Mutable(next) = X_FP;
  held_[k]->Set(next, true);
  s.Invalidate();  // the accelerations and the Jacobian served as workspaces
}

}  // namespace iac
