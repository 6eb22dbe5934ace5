#include "blocks/control/operational_pd_law.h"

#include <stdexcept>

#include "blocks/task_space.h"

namespace iac {

namespace {

// k copies of the paper's gain (Sec. VI); none for a nonpositive k (rejected later).
Eigen::VectorXd DefaultGains(int k) {
  return Eigen::VectorXd::Constant(k > 0 ? k : 0, OperationalPdLaw::kDefaultGain);
}

}  // namespace

OperationalPdLaw::OperationalPdLaw(std::string name, int dimension)
    : OperationalPdLaw(std::move(name), DefaultGains(dimension), DefaultGains(dimension)) {}

OperationalPdLaw::OperationalPdLaw(std::string name, const Eigen::VectorXd& k_p,
                                   const Eigen::VectorXd& k_v)
    : OperationalPdLaw(std::move(name), false, k_p, k_v) {}

OperationalPdLaw::OperationalPdLaw(std::string name, TaskKind kind)
    : OperationalPdLaw(std::move(name), kind, DefaultGains(TaskDimension(kind)),
                       DefaultGains(TaskDimension(kind))) {}

OperationalPdLaw::OperationalPdLaw(std::string name, TaskKind kind, const Eigen::VectorXd& k_p,
                                   const Eigen::VectorXd& k_v)
    : OperationalPdLaw(std::move(name), kind == TaskKind::kPose, k_p, k_v) {
  if (dimension_ != TaskDimension(kind)) {
    throw std::invalid_argument("OperationalPdLaw '" + path() + "': the task has " +
                                std::to_string(TaskDimension(kind)) +
                                " coordinates but k_p and k_v have " + std::to_string(dimension_));
  }
}

OperationalPdLaw::OperationalPdLaw(std::string name, bool pose, const Eigen::VectorXd& k_p,
                                   const Eigen::VectorXd& k_v)
    : LeafBlock(std::move(name)), dimension_(static_cast<int>(k_p.size())), pose_(pose) {
  if (dimension_ == 0 || k_v.size() != k_p.size()) {
    throw std::invalid_argument("OperationalPdLaw '" + path() +
                                "': k_p and k_v must have the same, nonzero size (the task "
                                "dimension); got " +
                                std::to_string(k_p.size()) + " and " + std::to_string(k_v.size()));
  }
  if (!k_p.allFinite() || !k_v.allFinite()) {
    throw std::invalid_argument("OperationalPdLaw '" + path() + "': k_p and k_v must be finite");
  }
  if (pose && dimension_ != 6) {
    throw std::invalid_argument("OperationalPdLaw '" + path() +
                                "': a pose task has 6 coordinates but k_p and k_v have " +
                                std::to_string(dimension_));
  }
  const int pose_size = pose ? TaskPoseSize(TaskKind::kPose) : dimension_;
  X_ = &DeclareInput("X", pose_size);
  Xd_ = &DeclareInput("Xd", dimension_);
  X_d_ = &DeclareInput("X_d", pose_size);
  Xd_d_ = &DeclareInput("Xd_d", dimension_);
  Xdd_d_ = &DeclareInput("Xdd_d", dimension_);
  k_p_ = &DeclareParameter("k_p", k_p);
  k_v_ = &DeclareParameter("k_v", k_v);
  DeclareOutput("Xdd_c", dimension_,
                pose ? &OperationalPdLaw::CalcPoseXdd_c : &OperationalPdLaw::CalcXdd_c);
}

void OperationalPdLaw::CalcXdd_c(const BlockContext& context,
                                 Eigen::Ref<Eigen::VectorXd> Xdd_c) const {
  // Eq. (50): Xdd_c = Xdd_d - k_v (Xd - Xd_d) - k_p (X - X_d).
  Xdd_c = Xdd_d_->Eval(context) -
          k_v_->Eval(context).cwiseProduct(Xd_->Eval(context) - Xd_d_->Eval(context)) -
          k_p_->Eval(context).cwiseProduct(X_->Eval(context) - X_d_->Eval(context));
}

void OperationalPdLaw::CalcPoseXdd_c(const BlockContext& context,
                                     Eigen::Ref<Eigen::VectorXd> Xdd_c) const {
  const Eigen::VectorXd& X = X_->Eval(context);
  const Eigen::VectorXd& X_d = X_d_->Eval(context);
  // e = [e_R; p - p_d], e_R = log(q q_d^-1) in W, the short way.
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = AttitudeError(QuaternionFromWxyz(X.head<4>()), QuaternionFromWxyz(X_d.head<4>()));
  e.tail<3>() = X.tail<3>() - X_d.tail<3>();
  // Eq. (50) with e_dot = [w - w_d; v - v_d].
  Xdd_c = Xdd_d_->Eval(context) -
          k_v_->Eval(context).cwiseProduct(Xd_->Eval(context) - Xd_d_->Eval(context)) -
          k_p_->Eval(context).cwiseProduct(e);
}

}  // namespace iac
