#pragma once

#include <memory>
#include <string>

#include "blocks/trajectory/end_effector_trajectory.h"
#include "diagrams/scenario/scenario.h"

namespace iac {

/// The trajectory block flying a scenario's path (Scenario::Path) from t = 0: lines with
/// their trapezoidal speed (blocks/trajectory/trapezoidal_line.h), arcs at constant speed from
/// where the path is about their centre (blocks/trajectory/circular_arc.h: in the plane for a
/// planar task, about `normal` otherwise), holds (blocks/trajectory/dwell.h); for a pose task the
/// attitude slerps to each segment's `attitude` on the segment's own timing law (or holds). Throws
/// std::invalid_argument naming the segment (e.g. an arc whose start is at its centre).
/// One segment of a path where the path is at `from` (task coordinates). Throws
/// std::invalid_argument if a line's `from` is not there (to 1e-9 (1 + |from|) m) or the
/// segment's block rejects it.
std::shared_ptr<const TrajectorySegment> MakeScenarioSegment(const Scenario::Segment& segment,
                                                             const Eigen::VectorXd& from,
                                                             TaskKind task);

std::unique_ptr<EndEffectorTrajectory> MakeScenarioTrajectory(const Scenario& scenario,
                                                              const std::string& name);

}  // namespace iac
