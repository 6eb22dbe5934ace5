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

namespace {

/// The spectral radius of G (SpacecraftLoopGain), in matrices of type `Matrix`: with a
/// fixed largest size, nothing is allocated on the heap.
template <class Matrix>
double SpectralRadiusIn(const Eigen::Ref<const Eigen::MatrixXd>& H,
                        const Eigen::Ref<const Eigen::MatrixXd>& J, int nb) {
  const int n = static_cast<int>(H.rows()) - nb;
  const Matrix H_ss = H.topLeftCorner(nb, nb);
  const Matrix H_sm = H.topRightCorner(nb, n);
  const Matrix base_solve = Eigen::LDLT<Matrix>(H_ss).solve(H_sm);
  const Matrix J_m = J.rightCols(n);
  const Matrix J_s = J.leftCols(nb);
  const Matrix G = Eigen::CompleteOrthogonalDecomposition<Matrix>(J_m).solve(J_s * base_solve);
  return Eigen::EigenSolver<Matrix>(G, false).eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace

double SpacecraftLoopGain::SpectralRadius(const Eigen::Ref<const Eigen::MatrixXd>& H,
                                          const Eigen::Ref<const Eigen::MatrixXd>& J,
                                          int num_base_v) {
  if (num_base_v == 0) return 0.0;
  constexpr int kMax = 16;  // up to 16 velocity coordinates (a free base and 10 joints)
  if (H.rows() <= kMax && J.rows() <= kMax) {
    using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMax, kMax>;
    return SpectralRadiusIn<Small>(H, J, num_base_v);
  }
  return SpectralRadiusIn<Eigen::MatrixXd>(H, J, num_base_v);
}

}  // namespace iac
