# A short spatial run for the animation tests (tests/diagrams/run_animation_test.cc,
# tests/browser): the ETS-VII (robots/ets7.urdf) on its free-floating chaser moves its tool
# 0.19 m along a line, then a quarter circle of radius 0.1 m, on a position task (k = 3),
# carrying a 60 kg box (a 0.2 m cube) that it releases at 2.5 s, with Integrated Adaptive
# Control. The path starts at the tool's position at the initial joints.
name: ets7_reach
description: "ETS-VII: a 60 kg box carried along a line and an arc, released at 2.5 s (IAC)"
robot:
  urdf: ets7
  initial:
    joints: [0, 0.5, -1.0, 0.5, 0, 0]
payloads:
  - name: box
    frame: tool
    mass: 60
    center_of_mass: [0, 0, 0.15]
    inertia: [0.4, 0.4, 0.4]
    release_time: 2.5
task: {kind: position}
path:
  start: [-0.12422320459472191, -0.275, 2.0914587395239765]
  segments:
    - line: {to: [0.02577679540527809, -0.325, 2.1914587395239765], duration: 2}
    - arc: {center: [0.02577679540527809, -0.325, 2.0914587395239765], sweep: 1.5707963267948966, normal: [0, 1, 0], duration: 2}
  obstacles:
    - {center: [0.2, -0.325, 2.25], radius: 0.05}
controller:
  model:
    payloads: [{name: box, frame: tool, mass: 60, center_of_mass: [0, 0, 0.15], inertia: [0.4, 0.4, 0.4]}]
adaptation:
  kind: integrated
duration: 4
