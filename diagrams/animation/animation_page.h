#pragma once

#include <string>

#include "diagrams/animation/animation_scene.h"

namespace iac {

/// Writes an AnimationScene as ONE self-contained HTML file: the player's template with
/// three.js, its OrbitControls, the player's script and style sheet and the scene's JSON
/// (AnimationJson) all inlined, so that the page needs no network and no other file.
///
/// The player (scripts/animate/): play/pause, a time slider with the scene's markers,
/// speed 0.25x to 8x, orbit and zoom, a readout of t and the tracking error. The URL hash
/// `#t=3.25` shows t = 3.25 s paused (`&slider` gets there by moving the time slider,
/// `&robot=0` hides the bodies). When that frame is drawn
/// <body> gets data-status="ready", data-t and data-robot-box (the bodies' screen box,
/// CSS px "left top right bottom"); any script or WebGL error shows in a box, sets
/// data-status="error" and a document.title starting with "ERROR".
class AnimationPage {
 public:
  struct Options {
    /// Folder of player.html, error_guard.js, player.js, player.css (DefaultPlayerDir()).
    std::string player_dir;
    /// Folder of Debian's libjs-three: three.min.js, examples/js/controls/OrbitControls.js.
    std::string three_dir = "/usr/share/javascript/three";
    /// Frames kept per second of run time (AnimationJson::KeptFrames); 0 keeps all.
    double max_frame_rate_hz = 60;
  };

  /// Reads every file to inline; throws std::runtime_error naming a missing or unreadable
  /// file, or a script that cannot be inlined (it contains "</script").
  explicit AnimationPage(Options options);

  /// The page of `scene` (validated: throws std::invalid_argument naming what is wrong).
  std::string Html(const AnimationScene& scene) const;
  /// Writes Html(scene) to `path`; throws std::runtime_error naming it if it cannot.
  void Write(const AnimationScene& scene, const std::string& path) const;

  /// $IAC_ANIMATE_DIR, else the installed copy next to this program
  /// (<exe>/../share/iac/animate), else this source tree's scripts/animate.
  static std::string DefaultPlayerDir();

 private:
  Options options_;
  std::string template_, error_guard_js_, three_js_, orbit_controls_js_, player_js_, player_css_;
  std::string mesh_loaders_js_;  // STL, OBJ and Collada loaders, for scenes with meshes
};

}  // namespace iac
