name: grid
base: fig4
set:
  duration: 0.2
grid:
  controller.law: [paper, extended]
  payloads[0].mass: [0, 100]
retention: none
