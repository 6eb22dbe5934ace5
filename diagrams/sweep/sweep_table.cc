#include "diagrams/sweep/sweep_table.h"

#include "framework/number_text.h"

namespace iac {

const std::vector<std::string>& SweepTable::ResultColumns() {
  static const std::vector<std::string> columns{"rms_error_m",
                                                "max_error_m",
                                                "final_error_m",
                                                "orientation_rms_deg",
                                                "orientation_max_deg",
                                                "base_attitude_change_deg",
                                                "obstacle_clearance_m",
                                                "peak_torque_Nm",
                                                "actuator_work_J",
                                                "param_error_final",
                                                "momentum_drift_rel",
                                                "max_rho_G",
                                                "end_time_s",
                                                "steps",
                                                "status",
                                                "reason"};
  return columns;
}

SweepTable::SweepTable(std::vector<std::string> keys) : keys_(std::move(keys)) {}

std::string SweepTable::Header() const {
  std::string header = "index,seed";
  for (const std::string& key : keys_) header += "," + Field(key);
  for (const std::string& column : ResultColumns()) header += "," + column;
  return header;
}

std::string SweepTable::Prefix(const SweepPoint& point) const {
  std::string line = std::to_string(point.index) + "," + std::to_string(point.seed);
  for (const std::string& label : point.labels) line += "," + Field(label);
  return line;
}

std::string SweepTable::Row(const SweepPoint& point, const RunSummary& s,
                            SweepStatus status) const {
  std::string line = Prefix(point);
  for (const double figure :
       {s.rms_error_m, s.max_error_m, s.final_error_m, s.orientation_rms_deg, s.orientation_max_deg,
        s.base_attitude_change_deg, s.obstacle_clearance_m, s.peak_torque_Nm, s.actuator_work_J,
        s.param_error_final, s.momentum_drift_rel, s.max_rho_G, s.end_time_s}) {
    line += ",";
    AppendNumber(line, figure);
  }
  const std::string reason = status == SweepStatus::kOk ? "" : s.stop_reason;
  return line + "," + std::to_string(s.steps) + "," + SweepStatusName(status) + "," + Field(reason);
}

std::string SweepTable::FailedRow(const SweepPoint& point, const std::string& reason) const {
  std::string line = Prefix(point);
  for (std::size_t i = 0; i + 2 < ResultColumns().size(); ++i) line += ",";
  return line + ",failed," + Field(reason);
}

std::string SweepTable::Field(const std::string& text) {
  std::string field;
  bool quote = false;
  for (const char c : text) {
    const bool line_break = c == '\n' || c == '\r';
    quote = quote || c == ',' || c == '"';
    field += line_break ? ' ' : c;
    if (c == '"') field += '"';
  }
  return quote ? "\"" + field + "\"" : field;
}

std::optional<std::vector<std::string>> SweepTable::Split(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  if (quoted) return std::nullopt;
  return fields;
}

}  // namespace iac
