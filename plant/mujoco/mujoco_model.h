#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "plant/model/mass_properties.h"
#include "plant/model/payload.h"
#include "plant/model/robot_model.h"

namespace iac {

/// MuJoCo 2.2 as a second, independent engine for a RobotModel: the MJCF of
/// plant/mujoco/mujoco_mjcf.h loaded into an mjModel and mjData it owns, queried in OUR coordinates
/// (plant/model/coordinates.h, converted in plant/mujoco/mujoco_coordinates.h):
///   q = [base q; joint q; each free body's q (7)], v = [base v; joint v; each free body's v (6)],
/// a free body's q and v in the free-base convention ([qw qx qy qz; p_WB], [w_WB in W; v_WB]).
/// Equations of motion in these coordinates: M(q) vdot + c(q, v) = [0; u; 0] (u the arm joint
/// torques, N m or N; no force on the base or the free bodies; no gravity, contact or limits).
///
/// The model and its data, as MuJoCo's own mjModel and mjData: the model is built once and
/// never changes; every query writes only the MujocoModelData it is given (an mjData and
/// workspaces), so one model serves any number of callers at once, each with its own data
/// (one per context, one per thread). Data made by one model must not be passed to another
/// (checked). After MakeData, queries allocate nothing (mjData's arena and fixed-size
/// workspaces), except error messages.
class MujocoModel;

/// The workspace of one caller's MujocoModel queries (see MujocoModel); made by
/// MujocoModel::MakeData, movable, not copyable.
class MujocoModelData {
 public:
  ~MujocoModelData();
  MujocoModelData(MujocoModelData&&) noexcept;
  MujocoModelData& operator=(MujocoModelData&&) noexcept;

 private:
  friend class MujocoModel;
  struct Impl;
  explicit MujocoModelData(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class MujocoModel {
 public:
  /// Writes and loads the MJCF. Throws RobotModelError for invalid payloads and, naming
  /// MuJoCo's message, if MuJoCo rejects the model (e.g. a repeated name, a body too light).
  MujocoModel(const RobotModel& robot, const std::vector<Payload>& held_payloads = {},
              const std::vector<Payload>& free_bodies = {});
  ~MujocoModel();
  MujocoModel(MujocoModel&&) noexcept;
  MujocoModel& operator=(MujocoModel&&) noexcept;

  int num_q() const;
  int num_v() const;
  int num_joints() const;
  /// The MJCF text the model was loaded from.
  const std::string& mjcf() const;

  /// A workspace for the queries below.
  MujocoModelData MakeData() const;

  /// vdot (size num_v(): rad/s^2, m/s^2) at (q, v) with arm joint torques `u` (size
  /// num_joints()), from mj_forward: qacc = M^-1 (qfrc_applied - qfrc_bias), converted.
  /// Throws std::invalid_argument naming the argument for wrong sizes, non-finite numbers
  /// or a zero quaternion (as every query).
  void CalcAcceleration(MujocoModelData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& v,
                        const Eigen::Ref<const Eigen::VectorXd>& u,
                        Eigen::Ref<Eigen::VectorXd> vdot) const;
  /// M(q), num_v() x num_v() (kg, kg m, kg m^2), symmetric: mj_fullM, converted.
  void CalcMassMatrix(MujocoModelData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                      Eigen::Ref<Eigen::MatrixXd> M) const;
  /// c(q, v), size num_v() (N, N m): MuJoCo's qfrc_bias (RNE at qacc = 0), converted.
  void CalcBias(MujocoModelData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> c) const;
  /// Kinetic energy 0.5 v^T M v of everything, J.
  double CalcKineticEnergy(MujocoModelData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& v) const;
  /// Total momentum of everything (robot, payloads, free bodies) from MuJoCo's body
  /// velocities (mj_subtreeVel), in W, angular first: [angular momentum about W's origin
  /// (kg m^2/s); linear momentum (kg m/s)].
  Eigen::Matrix<double, 6, 1> CalcMomentum(MujocoModelData& data,
                                           const Eigen::Ref<const Eigen::VectorXd>& q,
                                           const Eigen::Ref<const Eigen::VectorXd>& v) const;
  /// X_WB of the MuJoCo body `body` at q: a robot body (RobotModel::bodies() names), a held
  /// payload or a free body (their names). Throws listing the bodies if there is none.
  Eigen::Isometry3d CalcBodyPose(MujocoModelData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const std::string& body) const;
  /// q advanced by `dt` (s) at constant v by MuJoCo's mj_integratePos (free blocks: p += dt v_WB,
  /// the attitude turned by dt w_B in B; the rest: q += dt v) into `q_next`.
  void IntegrateQ(MujocoModelData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                  Eigen::Ref<Eigen::VectorXd> q_next) const;
  /// The mass properties of `body` as MuJoCo compiled them, in the body frame: body_mass,
  /// body_ipos and R(body_iquat) diag(body_inertia) R^T. Throws listing the bodies.
  MassProperties CompiledMassProperties(const std::string& body) const;

 private:
  friend class MujocoModelData;
  struct Impl;
  /// The data's workspace, after checking that this model made it.
  MujocoModelData::Impl& Checked(MujocoModelData& data, const char* query) const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace iac
