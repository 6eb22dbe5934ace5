#include "blocks/operational_pd_law.h"

#include <stdexcept>

namespace iac {

OperationalPdLaw::OperationalPdLaw(std::string name, int dimension)
    : OperationalPdLaw(std::move(name),
                       Eigen::VectorXd::Constant(dimension > 0 ? dimension : 0, 4.0),
                       Eigen::VectorXd::Constant(dimension > 0 ? dimension : 0, 4.0)) {}

OperationalPdLaw::OperationalPdLaw(std::string name, const Eigen::VectorXd& k_p,
                                   const Eigen::VectorXd& k_v)
    : LeafBlock(std::move(name)), dimension_(static_cast<int>(k_p.size())) {
  if (dimension_ == 0 || k_v.size() != k_p.size()) {
    throw std::invalid_argument("OperationalPdLaw '" + path() +
                                "': k_p and k_v must have the same, nonzero size (the task "
                                "dimension); got " +
                                std::to_string(k_p.size()) + " and " + std::to_string(k_v.size()));
  }
  if (!k_p.allFinite() || !k_v.allFinite()) {
    throw std::invalid_argument("OperationalPdLaw '" + path() + "': k_p and k_v must be finite");
  }
  DeclareInput("X", dimension_);
  DeclareInput("Xd", dimension_);
  DeclareInput("X_d", dimension_);
  DeclareInput("Xd_d", dimension_);
  DeclareInput("Xdd_d", dimension_);
  k_p_ = DeclareParameter("k_p", k_p);
  k_v_ = DeclareParameter("k_v", k_v);
  DeclareOutput("Xdd_c", dimension_,
                [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> Xdd_c) {
                  const Eigen::VectorXd& X = context.input(0);
                  const Eigen::VectorXd& Xd = context.input(1);
                  const Eigen::VectorXd& X_d = context.input(2);
                  const Eigen::VectorXd& Xd_d = context.input(3);
                  const Eigen::VectorXd& Xdd_d = context.input(4);
                  const Eigen::VectorXd& kp = context.parameter(k_p_);
                  const Eigen::VectorXd& kv = context.parameter(k_v_);
                  Xdd_c = Xdd_d - kv.cwiseProduct(Xd - Xd_d) - kp.cwiseProduct(X - X_d);
                });
}

}  // namespace iac
