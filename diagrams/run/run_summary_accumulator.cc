#include "diagrams/run/run_summary_accumulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>

namespace iac {

namespace {

constexpr double kDegrees = 180.0 / M_PI;

/// The index of column `name` in `names`, or -1.
int Find(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

/// The indices of every column of `wanted` that is there; all or nothing.
std::vector<int> FindAll(const std::vector<std::string>& names,
                         const std::vector<std::string>& wanted) {
  std::vector<int> indices;
  for (const std::string& name : wanted) {
    const int index = Find(names, name);
    if (index < 0) return {};
    indices.push_back(index);
  }
  return indices;
}

std::vector<int> RequireAll(const std::vector<std::string>& names,
                            const std::vector<std::string>& wanted) {
  for (const std::string& name : wanted) {
    if (Find(names, name) < 0) throw std::invalid_argument("the log has no column '" + name + "'");
  }
  return FindAll(names, wanted);
}

/// The (x_hat, x) column pairs of the joint-space estimate: M_hat_ij with M_ij and b_hat_i
/// with b_i, in column order (pairs whose true column is not logged are skipped).
std::vector<std::pair<int, int>> EstimatePairs(const std::vector<std::string>& names) {
  std::vector<std::pair<int, int>> pairs;
  for (size_t c = 0; c < names.size(); ++c) {
    const std::string& name = names[c];
    std::string true_name;
    if (name.rfind("M_hat_", 0) == 0) true_name = "M_" + name.substr(6);
    if (name.rfind("b_hat_", 0) == 0) true_name = "b_" + name.substr(6);
    const int truth = true_name.empty() ? -1 : Find(names, true_name);
    if (truth >= 0) pairs.emplace_back(static_cast<int>(c), truth);
  }
  return pairs;
}

/// |x_hat - x| / |x| over the `size` pairs (x_hat_i, x_i) = pair(i), summed in that order
/// (so a run's last row and a CSV read back give the same number).
template <class Pair>
double RelativeError(int size, Pair pair) {
  double err = 0.0, norm = 0.0;
  for (int i = 0; i < size; ++i) {
    const auto [x_hat, x] = pair(i);
    err += (x_hat - x) * (x_hat - x);
    norm += x * x;
  }
  return std::sqrt(err / norm);
}

/// The angle between two attitudes (w, x, y, z), rad, the short way.
double AttitudeAngle(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  const double dot = std::min(1.0, std::abs(a.normalized().dot(b.normalized())));
  return 2.0 * std::acos(dot);
}

}  // namespace

RunSummaryAccumulator::RunSummaryAccumulator(const std::vector<std::string>& names,
                                             const SummarySpec& spec)
    : spec_(spec),
      rho_(Find(names, "rho_G")),
      clearance_(std::numeric_limits<double>::infinity()),
      last_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(names.size()))) {
  const bool spatial = Find(names, "ee_z") >= 0;
  std::vector<std::string> position{"ee_x", "ee_y"}, velocity{"ee_vx", "ee_vy"};
  if (spatial) {
    position.push_back("ee_z");
    velocity.push_back("ee_vz");
  }
  position_ = RequireAll(names, position);
  for (std::string& name : position) name += "_des";
  desired_ = RequireAll(names, position);
  velocity_ = FindAll(names, velocity);
  attitude_ = FindAll(names, {"ee_qw", "ee_qx", "ee_qy", "ee_qz"});
  desired_attitude_ = FindAll(names, {"ee_qw_des", "ee_qx_des", "ee_qy_des", "ee_qz_des"});
  linear_momentum_ = FindAll(names, spatial ? std::vector<std::string>{"p_x", "p_y", "p_z"}
                                            : std::vector<std::string>{"p_x", "p_y"});
  angular_momentum_ = FindAll(names, spatial ? std::vector<std::string>{"L_x", "L_y", "L_z"}
                                             : std::vector<std::string>{"L_z"});
  base_attitude_ = FindAll(names, {"qw_s", "qx_s", "qy_s", "qz_s"});
  if (base_attitude_.empty()) base_attitude_ = FindAll(names, {"theta_s"});
  for (int i = 1; Find(names, "u_" + std::to_string(i)) >= 0; ++i)
    torque_.push_back(Find(names, "u_" + std::to_string(i)));
  std::vector<std::string> joints;
  for (std::size_t i = 1; i <= torque_.size(); ++i) joints.push_back("q_" + std::to_string(i));
  joint_ = FindAll(names, joints);
  if (spec_.adaptive) estimate_ = EstimatePairs(names);
}

RunSummaryAccumulator::Small RunSummaryAccumulator::Gather(
    const Eigen::Ref<const Eigen::VectorXd>& row, const std::vector<int>& columns) {
  Small out(columns.size());
  for (size_t i = 0; i < columns.size(); ++i) out[i] = row[columns[i]];
  return out;
}

