#include "plant/free_floating_model.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

#include "plant/simbody_robot.h"

namespace iac {

struct FreeFloatingModel::Impl {
  Impl(const RobotParameters& nominal)
      : parameters(nominal), robot(nominal, SimbodyRobot::Payload::kWelded) {
    const int n = robot.num_joints();
    const int nu = robot.num_robot_coordinates();
    state = robot.default_state();
    last_q.setConstant(nu, std::nan(""));
    last_v.setConstant(nu, std::nan(""));
    H.setZero(nu, nu);
    C.setZero(nu);
    M_simbody.resize(nu, nu);
    J_simbody.resize(3, nu);
    C_simbody.resize(nu);
    tip_body.assign(1, robot.last_link().getMobilizedBodyIndex());
    tip_station.assign(1, robot.tip_station());
    tip_bias.resize(1);
    solved_sm.setZero(3, n);
    solved_s.setZero(3);
    reduced = ReducedDynamics::Sized(n);
    h_m_llt = Eigen::LLT<Eigen::MatrixXd>(n);
    M_inverse.setZero(n, n);
    b.setZero(n);
  }

  void CheckSizes(const char* query, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
    const int nu = robot.num_robot_coordinates();
    for (const auto& [name, vec] : {std::pair<const char*, const Eigen::VectorXd*>{"q", &q},
                                    std::pair<const char*, const Eigen::VectorXd*>{"v", &v}}) {
      if (vec->size() != nu) {
        std::ostringstream message;
        message << "FreeFloatingModel::" << query << ": " << name
                << " must have 3 + num_joints() = " << nu << " entries (theta, x, y, q_m), got "
                << vec->size();
        throw std::invalid_argument(message.str());
      }
    }
  }

  // Sets (q, v) and realizes to Velocity, unless they equal the previous query's.
  void SetConfiguration(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    if (q == last_q && v == last_v) return;
    SimTK::Vector& sq = state.updQ();
    SimTK::Vector& su = state.updU();
    for (int i = 0; i < q.size(); ++i) {
      sq[i] = q[i];
      su[i] = v[i];  // u = qdot for Planar and Pin mobilizers
    }
    robot.system().realize(state, SimTK::Stage::Velocity);
    last_q = q;
    last_v = v;
    dynamics_valid = false;
  }

  // H, C and the base solves at the current configuration.
  void EnsureDynamics() {
    if (dynamics_valid) return;
    const int nu = robot.num_robot_coordinates();
    const int n = robot.num_joints();
    robot.matter().calcM(state, M_simbody);
    for (int j = 0; j < nu; ++j) {
      for (int i = 0; i < nu; ++i) H(i, j) = M_simbody(i, j);
    }
    // Inverse dynamics with udot = 0 and no applied force: the Coriolis/centrifugal V.
    robot.matter().calcResidualForceIgnoringConstraints(state, no_forces, no_body_forces, no_udot,
                                                        C_simbody);
    for (int i = 0; i < nu; ++i) C[i] = C_simbody[i];
    h_ss_llt.compute(H.topLeftCorner<3, 3>());
    solved_sm = H.topRightCorner(3, n);
    h_ss_llt.solveInPlace(solved_sm);
    solved_s = C.head<3>();
    h_ss_llt.solveInPlace(solved_s);
    dynamics_valid = true;
  }

  RobotParameters parameters;
  SimbodyRobot robot;
  SimTK::State state;
  Eigen::VectorXd last_q, last_v;
  bool dynamics_valid = false;
  SimTK::Matrix M_simbody;
  SimTK::Matrix J_simbody;  // tip station Jacobian, 3 x nu
  SimTK::Vector C_simbody;
  const SimTK::Vector no_forces, no_udot;
  const SimTK::Vector_<SimTK::SpatialVec> no_body_forces;
  // The tip as one-task arrays: the array form of calcBiasForStationJacobian then fills
  // tip_bias without allocating (the single-station overload allocates its result).
  SimTK::Array_<SimTK::MobilizedBodyIndex> tip_body;
  SimTK::Array_<SimTK::Vec3> tip_station;
  SimTK::Vector_<SimTK::Vec3> tip_bias;
  Eigen::MatrixXd H;  // (3 + n) x (3 + n)
  Eigen::VectorXd C;  // 3 + n
  Eigen::LLT<Eigen::Matrix3d> h_ss_llt;
  Eigen::MatrixXd solved_sm;  // H_ss^-1 H_sm
  Eigen::Vector3d solved_s;   // H_ss^-1 V_s
  ReducedDynamics reduced;    // for CalcGeneralizedParameters
  Eigen::LLT<Eigen::MatrixXd> h_m_llt;
  Eigen::MatrixXd M_inverse;
  Eigen::VectorXd b;
};

FreeFloatingModel::FreeFloatingModel(const RobotParameters& nominal)
    : impl_(std::make_unique<Impl>(nominal)) {}
FreeFloatingModel::~FreeFloatingModel() = default;
FreeFloatingModel::FreeFloatingModel(FreeFloatingModel&&) noexcept = default;
FreeFloatingModel& FreeFloatingModel::operator=(FreeFloatingModel&&) noexcept = default;

int FreeFloatingModel::num_joints() const { return impl_->robot.num_joints(); }
const RobotParameters& FreeFloatingModel::parameters() const { return impl_->parameters; }

void FreeFloatingModel::CalcReducedDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                            ReducedDynamics* out) const {
  Impl& m = *impl_;
  m.CheckSizes("CalcReducedDynamics", q, v);
  m.SetConfiguration(q, v);
  m.EnsureDynamics();
  const int n = num_joints();
  out->H_ss = m.H.topLeftCorner<3, 3>();
  out->H_sm = m.H.topRightCorner(3, n);
  out->H_mm = m.H.bottomRightCorner(n, n);
  out->V_s = m.C.head<3>();
  out->V_mq = m.C.tail(n);
  // eq. (46)
  out->H_m = out->H_mm;
  out->H_m.noalias() -= out->H_sm.transpose() * m.solved_sm;
  out->V_m = out->V_mq;
  out->V_m.noalias() -= out->H_sm.transpose() * m.solved_s;
  // Symmetric in exact arithmetic; remove round-off asymmetry for Cholesky users.
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < i; ++j) {
      const double mean = 0.5 * (out->H_m(i, j) + out->H_m(j, i));
      out->H_m(i, j) = mean;
      out->H_m(j, i) = mean;
    }
  }
}

