# Paper Table 2, regular waves 2: Stokes wave, amplitude 5 m, period 15 s, head seas.
# Paper (800-1000 s): hysteretic tension 5.19-7.15 MN.
name: regular2
extends: hysy981_base.yaml
waves:
  kind: stokes2
  amplitude: 5.0               # [m]
  period: 15.0                 # [s]
  heading_deg: 0.0
