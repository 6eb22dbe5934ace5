# A seed URDF of tests/corpus/urdf (the scenario fuzzer reads from that folder), a pose task.
name: arm-pose
robot:
  urdf: seed-ets7.urdf
  initial: {joints: [0, 0.1, 0, 0.2, 0, 0.3]}
task: {kind: pose}
payloads:
  - {name: box, mass: 5, center_of_mass: [0, 0, 0.1], inertia: [0.1, 0.1, 0.1], grasp_time: 0.2}
path:
  start: [0, 0, 0]
  segments:
    - hold: {duration: 0.5}
controller:
  law: extended
  extended_form: composed
  gains: {kp: 4, kv: [4, 4, 4, 4, 4, 4]}
  null_space: {kp: 1, kv: 1}
adaptation: {kind: integrated, form: covariance, reset_times: [0.25], forgetting: 0.1}
integrator: {scheme: dopri5, abs_tol: 1e-8, rel_tol: 1e-6, min_step: 1e-9, max_step: 1e-3}
logging: {period: 0.01, signals: [tracking]}
divergence: {error: 1, torque: 1e4}
plant: {engine: mujoco}
