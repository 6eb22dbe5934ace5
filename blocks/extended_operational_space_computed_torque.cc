#include "blocks/extended_operational_space_computed_torque.h"

#include <cstdint>
#include <stdexcept>

#include "plant/end_effector_kinematics.h"

namespace iac {

class ExtendedOperationalSpaceComputedTorque::Scratch : public BlockScratch {
 public:
  explicit Scratch(int n) : kin(EndEffectorKinematics::Sized(n)), J(2, n + 3), A(2, n), u(n) {}
  std::uint64_t epoch = 0;
  EndEffectorKinematics kin;
  Eigen::MatrixXd J;  // [J_m, J_s]: the rows of xbar are joints first, then the base
  Eigen::MatrixXd A;
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  Eigen::VectorXd u;
  bool singular = false;
};

ExtendedOperationalSpaceComputedTorque::ExtendedOperationalSpaceComputedTorque(
    std::string name, const RobotParameters& nominal, DampedLeastSquares dls)
    : ExtendedOperationalSpaceComputedTorque(std::move(name), FreeFloatingModel(nominal),
                                             nominal.num_joints(), dls) {}

ExtendedOperationalSpaceComputedTorque::ExtendedOperationalSpaceComputedTorque(
    std::string name, int num_joints, DampedLeastSquares dls)
    : ExtendedOperationalSpaceComputedTorque(std::move(name), std::nullopt, num_joints, dls) {}

ExtendedOperationalSpaceComputedTorque::ExtendedOperationalSpaceComputedTorque(
    std::string name, std::optional<FreeFloatingModel> model, int num_joints,
    DampedLeastSquares dls)
    : LeafBlock(std::move(name)), model_(std::move(model)), n_(num_joints) {
  if (n_ < 1) {
    throw std::invalid_argument("ExtendedOperationalSpaceComputedTorque '" + path() +
                                "': num_joints must be >= 1, got " + std::to_string(n_));
  }
  Xdd_c_ = &DeclareInput("Xdd_c", 2);
  xbar_ = &DeclareMatrixInput("xbar", n_ + 1, is_direct() ? 2 : n_ + 3);
  if (!is_direct()) {
    q_ = &DeclareInput("q", 3 + n_);
    v_ = &DeclareInput("v", 3 + n_);
  }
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

std::unique_ptr<BlockScratch> ExtendedOperationalSpaceComputedTorque::AllocateScratch() const {
  return std::make_unique<Scratch>(n_);
}

void ExtendedOperationalSpaceComputedTorque::TaskModel(const Eigen::VectorXd& xbar,
                                                       const Eigen::VectorXd& q,
                                                       const Eigen::VectorXd& v, Scratch* s) const {
  const int r = n_ + 1;
  if (is_direct()) {
    // xbar = [a_1; d_1; a_2; d_2]: column i of this r x 2 map is row i of [A | d].
    const Eigen::Map<const Eigen::MatrixXd> X(xbar.data(), r, 2);
    s->A = X.topRows(n_).transpose();
    s->d = X.row(n_).transpose();
    return;
  }
  // Column j of this r x (n+3) map is row j of [M | b; M_s | b_s].
  const Eigen::Map<const Eigen::MatrixXd> X(xbar.data(), r, n_ + 3);
  model_->CalcEndEffector(q, v, &s->kin);
  s->J.leftCols(n_) = s->kin.J_m;
  s->J.rightCols(3) = s->kin.J_s;
  s->A.noalias() = s->J * X.topRows(n_).transpose();  // J_m M + J_s M_s
  s->d = s->kin.bias;
  s->d.noalias() += s->J * X.row(n_).transpose();  // + J_m b + J_s b_s
}

void ExtendedOperationalSpaceComputedTorque::CalcTaskModel(const Eigen::VectorXd& xbar,
                                                           const Eigen::VectorXd& q,
                                                           const Eigen::VectorXd& v,
                                                           Eigen::MatrixXd* A,
                                                           Eigen::Vector2d* d) const {
  const int size = (is_direct() ? 2 : n_ + 3) * (n_ + 1);
  if (xbar.size() != size || (!is_direct() && (q.size() != 3 + n_ || v.size() != 3 + n_))) {
    throw std::invalid_argument("ExtendedOperationalSpaceComputedTorque '" + path() +
                                "'::CalcTaskModel: xbar must have size " + std::to_string(size) +
                                " and q, v size " + std::to_string(3 + n_));
  }
  Scratch s(n_);
  TaskModel(xbar, q, v, &s);
  *A = s.A;
  *d = s.d;
}

const ExtendedOperationalSpaceComputedTorque::Scratch&
ExtendedOperationalSpaceComputedTorque::Update(const BlockContext& context) const {
  auto& s = context.scratch<Scratch>();
  if (s.epoch == context.epoch()) return s;
  const Eigen::VectorXd& xbar = xbar_->Eval(context);
  if (is_direct()) {
    TaskModel(xbar, xbar, xbar, &s);  // q, v unused in the direct form
  } else {
    TaskModel(xbar, q_->Eval(context), v_->Eval(context), &s);
  }
  const Eigen::Vector2d r = Xdd_c_->Eval(context) - s.d;
  s.singular = dls_.Solve(context, s.A, r, /*relative=*/true, s.u);
  s.epoch = context.epoch();
  return s;
}

}  // namespace iac
