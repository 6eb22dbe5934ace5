#include "diagrams/scenario/scenario_path.h"

#include <algorithm>
#include <stdexcept>

#include "blocks/trajectory/circular_arc.h"
#include "blocks/trajectory/dwell.h"
#include "blocks/trajectory/end_effector_trajectory.h"
#include "blocks/trajectory/trapezoidal_line.h"
#include "framework/number_text.h"

namespace iac {

std::shared_ptr<const TrajectorySegment> MakeScenarioSegment(const Scenario::Segment& s,
                                                             const Eigen::VectorXd& from,
                                                             TaskKind task) {
  using Kind = Scenario::Segment::Kind;
  switch (s.kind) {
    case Kind::kLine:
      // EndEffectorTrajectory's rule on the point alone: its scale, the whole path's largest
      // coordinate, is never smaller, so a path the reader accepts flies.
      if (s.from && !((*s.from - from).norm() <= EndEffectorTrajectory::kContinuityTolerance *
                                                     std::max(1.0, from.cwiseAbs().maxCoeff()))) {
        throw std::invalid_argument("line: 'from' is " + NumberText((*s.from - from).norm()) +
                                    " m from where the path is (it must be continuous)");
      }
      return std::make_shared<TrapezoidalLine>(s.from.value_or(from), s.to, s.duration, s.accel,
                                               s.decel);
    case Kind::kArc:
      if (task == TaskKind::kPlanarPosition) {
        return std::make_shared<CircularArc>(CircularArc::FromStart(
            Eigen::Vector2d(from), Eigen::Vector2d(s.center), s.sweep, s.duration));
      }
      return std::make_shared<CircularArc>(CircularArc::FromStart(
          Eigen::Vector3d(from), Eigen::Vector3d(s.center), s.normal, s.sweep, s.duration));
    case Kind::kHold:
      return std::make_shared<Dwell>(from, s.duration);
  }
  throw std::logic_error("MakeScenarioSegment: unknown segment kind");
}

std::unique_ptr<EndEffectorTrajectory> MakeScenarioTrajectory(const Scenario& scenario,
                                                              const std::string& name) {
  const bool pose = scenario.task.kind == TaskKind::kPose;
  std::vector<std::shared_ptr<const TrajectorySegment>> paths;
  std::vector<PoseSegment> poses;
  Eigen::VectorXd at = scenario.path.start;
  Eigen::Vector4d attitude = scenario.path.start_attitude.normalized();
  for (size_t k = 0; k < scenario.path.segments.size(); ++k) {
    const Scenario::Segment& s = scenario.path.segments[k];
    std::shared_ptr<const TrajectorySegment> segment;
    try {
      segment = MakeScenarioSegment(s, at, scenario.task.kind);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("path.segments[" + std::to_string(k) + "]: " + e.what());
    }
    at = segment->end_point();
    if (pose) {
      const Eigen::Vector4d end = s.attitude ? Eigen::Vector4d(s.attitude->normalized()) : attitude;
      poses.push_back({segment, attitude, end});
      attitude = end;
    }
    paths.push_back(segment);
  }
  if (pose) return std::make_unique<EndEffectorTrajectory>(name, poses);
  return std::make_unique<EndEffectorTrajectory>(name, std::move(paths));
}

}  // namespace iac
