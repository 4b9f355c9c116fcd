# Paper Table 2, irregular waves: P-M spectrum "5 m 10 s" read as Hs = 5 m, Tz = 10 s (AQWA's
# PM card; docs/theory.md#irregular-seas), head seas. Paper (800-1000 s): hysteretic 5.635-6.579 MN,
# nonlinear 5.826-6.356 MN. Compare seed averages (docs/validation.md#coupled-cases-against-the-paper).
name: irregular
extends: hysy981_base.yaml
waves:
  kind: pm
  hs: 5.0                      # [m]
  tz: 10.0                     # [s]
  heading_deg: 0.0
  f_min: 0.02                  # [Hz]
  f_max: 0.5                   # [Hz]
  random_amplitudes: true
  seed: 1
