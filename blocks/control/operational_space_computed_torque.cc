#include "blocks/control/operational_space_computed_torque.h"

#include <cstdint>

#include "plant/make_dynamics_model.h"
#include "plant/model/task_kinematics.h"

namespace iac {

class OperationalSpaceComputedTorque::Scratch : public BlockScratch, public Torques {
 public:
  explicit Scratch(const DynamicsModel& model)
      : Torques(model.num_joints()),
        data(model.MakeData()),
        kin(TaskKinematics::Sized(model.task_kind(), model.num_base_v(), model.num_joints())),
        r(model.task_dimension()),
        qdd(model.num_joints()),
        pull(model.num_joints()) {}
  std::uint64_t epoch = 0;
  DynamicsModelData data;
  TaskKinematics kin;
  Eigen::VectorXd r, qdd, pull;
};

OperationalSpaceComputedTorque::OperationalSpaceComputedTorque(
    std::string name, const RobotSetup& nominal, DampedLeastSquares dls,
    const NullSpacePosture::Defaults& posture)
    : OperationalSpaceComputedTorque(
          std::move(name), MakeDynamicsModel(nominal, PlantEngine::kSimbody), dls, posture) {}

OperationalSpaceComputedTorque::OperationalSpaceComputedTorque(
    std::string name, std::shared_ptr<const DynamicsModel> nominal, DampedLeastSquares dls,
    const NullSpacePosture::Defaults& posture)
    : OperationalSpaceLaw(std::move(name), "OperationalSpaceComputedTorque", nominal->num_joints(),
                          nominal->task_dimension()),
      model_(std::move(nominal)) {
  Xdd_c_ = &DeclareInput("Xdd_c", k_);
  H_ = &DeclareMatrixInput("H", n_, n_);
  V_ = &DeclareInput("V", n_);
  q_ = &DeclareInput("q", model_->num_q());
  v_ = &DeclareInput("v", model_->num_v());
  xdd_s_ = &DeclareInput("xdd_s", model_->num_base_v());
  DeclareSettingsAndOutputs(dls, posture);
}

std::unique_ptr<BlockScratch> OperationalSpaceComputedTorque::AllocateScratch() const {
  return std::make_unique<Scratch>(*model_);
}

const OperationalSpaceLaw::Torques& OperationalSpaceComputedTorque::Solve(
    const BlockContext& context) const {
  auto& s = context.scratch<Scratch>();
  if (s.epoch == context.epoch()) return s;
  const Eigen::VectorXd& q = q_->Eval(context);
  const Eigen::VectorXd& v = v_->Eval(context);
  model_->CalcTaskKinematics(s.data, q, v, &s.kin);
  // Eq. (49): the task acceleration the joints must supply.
  s.r = Xdd_c_->Eval(context) - s.kin.bias;
  s.r.noalias() -= s.kin.J_s * xdd_s_->Eval(context);
  if (posture_.Active(context)) {
    // qdd = z + J_m^# (r - J_m z): the posture pull z only in the task's null space.
    posture_.CalcPull(context, q.tail(n_), v.tail(n_), s.pull);
    s.r.noalias() -= s.kin.J_m * s.pull;
    s.singular = dls_.Solve(context, s.kin.J_m, s.r, /*relative=*/false, s.qdd);
    s.qdd += s.pull;
  } else {
    s.singular = dls_.Solve(context, s.kin.J_m, s.r, /*relative=*/false, s.qdd);
  }
  // Eq. (51).
  s.u = V_->Eval(context);
  s.u.noalias() += H_->EvalMatrix(context) * s.qdd;
  s.epoch = context.epoch();
  return s;
}

}  // namespace iac
