description: "a base scenario from a file beside the sweep, old flat keys"
base: seed-minimal.yaml
grid:
  t_end: [0.5, 1]
  k0: [10, 100]
random:
  samples: 2
retention: all
