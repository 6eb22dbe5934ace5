#include "plant/free_floating_plant.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "framework/block_scratch.h"
#include "framework/number_text.h"
#include "framework/numerical_failure.h"
#include "framework/state_update.h"
#include "plant/free_floating_model.h"
#include "plant/reduced_dynamics.h"
#include "plant/simbody_robot.h"

namespace iac {

struct FreeFloatingPlant::Impl {
  Impl(const RobotParameters& parameters, std::optional<double> release)
      : truth(parameters),
        release_time(release),
        robot(parameters, SimbodyRobot::Payload::kReleasable) {
    without_payload = truth;
    without_payload.payload_mass = 0.0;
    n = robot.num_joints();
    nq = robot.default_state().getNQ();
    nu = robot.default_state().getNU();
  }
  RobotParameters truth;
  RobotParameters without_payload;
  std::optional<double> release_time;
  SimbodyRobot robot;
  int n = 0, nq = 0, nu = 0;
};

/// Per-context Simbody State (realized lazily, keyed by the context's epoch) and the two
/// true reduced models used by the diagnostic outputs.
class FreeFloatingPlant::Scratch : public BlockScratch {
 public:
  Scratch(const Impl& impl)
      : state(impl.robot.default_state()),
        torques(impl.nu, 0.0),
        with_payload(impl.truth),
        without_payload(impl.without_payload),
        reduced(ReducedDynamics::Sized(impl.n)),
        q(3 + impl.n),
        v(3 + impl.n),
        x(impl.n * (impl.n + 1)) {
    locked = impl.robot.releasable();
  }
  SimTK::State state;
  std::uint64_t velocity_epoch = 0;      // state realized to Velocity at this epoch
  std::uint64_t acceleration_epoch = 0;  // state realized to Acceleration at this epoch
  bool locked;                           // payload mobilizer locked in `state`
  SimTK::Vector torques;                 // mobility forces, nu (zero on base and payload)
  FreeFloatingModel with_payload;
  FreeFloatingModel without_payload;
  ReducedDynamics reduced;
  Eigen::VectorXd q, v, x;
};

FreeFloatingPlant::FreeFloatingPlant(std::string name, const RobotParameters& truth,
                                     std::optional<double> release_time)
    : LeafBlock(std::move(name)) {
  if (release_time && !(std::isfinite(*release_time) && *release_time >= 0.0)) {
    throw std::invalid_argument("FreeFloatingPlant '" + path() +
                                "': release_time must be finite and >= 0 s, got " +
                                NumberText(*release_time));
  }
  impl_ = std::make_unique<Impl>(truth, release_time);
  const int n = impl_->n;
  const int nq = impl_->nq;

  u_ = &DeclareInput("u", n);
  {
    const SimTK::State& s = impl_->robot.default_state();
    Eigen::VectorXd q0(nq), u0(impl_->nu);
    for (int i = 0; i < nq; ++i) q0[i] = s.getQ()[i];
    for (int i = 0; i < impl_->nu; ++i) u0[i] = s.getU()[i];
    q_ = &DeclareContinuousState("q", q0);
    v_ = &DeclareContinuousState("u", u0);
  }
  released_ = &DeclareDiscreteValue<bool>("released", false);
  if (release_time) {
    DeclareEventTimes("release", {*release_time}, [this](const BlockContext&, StateUpdate& next) {
      released_->Set(next, true);
    });
  }

  const auto none = Feedthrough::None();
  DeclareOutput(
      "q_m", n,
      [this, n](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
        y = q_->Get(c).segment(3, n);
      },
      none);
  DeclareOutput(
      "qd_m", n,
      [this, n](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
        y = v_->Get(c).segment(3, n);
      },
      none);
  DeclareOutput("qdd_m", n, [this, n](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
    const SimTK::Vector& udot = RealizeAcceleration(c).getUDot();
    for (int i = 0; i < n; ++i) y[i] = udot[3 + i];
  });
  DeclareOutput(
      "x_s", 3,
      [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) { y = q_->Get(c).head(3); },
      none);
  DeclareOutput(
      "xd_s", 3,
      [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) { y = v_->Get(c).head(3); },
      none);
  DeclareOutput("xdd_s", 3, [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
    const SimTK::Vector& udot = RealizeAcceleration(c).getUDot();
    for (int i = 0; i < 3; ++i) y[i] = udot[i];
  });
  DeclareOutput("ee_acceleration", 2, [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
    const SimbodyRobot& r = impl_->robot;
    const SimTK::Vec3 a =
        r.last_link().findStationAccelerationInGround(RealizeAcceleration(c), r.tip_station());
    y << a[0], a[1];
  });
  DeclareOutput(
      "ee_position", 2,
      [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
        const SimbodyRobot& r = impl_->robot;
        const SimTK::Vec3 p =
            r.last_link().findStationLocationInGround(RealizeVelocity(c), r.tip_station());
        y << p[0], p[1];
      },
      none);
  DeclareOutput(
      "ee_velocity", 2,
      [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
        const SimbodyRobot& r = impl_->robot;
        const SimTK::Vec3 p =
            r.last_link().findStationVelocityInGround(RealizeVelocity(c), r.tip_station());
        y << p[0], p[1];
      },
      none);
  DeclareOutput(
      "momentum", 3,
      [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
        const SimTK::SpatialVec h =
            impl_->robot.matter().calcSystemMomentumAboutGroundOrigin(RealizeVelocity(c));
        y << h[1][0], h[1][1], h[0][2];
      },
      none);
  DeclareOutput(
      "kinetic_energy", 1,
      [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
        y[0] = impl_->robot.matter().calcKineticEnergy(RealizeVelocity(c));
      },
      none);
  DeclareOutput(
      "payload_position", 2,
      [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
        const SimbodyRobot& r = impl_->robot;
        const SimTK::State& s = RealizeVelocity(c);
        const SimTK::Vec3 p = r.has_payload_body()
                                  ? r.payload().getBodyOriginLocation(s)
                                  : r.last_link().findStationLocationInGround(s, r.tip_station());
        y << p[0], p[1];
      },
      none);
  DeclareOutput(
      "payload_velocity", 2,
      [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
        const SimbodyRobot& r = impl_->robot;
        const SimTK::State& s = RealizeVelocity(c);
        const SimTK::Vec3 p = r.has_payload_body()
                                  ? r.payload().getBodyOriginVelocity(s)
                                  : r.last_link().findStationVelocityInGround(s, r.tip_station());
        y << p[0], p[1];
      },
      none);
  DeclareMatrixOutput(
      "H_m", n, n,
      [this](const BlockContext& c, Eigen::Map<Eigen::MatrixXd> H) {
        H = TrueReducedDynamics(c).H_m;
      },
      none);
  DeclareOutput(
      "V_m", n,
      [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
        y = TrueReducedDynamics(c).V_m;
      },
      none);
  DeclareOutput(
      "x_true", n * (n + 1),
      [this](const BlockContext& c, Eigen::Ref<Eigen::VectorXd> y) {
        Scratch& s = c.scratch<Scratch>();
        ReadRobotState(c, &s.q, &s.v);
        TrueModel(c).CalcGeneralizedParameters(s.q, s.v, &s.x);
        y = s.x;
      },
      none);
}

FreeFloatingPlant::~FreeFloatingPlant() = default;

int FreeFloatingPlant::num_joints() const { return impl_->n; }
const RobotParameters& FreeFloatingPlant::parameters() const { return impl_->truth; }
std::optional<double> FreeFloatingPlant::release_time() const { return impl_->release_time; }
bool FreeFloatingPlant::has_payload() const { return impl_->robot.has_payload_body(); }
int FreeFloatingPlant::num_q() const { return impl_->nq; }
int FreeFloatingPlant::num_u() const { return impl_->nu; }

Eigen::VectorXd FreeFloatingPlant::MakeContinuousState(const Eigen::VectorXd& q,
                                                       const Eigen::VectorXd& v) const {
  const int m = 3 + impl_->n;
  if (q.size() != m || v.size() != m) {
    std::ostringstream message;
    message << "FreeFloatingPlant '" << path() << "': MakeContinuousState needs q and v of size "
            << "3 + num_joints() = " << m << ", got " << q.size() << " and " << v.size();
    throw std::invalid_argument(message.str());
  }
  Eigen::VectorXd x = Eigen::VectorXd::Zero(impl_->nq + impl_->nu);
  x.head(m) = q;
  x.segment(impl_->nq, m) = v;
  return x;
}

void FreeFloatingPlant::ReadRobotState(const Eigen::Ref<const Eigen::VectorXd>& continuous_state,
                                       Eigen::VectorXd* q, Eigen::VectorXd* v) const {
  const int m = 3 + impl_->n;
  *q = continuous_state.head(m);
  *v = continuous_state.segment(impl_->nq, m);
}

void FreeFloatingPlant::ReadRobotState(const BlockContext& context, Eigen::VectorXd* q,
                                       Eigen::VectorXd* v) const {
  const int m = 3 + impl_->n;
  *q = q_->Get(context).head(m);
  *v = v_->Get(context).head(m);
}

std::unique_ptr<BlockScratch> FreeFloatingPlant::AllocateScratch() const {
  return std::make_unique<Scratch>(*impl_);
}

void FreeFloatingPlant::Realize(SimTK::State& state, SimTK::Stage stage) const {
  try {
    impl_->robot.system().realize(state, stage);
  } catch (const std::exception& e) {
    throw NumericalFailure(std::string("Simbody could not realize the state: ") + e.what());
  }
}

const SimTK::State& FreeFloatingPlant::RealizeVelocity(const BlockContext& context) const {
  Scratch& s = context.scratch<Scratch>();
  if (s.velocity_epoch == context.epoch()) return s.state;
  const SimbodyRobot& robot = impl_->robot;
  if (robot.releasable()) {
    const bool lock = !released_->Get(context);
    if (lock != s.locked) {
      if (lock) {
        robot.payload().lockAt(s.state, SimTK::Vec3(0.0), SimTK::Motion::Position);
      } else {
        robot.payload().unlock(s.state);
      }
      s.locked = lock;
    }
  }
  const auto q_value = q_->Get(context);
  const auto u_value = v_->Get(context);
  SimTK::Vector& q = s.state.updQ();
  for (int i = 0; i < impl_->nq; ++i) q[i] = q_value[i];
  SimTK::Vector& u = s.state.updU();
  for (int i = 0; i < impl_->nu; ++i) u[i] = u_value[i];
  Realize(s.state, SimTK::Stage::Velocity);
  s.velocity_epoch = context.epoch();
  return s.state;
}

const SimTK::State& FreeFloatingPlant::RealizeAcceleration(const BlockContext& context) const {
  Scratch& s = context.scratch<Scratch>();
  if (s.acceleration_epoch == context.epoch()) return s.state;
  RealizeVelocity(context);
  const Eigen::VectorXd& torque = u_->Eval(context);
  for (int i = 0; i < impl_->n; ++i) s.torques[3 + i] = torque[i];
  impl_->robot.torques().setAllMobilityForces(s.state, s.torques);
  Realize(s.state, SimTK::Stage::Acceleration);
  s.acceleration_epoch = context.epoch();
  return s.state;
}

const FreeFloatingModel& FreeFloatingPlant::TrueModel(const BlockContext& context) const {
  Scratch& s = context.scratch<Scratch>();
  return (has_payload() && !released_->Get(context)) ? s.with_payload : s.without_payload;
}

const ReducedDynamics& FreeFloatingPlant::TrueReducedDynamics(const BlockContext& context) const {
  Scratch& s = context.scratch<Scratch>();
  ReadRobotState(context, &s.q, &s.v);
  TrueModel(context).CalcReducedDynamics(s.q, s.v, &s.reduced);
  return s.reduced;
}

void FreeFloatingPlant::CalcTimeDerivatives(const BlockContext& context,
                                            Eigen::Ref<Eigen::VectorXd> xdot) const {
  const SimTK::State& state = RealizeAcceleration(context);
  const SimTK::Vector& qdot = state.getQDot();
  const SimTK::Vector& udot = state.getUDot();
  auto q_dot = q_->Derivative(xdot);
  auto u_dot = v_->Derivative(xdot);
  for (int i = 0; i < impl_->nq; ++i) q_dot[i] = qdot[i];
  for (int i = 0; i < impl_->nu; ++i) u_dot[i] = udot[i];
}

}  // namespace iac
