#include "blocks/spacecraft_loop_gain.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "plant/end_effector_kinematics.h"
#include "plant/reduced_dynamics.h"

namespace iac {

namespace {

RobotParameters WithoutPayload(RobotParameters p) {
  p.payload_mass = 0.0;
  return p;
}

}  // namespace

SpacecraftLoopGain::SpacecraftLoopGain(std::string name, const RobotParameters& truth,
                                       std::optional<double> release_time)
    : LeafBlock(std::move(name)), loaded_(truth), release_time_(release_time) {
  const int n = truth.num_joints();
  if (release_time_ && truth.payload_mass > 0.0) released_.emplace(WithoutPayload(truth));
  const InputPort& q = DeclareInput("q", 3 + n);
  const InputPort& v = DeclareInput("v", 3 + n);
  DeclareOutput(
      "rho", 1,
      [this, q = &q, v = &v](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> rho) {
        const bool after = released_ && context.time() >= *release_time_;
        rho[0] = SpectralRadius(after ? *released_ : loaded_, q->Eval(context), v->Eval(context));
      });
}

SpacecraftLoopGain::~SpacecraftLoopGain() = default;

double SpacecraftLoopGain::SpectralRadius(const FreeFloatingModel& model, const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& v) {
  const int n = model.num_joints();
  ReducedDynamics dynamics = ReducedDynamics::Sized(n);
  EndEffectorKinematics kinematics = EndEffectorKinematics::Sized(n);
  model.CalcReducedDynamics(q, v, &dynamics);
  model.CalcEndEffector(q, v, &kinematics);
  const Eigen::MatrixXd G = kinematics.J_m.completeOrthogonalDecomposition().solve(
      kinematics.J_s * dynamics.H_ss.ldlt().solve(dynamics.H_sm));
  return G.eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace iac
