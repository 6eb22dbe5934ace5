#include "blocks/diagnostics/measurement_residual.h"

namespace iac {

MeasurementResidual::MeasurementResidual(std::string name, int num_inputs, int num_measurements)
    : LeafBlock(std::move(name)) {
  const int n = num_inputs, m = num_measurements;
  const InputPort& u = DeclareInput("u", n);
  const InputPort& z = DeclareInput("z", m);
  const InputPort& xbar = DeclareMatrixInput("xbar", n + 1, m);
  DeclareOutput("residual", m,
                [u = &u, z = &z, xbar = &xbar, n](const BlockContext& context,
                                                  Eigen::Ref<Eigen::VectorXd> r) {
                  const auto X = xbar->EvalMatrix(context);
                  r = z->Eval(context);
                  r.noalias() -= X.topRows(n).transpose() * u->Eval(context);
                  r -= X.row(n).transpose();
                });
}

}  // namespace iac
