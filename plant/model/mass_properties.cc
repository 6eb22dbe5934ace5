#include "plant/model/mass_properties.h"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "framework/number_text.h"
#include "plant/model/robot_model_error.h"

namespace iac {
namespace {

// Relative tolerance of the triangle inequality: rounding in the principal moments only.
constexpr double kTriangleTolerance = 1e-12;

Eigen::Matrix3d Symmetrized(const Eigen::Matrix3d& matrix) {
  return 0.5 * (matrix + matrix.transpose());
}

// The inertia of a point mass `mass` at offset `d` about the reference point.
Eigen::Matrix3d PointInertia(double mass, const Eigen::Vector3d& d) {
  return mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

std::string MatrixText(const Eigen::Matrix3d& matrix) {
  return "[" + VectorText(matrix.row(0).transpose()) + ", " +
         VectorText(matrix.row(1).transpose()) + ", " + VectorText(matrix.row(2).transpose()) + "]";
}

}  // namespace

MassProperties MassProperties::Transformed(const Eigen::Isometry3d& X_AB) const {
  const Eigen::Matrix3d R_AB = X_AB.linear();
  return MassProperties{mass, X_AB * center_of_mass,
                        Symmetrized(R_AB * inertia * R_AB.transpose())};
}

MassProperties MassProperties::Combined(const MassProperties& other) const {
  if (other.IsMassless()) return *this;
  if (IsMassless()) return other;
  const double total = mass + other.mass;
  const Eigen::Vector3d c = (mass * center_of_mass + other.mass * other.center_of_mass) / total;
  const Eigen::Matrix3d about_c = inertia + PointInertia(mass, center_of_mass - c) + other.inertia +
                                  PointInertia(other.mass, other.center_of_mass - c);
  return MassProperties{total, c, Symmetrized(about_c)};
}

std::string MassProperties::MassProblem(double value) {
  if (std::isfinite(value) && value > 0.0) return "";
  return "must be > 0, got " + NumberText(value);
}

std::string MassProperties::InertiaProblem(const Eigen::Matrix3d& value) {
  if (!value.allFinite()) return "must be finite, got " + MatrixText(value);
  if (value != value.transpose()) return "must be symmetric, got " + MatrixText(value);
  const Eigen::Vector3d moments =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(value, Eigen::EigenvaluesOnly)
          .eigenvalues();  // ascending
  if (!(moments[0] > 0.0)) {
    return "must be positive definite, got principal moments " + VectorText(moments);
  }
  if (moments[0] + moments[1] < moments[2] - kTriangleTolerance * moments.sum()) {
    return "must satisfy the triangle inequality (principal moments I1 + I2 >= I3), got "
           "principal moments " +
           VectorText(moments) + ": " + NumberText(moments[0]) + " + " + NumberText(moments[1]) +
           " < " + NumberText(moments[2]);
  }
  return "";
}

std::string MassProperties::Problem() const {
  if (const std::string problem = MassProblem(mass); !problem.empty()) return "mass " + problem;
  if (!center_of_mass.allFinite()) {
    return "center_of_mass must be finite, got " + VectorText(center_of_mass);
  }
  if (const std::string problem = InertiaProblem(inertia); !problem.empty()) {
    return "inertia " + problem;
  }
  return "";
}

}  // namespace iac
