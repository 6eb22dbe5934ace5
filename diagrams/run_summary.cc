#include "diagrams/run_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include "diagrams/paper_path.h"

namespace iac {

RunSummary RunSummary::FromLog(const LogTable& log, const ExperimentConfig& config) {
  const bool adaptive = config.adaptation == Adaptation::kIntegrated;
  const RobotParameters truth = config.TrueRobot();
  double total_mass = truth.base_mass + truth.payload_mass, reach = 0.0;
  for (const auto& link : truth.links) {
    total_mass += link.mass;
    reach += link.length;
  }
  RunSummary s;
  const int rows = log.num_rows();
  if (rows == 0) return s;
  const int ex = log.index("ee_x"), ey = log.index("ee_y");
  const int dx = log.index("ee_x_des"), dy = log.index("ee_y_des");
  const Eigen::Vector2d center = PaperPath::ObstacleCenter();
  double sum_squares = 0.0;
  s.obstacle_clearance_m = std::numeric_limits<double>::infinity();
  std::vector<int> torque;
  for (int i = 1; log.has("u_" + std::to_string(i)); ++i)
    torque.push_back(log.index("u_" + std::to_string(i)));
  double max_speed = 0.0;
  const int px = log.index("p_x"), py = log.index("p_y"), lz = log.index("L_z");
  double drift_p = 0.0, drift_l = 0.0;
  for (int k = 0; k < rows; ++k) {
    const Eigen::Vector2d ee(log.at(k, ex), log.at(k, ey));
    const double e = (ee - Eigen::Vector2d(log.at(k, dx), log.at(k, dy))).norm();
    sum_squares += e * e;
    s.max_error_m = std::max(s.max_error_m, e);
    s.obstacle_clearance_m =
        std::min(s.obstacle_clearance_m, (ee - center).norm() - PaperPath::kObstacleRadius);
    for (int c : torque) s.peak_torque_Nm = std::max(s.peak_torque_Nm, std::abs(log.at(k, c)));
    max_speed = std::max(max_speed, std::hypot(log.at(k, "ee_vx"), log.at(k, "ee_vy")));
    drift_p =
        std::max(drift_p, std::hypot(log.at(k, px) - log.at(0, px), log.at(k, py) - log.at(0, py)));
    drift_l = std::max(drift_l, std::abs(log.at(k, lz) - log.at(0, lz)));
  }
  s.rms_error_m = std::sqrt(sum_squares / rows);
  s.final_error_m = std::hypot(log.at(rows - 1, ex) - log.at(rows - 1, dx),
                               log.at(rows - 1, ey) - log.at(rows - 1, dy));
  const double scale = total_mass * std::max(max_speed, 1e-12);
  s.momentum_drift_rel = std::max(drift_p / scale, drift_l / (scale * reach));
  if (log.has("rho_G")) {
    for (int k = 0; k < rows; ++k) s.max_rho_G = std::max(s.max_rho_G, log.at(k, "rho_G"));
  }
  s.param_error_final = std::numeric_limits<double>::quiet_NaN();
  if (adaptive) {
    double err = 0.0, norm = 0.0;
    for (size_t c = 0; c < log.names().size(); ++c) {
      const std::string& name = log.names()[c];
      std::string true_name;
      if (name.rfind("M_hat_", 0) == 0) true_name = "M_" + name.substr(6);
      if (name.rfind("b_hat_", 0) == 0) true_name = "b_" + name.substr(6);
      if (true_name.empty()) continue;
      const double x = log.at(rows - 1, true_name), xhat = log.at(rows - 1, static_cast<int>(c));
      err += (xhat - x) * (xhat - x);
      norm += x * x;
    }
    s.param_error_final = std::sqrt(err / norm);
  }
  return s;
}

namespace {

void Number(std::ostream& out, const char* key, double v, bool last = false) {
  out << "  \"" << key << "\": ";
  if (std::isfinite(v)) {
    out << v;
  } else {
    out << "null";
  }
  out << (last ? "\n" : ",\n");
}

std::string Escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += (c == '\n' ? ' ' : c);
  }
  return out;
}

}  // namespace

void RunSummary::WriteJson(std::ostream& out, const std::string& name) const {
  const auto precision = out.precision(10);
  out << "{\n  \"name\": \"" << Escaped(name) << "\",\n";
  Number(out, "rms_error_m", rms_error_m);
  Number(out, "max_error_m", max_error_m);
  Number(out, "final_error_m", final_error_m);
  Number(out, "obstacle_clearance_m", obstacle_clearance_m);
  Number(out, "peak_torque_Nm", peak_torque_Nm);
  Number(out, "param_error_final", param_error_final);
  Number(out, "momentum_drift_rel", momentum_drift_rel);
  Number(out, "max_rho_G", max_rho_G);
  out << "  \"diverged\": " << (diverged ? "true" : "false") << ",\n";
  Number(out, "diverged_at_s", diverged ? diverged_at_s : std::numeric_limits<double>::quiet_NaN());
  out << "  \"stop_reason\": \"" << Escaped(stop_reason) << "\",\n";
  out << "  \"steps\": " << steps << ",\n";
  Number(out, "wall_time_s", wall_time_s, true);
  out << "}\n";
  out.precision(precision);
}

}  // namespace iac
