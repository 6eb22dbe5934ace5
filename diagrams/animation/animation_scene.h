#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace iac {

/// Everything an animation of one run needs, free of any engine: what the bodies look like,
/// where they are at each frame, and what to draw around them. RunAnimation builds it from a
/// run's files, AnimationPage writes it as a three.js page, AnimationStill as an SVG picture
/// of one frame.
///
/// Frames and units: SI (m, s). "World" is the inertial frame W of the run, right-handed,
/// z up on screen. A pose is the position (m) of a frame's origin in its parent frame
/// and the unit quaternion (w, x, y, z) that rotates vectors of the frame into the parent:
/// v_parent = q v_frame q* + p. A planar run lies in W's plane z = 0 (rotations about z
/// only); that plane is drawn as the floor.
struct AnimationScene {
  using Vec3 = std::array<double, 3>;  ///< x, y, z (m)
  using Quat = std::array<double, 4>;  ///< w, x, y, z; unit norm

  /// A rigid placement: v_parent = q v_frame q* + position.
  struct Pose {
    Vec3 position{0, 0, 0};  ///< origin of the frame in its parent, m
    Quat rotation{1, 0, 0, 0};

    /// The pose of X (X_parent_frame), its quaternion with w >= 0.
    static Pose Of(const Eigen::Isometry3d& X);
  };

  /// `v` as a Vec3.
  static Vec3 Point(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

  enum class ShapeKind { kBox, kCylinder, kSphere, kCapsule, kMesh };

  /// One solid of a body, in the body frame. Its own frame S is centred on the solid;
  /// the axis of a cylinder or capsule is S's z axis.
  struct Shape {
    ShapeKind kind = ShapeKind::kBox;
    /// Sizes, m: box {edge x, edge y, edge z}; cylinder {radius, length, 0};
    /// capsule {radius, distance between the centres of its end spheres, 0};
    /// sphere {radius, 0, 0}; mesh: its scale factors along x, y, z.
    Vec3 size{0, 0, 0};
    /// A mesh's format ("stl", "obj", "dae") and its file's bytes in base64 (MeshLibrary).
    std::string mesh_format, mesh_base64;
    Pose offset;                     ///< S in the body frame
    std::string colour = "#8899aa";  ///< "#rrggbb"

    /// A cylinder or capsule of `radius` (m) whose axis runs from `from` to `to` (body frame,
    /// m): a link drawn from its joint to the next one.
    static Shape Segment(ShapeKind kind, const Vec3& from, const Vec3& to, double radius,
                         const std::string& colour);
  };

  /// A rigid body (the base, a link, a payload) and the solids that draw it.
  struct Body {
    std::string name;
    std::vector<Shape> shapes;
  };

  /// The state of the scene at time t. `poses[i]` and `visible[i]` belong to bodies[i].
  struct Frame {
    double t = 0;             ///< s, strictly ascending over frames
    std::vector<Pose> poses;  ///< body frame in W
    /// false hides bodies[i] at this frame (a payload not yet loaded); a released payload
    /// that still flies stays visible.
    std::vector<bool> visible;
    Vec3 end_effector{0, 0, 0};  ///< flown end-effector point in W, m
    Vec3 desired{0, 0, 0};       ///< desired end-effector point in W at t, m
    double tracking_error = 0;   ///< m, shown in the readout (the run's own measure)
  };

  /// A spherical obstacle; drawn as a disc in the floor for planar runs.
  struct Obstacle {
    Vec3 centre{0, 0, 0};  ///< in W, m
    double radius = 0;     ///< m
  };

  /// A named instant shown on the time slider (e.g. "release" at 0.5 s).
  struct Marker {
    std::string name;
    double t = 0;  ///< s
  };

  /// What could not be drawn as the files say (a mesh not found, ...), for the user.
  std::vector<std::string> warnings;
  std::string title;
  bool planar = false;
  std::vector<Body> bodies;
  /// The desired and the flown paths are the polylines through the frames' `desired` and
  /// `end_effector` points; the flown one is drawn up to the current time.
  std::vector<Frame> frames;
  std::vector<Obstacle> obstacles;
  std::vector<Marker> markers;

  /// Throws std::invalid_argument naming the first thing wrong: no frames, a body or frame
  /// whose count of poses or visibility flags differs from the bodies', a non-finite
  /// number, a non-unit quaternion, times not strictly ascending, a bad size or colour.
  void Validate() const;
};

}  // namespace iac
