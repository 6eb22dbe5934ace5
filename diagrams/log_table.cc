#include "diagrams/log_table.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "framework/signal_log.h"

namespace iac {

LogTable::LogTable(std::vector<std::string> names, std::vector<std::vector<double>> rows)
    : names_(std::move(names)), rows_(std::move(rows)) {}

LogTable LogTable::FromLog(const SignalLog& log, const std::vector<std::string>& names) {
  std::vector<std::string> all{"t"};
  all.insert(all.end(), names.begin(), names.end());
  std::vector<std::vector<double>> rows(log.num_samples());
  for (int k = 0; k < log.num_samples(); ++k) {
    rows[k].push_back(log.times()[k]);
    for (int c = 0; c < log.num_columns(); ++c) rows[k].push_back(log.value(k, c));
  }
  return LogTable(std::move(all), std::move(rows));
}

LogTable LogTable::ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::istringstream header(line);
    std::string name;
    while (std::getline(header, name, ',')) names.push_back(name);
  }
  std::vector<std::vector<double>> rows;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    if (row.size() != names.size()) {
      throw std::runtime_error("'" + path + "' line " + std::to_string(line_number) + ": " +
                               std::to_string(row.size()) + " values for " +
                               std::to_string(names.size()) + " columns");
    }
    rows.push_back(std::move(row));
  }
  return LogTable(std::move(names), std::move(rows));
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
