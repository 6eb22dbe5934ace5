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
  X_ = &DeclareInput("X", dimension_);
  Xd_ = &DeclareInput("Xd", dimension_);
  X_d_ = &DeclareInput("X_d", dimension_);
  Xd_d_ = &DeclareInput("Xd_d", dimension_);
  Xdd_d_ = &DeclareInput("Xdd_d", dimension_);
  k_p_ = &DeclareParameter("k_p", k_p);
  k_v_ = &DeclareParameter("k_v", k_v);
  DeclareOutput("Xdd_c", dimension_, &OperationalPdLaw::CalcXdd_c);
}

void OperationalPdLaw::CalcXdd_c(const BlockContext& context,
                                 Eigen::Ref<Eigen::VectorXd> Xdd_c) const {
  // Eq. (50): Xdd_c = Xdd_d - k_v (Xd - Xd_d) - k_p (X - X_d).
  Xdd_c = Xdd_d_->Eval(context) -
          k_v_->Eval(context).cwiseProduct(Xd_->Eval(context) - Xd_d_->Eval(context)) -
          k_p_->Eval(context).cwiseProduct(X_->Eval(context) - X_d_->Eval(context));
}

}  // namespace iac
