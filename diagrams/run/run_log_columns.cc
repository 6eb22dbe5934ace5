#include "diagrams/run/run_log_columns.h"

#include <cmath>
#include <set>

#include "diagrams/scenario/signal_groups.h"
#include "diagrams/yaml/input_error.h"

namespace iac {
namespace {

/// Looks up columns, remembering the missing ones and the groups that would log them.
class ColumnFinder {
 public:
  explicit ColumnFinder(const LogTable& log) : log_(log) {}

  std::vector<int> Find(const std::vector<std::string>& names, const std::string& group) {
    std::vector<int> indices;
    for (const std::string& name : names) {
      if (log_.has(name)) {
        indices.push_back(log_.index(name));
      } else {
        missing_ += (missing_.empty() ? "" : ", ") + name;
        if (!group.empty()) groups_.insert("\"" + group + "\"");
      }
    }
    return indices;
  }

  /// Throws if a column was missing.
  void Check(const std::string& csv_path) const {
    if (missing_.empty()) return;
    std::string groups;
    for (const std::string& group : groups_) groups += (groups.empty() ? "" : ", ") + group;
    const std::string hint =
        groups.empty() ? "is it a run's CSV?"
                       : "logging.signals must include " + groups + ", or be empty: all groups";
    throw InputError(csv_path, 0, 0, "",
                     "lacks the column(s) " + missing_ + " that an animation needs (" + hint + ")");
  }

 private:
  const LogTable& log_;
  std::string missing_;
  std::set<std::string> groups_;
};

/// The position part of a task pose's columns (the last 2 or 3).
std::vector<std::string> PositionColumns(TaskKind kind) {
  const std::vector<std::string> pose = TaskPoseColumns(kind);
  const int k = kind == TaskKind::kPlanarPosition ? 2 : 3;
  return std::vector<std::string>(pose.end() - k, pose.end());
}

Eigen::VectorXd Values(const LogTable& log, int row, const std::vector<int>& columns) {
  Eigen::VectorXd values(columns.size());
  for (size_t i = 0; i < columns.size(); ++i) values[i] = log.at(row, columns[i]);
  return values;
}

}  // namespace

RunLogColumns::RunLogColumns(const LogTable& log, const RobotSetup& setup,
                             const std::string& csv_path) {
  ColumnFinder finder(log);
  const std::vector<int> time = finder.Find({"t"}, "");
  time_ = time.empty() ? -1 : time[0];
  std::vector<std::string> q = BaseColumns(setup.robot.base_kind());
  for (const std::string& joint : IndexedColumns("q_", setup.robot.num_joints()))
    q.push_back(joint);
  q_ = finder.Find(q, "state");
  position_ = finder.Find(PositionColumns(setup.task.kind), "tracking");
  desired_ = finder.Find(SuffixedColumns(PositionColumns(setup.task.kind), "_des"), "tracking");
  for (const Payload& payload : setup.payloads)
    payloads_.push_back(finder.Find(PayloadPoseColumns(payload.name), "payloads"));
  finder.Check(csv_path);
}

Eigen::VectorXd RunLogColumns::RobotQ(const LogTable& log, int row) const {
  return Values(log, row, q_);
}

Eigen::VectorXd RunLogColumns::TaskPosition(const LogTable& log, int row) const {
  return Values(log, row, position_);
}

Eigen::VectorXd RunLogColumns::DesiredPosition(const LogTable& log, int row) const {
  return Values(log, row, desired_);
}

Eigen::Isometry3d RunLogColumns::PayloadPose(const LogTable& log, int row, int i) const {
  const Eigen::VectorXd pose = Values(log, row, payloads_[i]);
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  X_WP.linear() = QuaternionFromWxyz(pose.head<4>()).normalized().toRotationMatrix();
  X_WP.translation() = pose.tail<3>();
  return X_WP;
}

bool RunLogColumns::Finite(const LogTable& log, int row) const {
  bool finite = RobotQ(log, row).allFinite() && TaskPosition(log, row).allFinite() &&
                DesiredPosition(log, row).allFinite() && std::isfinite(Time(log, row));
  for (const std::vector<int>& payload : payloads_)
    finite = finite && Values(log, row, payload).allFinite();
  return finite;
}

}  // namespace iac
