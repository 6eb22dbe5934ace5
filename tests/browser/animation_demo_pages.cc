// Writes the demo animations that tests/browser/animation_test.py checks in Chromium:
//   planar.html/.svg   the paper's planar 2-link robot on its 1 m base flying the Fig. 2 path
//                      around (1.5, 1.73) m, 10 s logged every 1 ms (10001 frames), the
//                      payload released at 0.5 s and flying off;
//   spatial.html/.svg  a 3-D 6-link chain on a 2 m box base, 6 s every 10 ms, a probe hidden
//                      until it deploys at 1 s;
//   no_bodies.html     the planar run without bodies (the robot check must fail on it);
//   meshes.html        the spatial run with its links drawn by meshes instead: an ASCII STL
//                      box on odd links, an OBJ box on even ones (inlined as `iac` inlines a
//                      URDF's meshes), so the page differs from spatial.html;
//   index.html         the index page of the two runs.
// The motions are made-up kinematics (no dynamics): the base drifts and turns, the arm
// follows the path with a decaying error. Usage: animation_demo_pages <out_dir>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <Eigen/Geometry>

#include "diagrams/animation/animation_index.h"
#include "diagrams/animation/animation_page.h"
#include "diagrams/animation/animation_scene.h"
#include "diagrams/animation/animation_still.h"
#include "diagrams/animation/mesh_library.h"
#include "diagrams/scenario/scenario_path.h"
#include "tests/diagrams/shipped_scenario.h"

namespace {

using iac::AnimationScene;
using Shape = AnimationScene::Shape;
using Kind = AnimationScene::ShapeKind;

AnimationScene::Vec3 Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

AnimationScene::Pose Pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  return {Vec(p), {q.w(), q.x(), q.y(), q.z()}};
}

Eigen::Quaterniond AboutZ(double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
}

AnimationScene::Body Box(const std::string& name, double side, double height,
                         const std::string& colour) {
  Shape box;
  box.size = {side, side, height};
  box.colour = colour;
  return {name, {box}};
}

/// A link drawn as a capsule along its body frame's x (planar) or z (spatial) axis.
AnimationScene::Body Link(const std::string& name, const Eigen::Vector3d& tip, double radius,
                          const std::string& colour) {
  return {name, {Shape::Segment(Kind::kCapsule, {0, 0, 0}, Vec(tip), radius, colour)}};
}

// ---- Planar: the paper's robot (Tables 1-2): 1 m base, joint 1 at (0.5, 0), links of 2 m.

constexpr double kLink = 2.0, kRelease = 0.5;

/// Joint angles (q1, q2), elbow up, that put the tip at `r` (from joint 1, base frame).
Eigen::Vector2d PlanarInverse(const Eigen::Vector2d& r) {
  const double c2 = (r.squaredNorm() - 2 * kLink * kLink) / (2 * kLink * kLink);
  const double q2 = std::acos(std::clamp(c2, -1.0, 1.0));
  return {std::atan2(r.y(), r.x()) - std::atan2(kLink * std::sin(q2), kLink * (1 + std::cos(q2))),
          q2};
}

/// The flown point at t: the desired one plus a decaying spiral error, m.
Eigen::Vector2d PlanarError(double t) {
  return 0.004 * std::exp(-t / 3) * Eigen::Vector2d(std::cos(2 * t), std::sin(2 * t));
}

AnimationScene::Frame PlanarFrame(double t, const Eigen::Vector2d& desired,
                                  AnimationScene::Pose released) {
  const double theta = -0.06 * (1 - std::cos(0.4 * t));  // the base turns as the arm reaches
  const Eigen::Vector3d base(-0.004 * t, -0.002 * t, 0);
  const Eigen::Vector2d flown = desired + PlanarError(t);
  const Eigen::Vector3d mount = base + AboutZ(theta) * Eigen::Vector3d(0.5, 0, 0);
  const Eigen::Vector2d r =
      (AboutZ(-theta) * (Eigen::Vector3d(flown.x(), flown.y(), 0) - mount)).head<2>();
  const Eigen::Vector2d q = PlanarInverse(r);
  const Eigen::Vector3d elbow = mount + AboutZ(theta + q[0]) * Eigen::Vector3d(kLink, 0, 0);
  AnimationScene::Frame frame;
  frame.t = t;
  frame.poses = {Pose(base, AboutZ(theta)), Pose(mount, AboutZ(theta + q[0])),
                 Pose(elbow, AboutZ(theta + q[0] + q[1])), released};
  if (t <= kRelease) frame.poses[3] = Pose({flown.x(), flown.y(), 0}, AboutZ(theta + q[0] + q[1]));
  frame.visible = {true, true, true, true};
  frame.end_effector = {flown.x(), flown.y(), 0};
  frame.desired = {desired.x(), desired.y(), 0};
  frame.tracking_error = PlanarError(t).norm();
  return frame;
}

