#include "diagrams/sweep/sweep_row.h"

#include <sstream>
#include <stdexcept>

#include "framework/number_text.h"

namespace iac {

const char* SweepStatusName(SweepStatus status) {
  switch (status) {
    case SweepStatus::kOk:
      return "ok";
    case SweepStatus::kDiverged:
      return "diverged";
    case SweepStatus::kFailed:
      return "failed";
    case SweepStatus::kInterrupted:
      break;
  }
  return "interrupted";
}

std::string SweepRow::Message() const {
  return std::to_string(index) + ' ' + std::to_string(static_cast<int>(status)) + ' ' +
         NumberText(wall_time_s) + ' ' + line;
}

SweepRow SweepRow::FromMessage(const std::string& message) {
  std::istringstream in(message);
  SweepRow row;
  int status = -1;
  in >> row.index >> status >> row.wall_time_s;
  if (!in || in.get() != ' ' || status < 0 ||
      status > static_cast<int>(SweepStatus::kInterrupted)) {
    throw std::runtime_error("not a sweep row message: '" + message.substr(0, 60) + "'");
  }
  row.status = static_cast<SweepStatus>(status);
  std::getline(in, row.line, '\0');
  return row;
}

}  // namespace iac
