#include "diagrams/animation/animation_still.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "diagrams/animation/markup_text.h"
#include "framework/number_text.h"

namespace iac {
namespace {

using Scene = AnimationScene;
using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
constexpr int kSilhouettePoints = 48;  // support points around each shape's outline
constexpr double kMarginPx = 16, kHeaderPx = 28;
constexpr char kBackground[] = "#1b1f27";
/// The title's room: the width but the margins and the time's 110 px, at 8.5 px a character
/// (15 px sans-serif).
size_t TitleChars(int width_px) {
  return width_px > 2 * kMarginPx + 110 + 85
             ? static_cast<size_t>((width_px - 2 * kMarginPx - 110) / 8.5)
             : 10;
}

/// The orthographic view: screen x along `right`, screen y along `up` (both in W), and
/// `toward` (from the scene to the viewer) orders depth.
struct Projection {
  Vector3d right, up, toward;
  Vector2d operator()(const Vector3d& p) const { return {p.dot(right), p.dot(up)}; }
};

Projection ViewOf(const Scene& scene) {
  if (scene.planar) return {Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ()};
  const double azimuth = -55 * kPi / 180, elevation = 25 * kPi / 180;
  const Vector3d toward(std::cos(elevation) * std::cos(azimuth),
                        std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  const Vector3d right = (-toward).cross(Vector3d::UnitZ()).normalized();
  return {right, right.cross(-toward), toward};
}

Vector3d Vec(const Scene::Vec3& v) { return {v[0], v[1], v[2]}; }

Eigen::Quaterniond Rotation(const Scene::Quat& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}

/// A shape placed in W: its centre and the rotation of its frame S into W.
struct PlacedShape {
  const Scene::Shape* shape;
  Vector3d centre;
  Eigen::Quaterniond rotation;
};

PlacedShape Place(const Scene::Pose& body, const Scene::Shape& shape) {
  const Eigen::Quaterniond q = Rotation(body.rotation);
  return {&shape, Vec(body.position) + q * Vec(shape.offset.position),
          q * Rotation(shape.offset.rotation)};
}

/// The point of the placed shape farthest along the unit direction `d` (W): its
/// silhouette seen along any view is the projection of these points.
Vector3d Support(const PlacedShape& placed, const Vector3d& d) {
  const Vector3d local = placed.rotation.conjugate() * d;
  const Scene::Vec3& s = placed.shape->size;
  const double half = s[1] / 2, sign_z = local.z() >= 0 ? 1 : -1;
  Vector3d point;
  switch (placed.shape->kind) {
    case Scene::ShapeKind::kBox:
      point = {std::copysign(s[0] / 2, local.x()), std::copysign(s[1] / 2, local.y()),
               std::copysign(s[2] / 2, local.z())};
      break;
    case Scene::ShapeKind::kSphere:
      point = s[0] * local;
      break;
    case Scene::ShapeKind::kCapsule:
      point = Vector3d(0, 0, sign_z * half) + s[0] * local;
      break;
    default: {  // cylinder
      const Vector2d radial(local.x(), local.y());
      const double norm = radial.norm();
      const Vector2d rim = norm > 1e-12 ? Vector2d(s[0] * radial / norm) : Vector2d::Zero();
      point = {rim.x(), rim.y(), sign_z * half};
    }
  }
  return placed.centre + placed.rotation * point;
}

/// Every visible shape of frame k, placed.
std::vector<PlacedShape> PlacedShapes(const Scene& scene, size_t k) {
  std::vector<PlacedShape> placed;
  for (size_t i = 0; i < scene.bodies.size(); ++i) {
    if (!scene.frames[k].visible[i]) continue;
    for (const Scene::Shape& shape : scene.bodies[i].shapes)
      placed.push_back(Place(scene.frames[k].poses[i], shape));
  }
  return placed;
}

/// A screen rectangle (m) that grows to hold points.
struct ScreenBox {
  Vector2d min = Vector2d::Constant(std::numeric_limits<double>::infinity());
  Vector2d max = -min;
  void Add(const Vector2d& p, double radius = 0) {
    min = min.cwiseMin(p - Vector2d::Constant(radius));
    max = max.cwiseMax(p + Vector2d::Constant(radius));
  }
};

/// The screen box of the whole run: all visible shapes at all frames, both paths, the
/// obstacles and the origin.
ScreenBox RunBounds(const Scene& scene, const Projection& view) {
  ScreenBox bounds;
  bounds.Add(Vector2d::Zero());
  for (size_t k = 0; k < scene.frames.size(); ++k) {
    for (const PlacedShape& placed : PlacedShapes(scene, k)) {
      for (const Vector3d& d : {view.right, view.up, Vector3d(-view.right), Vector3d(-view.up)})
        bounds.Add(view(Support(placed, d)));
    }
    bounds.Add(view(Vec(scene.frames[k].end_effector)));
    bounds.Add(view(Vec(scene.frames[k].desired)));
  }
  for (const Scene::Obstacle& obstacle : scene.obstacles)
    bounds.Add(view(Vec(obstacle.centre)), obstacle.radius);
  return bounds;
}

/// Screen (m, y up) to picture (px, y down), fitting `bounds` centred in the drawing area.
struct Mapping {
  double scale = 1;  // px per m
  Vector2d centre_m, centre_px;

  Mapping(const ScreenBox& bounds, int width_px, int height_px) {
    const Vector2d area(width_px - 2 * kMarginPx, height_px - 2 * kMarginPx - kHeaderPx);
    const Vector2d extent = (bounds.max - bounds.min).cwiseMax(1e-9);
    scale = std::min(area.x() / extent.x(), area.y() / extent.y());
    centre_m = (bounds.min + bounds.max) / 2;
    centre_px = {width_px / 2.0, kHeaderPx + kMarginPx + area.y() / 2};
  }
  Vector2d operator()(const Vector2d& p) const {
    return {centre_px.x() + scale * (p.x() - centre_m.x()),
            centre_px.y() - scale * (p.y() - centre_m.y())};
  }
};

/// A coordinate in px, to 0.01 px.
std::string Px(double value) { return NumberText(std::round(value * 100) / 100); }

std::string PointList(const std::vector<Vector2d>& points) {
  std::string text;
  for (const Vector2d& p : points) text += (text.empty() ? "" : " ") + Px(p.x()) + "," + Px(p.y());
  return text;
}

struct Picture {
  const Scene& scene;
  size_t frame;
  Projection view;
  Mapping map;
  int width_px;
  std::string svg;

  Vector2d At(const Vector3d& p) const { return map(view(p)); }
};

void AppendAxes(Picture& pic, double length_m) {
  const char* colours[] = {"#e63946", "#2a9d8f", "#4361ee"};
  const Vector2d origin = pic.At(Vector3d::Zero());
  for (int axis = 0; axis < 3; ++axis) {
    const Vector2d tip = pic.At(length_m * Vector3d::Unit(axis));
    if ((tip - origin).norm() < 1) continue;  // seen end-on
    pic.svg += "<line class=\"axis\" x1=\"" + Px(origin.x()) + "\" y1=\"" + Px(origin.y()) +
               "\" x2=\"" + Px(tip.x()) + "\" y2=\"" + Px(tip.y()) + "\" stroke=\"" +
               colours[axis] + "\" stroke-width=\"2\"/>\n";
  }
}

/// Appends `p` to a polyline unless it is within half a pixel of the last point.
void AddPoint(std::vector<Vector2d>& line, const Vector2d& p) {
  if (line.empty() || (p - line.back()).norm() >= 0.5) line.push_back(p);
}

void AppendPaths(Picture& pic) {
  std::vector<Vector2d> desired, flown;
  for (size_t k = 0; k < pic.scene.frames.size(); ++k) {
    AddPoint(desired, pic.At(Vec(pic.scene.frames[k].desired)));
    if (k <= pic.frame) AddPoint(flown, pic.At(Vec(pic.scene.frames[k].end_effector)));
  }
  pic.svg += "<polyline class=\"desired\" points=\"" + PointList(desired) +
             "\" fill=\"none\" stroke=\"#4cc9f0\" stroke-width=\"1.5\" "
             "stroke-dasharray=\"6 4\"/>\n";
  pic.svg += "<polyline class=\"flown\" points=\"" + PointList(flown) +
             "\" fill=\"none\" stroke=\"#ffb703\" stroke-width=\"1.5\"/>\n";
}

/// The silhouette of a placed shape in px, without repeated points (a box's corners).
std::vector<Vector2d> Silhouette(const Picture& pic, const PlacedShape& placed) {
  std::vector<Vector2d> outline;
  for (int i = 0; i < kSilhouettePoints; ++i) {
    const double angle = 2 * kPi * i / kSilhouettePoints;
    const Vector3d d = std::cos(angle) * pic.view.right + std::sin(angle) * pic.view.up;
    const Vector2d p = pic.At(Support(placed, d));
    if (outline.empty() || (p - outline.back()).norm() > 0.01) outline.push_back(p);
  }
  return outline;
}

/// `colour` ("#rrggbb") with each channel scaled by `factor` in [0, 1].
std::string Shade(const std::string& colour, double factor) {
  char text[8];
  const long rgb = std::strtol(colour.c_str() + 1, nullptr, 16);
  auto channel = [&](int shift) {
    return static_cast<int>(std::lround(((rgb >> shift) & 0xff) * factor));
  };
  std::snprintf(text, sizeof(text), "#%02x%02x%02x", channel(16), channel(8), channel(0));
  return text;
}

std::string Polygon(const std::vector<Vector2d>& points, const std::string& fill) {
  return "<polygon points=\"" + PointList(points) + "\" fill=\"" + fill + "\"/>";
}

/// A box's faces that look toward the viewer, lit like the player's sun.
std::string BoxFaces(const Picture& pic, const PlacedShape& placed) {
  const Vector3d light = Vector3d(1, -2, 3).normalized();
  std::string faces;
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-1.0, 1.0}) {
      const Vector3d n = placed.rotation * (side * Vector3d::Unit(axis));
      if (n.dot(pic.view.toward) <= 1e-9) continue;
      const Vector3d u = placed.rotation * Vector3d::Unit((axis + 1) % 3);
      const Vector3d v = placed.rotation * Vector3d::Unit((axis + 2) % 3);
      const Scene::Vec3& size = placed.shape->size;
      const Vector3d centre = placed.centre + n * size[axis] / 2;
      const double hu = size[(axis + 1) % 3] / 2, hv = size[(axis + 2) % 3] / 2;
      std::vector<Vector2d> corners;
      for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
        corners.push_back(pic.At(centre + a * hu * u + b * hv * v));
      faces +=
          Polygon(corners, Shade(placed.shape->colour, 0.55 + 0.45 * std::max(0.0, n.dot(light))));
    }
  }
  return faces;
}

