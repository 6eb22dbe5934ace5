#include "plant/simbody/simbody_plant.h"

#include <cstdint>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "framework/block_scratch.h"
#include "framework/number_text.h"
#include "framework/numerical_failure.h"
#include "framework/state_update.h"
#include "plant/model/dynamics_reduction.h"
#include "plant/model/realized_state.h"
#include "plant/simbody/simbody_system.h"
#include "plant/simbody/simbody_task.h"

namespace iac {

struct SimbodyPlant::Impl {
  explicit Impl(const RobotSetup& s)
      : setup(s.Validated()),
        system(setup.robot, setup.payloads, SimbodySystem::PayloadMode::kLockable),
        task(system, setup.task, setup.task_frame_name()) {
    const SimTK::State& state = system.default_state();
    n = system.num_joints();
    nq = system.num_robot_q();
    nv = system.num_robot_u();
    nbq = nq - n;
    nbv = nv - n;
    nq_all = state.getNQ();
    nu_all = state.getNU();
    for (int k = 0; k < system.num_payloads(); ++k) {
      payload_u.push_back(system.payload(k).getFirstUIndex(state));
      payload_nu.push_back(system.payload(k).getNumU(state));
      payload_q.push_back(system.payload(k).getFirstQIndex(state));
      payload_nq.push_back(system.payload(k).getNumQ(state));
    }
  }
  RobotSetup setup;
  SimbodySystem system;
  SimbodyTask task;
  int n = 0, nq = 0, nv = 0, nbq = 0, nbv = 0, nq_all = 0, nu_all = 0;
  std::vector<int> payload_u, payload_nu, payload_q, payload_nq;
};

/// Per-context Simbody State (realized lazily, keyed by the context's epoch), the torques,
/// and the true model computed from that state. A new epoch at the q, v and payload locks
/// the state was realized at (the monitor after a step, the events there, the next step's
/// first stage) realizes nothing again: the same numbers give the same results.
class SimbodyPlant::Scratch : public BlockScratch {
 public:
  explicit Scratch(const Impl& impl)
      : state(impl.system.default_state()),
        torques(impl.nu_all, 0.0),
        task(impl.task.MakeScratch()),
        H(impl.nv, impl.nv),
        V(impl.nv),
        J(impl.task.dimension(), impl.nv),
        bias(impl.task.dimension()),
        reduction(impl.nbv, impl.n),
        reduced(ReducedDynamics::Sized(impl.nbv, impl.n)),
        x(impl.n * (impl.n + 1)) {
    M_simbody.resize(impl.nu_all, impl.nu_all);
    C_simbody.resize(impl.nu_all);
    for (int k = 0; k < impl.system.num_payloads(); ++k) {
      locked.push_back(!impl.system.payload_spec(k).grasp_time.has_value());
    }
  }
  SimTK::State state;
  std::uint64_t velocity_epoch = 0;      // state realized to Velocity at this epoch
  std::uint64_t acceleration_epoch = 0;  // state realized to Acceleration at this epoch
  RealizedState realized;                // the (q, v) (and locks) `state` was realized at
  std::uint64_t model_stamp = 0;         // the true model below computed at its stamp
  std::vector<bool> locked;              // payload mobilizers locked in `state`
  SimTK::Vector torques;                 // mobility forces, nu (zero but on the joints)
  SimbodyTask::Scratch task;
  SimTK::Matrix M_simbody;
  SimTK::Vector C_simbody;
  const SimTK::Vector no_forces, no_udot;
  const SimTK::Vector_<SimTK::SpatialVec> no_body_forces;
  Eigen::MatrixXd M_all;  // the whole system's mass matrix (with every payload)
  Eigen::VectorXd C_all;
  Eigen::MatrixXd H;  // nv x nv: the robot with its held payloads
  Eigen::VectorXd V;
  Eigen::MatrixXd J;
  Eigen::VectorXd bias;
  DynamicsReduction reduction;
  ReducedDynamics reduced;
  Eigen::VectorXd x;
};

SimbodyPlant::SimbodyPlant(std::string name, const RobotSetup& setup, Eigen::VectorXd q0,
                           Eigen::VectorXd v0)
    : FreeFloatingPlant(std::move(name), "SimbodyPlant", setup) {
  impl_ = std::make_unique<Impl>(setup);
  u_ = &DeclareInput("u", impl_->n);
  DeclareState(q0, v0);
  DeclareOutputs(*q_, *v_);
  DeclarePayloadEvents(impl_->setup.payloads);
}

SimbodyPlant::~SimbodyPlant() = default;

const RobotSetup& SimbodyPlant::setup() const { return impl_->setup; }
int SimbodyPlant::num_state_q() const { return impl_->nq_all; }
int SimbodyPlant::num_state_u() const { return impl_->nu_all; }

void SimbodyPlant::DeclareState(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) {
  const SimTK::State& s = impl_->system.default_state();
  Eigen::VectorXd q(impl_->nq_all), u(impl_->nu_all);
  for (int i = 0; i < impl_->nq_all; ++i) q[i] = s.getQ()[i];
  for (int i = 0; i < impl_->nu_all; ++i) u[i] = s.getU()[i];
  CheckInitialState(q0, v0);
  if (q0.size() != 0) q.head(impl_->nq) = q0;
  if (v0.size() != 0) u.head(impl_->nv) = v0;
  q_ = &DeclareContinuousState("q", q);
  v_ = &DeclareContinuousState("u", u);
  for (const Payload& p : impl_->setup.payloads) {
    held_.push_back(&DeclareDiscreteValue<bool>("held_" + p.name, !p.grasp_time.has_value()));
  }
}

void SimbodyPlant::Release(int k, const BlockContext&, StateUpdate& next) const {
  held_[k]->Set(next, false);
}

void SimbodyPlant::CalcQddM(const BlockContext& c, VectorRef y) const {
  const SimTK::Vector& udot = RealizeAcceleration(c).getUDot();
  for (int i = 0; i < impl_->n; ++i) y[i] = udot[impl_->nbv + i];
}

void SimbodyPlant::CalcXddS(const BlockContext& c, VectorRef y) const {
  const SimTK::Vector& udot = RealizeAcceleration(c).getUDot();
  for (int i = 0; i < impl_->nbv; ++i) y[i] = udot[i];
}

void SimbodyPlant::CalcMomentum(const BlockContext& c, VectorRef y) const {
  const SimTK::SpatialVec h = impl_->system.matter().calcSystemCentralMomentum(RealizeVelocity(c));
  if (impl_->setup.robot.base_kind() == BaseKind::kPlanar) {
    y << h[0][2], h[1][0], h[1][1];
  } else {
    y << h[0][0], h[0][1], h[0][2], h[1][0], h[1][1], h[1][2];
  }
}

void SimbodyPlant::CalcKineticEnergy(const BlockContext& c, VectorRef y) const {
  y[0] = impl_->system.matter().calcKineticEnergy(RealizeVelocity(c));
}

void SimbodyPlant::CalcEePose(const BlockContext& c, VectorRef y) const {
  impl_->task.CalcPose(RealizeVelocity(c), y);
}

void SimbodyPlant::CalcEeVelocity(const BlockContext& c, VectorRef y) const {
  impl_->task.CalcVelocity(RealizeVelocity(c), y);
}

void SimbodyPlant::CalcEeAcceleration(const BlockContext& c, VectorRef y) const {
  impl_->task.CalcAcceleration(RealizeAcceleration(c), y);
}

void SimbodyPlant::CalcH(const BlockContext& c, MatrixMap y) const { y = TrueModel(c).H; }
void SimbodyPlant::CalcV(const BlockContext& c, VectorRef y) const { y = TrueModel(c).V; }
void SimbodyPlant::CalcJ(const BlockContext& c, MatrixMap y) const { y = TrueModel(c).J; }
void SimbodyPlant::CalcJBias(const BlockContext& c, VectorRef y) const { y = TrueModel(c).bias; }
void SimbodyPlant::CalcHm(const BlockContext& c, MatrixMap y) const {
  y = TrueModel(c).reduced.H_m;
}
void SimbodyPlant::CalcVm(const BlockContext& c, VectorRef y) const {
  y = TrueModel(c).reduced.V_m;
}
void SimbodyPlant::CalcXTrue(const BlockContext& c, MatrixMap y) const {
  y = Eigen::Map<const Eigen::MatrixXd>(TrueModel(c).x.data(), impl_->n + 1, impl_->n);
}

void SimbodyPlant::CalcPayloadPoses(const BlockContext& c, VectorRef y) const {
  const SimTK::State& s = RealizeVelocity(c);
  for (int k = 0; k < num_payloads(); ++k) {
    const SimTK::Transform& X = impl_->system.payload(k).getBodyTransform(s);
    const SimTK::Quaternion quaternion = X.R().convertRotationToQuaternion();
    const double sign = quaternion[0] < 0.0 ? -1.0 : 1.0;
    for (int i = 0; i < 4; ++i) y[7 * k + i] = sign * quaternion[i];
    for (int i = 0; i < 3; ++i) y[7 * k + 4 + i] = X.p()[i];
  }
}

void SimbodyPlant::CalcPayloadVelocities(const BlockContext& c, VectorRef y) const {
  const SimTK::State& s = RealizeVelocity(c);
  for (int k = 0; k < num_payloads(); ++k) {
    const SimTK::SpatialVec& V = impl_->system.payload(k).getBodyVelocity(s);
    for (int i = 0; i < 3; ++i) {
      y[6 * k + i] = V[0][i];
      y[6 * k + 3 + i] = V[1][i];
    }
  }
}

Eigen::VectorXd SimbodyPlant::MakeContinuousState(const Eigen::VectorXd& q,
                                                  const Eigen::VectorXd& v) const {
  const Impl& m = *impl_;
  if (q.size() != m.nq || v.size() != m.nv) {
    throw std::invalid_argument("SimbodyPlant '" + path() +
                                "': MakeContinuousState needs q and v of sizes " +
                                std::to_string(m.nq) + " and " + std::to_string(m.nv) + ", got " +
                                std::to_string(q.size()) + " and " + std::to_string(v.size()));
  }
  const SimTK::State& s = m.system.default_state();
  Eigen::VectorXd x(m.nq_all + m.nu_all);
  for (int i = 0; i < m.nq_all; ++i) x[i] = s.getQ()[i];
  for (int i = 0; i < m.nu_all; ++i) x[m.nq_all + i] = s.getU()[i];
  x.head(m.nq) = q;
  x.segment(m.nq_all, m.nv) = v;
  return x;
}

std::unique_ptr<BlockScratch> SimbodyPlant::AllocateScratch() const {
  return std::make_unique<Scratch>(*impl_);
}

void SimbodyPlant::Realize(SimTK::State& state, SimTK::Stage stage) const {
  try {
    impl_->system.system().realize(state, stage);
  } catch (const std::exception& e) {
    throw NumericalFailure(std::string("Simbody could not realize the state: ") + e.what());
  }
}

const SimTK::State& SimbodyPlant::RealizeVelocity(const BlockContext& context) const {
  Scratch& s = context.scratch<Scratch>();
  if (s.velocity_epoch == context.epoch()) return s.state;
  const Impl& m = *impl_;
  const auto q_value = q_->Get(context);
  const auto u_value = v_->Get(context);
  bool changed = s.realized.Differs(q_value, u_value);
  for (int k = 0; k < num_payloads(); ++k) {
    const bool lock = held_[k]->Get(context);
    if (lock == s.locked[k]) continue;
    changed = true;
    if (lock) {
      SimTK::Vector at(m.payload_nq[k]);
      for (int i = 0; i < m.payload_nq[k]; ++i) at[i] = q_value[m.payload_q[k] + i];
      m.system.payload(k).lockAt(s.state, at, SimTK::Motion::Position);
    } else {
      m.system.payload(k).unlock(s.state);
    }
    s.locked[k] = lock;
  }
  if (!changed) {
    s.velocity_epoch = context.epoch();
    return s.state;
  }
  s.realized.Forget();  // until realized: a failure below leaves nothing to reuse
  SimTK::Vector& q = s.state.updQ();
  for (int i = 0; i < m.nq_all; ++i) q[i] = q_value[i];
  SimTK::Vector& u = s.state.updU();
  for (int i = 0; i < m.nu_all; ++i) u[i] = u_value[i];
  Realize(s.state, SimTK::Stage::Velocity);
  s.realized.Keep(q_value, u_value);
  s.velocity_epoch = context.epoch();
  return s.state;
}

const SimTK::State& SimbodyPlant::RealizeAcceleration(const BlockContext& context) const {
  Scratch& s = context.scratch<Scratch>();
  if (s.acceleration_epoch == context.epoch()) return s.state;
  RealizeVelocity(context);
  const Eigen::VectorXd& torque = u_->Eval(context);
  const int first = impl_->nbv;
  for (int i = 0; i < impl_->n; ++i) s.torques[first + i] = torque[i];
  impl_->system.torques().setAllMobilityForces(s.state, s.torques);
  Realize(s.state, SimTK::Stage::Acceleration);
  s.acceleration_epoch = context.epoch();
  return s.state;
}

void SimbodyPlant::CalcTimeDerivatives(const BlockContext& context,
                                       Eigen::Ref<Eigen::VectorXd> xdot) const {
  const SimTK::State& state = RealizeAcceleration(context);
  const SimTK::Vector& qdot = state.getQDot();
  const SimTK::Vector& udot = state.getUDot();
  auto q_dot = q_->Derivative(xdot);
  auto u_dot = v_->Derivative(xdot);
  for (int i = 0; i < impl_->nq_all; ++i) q_dot[i] = qdot[i];
  for (int i = 0; i < impl_->nu_all; ++i) u_dot[i] = udot[i];
}

void SimbodyPlant::Grasp(int k, const BlockContext& pre, StateUpdate& next) const {
  // A rigid capture: the impulse on the payload's mobility makes its relative velocity zero
  // and, being internal to the system, conserves the total momentum. With G selecting the
  // payload's u and those of the payloads already held (M is of every mobility, locked or
  // not: a held payload must stay rigid through the impulse too):
  // u+ = u- - M^-1 G^T (G M^-1 G^T)^-1 G u-.
  const Impl& m = *impl_;
  Scratch& s = pre.scratch<Scratch>();
  const SimTK::State& state = RealizeVelocity(pre);
  m.system.matter().calcM(state, s.M_simbody);
  Eigen::MatrixXd M(m.nu_all, m.nu_all);
  for (int j = 0; j < m.nu_all; ++j) {
    for (int i = 0; i < m.nu_all; ++i) M(i, j) = s.M_simbody(i, j);
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  std::vector<int> rows;  // G's: the payload's u, then every held payload's
  for (int j = 0; j < num_payloads(); ++j) {
    if (j != k && !held_[j]->Get(pre)) continue;
    for (int i = 0; i < m.payload_nu[j]; ++i) rows.push_back(m.payload_u[j] + i);
  }
  const int size = static_cast<int>(rows.size());
  Eigen::MatrixXd Gt = Eigen::MatrixXd::Zero(m.nu_all, size);
  for (int i = 0; i < size; ++i) Gt(rows[i], i) = 1.0;
  const Eigen::MatrixXd MinvGt = llt.solve(Gt);
  const Eigen::LLT<Eigen::MatrixXd> schur(MinvGt(rows, Eigen::all));
  if (llt.info() != Eigen::Success || schur.info() != Eigen::Success) {
    throw NumericalFailure("the mass matrix is not positive definite at the grasp of '" +
                           m.setup.payloads[k].name + "'");
  }
  const Eigen::VectorXd u_minus = v_->Get(pre);
  const Eigen::VectorXd u_plus = u_minus - MinvGt * schur.solve(u_minus(rows));
  auto u = v_->Mutable(next);
  u = u_plus;
  u(rows).setZero();  // exactly, not to round-off
  held_[k]->Set(next, true);
}

const SimbodyPlant::Scratch& SimbodyPlant::TrueModel(const BlockContext& context) const {
  Scratch& s = context.scratch<Scratch>();
  const SimTK::State& state = RealizeVelocity(context);
  if (s.model_stamp == s.realized.stamp()) return s;
  const Impl& m = *impl_;
  m.system.matter().calcM(state, s.M_simbody);
  m.system.matter().calcResidualForceIgnoringConstraints(state, s.no_forces, s.no_body_forces,
                                                         s.no_udot, s.C_simbody);
  s.M_all.resize(m.nu_all, m.nu_all);
  s.C_all.resize(m.nu_all);
  for (int j = 0; j < m.nu_all; ++j) {
    for (int i = 0; i < m.nu_all; ++i) s.M_all(i, j) = s.M_simbody(i, j);
    s.C_all[j] = s.C_simbody[j];
  }
  // Held payloads are rigid parts of their bodies (their u are locked at zero): the robot's
  // rows. A free payload is eliminated (its equations say it feels no force): the Schur
  // complement, which is the robot's dynamics without it.
  std::vector<int> free;
  for (int k = 0; k < num_payloads(); ++k) {
    if (held_[k]->Get(context)) continue;
    for (int i = 0; i < m.payload_nu[k]; ++i) free.push_back(m.payload_u[k] + i);
  }
  s.H = s.M_all.topLeftCorner(m.nv, m.nv);
  s.V = s.C_all.head(m.nv);
  if (!free.empty()) {
    // Indexed through an Eigen map (an index vector copied into the view trips GCC 12's
    // -Wstringop-overflow, a false positive, in the file-by-file build).
    const Eigen::Map<const Eigen::VectorXi> f(free.data(), static_cast<Eigen::Index>(free.size()));
    const Eigen::MatrixXd M_rf = s.M_all(Eigen::seqN(0, m.nv), f);
    const Eigen::LLT<Eigen::MatrixXd> M_ff(s.M_all(f, f));
    s.H.noalias() -= M_rf * M_ff.solve(M_rf.transpose());
    s.V.noalias() -= M_rf * M_ff.solve(s.C_all(f));
  }
  m.task.CalcJacobian(state, s.task, s.J);
  m.task.CalcBias(state, s.task, s.bias);
  s.reduction.Reduce(s.H, s.V, &s.reduced);
  s.reduction.GeneralizedParameters(s.reduced, &s.x);
  s.model_stamp = s.realized.stamp();
  return s;
}

}  // namespace iac
