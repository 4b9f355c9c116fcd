# HYSY-981 platform alone in Airy waves, a = 5 m, T = 15 s, head seas (paper's regular
# waves 2 without the Stokes harmonic, which the hull excitation ignores anyway: docs/theory.md#airy-and-stokes-second-order).
name: platform_regular
extends: hull/hysy981.yaml
waves: {kind: airy, amplitude: 5.0, period: 15.0, heading_deg: 0.0}
solver: {dt: 0.05, duration: 600}
output: {dt: 0.1, transient: 300}
