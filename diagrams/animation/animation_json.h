#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "diagrams/animation/animation_scene.h"

namespace iac {

/// The JSON text of an AnimationScene that scripts/animate/player.js reads. Compact:
/// positions and quaternion components rounded to 1e-4 (m, or unit), times to 1e-6 s, the
/// tracking error to 4 significant digits; frames thinned to a largest frame rate (the
/// player interpolates between frames). Layout (frames and units as in AnimationScene):
///   {"title": "...", "planar": true|false, "frames_in_run": N,
///    "bodies": [{"name": "base", "shapes": [{"kind": "box"|"cylinder"|"sphere"|"capsule",
///                "size": [3], "p": [3], "q": [w, x, y, z], "colour": "#rrggbb"}]}],
///    "t": [K],                                     kept frame times, s
///    "poses": [K][7 * bodies]  x, y, z, w, qx, qy, qz of each body in W
///    "visible": [K] strings, one '1' or '0' per body
///    "ee": [K][3], "desired": [K][3]               in W, m
///    "error": [K]                                  m
///    "obstacles": [{"c": [3], "r": r}], "markers": [{"name": "...", "t": t}]}
/// Strings escape '<', '>' and '&' so the text can sit inside an HTML <script> element.
class AnimationJson {
 public:
  /// The indices of the frames kept at no more than `max_frame_rate_hz` (0: all): the first,
  /// the last, each frame at least 1 / max_frame_rate_hz after the previous kept one, and
  /// both frames around every change of a visibility flag, so that a body appears or
  /// vanishes at its logged time.
  static std::vector<size_t> KeptFrames(const AnimationScene& scene, double max_frame_rate_hz);

  /// The JSON text of `scene` (validated first: throws std::invalid_argument) with the
  /// frames of KeptFrames(scene, max_frame_rate_hz).
  static std::string Write(const AnimationScene& scene, double max_frame_rate_hz);

  /// `text` as a JSON string literal, quotes included, with '<', '>', '&' escaped.
  static std::string Quote(const std::string& text);
};

}  // namespace iac
