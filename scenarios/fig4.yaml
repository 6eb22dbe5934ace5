# 200 kg payload unknown, IAC, xbar(0) nominal (eq. 51)
# The paper's Sec. VI (Tables 1-2): spacecraft 500 kg, 41.5 kg m^2; two 2 m links of 25 kg,
# 8.3 kg m^2; k_p = k_v = 4; k0 = 50 with resets every 0.1 s (the defaults); 1 ms sampling.
name: fig4
description: "200 kg payload unknown, IAC, xbar(0) nominal (eq. 51)"
robot:
  urdf: paper
  base: {mass: 500, inertia: 41.5}
  initial:
    joints: [0, 2.0943951023931953]    # Table 2: q_m(0) = (0, 2 pi / 3)
payloads:                              # the point mass at the tip; mass 0: none
  - {name: payload, frame: tool, mass: 200}
task: {kind: planar_position, frame: tool}
# Our reconstruction of the paper's Fig. 2 (it gives no numbers): a trapezoidal line from
# S = (1.5, sqrt 3) along u = (cos 36.61 deg, sin 36.61 deg), a half circle of radius 0.15
# about C = A + 0.15 u at 1.5 times the line's cruise speed (velocity steps at A and B), a
# second line, then a hold; small and mostly radial, so the loaded arm does not spin the
# base. The points are A = S + 0.25 u, B = A + 0.30 u, F = B + 0.20 u, written exactly.
path:
  start: [1.5, 1.7320508075688772]
  segments:
    - line: {to: [1.7006783505231322, 1.881142053560434], duration: 3, accel: 0.5, decel: 0.25}
    - arc: {center: [1.8210853608370114, 1.9705968011553678], sweep: 3.141592653589793, duration: 2.356194490192345}
    - line: {from: [1.941492371150891, 2.0600515487503017], to: [2.1020350515693966, 2.179324545543547], duration: 2}
  obstacles:
    - {center: [1.8210853608370117, 1.9705968011553678], radius: 0.08}
controller:
  law: paper
  model:
    payloads: [{name: payload, frame: tool, mass: 0}]
adaptation:
  kind: integrated
# Every signal group, the diagnostics too: rho_G, the true [M | b], the accelerations and
# the innovation evaluate the plant's dynamics again at each row (README, Performance).
logging: {signals: all}