/// An element of the picture and its depth (m toward the viewer) for painter's order.
struct Drawn {
  double depth;
  std::string svg;
};

void AddObstacles(const Picture& pic, std::vector<Drawn>& drawn) {
  for (const Scene::Obstacle& obstacle : pic.scene.obstacles) {
    const Vector2d c = pic.At(Vec(obstacle.centre));
    drawn.push_back({Vec(obstacle.centre).dot(pic.view.toward),
                     "<circle class=\"obstacle\" cx=\"" + Px(c.x()) + "\" cy=\"" + Px(c.y()) +
                         "\" r=\"" + Px(obstacle.radius * pic.map.scale) +
                         "\" fill=\"#e63946\" fill-opacity=\"0.35\" stroke=\"#e63946\"/>\n"});
  }
}

void AddBodies(const Picture& pic, std::vector<Drawn>& drawn) {
  const Scene::Frame& frame = pic.scene.frames[pic.frame];
  for (size_t i = 0; i < pic.scene.bodies.size(); ++i) {
    if (!frame.visible[i]) continue;
    for (const Scene::Shape& shape : pic.scene.bodies[i].shapes) {
      const PlacedShape placed = Place(frame.poses[i], shape);
      const std::string outline = shape.kind == Scene::ShapeKind::kBox
                                      ? BoxFaces(pic, placed)
                                      : Polygon(Silhouette(pic, placed), shape.colour);
      drawn.push_back({placed.centre.dot(pic.view.toward),
                       "<g class=\"shape\" data-body=\"" + MarkupText(pic.scene.bodies[i].name) +
                           "\" stroke=\"#000\" stroke-opacity=\"0.5\">" + outline + "</g>\n"});
    }
  }
}

