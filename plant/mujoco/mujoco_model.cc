#include "plant/mujoco/mujoco_model.h"

#include <stdexcept>

#include "plant/mujoco/mujoco_coordinates.h"
#include "plant/mujoco/mujoco_load.h"
#include "plant/mujoco/mujoco_mjcf.h"

namespace iac {

struct MujocoModel::Impl {
  Impl(const RobotModel& robot, const std::vector<Payload>& held_payloads,
       const std::vector<Payload>& free_bodies)
      : mjcf(WriteMujocoMjcf(robot, held_payloads, free_bodies)),
        model(LoadMujocoMjcf(mjcf)),
        data(mj_makeData(model.get())),
        coordinates(robot.base_kind(), robot.num_joints(), static_cast<int>(free_bodies.size())),
        num_joints(robot.num_joints()),
        first_joint_v(NumBaseV(robot.base_kind())),
        full_m(model->nv, model->nv),
        product(model->nv) {}

  Eigen::Map<Eigen::VectorXd> Qpos() const { return {data->qpos, model->nq}; }
  Eigen::Map<Eigen::VectorXd> Qvel() const { return {data->qvel, model->nv}; }

  [[noreturn]] static void Fail(const char* query, const std::string& problem) {
    throw std::invalid_argument(std::string("MujocoModel::") + query + ": " + problem);
  }

  static void CheckSize(const char* query, const char* name, Eigen::Index size, int expected) {
    if (size != expected) {
      Fail(query, std::string(name) + " must have " + std::to_string(expected) + " entries, got " +
                      std::to_string(size));
    }
  }

  void SetQ(const char* query, const Eigen::Ref<const Eigen::VectorXd>& q) const {
    if (const std::string problem = coordinates.QProblem(q); !problem.empty()) Fail(query, problem);
    coordinates.QposFromQ(q, Qpos());
  }

  void SetState(const char* query, const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Ref<const Eigen::VectorXd>& v) const {
    SetQ(query, q);
    if (v.size() != model->nv || !v.allFinite()) {
      Fail(query,
           "v must hold " + std::to_string(model->nv) + " finite numbers, got " + VectorText(v));
    }
    coordinates.QvelFromV(q, v, Qvel());
  }

  int BodyId(const std::string& name) const {
    const int id = mj_name2id(model.get(), mjOBJ_BODY, name.c_str());
    if (id > 0) return id;
    std::string names;
    for (int i = 1; i < model->nbody; ++i) {
      names += std::string(i > 1 ? ", '" : "'") + mj_id2name(model.get(), mjOBJ_BODY, i) + "'";
    }
    throw std::invalid_argument("MujocoModel: no body '" + name + "'; bodies: " + names);
  }

