#include "blocks/diagnostics/spacecraft_loop_gain.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>

namespace iac {

SpacecraftLoopGain::SpacecraftLoopGain(std::string name, int num_base_v, int num_joints,
                                       int task_dimension)
    : LeafBlock(std::move(name)) {
  const int nv = num_base_v + num_joints;
  const InputPort& H = DeclareMatrixInput("H", nv, nv);
  const InputPort& J = DeclareMatrixInput("J", task_dimension, nv);
  DeclareOutput(
      "rho", 1,
      [H = &H, J = &J, num_base_v](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> rho) {
        rho[0] = SpectralRadius(H->EvalMatrix(context), J->EvalMatrix(context), num_base_v);
      });
}

double SpacecraftLoopGain::SpectralRadius(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                          const Eigen::Ref<const Eigen::MatrixXd>& J,
                                          int num_base_v) {
  const int nb = num_base_v;
  const int n = static_cast<int>(H.rows()) - nb;
  if (nb == 0) return 0.0;
  const Eigen::MatrixXd base_solve = H.topLeftCorner(nb, nb).ldlt().solve(H.topRightCorner(nb, n));
  const Eigen::MatrixXd J_m = J.rightCols(n);
  const Eigen::MatrixXd G =
      J_m.completeOrthogonalDecomposition().solve(J.leftCols(nb) * base_solve);
  return G.eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace iac