void FreeFloatingModel::CalcEndEffector(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                        EndEffectorKinematics* out) const {
  Impl& m = *impl_;
  m.CheckSizes("CalcEndEffector", q, v);
  m.SetConfiguration(q, v);
  m.EnsureDynamics();
  const SimbodyRobot& robot = m.robot;
  const int n = num_joints();
  const SimTK::MobilizedBody& last = robot.last_link();
  const SimTK::Vec3 p = last.findStationLocationInGround(m.state, robot.tip_station());
  const SimTK::Vec3 pd = last.findStationVelocityInGround(m.state, robot.tip_station());
  out->position = Eigen::Vector2d(p[0], p[1]);
  out->velocity = Eigen::Vector2d(pd[0], pd[1]);
  // Station Jacobian (3 x nu, w.r.t. u = qdot) of the tip; rows x, y.
  robot.matter().calcStationJacobian(m.state, last.getMobilizedBodyIndex(), robot.tip_station(),
                                     m.J_simbody);
  out->J_s.resize(2, 3);
  out->J_m.resize(2, n);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 3; ++c) out->J_s(r, c) = m.J_simbody(r, c);
    for (int c = 0; c < n; ++c) out->J_m(r, c) = m.J_simbody(r, 3 + c);
  }
  robot.matter().calcBiasForStationJacobian(m.state, m.tip_body, m.tip_station, m.tip_bias);
  out->bias = Eigen::Vector2d(m.tip_bias[0][0], m.tip_bias[0][1]);
  out->J_star = out->J_m;
  out->J_star.noalias() -= out->J_s * m.solved_sm;
}

void FreeFloatingModel::CalcGeneralizedParameters(const Eigen::VectorXd& q,
                                                  const Eigen::VectorXd& v,
                                                  Eigen::VectorXd* x) const {
  Impl& m = *impl_;
  m.CheckSizes("CalcGeneralizedParameters", q, v);
  CalcReducedDynamics(q, v, &m.reduced);
  m.h_m_llt.compute(m.reduced.H_m);
  m.M_inverse.setIdentity();
  m.h_m_llt.solveInPlace(m.M_inverse);
  m.b = m.reduced.V_m;
  m.h_m_llt.solveInPlace(m.b);
  m.b = -m.b;
  PackGeneralizedParameters(m.M_inverse, m.b, x);
}

Eigen::Vector3d FreeFloatingModel::CalcMomentum(const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& v) const {
  Impl& m = *impl_;
  m.CheckSizes("CalcMomentum", q, v);
  m.SetConfiguration(q, v);
  const SimTK::SpatialVec h = m.robot.matter().calcSystemMomentumAboutGroundOrigin(m.state);
  return Eigen::Vector3d(h[1][0], h[1][1], h[0][2]);
}

double FreeFloatingModel::CalcKineticEnergy(const Eigen::VectorXd& q,
                                            const Eigen::VectorXd& v) const {
  Impl& m = *impl_;
  m.CheckSizes("CalcKineticEnergy", q, v);
  m.SetConfiguration(q, v);
  return m.robot.matter().calcKineticEnergy(m.state);
}

void FreeFloatingModel::PackGeneralizedParameters(const Eigen::MatrixXd& M,
                                                  const Eigen::VectorXd& b, Eigen::VectorXd* x) {
  const int n = static_cast<int>(b.size());
  if (M.rows() != n || M.cols() != n) {
    std::ostringstream message;
    message << "FreeFloatingModel::PackGeneralizedParameters: M must be " << n << " x " << n
            << " (the size of b), got " << M.rows() << " x " << M.cols();
    throw std::invalid_argument(message.str());
  }
  x->resize(n * (n + 1));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) (*x)[i * (n + 1) + j] = M(i, j);
    (*x)[i * (n + 1) + n] = b[i];
  }
}

void FreeFloatingModel::UnpackGeneralizedParameters(const Eigen::VectorXd& x, Eigen::MatrixXd* M,
                                                    Eigen::VectorXd* b) {
  const int size = static_cast<int>(x.size());
  int n = static_cast<int>(std::lround((std::sqrt(1.0 + 4.0 * size) - 1.0) / 2.0));
  if (n < 1 || n * (n + 1) != size) {
    std::ostringstream message;
    message << "FreeFloatingModel::UnpackGeneralizedParameters: x must have n (n + 1) entries "
               "for some n >= 1, got "
            << size;
    throw std::invalid_argument(message.str());
  }
  M->resize(n, n);
  b->resize(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) (*M)(i, j) = x[i * (n + 1) + j];
    (*b)[i] = x[i * (n + 1) + n];
  }
}

}  // namespace iac
