#include "blocks/operational_space_computed_torque.h"

#include <cstdint>

#include "plant/end_effector_kinematics.h"

namespace iac {

class OperationalSpaceComputedTorque::Scratch : public BlockScratch {
 public:
  explicit Scratch(int n) : kin(EndEffectorKinematics::Sized(n)), qdd(n), u(n) {}
  std::uint64_t epoch = 0;
  EndEffectorKinematics kin;
  Eigen::VectorXd qdd, u;
  bool singular = false;
};

OperationalSpaceComputedTorque::OperationalSpaceComputedTorque(std::string name,
                                                               const RobotParameters& nominal,
                                                               DampedLeastSquares dls)
    : LeafBlock(std::move(name)), model_(nominal), n_(model_.num_joints()) {
  Xdd_c_ = &DeclareInput("Xdd_c", 2);
  H_ = &DeclareMatrixInput("H", n_, n_);
  V_ = &DeclareInput("V", n_);
  q_ = &DeclareInput("q", 3 + n_);
  v_ = &DeclareInput("v", 3 + n_);
  xdd_s_ = &DeclareInput("xdd_s", 3);
  dls_ = DampedLeastSquaresParameters(
      dls, [this](std::string parameter, double value) -> const Parameter& {
        return DeclareScalarParameter(std::move(parameter), value, ParameterSign::kPositive);
      });
  DeclareOutput("u", n_, [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> u) {
    u = Update(context).u;
  });
  DeclareOutput("singular", 1,
                [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> out) {
                  out(0) = Update(context).singular ? 1.0 : 0.0;
                });
}

std::unique_ptr<BlockScratch> OperationalSpaceComputedTorque::AllocateScratch() const {
  return std::make_unique<Scratch>(n_);
}

const OperationalSpaceComputedTorque::Scratch& OperationalSpaceComputedTorque::Update(
    const BlockContext& context) const {
  auto& s = context.scratch<Scratch>();
  if (s.epoch == context.epoch()) return s;
  model_.CalcEndEffector(q_->Eval(context), v_->Eval(context), &s.kin);
  // Eq. (49): the end-effector acceleration the joints must supply.
  Eigen::Vector2d r = Xdd_c_->Eval(context) - s.kin.bias;
  r.noalias() -= s.kin.J_s * xdd_s_->Eval(context);
  s.singular = dls_.Solve(context, s.kin.J_m, r, /*relative=*/false, s.qdd);
  // Eq. (51).
  s.u = V_->Eval(context);
  s.u.noalias() += H_->EvalMatrix(context) * s.qdd;
  s.epoch = context.epoch();
  return s;
}

}  // namespace iac
