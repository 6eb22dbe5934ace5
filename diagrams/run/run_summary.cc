#include "diagrams/run/run_summary.h"

#include <cmath>
#include <limits>
#include <ostream>

namespace iac {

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
  Number(out, "orientation_rms_deg", orientation_rms_deg);
  Number(out, "orientation_max_deg", orientation_max_deg);
  Number(out, "base_attitude_change_deg", base_attitude_change_deg);
  Number(out, "obstacle_clearance_m", obstacle_clearance_m);
  Number(out, "peak_torque_Nm", peak_torque_Nm);
  Number(out, "actuator_work_J", actuator_work_J);
  Number(out, "param_error_final", param_error_final);
  Number(out, "momentum_drift_rel", momentum_drift_rel);
  Number(out, "max_rho_G", max_rho_G);
  out << "  \"diverged\": " << (diverged ? "true" : "false") << ",\n";
  out << "  \"interrupted\": " << (interrupted ? "true" : "false") << ",\n";
  Number(out, "end_time_s", end_time_s);
  Number(out, "diverged_at_s", diverged ? diverged_at_s : std::numeric_limits<double>::quiet_NaN());
  out << "  \"stop_reason\": \"" << Escaped(stop_reason) << "\",\n";
  out << "  \"steps\": " << steps << ",\n";
  Number(out, "wall_time_s", wall_time_s, true);
  out << "}\n";
  out.precision(precision);
}

}  // namespace iac
