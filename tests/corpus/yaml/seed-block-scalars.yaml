%YAML 1.2
---
name: |
  a literal
  block
duration: !!float 5
controller:
  law: >-
    paper
  gains:
    kp:
      - 1
      - 2
    kv: [1.5e0, +2]
...
