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
        coordinates(robot.base_kind(), robot.num_joints(), static_cast<int>(free_bodies.size())),
        num_joints(robot.num_joints()),
        first_joint_v(NumBaseV(robot.base_kind())) {}

  [[noreturn]] static void Fail(const char* query, const std::string& problem) {
    throw std::invalid_argument(std::string("MujocoModel::") + query + ": " + problem);
  }

  static void CheckSize(const char* query, const char* name, Eigen::Index size, int expected) {
    if (size != expected) {
      Fail(query, std::string(name) + " must have " + std::to_string(expected) + " entries, got " +
                      std::to_string(size));
    }
  }

  void SetQ(MujocoModelData::Impl& d, const char* query,
            const Eigen::Ref<const Eigen::VectorXd>& q) const;
  void SetState(MujocoModelData::Impl& d, const char* query,
                const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Ref<const Eigen::VectorXd>& v) const;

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
  MujocoCoordinates coordinates;
  int num_joints;
  int first_joint_v;  // the first arm joint in v (and qvel)
};

struct MujocoModelData::Impl {
  explicit Impl(const MujocoModel::Impl& m)
      : owner(&m),
        data(mj_makeData(m.model.get())),
        full_m(m.model->nv, m.model->nv),
        product(m.model->nv) {
    if (!data) throw std::runtime_error("MujocoModel: MuJoCo could not make its data");
  }
  Eigen::Map<Eigen::VectorXd> Qpos() const { return {data->qpos, owner->model->nq}; }
  Eigen::Map<Eigen::VectorXd> Qvel() const { return {data->qvel, owner->model->nv}; }

  const MujocoModel::Impl* owner;  // the model that made this data
  MujocoDataPointer data;
  Eigen::MatrixXd full_m;   // nv x nv, MuJoCo's order
  Eigen::VectorXd product;  // nv, M qvel
};

void MujocoModel::Impl::SetQ(MujocoModelData::Impl& d, const char* query,
                             const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (const std::string problem = coordinates.QProblem(q); !problem.empty()) Fail(query, problem);
  coordinates.QposFromQ(q, d.Qpos());
}

void MujocoModel::Impl::SetState(MujocoModelData::Impl& d, const char* query,
                                 const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& v) const {
  SetQ(d, query, q);
  if (v.size() != model->nv || !v.allFinite()) {
    Fail(query,
         "v must hold " + std::to_string(model->nv) + " finite numbers, got " + VectorText(v));
  }
  coordinates.QvelFromV(q, v, d.Qvel());
}

