base: fig2
set:
  duration: 0.1
  controller.gains.kp[1]: 5
random:
  samples: 3
  seed: 7
  draws:
    robot.base.mass: {uniform: [400, 600]}
    adaptation.k0: {log_uniform: [10, 1000]}
    payloads[0].center_of_mass[0]: {normal: {mean: 0, sd: 0.05, min: -0.1, max: 0.1}}
retention: failed
