# How does tracking degrade as the unknown payload grows, for each law, with and without
# Integrated Adaptive Control? fig4's planar path (the controller's model believes in no
# payload) with the payload's mass from 0 to 600 kg, under the paper's law (eqs. 49-51) and
# the extended law, with the nominal model fixed (fig3's setting) and with IAC (fig4's):
# 2 x 2 x 13 = 52 runs of 10 s. `iac sweep payload --out out/payload && iac plot out/payload`.
name: payload
description: "payload mass 0-600 kg x {paper, extended} law x {no adaptation, IAC}, fig4's path"
base: fig4
grid:
  controller.law: [paper, extended]
  adaptation.kind: [none, integrated]
  payloads[0].mass: [0, 50, 100, 150, 200, 250, 300, 350, 400, 450, 500, 550, 600]
retention: none