/// Obstacles and bodies, far to near (obstacles first at equal depth: a planar run's discs
/// lie under its bodies).
void AppendSolids(Picture& pic) {
  std::vector<Drawn> drawn;
  AddObstacles(pic, drawn);
  AddBodies(pic, drawn);
  std::stable_sort(drawn.begin(), drawn.end(),
                   [](const Drawn& a, const Drawn& b) { return a.depth < b.depth; });
  for (const Drawn& d : drawn) pic.svg += d.svg;
}

/// `title` cut to at most `max_chars` bytes (at a UTF-8 character boundary) with "..." when
/// it is longer, so that it ends before the time on the right.
std::string Shortened(const std::string& title, size_t max_chars) {
  if (title.size() <= max_chars) return title;
  size_t end = max_chars - 3;
  while (end > 0 && (static_cast<unsigned char>(title[end]) & 0xc0) == 0x80) --end;
  return title.substr(0, end) + "...";
}

void AppendLabels(Picture& pic) {
  const Scene::Frame& frame = pic.scene.frames[pic.frame];
  const Vector2d ee = pic.At(Vec(frame.end_effector));
  pic.svg += "<circle class=\"end-effector\" cx=\"" + Px(ee.x()) + "\" cy=\"" + Px(ee.y()) +
             "\" r=\"3\" fill=\"#ffb703\"/>\n";
  const std::string font = "\" font-family=\"sans-serif\" font-size=\"15\" fill=\"#e6e9ee\"";
  pic.svg += "<text class=\"title\" x=\"" + Px(kMarginPx) + "\" y=\"20" + font + ">" +
             MarkupText(Shortened(pic.scene.title, TitleChars(pic.width_px))) + "</text>\n";
  pic.svg += "<text class=\"time\" x=\"" + Px(pic.width_px - kMarginPx) + "\" y=\"20" + font +
             " text-anchor=\"end\">t = " + NumberText(std::round(frame.t * 1000) / 1000) +
             " s</text>\n";
}

}  // namespace

