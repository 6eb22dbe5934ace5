#include "blocks/control/operational_space_law.h"

#include <stdexcept>

namespace iac {

OperationalSpaceLaw::OperationalSpaceLaw(std::string name, const char* law, int num_joints,
                                         int task_dimension)
    : LeafBlock(std::move(name)), n_(num_joints), k_(task_dimension) {
  if (n_ < 1 || k_ < 1) {
    throw std::invalid_argument(std::string(law) + " '" + path() +
                                "': num_joints and task_dimension must be >= 1, got " +
                                std::to_string(n_) + " and " + std::to_string(k_));
  }
  RequireEnoughJoints(law, path(), n_, k_);
}

void OperationalSpaceLaw::DeclareSettingsAndOutputs(DampedLeastSquares dls,
                                                    const NullSpacePosture::Defaults& posture) {
  dls_ = DampedLeastSquaresParameters(
      dls, [this](std::string parameter, double value) -> const Parameter& {
        return DeclareScalarParameter(std::move(parameter), value, ParameterSign::kPositive);
      });
  if (n_ > k_) {
    posture_ = NullSpacePosture(posture, n_,
                                [this](std::string parameter, const Eigen::VectorXd& value,
                                       ParameterSign sign) -> const Parameter& {
                                  return DeclareParameter(std::move(parameter), value, sign);
                                });
  }
  DeclareOutput("u", n_, [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> u) {
    u = Solve(context).u;
  });
  DeclareOutput("singular", 1,
                [this](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> out) {
                  out(0) = Solve(context).singular ? 1.0 : 0.0;
                });
}

}  // namespace iac
