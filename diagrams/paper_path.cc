#include "diagrams/paper_path.h"

#include <cmath>
#include <vector>

#include "blocks/circular_arc.h"
#include "blocks/trapezoidal_line.h"

namespace iac {

Eigen::Vector2d PaperPath::Start() { return Eigen::Vector2d(1.5, std::sqrt(3.0)); }

Eigen::Vector2d PaperPath::Direction() {
  const double a = kDirectionDeg * M_PI / 180.0;
  return Eigen::Vector2d(std::cos(a), std::sin(a));
}

Eigen::Vector2d PaperPath::ObstacleCenter() {
  return Start() + (kLine1Length + kArcRadius) * Direction();
}

double PaperPath::ArcDuration() {
  const double cruise = kLine1Length / (kLine1Duration * (1.0 - (kLine1Accel + kLine1Decel) / 2.0));
  return M_PI * kArcRadius / (kArcSpeedFactor * cruise);
}

std::unique_ptr<EndEffectorTrajectory> PaperPath::MakeTrajectory(const std::string& name) {
  const Eigen::Vector2d u = Direction();
  const Eigen::Vector2d S = Start();
  const Eigen::Vector2d A = S + kLine1Length * u;
  const Eigen::Vector2d C = A + kArcRadius * u;
  const Eigen::Vector2d B = A + 2.0 * kArcRadius * u;
  const Eigen::Vector2d F = B + kLine2Length * u;
  // From A (at -u seen from C), turning counterclockwise passes C + r (u_y, -u_x): the
  // arc bulges to the right of u.
  std::vector<std::shared_ptr<const TrajectorySegment>> segments{
      std::make_shared<TrapezoidalLine>(S, A, kLine1Duration, kLine1Accel, kLine1Decel),
      std::make_shared<CircularArc>(CircularArc::FromStart(A, C, M_PI, ArcDuration())),
      std::make_shared<TrapezoidalLine>(B, F, kLine2Duration, kLine2Accel, kLine2Decel)};
  return std::make_unique<EndEffectorTrajectory>(name, std::move(segments));
}

}  // namespace iac
