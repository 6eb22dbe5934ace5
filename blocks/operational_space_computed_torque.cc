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
  DeclareInput("Xdd_c", 2);
  DeclareInput("H", n_ * n_);
  DeclareInput("V", n_);
  DeclareInput("q", 3 + n_);
  DeclareInput("v", 3 + n_);
  DeclareInput("xdd_s", 3);
  dls_ = DampedLeastSquaresParameters(dls, "OperationalSpaceComputedTorque '" + path() + "'",
                                      [this](std::string parameter, const Eigen::VectorXd& value) {
                                        return DeclareParameter(std::move(parameter), value);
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
  const Eigen::VectorXd& Xdd_c = context.input(0);
  const Eigen::VectorXd& V = context.input(2);
  model_.CalcEndEffector(context.input(3), context.input(4), &s.kin);
  // Eq. (49): the end-effector acceleration the joints must supply.
  Eigen::Vector2d r = Xdd_c - s.kin.bias;
  r.noalias() -= s.kin.J_s * context.input(5);
  s.singular = dls_.Solve(context, s.kin.J_m, r, /*relative=*/false, s.qdd);
  // Eq. (51).
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const RowMajor> H(context.input(1).data(), n_, n_);
  s.u = V;
  s.u.noalias() += H * s.qdd;
  s.epoch = context.epoch();
  return s;
}

}  // namespace iac