AnimationScene PlanarScene() {
  AnimationScene scene;
  scene.title = "Planar demo: 2-link arm on a 1 m base, payload released at 0.5 s";
  scene.planar = true;
  scene.bodies = {Box("base", 1.0, 0.3, "#8d99ae"), Link("link 1", {kLink, 0, 0}, 0.06, "#f4a261"),
                  Link("link 2", {kLink, 0, 0}, 0.05, "#e76f51"),
                  Box("payload", 0.16, 0.16, "#2a9d8f")};
  const iac::Scenario fig8 = iac::testing::ShippedScenario("fig8");
  auto path = iac::MakeScenarioTrajectory(fig8, "path");
  Eigen::VectorXd X(2), Xd(2), Xdd(2);
  path->Evaluate(kRelease, X, Xd, Xdd);
  const AnimationScene::Pose release = PlanarFrame(kRelease, X, {}).poses[3];
  const Eigen::Vector3d velocity(Xd.x() + 0.12, Xd.y() + 0.06, 0);  // pushed off, m/s
  const Eigen::Quaterniond turn(release.rotation[0], release.rotation[1], release.rotation[2],
                                release.rotation[3]);
  for (int k = 0; k <= 10000; ++k) {
    const double t = k * 1e-3, flight = t - kRelease;
    path->Evaluate(t, X, Xd, Xdd);
    const Eigen::Vector3d drift =
        Eigen::Vector3d(release.position[0], release.position[1], 0) + flight * velocity;
    scene.frames.push_back(PlanarFrame(t, X, Pose(drift, turn * AboutZ(0.8 * flight))));
  }
  const iac::Scenario::Obstacle& obstacle = fig8.path.obstacles.at(0);
  scene.obstacles = {{Vec({obstacle.center.x(), obstacle.center.y(), 0}), obstacle.radius}};
  scene.markers = {
      {"release", kRelease}, {"arc", 3.0}, {"line 2", 3.0 + fig8.path.segments.at(1).duration}};
  return scene;
}

// ---- Spatial: a 6-link chain on the top face of a 2 m cube.

constexpr int kLinks = 6;
constexpr double kSpatialLink = 0.6, kDeploy = 1.0;

AnimationScene::Frame SpatialFrame(double t) {
  const Eigen::Vector3d axes[kLinks] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
                                        Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(),
                                        Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  Eigen::Quaterniond q(
      Eigen::AngleAxisd(0.15 * std::sin(0.5 * t), Eigen::Vector3d(0.3, 0.5, 1).normalized()));
  Eigen::Vector3d p(0.03 * t, -0.02 * t, 0.01 * t);
  AnimationScene::Frame frame;
  frame.t = t;
  frame.poses.push_back(Pose(p, q));
  p += q * Eigen::Vector3d(0, 0, 1);  // joint 1 on the top face
  for (int i = 0; i < kLinks; ++i) {
    const double angle = 0.3 * (i + 1) * std::sin((0.6 + 0.15 * i) * t) + (i == 1 ? 0.6 : 0.2);
    q = q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, axes[i]));
    frame.poses.push_back(Pose(p, q));
    p += q * Eigen::Vector3d(0, 0, kSpatialLink);
  }
  frame.poses.push_back(Pose(p, q));  // the probe, at the tip
  frame.visible.assign(kLinks + 2, true);
  frame.visible.back() = t >= kDeploy;
  const Eigen::Vector3d error =
      0.01 * std::exp(-t) * Eigen::Vector3d(std::cos(3 * t), std::sin(3 * t), 0.5);
  frame.end_effector = Vec(p);
  frame.desired = Vec(p - error);
  frame.tracking_error = error.norm();
  return frame;
}

