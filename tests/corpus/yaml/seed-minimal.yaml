controller:
  law: paper
  gains: {kp: [4, 4], kv: [4, 4]}