AnimationStill::AnimationStill(int width_px, int height_px)
    : width_px_(width_px), height_px_(height_px) {}

std::string AnimationStill::Svg(const AnimationScene& scene, size_t frame) const {
  scene.Validate();
  if (frame >= scene.frames.size()) {
    throw std::invalid_argument("AnimationStill: frame " + std::to_string(frame) + " of '" +
                                scene.title + "', which has " +
                                std::to_string(scene.frames.size()) + " frames");
  }
  const Projection view = ViewOf(scene);
  const ScreenBox bounds = RunBounds(scene, view);
  Picture pic{scene, frame, view, Mapping(bounds, width_px_, height_px_), width_px_, ""};
  const std::string w = std::to_string(width_px_), h = std::to_string(height_px_);
  pic.svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h +
            "\" viewBox=\"0 0 " + w + " " + h + "\">\n<title>" + MarkupText(scene.title) +
            "</title>\n<rect class=\"background\" width=\"" + w + "\" height=\"" + h +
            "\" fill=\"" + kBackground + "\"/>\n";
  AppendAxes(pic, 0.1 * (bounds.max - bounds.min).maxCoeff());
  AppendPaths(pic);
  AppendSolids(pic);
  AppendLabels(pic);
  return pic.svg + "</svg>\n";
}

void AnimationStill::Write(const AnimationScene& scene, size_t frame,
                           const std::string& path) const {
  const std::string svg = Svg(scene, frame);
  std::ofstream out(path, std::ios::binary);
  out << svg;
  out.close();
  if (!out) throw std::runtime_error("AnimationStill: cannot write '" + path + "'");
}

}  // namespace iac
