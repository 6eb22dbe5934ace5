#pragma once

#include <cmath>

#include "diagrams/animation/animation_scene.h"

namespace iac {

/// A small valid planar scene for the animation tests: a 1 m box base turning about z and
/// a 2 m capsule link from (0.5, 0) in the base frame; `frames` frames `dt` (s) apart; one
/// obstacle and one marker.
inline AnimationScene TestScene(int frames, double dt) {
  AnimationScene scene;
  scene.title = "test scene";
  scene.planar = true;
  AnimationScene::Shape box;
  box.size = {1, 1, 0.3};
  scene.bodies = {{"base", {box}},
                  {"link",
                   {AnimationScene::Shape::Segment(AnimationScene::ShapeKind::kCapsule, {0, 0, 0},
                                                   {2, 0, 0}, 0.05, "#e76f51")}}};
  for (int k = 0; k < frames; ++k) {
    const double t = k * dt, half = 0.05 * t;
    AnimationScene::Frame frame;
    frame.t = t;
    const AnimationScene::Pose base{{0, 0, 0}, {std::cos(half), 0, 0, std::sin(half)}};
    const AnimationScene::Pose link{{0.5 * std::cos(2 * half), 0.5 * std::sin(2 * half), 0},
                                    {1, 0, 0, 0}};
    frame.poses.push_back(base);  // not "= {base, link}": GCC 12's -Wnonnull misfires there
    frame.poses.push_back(link);
    frame.visible = {true, true};
    frame.end_effector = {2.5, 0.1 * t, 0};
    frame.desired = {2.5, 0.1 * t + 0.001, 0};
    frame.tracking_error = 0.001;
    scene.frames.push_back(frame);
  }
  scene.obstacles = {{{2.5, 1, 0}, 0.2}};
  scene.markers = {{"release", 0.5}};
  return scene;
}

}  // namespace iac
