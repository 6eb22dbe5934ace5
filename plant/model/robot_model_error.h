#pragma once

#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "framework/number_text.h"

namespace iac {

/// An invalid robot description: a bad field of a RobotModel, or a URDF file that cannot
/// become one. The message names where (for URDF: "file:line: link 'name': "), the field,
/// what was expected and what was found, e.g.
///   my_arm.urdf:14: link 'link1': inertial/mass must be > 0, got -3
class RobotModelError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// "(1, 0, -2.5)": the entries of `vector` with NumberText, for messages.
inline std::string VectorText(const Eigen::Ref<const Eigen::VectorXd>& vector) {
  std::string text = "(";
  for (Eigen::Index i = 0; i < vector.size(); ++i) {
    if (i > 0) text += ", ";
    AppendNumber(text, vector[i]);
  }
  return text + ")";
}

}  // namespace iac