MujocoModelData::MujocoModelData(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MujocoModelData::~MujocoModelData() = default;
MujocoModelData::MujocoModelData(MujocoModelData&&) noexcept = default;
MujocoModelData& MujocoModelData::operator=(MujocoModelData&&) noexcept = default;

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

MujocoModelData MujocoModel::MakeData() const {
  return MujocoModelData(std::make_unique<MujocoModelData::Impl>(*impl_));
}

MujocoModelData::Impl& MujocoModel::Checked(MujocoModelData& data, const char* query) const {
  if (data.impl_ == nullptr || data.impl_->owner != impl_.get()) {
    Impl::Fail(query,
               "the data was made by another model (or moved from); make it with this "
               "model's MakeData()");
  }
  return *data.impl_;
}

void MujocoModel::CalcAcceleration(MujocoModelData& data,
                                   const Eigen::Ref<const Eigen::VectorXd>& q,
                                   const Eigen::Ref<const Eigen::VectorXd>& v,
                                   const Eigen::Ref<const Eigen::VectorXd>& u,
                                   Eigen::Ref<Eigen::VectorXd> vdot) const {
  const Impl& m = *impl_;
  MujocoModelData::Impl& d = Checked(data, "CalcAcceleration");
  m.SetState(d, "CalcAcceleration", q, v);
  Impl::CheckSize("CalcAcceleration", "u", u.size(), m.num_joints);
  Impl::CheckSize("CalcAcceleration", "vdot", vdot.size(), m.model->nv);
  // The joints' dofs are the same in v and qvel; qfrc_applied stays zero elsewhere.
  Eigen::Map<Eigen::VectorXd>(d.data->qfrc_applied + m.first_joint_v, m.num_joints) = u;
  mj_forward(m.model.get(), d.data.get());
  m.coordinates.VFromQvel(q, Eigen::Map<const Eigen::VectorXd>(d.data->qacc, m.model->nv), vdot);
}

void MujocoModel::CalcMassMatrix(MujocoModelData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 Eigen::Ref<Eigen::MatrixXd> M) const {
  const Impl& m = *impl_;
  MujocoModelData::Impl& d = Checked(data, "CalcMassMatrix");
  m.SetQ(d, "CalcMassMatrix", q);
  Impl::CheckSize("CalcMassMatrix", "M's rows", M.rows(), m.model->nv);
  Impl::CheckSize("CalcMassMatrix", "M's columns", M.cols(), m.model->nv);
  mj_kinematics(m.model.get(), d.data.get());
  mj_comPos(m.model.get(), d.data.get());
  mj_crb(m.model.get(), d.data.get());
  mj_fullM(m.model.get(), d.full_m.data(), d.data->qM);  // symmetric: row or column major
  m.coordinates.MassFromMujoco(q, d.full_m, M);
}

void MujocoModel::CalcBias(MujocoModelData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& v,
                           Eigen::Ref<Eigen::VectorXd> c) const {
  const Impl& m = *impl_;
  MujocoModelData::Impl& d = Checked(data, "CalcBias");
  m.SetState(d, "CalcBias", q, v);
  Impl::CheckSize("CalcBias", "c", c.size(), m.model->nv);
  mj_fwdPosition(m.model.get(), d.data.get());
  mj_fwdVelocity(m.model.get(), d.data.get());
  m.coordinates.VFromQvel(q, Eigen::Map<const Eigen::VectorXd>(d.data->qfrc_bias, m.model->nv), c);
}

double MujocoModel::CalcKineticEnergy(MujocoModelData& data,
                                      const Eigen::Ref<const Eigen::VectorXd>& q,
                                      const Eigen::Ref<const Eigen::VectorXd>& v) const {
  const Impl& m = *impl_;
  MujocoModelData::Impl& d = Checked(data, "CalcKineticEnergy");
  m.SetState(d, "CalcKineticEnergy", q, v);
  mj_kinematics(m.model.get(), d.data.get());
  mj_comPos(m.model.get(), d.data.get());
  mj_crb(m.model.get(), d.data.get());
  mj_mulM(m.model.get(), d.data.get(), d.product.data(), d.data->qvel);
  return 0.5 * d.product.dot(d.Qvel());
}

Eigen::Matrix<double, 6, 1> MujocoModel::CalcMomentum(
    MujocoModelData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
    const Eigen::Ref<const Eigen::VectorXd>& v) const {
  const Impl& m = *impl_;
  MujocoModelData::Impl& d = Checked(data, "CalcMomentum");
  m.SetState(d, "CalcMomentum", q, v);
  mj_kinematics(m.model.get(), d.data.get());
  mj_comPos(m.model.get(), d.data.get());
  mj_comVel(m.model.get(), d.data.get());
  mj_subtreeVel(m.model.get(), d.data.get());
  // The world body's subtree is everything: its angular momentum is about the centre of
  // mass c, so about W's origin it is L_c + c x p.
  const Eigen::Vector3d c = Eigen::Map<const Eigen::Vector3d>(d.data->subtree_com);
  const Eigen::Vector3d p =
      m.model->body_subtreemass[0] * Eigen::Map<const Eigen::Vector3d>(d.data->subtree_linvel);
  Eigen::Matrix<double, 6, 1> h;
  h << Eigen::Map<const Eigen::Vector3d>(d.data->subtree_angmom) + c.cross(p), p;
  return h;
}

Eigen::Isometry3d MujocoModel::CalcBodyPose(MujocoModelData& data,
                                            const Eigen::Ref<const Eigen::VectorXd>& q,
                                            const std::string& body) const {
  const Impl& m = *impl_;
  MujocoModelData::Impl& d = Checked(data, "CalcBodyPose");
  const int id = m.BodyId(body);
  m.SetQ(d, "CalcBodyPose", q);
  mj_kinematics(m.model.get(), d.data.get());
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = QuaternionFromWxyz(Eigen::Map<const Eigen::Vector4d>(d.data->xquat + 4 * id))
                      .toRotationMatrix();
  X_WB.translation() = Eigen::Map<const Eigen::Vector3d>(d.data->xpos + 3 * id);
  return X_WB;
}

void MujocoModel::IntegrateQ(MujocoModelData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                             Eigen::Ref<Eigen::VectorXd> q_next) const {
  const Impl& m = *impl_;
  MujocoModelData::Impl& d = Checked(data, "IntegrateQ");
  m.SetState(d, "IntegrateQ", q, v);
  Impl::CheckSize("IntegrateQ", "q_next", q_next.size(), m.model->nq);
  mj_integratePos(m.model.get(), d.data->qpos, d.data->qvel, dt);
  m.coordinates.QFromQpos(d.Qpos(), q_next);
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
