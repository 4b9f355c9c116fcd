# Paper Table 2, regular waves 1: Stokes wave, amplitude 5 m, period 10 s, head seas.
# Paper (800-1000 s): hysteretic tension 5.728-6.605 MN, nonlinear 5.948-6.397 MN.
name: regular1
extends: hysy981_base.yaml
waves:
  kind: stokes2
  amplitude: 5.0               # [m] first-order amplitude a (H = 10 m)
  period: 10.0                 # [s]
  heading_deg: 0.0
