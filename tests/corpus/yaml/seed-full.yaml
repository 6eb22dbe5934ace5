# the example scenario schema of tests/diagrams/example_scenario.h, every key
name: fig2
duration: 1e1
steps: +3
adapt: true
controller:
  law: extended
  gains:
    kp: [4, 4.5]
    kv: [4, .5]
  sample_period: 1e-3
spacecraft:
  mass: 500
  inertia:
    - [41.5, 0, 0]
    - [0, 41.5, 0]
    - [0, 0, 41.5]
payloads:
  - mass: 200
    position: [1, 2, 3]
  - {mass: 0}
