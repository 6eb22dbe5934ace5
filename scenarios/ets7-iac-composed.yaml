# ETS-VII (robots/ets7.urdf): the 2550 kg chaser and its 6-joint arm, free floating; the
# tool's full pose is the task (k = 6 = n). The path has the paper's shape in 3-D: from the
# tool's pose at q_m = 0, a trapezoidal line of 0.2 m along +y (4 s), a half circle of
# radius 0.1 m in the y-z plane below it around a sphere of radius 0.05 m, at 1.5 times the
# line's cruise speed (velocity steps in and out), a line of 0.15 m (3 s) on which the tool
# turns 30 deg about the world z axis, and a 2 s hold. Flown first with the ideal
# controller: no singularity, every joint within 0.7 rad of zero, the base turns < 0.1 deg.
name: ets7-iac-composed
description: "ETS-VII, 410 kg target unknown, IAC (extended law, composed form)"
robot:
  urdf: ets7
  initial:
    joints: [0, 0, 0, 0, 0, 0]
# The ETS-VII target satellite's mass, 410 kg: a 1 m cube of uniform density (I = m/6 about
# each axis) whose centre is 0.5 m beyond the tool point along the tool's z axis. Mass 0: none.
payloads:
  - {name: target, frame: tool, mass: 410, position: [0, 0, 0.5], inertia: [68.33333333333333, 68.33333333333333, 68.33333333333333]}
task: {kind: pose, frame: tool}
path:
  start: [0.37, -0.275, 2.5]
  start_attitude: [0.0, 0.7071067811865476, 0.0, 0.7071067811865476]
  segments:
    - line: {to: [0.37, -0.07500000000000001, 2.5], duration: 4.0, accel: 0.5, decel: 0.25}
    - arc: {center: [0.37, 0.024999999999999994, 2.5], sweep: 3.141592653589793, duration: 2.6179938779914944, normal: [1, 0, 0]}
    - line: {from: [0.37, 0.125, 2.5], to: [0.37, 0.275, 2.5], duration: 3.0, attitude: [-0.18301270189221933, 0.6830127018922194, 0.18301270189221933, 0.6830127018922194]}
    - hold: {duration: 2.0}
  obstacles:
    - {center: [0.37, 0.024999999999999994, 2.5], radius: 0.05}
controller:
  law: extended
  extended_form: composed   # z = [qdd_m; vd_s]: on ETS-VII better than the direct default
  # cond(A) = 3500 at q_m = 0 (a light wrist beside a 2.5 m shoulder; angular and linear
  # rows in different units), above the relative default's 1000: damp only below 1e-5.
  damping: {singular_threshold: 1e-5, max_damping: 1e-4}
  model:
    payloads: [{name: target, frame: tool, mass: 0}]
adaptation:
  kind: integrated
duration: 11.617993877991495
# Every signal group, the diagnostics too: rho_G, the true [M | b], the accelerations and
# the innovation evaluate the plant's dynamics again at each row (README, Performance).
logging: {signals: all}
