# Paper Sec. 3.2: one cylinder of Table 1 driven by a prescribed stroke
# s = 5 sin(2 pi t / 10) m from mid-stroke. Reproduces Figs 3-7 (docs/theory.md#prescribed-stroke-check-values:
# nonlinear 1.908945-2.682622 MN, hysteretic 1.795447-2.788087 MN, 4.4765 MJ per cycle).
name: tensioner_cyclic
description: Single cylinder, prescribed stroke 5 m at 10 s (Wang & Liu 2018, Sec. 3.2)
tensioner:
  model: hysteretic              # --set tensioner.model=nonlinear for the gas-only curve
  n_cylinders: 1
  operating_point: {mode: initial_stroke, initial_stroke: 0.0}   # mid-stroke
  cylinder: {piston_diameter: 560 mm, rod_diameter: 230 mm, stroke_limit: 7.62 m}  # Table 1
  hp_gas: {volume: 9380 L, pressure: 11.2 MPa}   # Table 1
  lp_gas: {volume: 2250 L, pressure: 0.1 MPa}    # Table 1
  gas_exponent: 1.4                              # adiabatic nitrogen, Table 1
  friction:                                      # paper Sec. 3.1
    stribeck: true
    viscous: true
    pressure: true
    stribeck_velocity: 0.05      # [m/s]
    pressure_drop: 2 bar
    coulomb_ratio: 0.5
    viscous_coefficient: 65818   # [N s/m]
    viscous_exponent: 1.0
stroke:
  amplitude: 5.0                 # [m] from mid-stroke
  period: 10.0                   # [s]
solver:
  dt: 1.0e-4                     # [s] every step enters the statistics
  duration: 40.0                 # [s] four cycles
output:
  dt: 0.01                       # [s] stored samples
  transient: 10.0                # [s] statistics over the last three cycles
