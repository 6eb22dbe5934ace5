#include "diagrams/animation/animation_scene.h"

#include <cctype>
#include <cmath>
#include <stdexcept>

#include "framework/number_text.h"
#include "plant/model/coordinates.h"

namespace iac {
namespace {

using Vec3 = AnimationScene::Vec3;
using Quat = AnimationScene::Quat;

/// How far from 1 a quaternion's norm may be (logged poses carry rounding).
constexpr double kUnitTolerance = 1e-6;

[[noreturn]] void Fail(const AnimationScene& scene, const std::string& what) {
  throw std::invalid_argument("AnimationScene '" + scene.title + "': " + what);
}

bool Finite(const Vec3& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

/// An empty text when `q` is a finite unit quaternion, else what is wrong with it.
std::string QuatProblem(const Quat& q) {
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!std::isfinite(norm)) return "a non-finite quaternion";
  if (std::abs(norm - 1) > kUnitTolerance) return "a quaternion of norm " + NumberText(norm);
  return "";
}

bool IsColour(const std::string& text) {
  if (text.size() != 7 || text[0] != '#') return false;
  for (size_t i = 1; i < text.size(); ++i) {
    if (!std::isxdigit(static_cast<unsigned char>(text[i]))) return false;
  }
  return true;
}

/// An empty text when `shape`'s sizes fit its kind, else what is wrong.
std::string SizeProblem(const AnimationScene::Shape& shape) {
  const Vec3& s = shape.size;
  if (!Finite(s)) return "a non-finite size";
  switch (shape.kind) {
    case AnimationScene::ShapeKind::kBox:
      if (s[0] > 0 && s[1] > 0 && s[2] > 0) return "";
      return "a box edge that is not positive";
    case AnimationScene::ShapeKind::kSphere:
      return s[0] > 0 ? "" : "a sphere radius that is not positive";
    default:
      if (s[0] > 0 && s[1] >= 0) return "";
      return "a radius that is not positive or a negative length";
  }
}

void ValidateBody(const AnimationScene& scene, const AnimationScene::Body& body) {
  const std::string where = "body '" + body.name + "'";
  if (body.name.empty()) Fail(scene, "a body has no name");
  for (size_t s = 0; s < body.shapes.size(); ++s) {
    const AnimationScene::Shape& shape = body.shapes[s];
    const std::string at = where + " shape " + std::to_string(s) + " has ";
    if (const std::string problem = SizeProblem(shape); !problem.empty()) Fail(scene, at + problem);
    if (!Finite(shape.offset.position)) Fail(scene, at + "a non-finite offset");
    if (const std::string problem = QuatProblem(shape.offset.rotation); !problem.empty())
      Fail(scene, at + problem + " in its offset");
    if (!IsColour(shape.colour)) Fail(scene, at + "colour '" + shape.colour + "', not #rrggbb");
  }
}

void ValidateFrame(const AnimationScene& scene, size_t k) {
  const AnimationScene::Frame& frame = scene.frames[k];
  const std::string at = "frame " + std::to_string(k) + " (t = " + NumberText(frame.t) + " s) ";
  const std::string bodies = std::to_string(scene.bodies.size()) + " bodies";
  if (!std::isfinite(frame.t)) Fail(scene, at + "has a non-finite time");
  if (k > 0 && !(frame.t > scene.frames[k - 1].t))
    Fail(scene, at + "is not after frame " + std::to_string(k - 1) + " (t = " +
                    NumberText(scene.frames[k - 1].t) + " s): times must ascend strictly");
  if (frame.poses.size() != scene.bodies.size())
    Fail(scene, at + "has " + std::to_string(frame.poses.size()) + " poses for " + bodies);
  if (frame.visible.size() != scene.bodies.size())
    Fail(scene,
         at + "has " + std::to_string(frame.visible.size()) + " visibility flags for " + bodies);
  for (size_t i = 0; i < frame.poses.size(); ++i) {
    const std::string body = "the pose of body '" + scene.bodies[i].name + "' has ";
    if (!Finite(frame.poses[i].position)) Fail(scene, at + body + "a non-finite position");
    if (const std::string problem = QuatProblem(frame.poses[i].rotation); !problem.empty())
      Fail(scene, at + body + problem);
  }
  if (!Finite(frame.end_effector)) Fail(scene, at + "has a non-finite end-effector point");
  if (!Finite(frame.desired)) Fail(scene, at + "has a non-finite desired point");
  if (!std::isfinite(frame.tracking_error)) Fail(scene, at + "has a non-finite tracking error");
}

void ValidateExtras(const AnimationScene& scene) {
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    const AnimationScene::Obstacle& obstacle = scene.obstacles[i];
    const std::string at = "obstacle " + std::to_string(i) + " has ";
    if (!Finite(obstacle.centre)) Fail(scene, at + "a non-finite centre");
    if (!(obstacle.radius > 0) || !std::isfinite(obstacle.radius))
      Fail(scene, at + "radius " + NumberText(obstacle.radius) + ", not a positive number");
  }
  for (const AnimationScene::Marker& marker : scene.markers) {
    if (marker.name.empty()) Fail(scene, "a marker has no name");
    if (!std::isfinite(marker.t)) Fail(scene, "marker '" + marker.name + "' has no finite time");
  }
}

}  // namespace

AnimationScene::Pose AnimationScene::Pose::Of(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q = CanonicalQuaternion(Eigen::Quaterniond(X.linear()));
  return {Point(X.translation()), {q.w(), q.x(), q.y(), q.z()}};
}

AnimationScene::Shape AnimationScene::Shape::Segment(ShapeKind kind, const Vec3& from,
                                                     const Vec3& to, double radius,
                                                     const std::string& colour) {
  const Vec3 d{to[0] - from[0], to[1] - from[1], to[2] - from[2]};
  const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  Shape shape;
  shape.kind = kind;
  shape.size = {radius, length, 0};
  shape.colour = colour;
  shape.offset.position = {(from[0] + to[0]) / 2, (from[1] + to[1]) / 2, (from[2] + to[2]) / 2};
  if (length == 0) return shape;
  // The shortest rotation taking z = (0, 0, 1) onto u = d / length: q ~ (1 + u_z, z x u).
  const Vec3 u{d[0] / length, d[1] / length, d[2] / length};
  Quat q{1 + u[2], -u[1], u[0], 0};
  if (q[0] < 1e-12) q = {0, 1, 0, 0};  // u = -z: half a turn about x
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
  shape.offset.rotation = {q[0] / norm, q[1] / norm, q[2] / norm, 0};
  return shape;
}

void AnimationScene::Validate() const {
  if (frames.empty()) Fail(*this, "has no frames");
  for (const Body& body : bodies) ValidateBody(*this, body);
  for (size_t k = 0; k < frames.size(); ++k) ValidateFrame(*this, k);
  ValidateExtras(*this);
}

}  // namespace iac
