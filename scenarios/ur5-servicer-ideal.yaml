# A UR5 arm (robots/ur5.urdf, Universal Robots' description as ros-industrial publishes it,
# BSD: robots/LICENSE.ur5), bolted to world in its file, mounted here on a 500 kg servicer
# (a 1 m cube) with its root 0.5 m above the cube's centre; the tool's full pose is the task
# (k = 6 = n). The path has fig2's shape from where the tool is at the initial joints (no
# start: forward kinematics): a trapezoidal line of 0.1 m along +y (4 s), a half circle of
# radius 0.05 m in the x-y plane around a sphere of radius 0.02 m at 1.5 times the line's
# cruise speed, a line of 0.075 m (3 s), and a 2 s hold: half of ETS-VII's path, which would
# stretch the arm into its elbow singularity (q_3 -> 0) from this pose.
name: ur5-servicer-ideal
description: "UR5 on a 500 kg servicer, no payload, true parameters known: the ideal response (eq. 51)"
robot:
  urdf: ur5
  end_effector: tool0
  mount:
    spacecraft: {mass: 500, size: [1, 1, 1]}
    position: [0, 0, 0.5]
  initial:
    joints: [0, -1.5707963267948966, 1.5707963267948966, -1.5707963267948966, -1.5707963267948966, 0]
payloads:
  - {name: box, frame: tool0, mass: 0}
task: {kind: pose}
path:
  segments:
    - line: {by: [0, 0.1, 0], duration: 4.0, accel: 0.5, decel: 0.25}
    - arc: {center: [0.4868999999987249, 0.25915, 0.9318590000028477], sweep: -3.141592653589793, duration: 2.6179938779914944, normal: [0, 0, 1]}
    - line: {by: [0, 0.075, 0], duration: 3.0}
    - hold: {duration: 2.0}
  obstacles:
    - {center: [0.4868999999987249, 0.25915, 0.9318590000028477], radius: 0.02}
controller:
  law: paper
  model:
    payloads: [{name: box, frame: tool0, mass: 0}]
duration: 11.617993877991495
logging: {signals: all}
