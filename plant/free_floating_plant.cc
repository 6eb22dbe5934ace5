#include "plant/free_floating_plant.h"

#include <stdexcept>

namespace iac {

FreeFloatingPlant::FreeFloatingPlant(std::string name, const char* class_name,
                                     const RobotSetup& setup)
    : LeafBlock(std::move(name)),
      class_name_(class_name),
      n_(setup.robot.num_joints()),
      nq_(setup.robot.num_q()),
      nv_(setup.robot.num_v()),
      nbq_(nq_ - n_),
      nbv_(nv_ - n_),
      k_(setup.task.dimension()),
      pose_size_(setup.task.pose_size()),
      payloads_(static_cast<int>(setup.payloads.size())),
      planar_(setup.robot.base_kind() == BaseKind::kPlanar) {}

void FreeFloatingPlant::CheckInitialState(const Eigen::VectorXd& q0,
                                          const Eigen::VectorXd& v0) const {
  const auto check = [this](const Eigen::VectorXd& value, int size, const char* what) {
    if (value.size() != 0 && (value.size() != size || !value.allFinite())) {
      throw std::invalid_argument(std::string(class_name_) + " '" + path() + "': the initial " +
                                  what + " must be finite of size " + std::to_string(size) +
                                  ", got " + std::to_string(value.size()) + " entries");
    }
  };
  check(q0, nq_, "q");
  check(v0, nv_, "v");
}

void FreeFloatingPlant::DeclarePayloadEvents(const std::vector<Payload>& payloads) {
  for (int k = 0; k < static_cast<int>(payloads.size()); ++k) {
    const Payload& p = payloads[k];
    if (p.grasp_time) {
      DeclareEventTimes(
          "grasp_" + p.name, {*p.grasp_time},
          [this, k](const BlockContext& pre, StateUpdate& next) { Grasp(k, pre, next); });
    }
    if (p.release_time) {
      DeclareEventTimes(
          "release_" + p.name, {*p.release_time},
          [this, k](const BlockContext& pre, StateUpdate& next) { Release(k, pre, next); });
    }
  }
}

void FreeFloatingPlant::DeclareOutputs(const StateGroup& q, const StateGroup& v) {
  const auto none = Feedthrough::None();
  const auto part = [](const StateGroup* group, int offset, int size) {
    return [group, offset, size](const BlockContext& c, VectorRef y) {
      y = group->Get(c).segment(offset, size);
    };
  };
  DeclareOutput("q", nq_, part(&q, 0, nq_), none);
  DeclareOutput("v", nv_, part(&v, 0, nv_), none);
  DeclareOutput("q_m", n_, part(&q, nbq_, n_), none);
  DeclareOutput("qd_m", n_, part(&v, nbv_, n_), none);
  DeclareOutput("qdd_m", n_, &FreeFloatingPlant::CalcQddM);
  DeclareOutput("x_s", nbq_, part(&q, 0, nbq_), none);
  DeclareOutput("xd_s", nbv_, part(&v, 0, nbv_), none);
  DeclareOutput("xdd_s", nbv_, &FreeFloatingPlant::CalcXddS);
  DeclareOutput("momentum", planar_ ? 3 : 6, &FreeFloatingPlant::CalcMomentum, none);
  DeclareOutput("kinetic_energy", 1, &FreeFloatingPlant::CalcKineticEnergy, none);
  DeclareOutput("ee_pose", pose_size_, &FreeFloatingPlant::CalcEePose, none);
  DeclareOutput("ee_velocity", k_, &FreeFloatingPlant::CalcEeVelocity, none);
  DeclareOutput("ee_acceleration", k_, &FreeFloatingPlant::CalcEeAcceleration);
  DeclareMatrixOutput("H", nv_, nv_, &FreeFloatingPlant::CalcH, none);
  DeclareOutput("V", nv_, &FreeFloatingPlant::CalcV, none);
  DeclareMatrixOutput("J", k_, nv_, &FreeFloatingPlant::CalcJ, none);
  DeclareOutput("J_bias", k_, &FreeFloatingPlant::CalcJBias, none);
  DeclareMatrixOutput("H_m", n_, n_, &FreeFloatingPlant::CalcHm, none);
  DeclareOutput("V_m", n_, &FreeFloatingPlant::CalcVm, none);
  DeclareMatrixOutput("x_true", n_ + 1, n_, &FreeFloatingPlant::CalcXTrue, none);
  DeclareOutput("payload_poses", 7 * payloads_, &FreeFloatingPlant::CalcPayloadPoses, none);
  DeclareOutput("payload_velocities", 6 * payloads_, &FreeFloatingPlant::CalcPayloadVelocities,
                none);
}

}  // namespace iac
