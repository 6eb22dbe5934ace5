#include "diagrams/run_summary_accumulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "diagrams/paper_path.h"

namespace iac {

namespace {

/// The index of column `name` in `names`, or -1.
int Find(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

/// The index of column `name`; throws naming it if absent.
int Require(const std::vector<std::string>& names, const std::string& name) {
  const int index = Find(names, name);
  if (index < 0) throw std::invalid_argument("the log has no column '" + name + "'");
  return index;
}

/// The (x_hat, x) column pairs of the joint-space estimate: M_hat_ij with M_ij and b_hat_i
/// with b_i, in column order.
std::vector<std::pair<int, int>> EstimatePairs(const std::vector<std::string>& names) {
  std::vector<std::pair<int, int>> pairs;
  for (size_t c = 0; c < names.size(); ++c) {
    const std::string& name = names[c];
    std::string true_name;
    if (name.rfind("M_hat_", 0) == 0) true_name = "M_" + name.substr(6);
    if (name.rfind("b_hat_", 0) == 0) true_name = "b_" + name.substr(6);
    if (!true_name.empty()) pairs.emplace_back(static_cast<int>(c), Require(names, true_name));
  }
  return pairs;
}

}  // namespace

RunSummaryAccumulator::RunSummaryAccumulator(const std::vector<std::string>& column_names,
                                             const ExperimentConfig& config)
    : ex_(Require(column_names, "ee_x")),
      ey_(Require(column_names, "ee_y")),
      dx_(Require(column_names, "ee_x_des")),
      dy_(Require(column_names, "ee_y_des")),
      vx_(Require(column_names, "ee_vx")),
      vy_(Require(column_names, "ee_vy")),
      px_(Require(column_names, "p_x")),
      py_(Require(column_names, "p_y")),
      lz_(Require(column_names, "L_z")),
      rho_(Find(column_names, "rho_G")),
      adaptive_(config.adaptation == Adaptation::kIntegrated),
      center_(PaperPath::ObstacleCenter()),
      clearance_(std::numeric_limits<double>::infinity()),
      last_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(column_names.size()))) {
  for (int i = 1; Find(column_names, "u_" + std::to_string(i)) >= 0; ++i)
    torque_.push_back(Find(column_names, "u_" + std::to_string(i)));
  if (adaptive_) estimate_ = EstimatePairs(column_names);
  const RobotParameters truth = config.TrueRobot();
  total_mass_ = truth.base_mass + truth.payload_mass;
  for (const auto& link : truth.links) {
    total_mass_ += link.mass;
    reach_ += link.length;
  }
}

void RunSummaryAccumulator::OnRow(double, const Eigen::Ref<const Eigen::VectorXd>& row) {
  if (rows_ == 0) first_momentum_ << row[px_], row[py_], row[lz_];
  ++rows_;
  const Eigen::Vector2d ee(row[ex_], row[ey_]);
  const double e = (ee - Eigen::Vector2d(row[dx_], row[dy_])).norm();
  sum_squares_ += e * e;
  max_error_ = std::max(max_error_, e);
  clearance_ = std::min(clearance_, (ee - center_).norm() - PaperPath::kObstacleRadius);
  for (int c : torque_) peak_torque_ = std::max(peak_torque_, std::abs(row[c]));
  max_speed_ = std::max(max_speed_, std::hypot(row[vx_], row[vy_]));
  drift_p_ =
      std::max(drift_p_, std::hypot(row[px_] - first_momentum_[0], row[py_] - first_momentum_[1]));
  drift_l_ = std::max(drift_l_, std::abs(row[lz_] - first_momentum_[2]));
  if (rho_ >= 0) max_rho_ = std::max(max_rho_, row[rho_]);
  last_ = row;
}

RunSummary RunSummaryAccumulator::summary() const {
  RunSummary s;
  if (rows_ == 0) return s;
  s.rms_error_m = std::sqrt(sum_squares_ / static_cast<double>(rows_));
  s.max_error_m = max_error_;
  s.final_error_m = std::hypot(last_[ex_] - last_[dx_], last_[ey_] - last_[dy_]);
  s.obstacle_clearance_m = clearance_;
  s.peak_torque_Nm = peak_torque_;
  const double scale = total_mass_ * std::max(max_speed_, 1e-12);
  s.momentum_drift_rel = std::max(drift_p_ / scale, drift_l_ / (scale * reach_));
  s.max_rho_G = max_rho_;
  s.param_error_final = adaptive_ ? ParamError() : std::numeric_limits<double>::quiet_NaN();
  return s;
}

double RunSummaryAccumulator::ParamError() const {
  double err = 0.0, norm = 0.0;
  for (const auto& [xhat, x] : estimate_) {
    err += (last_[xhat] - last_[x]) * (last_[xhat] - last_[x]);
    norm += last_[x] * last_[x];
  }
  return std::sqrt(err / norm);
}

}  // namespace iac
