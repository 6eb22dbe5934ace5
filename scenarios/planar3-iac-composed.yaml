# The redundant arm (robots/planar3.urdf): a 500 kg spacecraft (inertia below) with
# three 1.33 m links of 16.7 kg (n = 3 joints for a planar position task, k = 2). From
# q_m(0) = (0, 1, 1) rad the paper's path shape: a trapezoidal line of 0.25 m along the
# +x direction, a half circle of radius 0.15 m around
# an obstacle at 1.5 times the line's cruise speed, a line of 0.20 m, then a hold. The
# minimum-norm torque J_m^# leaves the arm's self-motion free; the null-space posture term
# (controller.null_space) pulls the joints back toward q_m(0) without disturbing the task.
name: planar3-iac-composed
description: "3-link arm, 200 kg payload unknown, IAC (extended law, composed form)"
robot:
  urdf: planar3
  # A 500 kg spacecraft as a 2 m cube (I = m 8/12 = 333 kg m^2), not the paper's 41.5: with
  # 41.5 the loaded arm (200 kg at 2.8 m: ~1600 kg m^2) spins the base by more than 6 rad on
  # this path even with the payload known, so no controller could fly it.
  base: {mass: 500, inertia: 333.3333333333333}
  initial:
    joints: [0, 1, 1]
payloads:
  - {name: payload, frame: tool, mass: 200}
task: {kind: planar_position, frame: tool}
path:
  start: [1.998873959094663, 2.334357882178104]
  segments:
    - line: {to: [2.248873959094663, 2.334357882178104], duration: 3, accel: 0.5, decel: 0.25}
    - arc: {center: [2.398873959094663, 2.334357882178104], sweep: 3.141592653589793, duration: 2.356194490192345}
    - line: {from: [2.5488739590946627, 2.334357882178104], to: [2.748873959094663, 2.334357882178104], duration: 2}
  obstacles:
    - {center: [2.398873959094663, 2.334357882178104], radius: 0.08}
controller:
  law: extended
  extended_form: composed   # z = [qdd_m; vd_s]: flies where the direct default diverges
  model:
    payloads: [{name: payload, frame: tool, mass: 0}]
adaptation:
  kind: integrated
# Every signal group, the diagnostics too: rho_G, the true [M | b], the accelerations and
# the innovation evaluate the plant's dynamics again at each row (README, Performance).
logging: {signals: all}
