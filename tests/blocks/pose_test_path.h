#pragma once

// Test helper: a 3-D pose path like the paper's Fig. 2 but off the plane: a rest-to-rest
// line, a half circle in a tilted plane flown at constant speed, a rest-to-rest line, with
// the attitude turning 20 deg on the first line, 10 deg more on the arc and holding on the
// last line (30 deg in all).

#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "blocks/trajectory/circular_arc.h"
#include "blocks/trajectory/end_effector_trajectory.h"
#include "blocks/trajectory/trapezoidal_line.h"
#include "plant/model/coordinates.h"

namespace iac::testing {

struct PoseTestPath {
  Eigen::Vector3d p0{0.5, -0.2, 0.3}, p1{0.8, 0.1, 0.5};
  Eigen::Vector3d u = (p1 - p0).normalized();  // the lines' direction
  double radius = 0.15;
  Eigen::Vector3d center = p1 + radius * u;
  Eigen::Vector3d normal = u.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Vector3d p2 = p1 + 2.0 * radius * u, p3 = p2 + 0.2 * u;
  Eigen::Quaterniond q0{Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, -1, 2).normalized())};
  Eigen::Quaterniond q1 =
      Eigen::AngleAxisd(20.0 * M_PI / 180, Eigen::Vector3d(0, 1, 1).normalized()) * q0;
  Eigen::Quaterniond q2 = Eigen::AngleAxisd(10.0 * M_PI / 180, Eigen::Vector3d::UnitX()) * q1;
  std::shared_ptr<TrapezoidalLine> line1 = std::make_shared<TrapezoidalLine>(p0, p1, 2.0);
  std::shared_ptr<CircularArc> arc =
      std::make_shared<CircularArc>(CircularArc::FromStart(p1, center, normal, M_PI, 1.2));
  std::shared_ptr<TrapezoidalLine> line2 = std::make_shared<TrapezoidalLine>(p2, p3, 1.5, 0.3, 0.2);

  std::vector<PoseSegment> Segments() const {
    return {{line1, WxyzFromQuaternion(q0), WxyzFromQuaternion(q1)},
            {arc, WxyzFromQuaternion(q1), WxyzFromQuaternion(q2)},
            {line2, WxyzFromQuaternion(q2), WxyzFromQuaternion(q2)}};
  }
  EndEffectorTrajectory Make(double start = 0.5) const {
    return EndEffectorTrajectory("pose_path", Segments(), start);
  }
};

}  // namespace iac::testing
