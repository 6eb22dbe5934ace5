#include "blocks/joint_space_computed_torque.h"

#include <memory>
#include <stdexcept>

namespace iac {

class JointSpaceComputedTorque::Scratch : public BlockScratch {
 public:
  explicit Scratch(int n) : qdd_c(n) {}
  Eigen::VectorXd qdd_c;
};

JointSpaceComputedTorque::JointSpaceComputedTorque(std::string name, int num_joints)
    : JointSpaceComputedTorque(std::move(name),
                               Eigen::VectorXd::Constant(std::max(num_joints, 0), 4.0),
                               Eigen::VectorXd::Constant(std::max(num_joints, 0), 4.0)) {}

JointSpaceComputedTorque::JointSpaceComputedTorque(std::string name, const Eigen::VectorXd& k_p,
                                                   const Eigen::VectorXd& k_v)
    : LeafBlock(std::move(name)), n_(static_cast<int>(k_p.size())) {
  if (n_ == 0 || k_v.size() != k_p.size()) {
    throw std::invalid_argument("JointSpaceComputedTorque '" + path() +
                                "': k_p and k_v must have the same, nonzero size (the number of "
                                "joints); got " +
                                std::to_string(k_p.size()) + " and " + std::to_string(k_v.size()));
  }
  if (!k_p.allFinite() || !k_v.allFinite()) {
    throw std::invalid_argument("JointSpaceComputedTorque '" + path() +
                                "': k_p and k_v must be finite");
  }
  DeclareInput("q", n_);
  DeclareInput("v", n_);
  DeclareInput("q_d", n_);
  DeclareInput("v_d", n_);
  DeclareInput("qdd_d", n_);
  DeclareInput("H", n_ * n_);
  DeclareInput("V", n_);
  k_p_ = DeclareParameter("k_p", k_p);
  k_v_ = DeclareParameter("k_v", k_v);
  DeclareOutput("u", n_, [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> u) {
    auto& s = context.scratch<Scratch>();
    const Eigen::VectorXd& kp = context.parameter(k_p_);
    const Eigen::VectorXd& kv = context.parameter(k_v_);
    s.qdd_c = context.input(4) - kv.cwiseProduct(context.input(1) - context.input(3)) -
              kp.cwiseProduct(context.input(0) - context.input(2));
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const Eigen::Map<const RowMajor> H(context.input(5).data(), n_, n_);
    u = context.input(6);
    u.noalias() += H * s.qdd_c;
  });
}

std::unique_ptr<BlockScratch> JointSpaceComputedTorque::AllocateScratch() const {
  return std::make_unique<Scratch>(n_);
}

}  // namespace iac
