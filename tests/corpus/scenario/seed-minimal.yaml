robot:
  urdf: paper
path:
  start: [1.5, 1.7320508075688772]
  segments:
    - line: {to: [1.6, 1.8], duration: 1}
