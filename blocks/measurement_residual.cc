#include "blocks/measurement_residual.h"

namespace iac {

MeasurementResidual::MeasurementResidual(std::string name, int num_inputs, int num_measurements)
    : LeafBlock(std::move(name)) {
  const int n = num_inputs, m = num_measurements;
  DeclareInput("u", n);
  DeclareInput("z", m);
  DeclareInput("xbar", m * (n + 1));
  DeclareOutput("residual", m, [n, m](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> r) {
    const Eigen::VectorXd& u = context.input(0);
    const Eigen::VectorXd& z = context.input(1);
    const Eigen::VectorXd& xbar = context.input(2);
    for (int i = 0; i < m; ++i) {
      r[i] = z[i] - u.dot(xbar.segment(i * (n + 1), n)) - xbar[i * (n + 1) + n];
    }
  });
}

}  // namespace iac
