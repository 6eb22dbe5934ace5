#include "diagrams/animation/animation_bodies.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <string>

#include <Eigen/Eigenvalues>

namespace iac {
namespace {

using Scene = AnimationScene;

constexpr char kLinkColour[] = "#bfc5cf";
constexpr char kBaseColour[] = "#ccaa44";
constexpr char kPayloadColour[] = "#2a9d8f";

/// "#rrggbb" of a URDF rgba (opacity dropped).
std::string Colour(const Eigen::Vector4d& rgba) {
  char text[8];
  auto channel = [&](int i) {
    return static_cast<int>(std::lround(255 * std::clamp(rgba[i], 0.0, 1.0)));
  };
  std::snprintf(text, sizeof(text), "#%02x%02x%02x", channel(0), channel(1), channel(2));
  return text;
}

/// The animation shape of a URDF visual; a mesh only if `meshes` reads it (else none, and
/// the library's warning says that `instead` is drawn).
std::optional<Scene::Shape> ShapeOf(const VisualShape& visual, MeshLibrary* meshes,
                                    const std::string& instead = "a capsule") {
  Scene::Shape shape;
  const Eigen::Vector3d& s = visual.size;
  switch (visual.kind) {
    case VisualShape::Kind::kBox:
      shape.kind = Scene::ShapeKind::kBox;
      shape.size = Scene::Point(s);
      break;
    case VisualShape::Kind::kCylinder:
      shape.kind = Scene::ShapeKind::kCylinder;
      shape.size = {s[0], s[1], 0};
      break;
    case VisualShape::Kind::kSphere:
      shape.kind = Scene::ShapeKind::kSphere;
      shape.size = {s[0], 0, 0};
      break;
    case VisualShape::Kind::kMesh: {
      const std::optional<MeshData> mesh =
          meshes != nullptr ? meshes->Read(visual.mesh_file, instead) : std::nullopt;
      if (!mesh) return std::nullopt;
      shape.kind = Scene::ShapeKind::kMesh;
      shape.size = Scene::Point(s);
      shape.mesh_format = mesh->format;
      shape.mesh_base64 = mesh->base64;
      break;
    }
  }
  shape.offset = Scene::Pose::Of(visual.pose);
  shape.colour = Colour(visual.rgba);
  return shape;
}

/// Where arm link `body`'s drawn segment ends, in its frame: the next joint, or the end
/// effector on the last link (its origin when the end effector is on another body).
Eigen::Vector3d SegmentEnd(const RobotModel& robot, int body) {
  if (body < robot.num_joints()) return robot.joints()[body].pose.translation();
  const RobotFrame& tool = robot.end_effector_frame();
  if (tool.body == body) return tool.pose.translation();
  return Eigen::Vector3d::Zero();
}

Scene::Shape LinkWithoutVisuals(const RobotModel& robot, int body) {
  const Eigen::Vector3d end = SegmentEnd(robot, body);
  const double radius = std::max(0.03 * end.norm(), 0.01);
  return Scene::Shape::Segment(Scene::ShapeKind::kCapsule, {0, 0, 0}, Scene::Point(end), radius,
                               kLinkColour);
}

Scene::Shape BaseWithoutVisuals(const RobotModel& robot) {
  const double mount = robot.num_joints() > 0 ? robot.joints()[0].pose.translation().norm() : 0;
  const double edge = std::max(2 * mount, 0.2);
  Scene::Shape cube;
  cube.size = {edge, edge, edge};
  cube.colour = kBaseColour;
  return cube;
}

/// The smallest dimension of a shape across it (m).
double Thickness(const Scene::Shape& shape) {
  if (shape.kind == Scene::ShapeKind::kMesh) return 0.0;  // unknown: not counted
  if (shape.kind == Scene::ShapeKind::kBox)
    return std::min({shape.size[0], shape.size[1], shape.size[2]});
  return 2 * shape.size[0];
}

/// The shapes of `body`: its visuals, and for a link whose visual mesh cannot be inlined, that
/// link's collision geometry instead (each link's once).
std::vector<Scene::Shape> ShapesOf(const RobotBody& body, MeshLibrary* meshes) {
  std::vector<Scene::Shape> shapes;
  std::set<std::string> replaced;  // links drawn with their collision geometry
  for (const VisualShape& visual : body.visuals) {
    const bool has_collisions = std::any_of(
        body.collisions.begin(), body.collisions.end(),
        [&](const VisualShape& c) { return !visual.link.empty() && c.link == visual.link; });
    const std::string instead =
        has_collisions ? "link '" + visual.link + "''s collision geometry" : "a capsule";
    if (std::optional<Scene::Shape> shape = ShapeOf(visual, meshes, instead)) {
      shapes.push_back(*shape);
    } else if (has_collisions && replaced.insert(visual.link).second) {
      for (const VisualShape& collision : body.collisions) {
        if (collision.link != visual.link) continue;
        if (std::optional<Scene::Shape> coarse = ShapeOf(collision, meshes))
          shapes.push_back(*coarse);
      }
    }
  }
  return shapes;
}

}  // namespace

std::vector<AnimationScene::Body> AnimationBodies::OfRobot(const RobotModel& robot,
                                                           MeshLibrary* meshes) {
  std::vector<Scene::Body> bodies;
  for (int i = 0; i < static_cast<int>(robot.bodies().size()); ++i) {
    Scene::Body body{robot.bodies()[i].name, ShapesOf(robot.bodies()[i], meshes)};
    if (body.shapes.empty())
      body.shapes.push_back(i == 0 ? BaseWithoutVisuals(robot) : LinkWithoutVisuals(robot, i));
    bodies.push_back(std::move(body));
  }
  return bodies;
}

AnimationScene::Body AnimationBodies::OfPayload(const Payload& payload, double min_edge) {
  const MassProperties& m = payload.mass_properties;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(m.inertia);
  Eigen::Matrix3d axes = principal.eigenvectors();  // columns: principal axes in P
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  const Eigen::Vector3d moments = principal.eigenvalues();
  Scene::Shape box;
  for (int i = 0; i < 3; ++i) {
    // A uniform box of edges a: I_i = m (a_j^2 + a_k^2) / 12, so a_i^2 = 6 (I_j + I_k - I_i) / m.
    const double squared = 6 * (moments.sum() - 2 * moments[i]) / m.mass;
    box.size[i] = std::max(std::sqrt(std::max(squared, 0.0)), min_edge);
  }
  Eigen::Isometry3d X_PS = Eigen::Isometry3d::Identity();
  X_PS.linear() = axes;
  X_PS.translation() = m.center_of_mass;
  box.offset = Scene::Pose::Of(X_PS);
  box.colour = kPayloadColour;
  return {payload.name, {box}};
}

double AnimationBodies::ArmThickness(const std::vector<AnimationScene::Body>& bodies) {
  double thinnest = 0;
  for (size_t i = 1; i < bodies.size(); ++i) {
    for (const Scene::Shape& shape : bodies[i].shapes) {
      const double t = Thickness(shape);
      if (t > 0 && (thinnest == 0 || t < thinnest)) thinnest = t;
    }
  }
  return thinnest > 0 ? thinnest : 0.1;
}

}  // namespace iac
