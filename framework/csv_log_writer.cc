#include "framework/csv_log_writer.h"

#include <stdexcept>

#include "framework/number_text.h"

namespace iac {

namespace {

/// The longest text AppendNumber writes for a double ("-2.2250738585072014e-308") and
/// its separator.
constexpr std::size_t kMaxCellChars = 25;

}  // namespace

CsvLogWriter::CsvLogWriter(const std::string& path, const std::vector<std::string>& column_names,
                           std::size_t buffer_bytes)
    : file_(path, buffer_bytes, kSyncBytes), num_columns_(static_cast<int>(column_names.size())) {
  line_ = "t";
  for (const std::string& name : column_names) line_ += "," + name;
  line_ += '\n';
  file_.Append(line_);
  line_.clear();
  line_.reserve(kMaxCellChars * (column_names.size() + 1) + 1);
}

void CsvLogWriter::OnRow(double t, const Eigen::Ref<const Eigen::VectorXd>& values) {
  if (values.size() != num_columns_) {
    throw std::invalid_argument("CsvLogWriter '" + file_.path() + "': a row of " +
                                std::to_string(values.size()) + " values for " +
                                std::to_string(num_columns_) + " columns");
  }
  line_.clear();
  AppendNumber(line_, t);
  for (Eigen::Index c = 0; c < values.size(); ++c) {
    line_ += ',';
    AppendNumber(line_, values[c]);
  }
  line_ += '\n';
  file_.Append(line_);
  if (file_.failed()) failed_.store(true, std::memory_order_release);
}

}  // namespace iac