double RunSummaryAccumulator::BaseTurn(const Eigen::Ref<const Eigen::VectorXd>& row) const {
  if (base_attitude_.size() == 1) return std::abs(row[base_attitude_[0]] - first_base_[0]);
  if (base_attitude_.size() == 4) return AttitudeAngle(Gather(row, base_attitude_), first_base_);
  return 0.0;
}

void RunSummaryAccumulator::OnRow(double, const Eigen::Ref<const Eigen::VectorXd>& row) {
  if (rows_ == 0) {
    first_linear_ = Gather(row, linear_momentum_);
    first_angular_ = Gather(row, angular_momentum_);
    first_base_ = Gather(row, base_attitude_);
  }
  ++rows_;
  const Small p = Gather(row, position_);
  const double e = (p - Gather(row, desired_)).norm();
  sum_squares_ += e * e;
  max_error_ = std::max(max_error_, e);
  for (const Scenario::Obstacle& o : spec_.obstacles) {
    clearance_ = std::min(clearance_, (p - o.center).norm() - o.radius);
  }
  if (!attitude_.empty() && !desired_attitude_.empty()) {
    const double angle =
        AttitudeAngle(Gather(row, attitude_), Gather(row, desired_attitude_)) * kDegrees;
    sum_squares_attitude_ += angle * angle;
    max_attitude_ = std::max(max_attitude_, angle);
  }
  max_base_turn_ = std::max(max_base_turn_, BaseTurn(row));
  for (int c : torque_) peak_torque_ = std::max(peak_torque_, std::abs(row[c]));
  if (rows_ > 1) {  // u held over (t_k-1, t_k): its work there is u . (q(t_k) - q(t_k-1))
    for (std::size_t i = 0; i < joint_.size(); ++i) {
      work_ += std::abs(row[torque_[i]] * (row[joint_[i]] - last_[joint_[i]]));
    }
  }
  if (!velocity_.empty()) max_speed_ = std::max(max_speed_, Gather(row, velocity_).norm());
  if (!linear_momentum_.empty()) {
    drift_p_ = std::max(drift_p_, (Gather(row, linear_momentum_) - first_linear_).norm());
    drift_l_ = std::max(drift_l_, (Gather(row, angular_momentum_) - first_angular_).norm());
  }
  if (rho_ >= 0) max_rho_ = std::max(max_rho_, row[rho_]);
  last_ = row;
}

RunSummary RunSummaryAccumulator::summary() const {
  RunSummary s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (rows_ == 0) return s;
  const double rows = static_cast<double>(rows_);
  s.rms_error_m = std::sqrt(sum_squares_ / rows);
  s.max_error_m = max_error_;
  s.final_error_m = (Gather(last_, position_) - Gather(last_, desired_)).norm();
  const bool attitude = !attitude_.empty() && !desired_attitude_.empty();
  s.orientation_rms_deg = attitude ? std::sqrt(sum_squares_attitude_ / rows) : nan;
  s.orientation_max_deg = attitude ? max_attitude_ : nan;
  s.base_attitude_change_deg = base_attitude_.empty() ? nan : max_base_turn_ * kDegrees;
  s.obstacle_clearance_m = spec_.obstacles.empty() ? nan : clearance_;
  s.peak_torque_Nm = peak_torque_;
  s.actuator_work_J = joint_.empty() || torque_.empty() ? nan : work_;
  const double scale = spec_.total_mass * std::max(max_speed_, 1e-12);
  s.momentum_drift_rel =
      linear_momentum_.empty() ? nan : std::max(drift_p_ / scale, drift_l_ / (scale * spec_.reach));
  s.max_rho_G = rho_ >= 0 ? max_rho_ : nan;
  s.param_error_final = !spec_.adaptive ? nan : final_param_error_.value_or(ParamError());
  return s;
}

void RunSummaryAccumulator::SetFinalEstimate(const Eigen::VectorXd& x_hat,
                                             const Eigen::VectorXd& x) {
  final_param_error_ = RelativeError(static_cast<int>(x.size()), [&](int i) {
    return std::pair{x_hat[i], x[i]};
  });
}

double RunSummaryAccumulator::ParamError() const {
  if (estimate_.empty()) return std::numeric_limits<double>::quiet_NaN();
  return RelativeError(static_cast<int>(estimate_.size()), [&](int i) {
    return std::pair{last_[estimate_[i].first], last_[estimate_[i].second]};
  });
}

RunSummary RunSummaryAccumulator::FromLog(const LogTable& log, const SummarySpec& spec) {
  const std::vector<std::string> columns(log.names().begin() + 1, log.names().end());
  RunSummaryAccumulator accumulator(columns, spec);
  for (int k = 0; k < log.num_rows(); ++k) {
    const double* row = log.row(k);
    accumulator.OnRow(row[0], Eigen::Map<const Eigen::VectorXd>(row + 1, log.num_columns() - 1));
  }
  return accumulator.summary();
}

}  // namespace iac
