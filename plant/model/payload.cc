#include "plant/model/payload.h"

#include <cmath>
#include <set>

#include "framework/number_text.h"
#include "plant/model/robot_model.h"

namespace iac {

namespace {

void CheckTime(const std::string& me, const char* field, const std::optional<double>& t) {
  if (t && !(std::isfinite(*t) && *t >= 0.0)) {
    throw RobotModelError(me + field + " must be finite and >= 0 s, got " + NumberText(*t));
  }
}

bool IsRigid(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d R = pose.linear();
  return pose.matrix().allFinite() &&
         (R * R.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-9 && R.determinant() > 0.0;
}

}  // namespace

Payload Payload::PointMass(std::string name, std::string frame, double mass, double inertia) {
  Payload p;
  p.name = std::move(name);
  p.frame = std::move(frame);
  p.mass_properties.mass = mass;
  p.mass_properties.inertia = Eigen::Vector3d(0.5 * inertia, 0.5 * inertia, inertia).asDiagonal();
  return p;
}

bool Payload::HeldAt(double t) const {
  return (!grasp_time || t >= *grasp_time) && (!release_time || t < *release_time);
}

void Payload::Validate(const RobotModel& robot) const {
  const std::string me = "payload '" + name + "': ";
  if (name.empty()) throw RobotModelError("payload: name must not be empty");
  robot.frame(frame);  // throws listing the frames
  if (!IsRigid(pose)) throw RobotModelError(me + "pose must be a rigid transform");
  const std::string problem = mass_properties.Problem();
  if (!problem.empty()) throw RobotModelError(me + problem);
  CheckTime(me, "grasp_time", grasp_time);
  CheckTime(me, "release_time", release_time);
  if (grasp_time && release_time && !(*release_time > *grasp_time)) {
    throw RobotModelError(me + "release_time must be after grasp_time, got " +
                          NumberText(*release_time) + " <= " + NumberText(*grasp_time));
  }
}

void ValidatePayloads(const std::vector<Payload>& payloads, const RobotModel& robot) {
  std::set<std::string> names;
  for (const Payload& p : payloads) {
    p.Validate(robot);
    if (!names.insert(p.name).second) {
      throw RobotModelError("payload '" + p.name + "': two payloads have this name");
    }
  }
}

}  // namespace iac
