#include "framework/signal_log.h"

#include <ostream>
#include <stdexcept>

namespace iac {

Eigen::VectorXd SignalLog::column(int c) const {
  Eigen::VectorXd out(num_samples());
  for (int k = 0; k < num_samples(); ++k) out[k] = value(k, c);
  return out;
}

void SignalLog::Reserve(int num_samples) {
  times_.reserve(num_samples);
  values_.reserve(static_cast<size_t>(num_samples) * num_columns_);
}

void SignalLog::Append(double t, const Eigen::VectorXd& row) {
  times_.push_back(t);
  values_.insert(values_.end(), row.data(), row.data() + row.size());
}

void SignalLog::Clear() {
  times_.clear();
  values_.clear();
}

void SignalLog::WriteCsv(std::ostream& out, const std::vector<std::string>& column_names) const {
  if (static_cast<int>(column_names.size()) != num_columns_) {
    throw std::invalid_argument("SignalLog::WriteCsv: " + std::to_string(column_names.size()) +
                                " column names for " + std::to_string(num_columns_) + " columns");
  }
  out << "t";
  for (const auto& name : column_names) out << ',' << name;
  out << '\n';
  const auto precision = out.precision(17);
  for (int k = 0; k < num_samples(); ++k) {
    out << times_[k];
    for (int c = 0; c < num_columns_; ++c) out << ',' << value(k, c);
    out << '\n';
  }
  out.precision(precision);
}

}  // namespace iac
