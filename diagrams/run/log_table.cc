#include "diagrams/run/log_table.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace iac {

namespace {

/// The comma-separated fields of a header line.
std::vector<std::string> SplitNames(std::string_view line) {
  std::vector<std::string> names;
  for (;;) {
    const size_t comma = line.find(',');
    names.emplace_back(line.substr(0, comma));
    if (comma == std::string_view::npos) return names;
    line.remove_prefix(comma + 1);
  }
}

/// Appends the numbers of one CSV line to `values`; returns how many, or -1 at the first
/// text that is not a number followed by ',' or the end of the line.
int ParseRow(std::string_view line, std::vector<double>& values) {
  const char* p = line.data();
  const char* end = p + line.size();
  int count = 0;
  for (;;) {
    double value;
    const std::from_chars_result r = std::from_chars(p, end, value);
    if (r.ec != std::errc() || (r.ptr != end && *r.ptr != ',')) return -1;
    values.push_back(value);
    ++count;
    if (r.ptr == end) return count;
    p = r.ptr + 1;
  }
}

}  // namespace

LogTable::LogTable(std::vector<std::string> names, std::vector<double> values)
    : names_(std::move(names)), values_(std::move(values)) {
  if (names_.empty() || values_.size() % names_.size() != 0) {
    throw std::invalid_argument("LogTable: " + std::to_string(values_.size()) +
                                " values do not make rows of " + std::to_string(names_.size()));
  }
  num_rows_ = static_cast<int>(values_.size() / names_.size());
}

LogTable LogTable::ReadCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> names = SplitNames(line);
  std::vector<double> values;
  const int columns = static_cast<int>(names.size());
  for (int line_number = 2; std::getline(in, line); ++line_number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const int count = ParseRow(line, values);
    if (count == columns) continue;
    const std::string what =
        count < 0 ? "a cell is not a number"
                  : std::to_string(count) + " values for " + std::to_string(columns) + " columns";
    throw std::runtime_error("'" + path + "' line " + std::to_string(line_number) + ": " + what);
  }
  return LogTable(std::move(names), std::move(values));
}

bool LogTable::has(const std::string& name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

int LogTable::index(const std::string& name) const {
  auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) throw std::invalid_argument("the log has no column '" + name + "'");
  return static_cast<int>(it - names_.begin());
}

}  // namespace iac