  std::string mjcf;
  MujocoModelPointer model;
  MujocoDataPointer data;
  MujocoCoordinates coordinates;
  int num_joints;
  int first_joint_v;        // the first arm joint in v (and qvel)
  Eigen::MatrixXd full_m;   // nv x nv, MuJoCo's order
  Eigen::VectorXd product;  // nv, M qvel
};

MujocoModel::MujocoModel(const RobotModel& robot, const std::vector<Payload>& held_payloads,
                         const std::vector<Payload>& free_bodies)
    : impl_(std::make_unique<Impl>(robot, held_payloads, free_bodies)) {}
MujocoModel::~MujocoModel() = default;
MujocoModel::MujocoModel(MujocoModel&&) noexcept = default;
MujocoModel& MujocoModel::operator=(MujocoModel&&) noexcept = default;

int MujocoModel::num_q() const { return impl_->model->nq; }
int MujocoModel::num_v() const { return impl_->model->nv; }
int MujocoModel::num_joints() const { return impl_->num_joints; }
const std::string& MujocoModel::mjcf() const { return impl_->mjcf; }

void MujocoModel::CalcAcceleration(const Eigen::Ref<const Eigen::VectorXd>& q,
                                   const Eigen::Ref<const Eigen::VectorXd>& v,
                                   const Eigen::Ref<const Eigen::VectorXd>& u,
                                   Eigen::Ref<Eigen::VectorXd> vdot) const {
  Impl& m = *impl_;
  m.SetState("CalcAcceleration", q, v);
  Impl::CheckSize("CalcAcceleration", "u", u.size(), m.num_joints);
  Impl::CheckSize("CalcAcceleration", "vdot", vdot.size(), m.model->nv);
  // The joints' dofs are the same in v and qvel; qfrc_applied stays zero elsewhere.
  Eigen::Map<Eigen::VectorXd>(m.data->qfrc_applied + m.first_joint_v, m.num_joints) = u;
  mj_forward(m.model.get(), m.data.get());
  m.coordinates.VFromQvel(q, Eigen::Map<const Eigen::VectorXd>(m.data->qacc, m.model->nv), vdot);
}

void MujocoModel::CalcMassMatrix(const Eigen::Ref<const Eigen::VectorXd>& q,
                                 Eigen::Ref<Eigen::MatrixXd> M) const {
  Impl& m = *impl_;
  m.SetQ("CalcMassMatrix", q);
  Impl::CheckSize("CalcMassMatrix", "M's rows", M.rows(), m.model->nv);
  Impl::CheckSize("CalcMassMatrix", "M's columns", M.cols(), m.model->nv);
  mj_kinematics(m.model.get(), m.data.get());
  mj_comPos(m.model.get(), m.data.get());
  mj_crb(m.model.get(), m.data.get());
  mj_fullM(m.model.get(), m.full_m.data(), m.data->qM);  // symmetric: row or column major
  m.coordinates.MassFromMujoco(q, m.full_m, M);
}

void MujocoModel::CalcBias(const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& v,
                           Eigen::Ref<Eigen::VectorXd> c) const {
  Impl& m = *impl_;
  m.SetState("CalcBias", q, v);
  Impl::CheckSize("CalcBias", "c", c.size(), m.model->nv);
  mj_fwdPosition(m.model.get(), m.data.get());
  mj_fwdVelocity(m.model.get(), m.data.get());
  m.coordinates.VFromQvel(q, Eigen::Map<const Eigen::VectorXd>(m.data->qfrc_bias, m.model->nv), c);
}

double MujocoModel::CalcKineticEnergy(const Eigen::Ref<const Eigen::VectorXd>& q,
                                      const Eigen::Ref<const Eigen::VectorXd>& v) const {
  Impl& m = *impl_;
  m.SetState("CalcKineticEnergy", q, v);
  mj_kinematics(m.model.get(), m.data.get());
  mj_comPos(m.model.get(), m.data.get());
  mj_crb(m.model.get(), m.data.get());
  mj_mulM(m.model.get(), m.data.get(), m.product.data(), m.data->qvel);
  return 0.5 * m.product.dot(m.Qvel());
}

Eigen::Matrix<double, 6, 1> MujocoModel::CalcMomentum(
    const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v) const {
  Impl& m = *impl_;
  m.SetState("CalcMomentum", q, v);
  mj_kinematics(m.model.get(), m.data.get());
  mj_comPos(m.model.get(), m.data.get());
  mj_comVel(m.model.get(), m.data.get());
  mj_subtreeVel(m.model.get(), m.data.get());
  // The world body's subtree is everything: its angular momentum is about the centre of
  // mass c, so about W's origin it is L_c + c x p.
  const Eigen::Vector3d c = Eigen::Map<const Eigen::Vector3d>(m.data->subtree_com);
  const Eigen::Vector3d p =
      m.model->body_subtreemass[0] * Eigen::Map<const Eigen::Vector3d>(m.data->subtree_linvel);
  Eigen::Matrix<double, 6, 1> h;
  h << Eigen::Map<const Eigen::Vector3d>(m.data->subtree_angmom) + c.cross(p), p;
  return h;
}

Eigen::Isometry3d MujocoModel::CalcBodyPose(const Eigen::Ref<const Eigen::VectorXd>& q,
                                            const std::string& body) const {
  Impl& m = *impl_;
  const int id = m.BodyId(body);
  m.SetQ("CalcBodyPose", q);
  mj_kinematics(m.model.get(), m.data.get());
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = QuaternionFromWxyz(Eigen::Map<const Eigen::Vector4d>(m.data->xquat + 4 * id))
                      .toRotationMatrix();
  X_WB.translation() = Eigen::Map<const Eigen::Vector3d>(m.data->xpos + 3 * id);
  return X_WB;
}

void MujocoModel::IntegrateQ(const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                             Eigen::Ref<Eigen::VectorXd> q_next) const {
  Impl& m = *impl_;
  m.SetState("IntegrateQ", q, v);
  Impl::CheckSize("IntegrateQ", "q_next", q_next.size(), m.model->nq);
  mj_integratePos(m.model.get(), m.data->qpos, m.data->qvel, dt);
  m.coordinates.QFromQpos(m.Qpos(), q_next);
}

MassProperties MujocoModel::CompiledMassProperties(const std::string& body) const {
  const mjModel& model = *impl_->model;
  const int id = impl_->BodyId(body);
  const Eigen::Matrix3d R_BI =
      QuaternionFromWxyz(Eigen::Map<const Eigen::Vector4d>(model.body_iquat + 4 * id))
          .normalized()
          .toRotationMatrix();
  const Eigen::Matrix3d inertia =
      R_BI * Eigen::Map<const Eigen::Vector3d>(model.body_inertia + 3 * id).asDiagonal() *
      R_BI.transpose();
  return MassProperties{model.body_mass[id],
                        Eigen::Map<const Eigen::Vector3d>(model.body_ipos + 3 * id),
                        0.5 * (inertia + inertia.transpose())};
}

}  // namespace iac