AnimationScene SpatialScene() {
  AnimationScene scene;
  scene.title = "Spatial demo: 6-link chain on a 2 m base";
  scene.bodies = {Box("base", 2.0, 2.0, "#8d99ae")};
  const char* colours[] = {"#f4a261", "#e76f51"};
  for (int i = 0; i < kLinks; ++i) {
    scene.bodies.push_back(
        Link("link " + std::to_string(i + 1), {0, 0, kSpatialLink}, 0.07, colours[i % 2]));
  }
  Shape probe;
  probe.kind = Kind::kSphere;
  probe.size = {0.12, 0, 0};
  probe.colour = "#2a9d8f";
  scene.bodies.push_back({"probe", {probe}});
  for (int k = 0; k <= 600; ++k) scene.frames.push_back(SpatialFrame(k * 0.01));
  scene.obstacles = {{{1.6, -1.2, 2.2}, 0.3}};
  scene.markers = {{"deploy", kDeploy}};
  return scene;
}

/// The corners of a box w x w x length along z from the origin, as (x, y, z) in [0, 1]^3.
Eigen::Vector3d Corner(int x, int y, int z, double w, double length) {
  return {(x - 0.5) * w, (y - 0.5) * w, z * length};
}

/// The box's 12 triangles, each by three corner indices (bit 0: x, bit 1: y, bit 2: z).
const int kBoxTriangles[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                  {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};

std::string BoxStl(double w, double length) {
  std::string stl = "solid box\n";
  for (const auto& triangle : kBoxTriangles) {
    stl += " facet normal 0 0 0\n  outer loop\n";
    for (int c : triangle) {
      const Eigen::Vector3d p = Corner(c & 1, (c >> 1) & 1, (c >> 2) & 1, w, length);
      stl += "   vertex " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
             std::to_string(p.z()) + "\n";
    }
    stl += "  endloop\n endfacet\n";
  }
  return stl + "endsolid box\n";
}

std::string BoxObj(double w, double length) {
  std::string obj;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d p = Corner(c & 1, (c >> 1) & 1, (c >> 2) & 1, w, length);
    obj += "v " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
           std::to_string(p.z()) + "\n";
  }
  for (const auto& triangle : kBoxTriangles) {
    obj += "f " + std::to_string(triangle[0] + 1) + " " + std::to_string(triangle[1] + 1) + " " +
           std::to_string(triangle[2] + 1) + "\n";
  }
  return obj;
}

/// The spatial scene with each link a mesh (twice as thick as its capsule, to be seen).
AnimationScene MeshScene(AnimationScene scene) {
  scene.title = "Spatial demo with meshes (STL and OBJ)";
  for (int i = 1; i <= kLinks; ++i) {
    Shape mesh;
    mesh.kind = Kind::kMesh;
    mesh.size = {1, 1, 1};
    mesh.colour = i % 2 ? "#264653" : "#e9c46a";
    mesh.mesh_format = i % 2 ? "stl" : "obj";
    mesh.mesh_base64 = iac::Base64(i % 2 ? BoxStl(0.28, kSpatialLink) : BoxObj(0.28, kSpatialLink));
    scene.bodies[i].shapes = {mesh};
  }
  return scene;
}

AnimationScene NoBodies(AnimationScene scene) {
  scene.title += " (no bodies)";
  scene.bodies.clear();
  for (AnimationScene::Frame& frame : scene.frames) {
    frame.poses.clear();
    frame.visible.clear();
  }
  return scene;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: animation_demo_pages <out_dir>\n";
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out);
  iac::AnimationPage::Options options;
  options.player_dir = iac::AnimationPage::DefaultPlayerDir();
  const iac::AnimationPage page(options);
  const iac::AnimationStill still;
  const AnimationScene planar = PlanarScene(), spatial = SpatialScene();
  page.Write(planar, (out / "planar.html").string());
  still.Write(planar, 2000, (out / "planar.svg").string());
  page.Write(spatial, (out / "spatial.html").string());
  still.Write(spatial, 300, (out / "spatial.svg").string());
  page.Write(NoBodies(planar), (out / "no_bodies.html").string());
  page.Write(MeshScene(spatial), (out / "meshes.html").string());
  iac::AnimationIndex::Write(
      "IAC demo animations",
      {{planar.title, "planar.html", "planar.svg"}, {spatial.title, "spatial.html", "spatial.svg"}},
      (out / "index.html").string());
  for (const char* name : {"planar.html", "spatial.html", "no_bodies.html", "meshes.html"}) {
    std::cout << name << ": " << std::filesystem::file_size(out / name) << " bytes\n";
  }
  return 0;
}
