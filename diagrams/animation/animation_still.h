#pragma once

#include <cstddef>
#include <string>

#include "diagrams/animation/animation_scene.h"

namespace iac {

/// An SVG picture of one frame of an AnimationScene, drawn without a browser for an index
/// page. An orthographic projection: a planar run's plane seen from above (x to the right,
/// y up); a 3-D run from a fixed oblique view (looking from azimuth -55 deg, elevation
/// 25 deg, like the player's first view), z up. The scale fits the whole run, so stills of
/// one run share it. Drawn in this order: the world axes (<line class="axis">), the desired
/// path (dashed, <polyline class="desired">), the flown path up to the frame (<polyline
/// class="flown">), then far to near the obstacles (<circle class="obstacle">) and each
/// visible body's shapes (<g class="shape" data-body="name">: a box's faces seen, shaded;
/// other shapes as filled silhouettes), the end effector (<circle class="end-effector">),
/// the title (<text class="title">, shortened with "..." to end before the time) and the
/// time (<text class="time">).
class AnimationStill {
 public:
  /// A picture of width_px x height_px (SVG user units, px).
  explicit AnimationStill(int width_px = 640, int height_px = 480);

  /// The SVG text of `scene` at frames[frame]; throws std::invalid_argument if the scene is
  /// invalid or `frame` is not one of its frames.
  std::string Svg(const AnimationScene& scene, size_t frame) const;
  /// Writes Svg(scene, frame) to `path`; throws std::runtime_error naming it if it cannot.
  void Write(const AnimationScene& scene, size_t frame, const std::string& path) const;

 private:
  int width_px_, height_px_;
};

}  // namespace iac
