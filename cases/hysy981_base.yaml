# HYSY-981 coupled system shared by the paper's coupled cases (Wang & Liu 2018, Sec. 4):
# platform (cases/hull/hysy981.yaml), mooring (cases/mooring/hysy981.yaml), the riser of
# Table 4 and three Table 1 cylinders. regular1/regular2/irregular extend this file.
name: hysy981_base
extends: [hull/hysy981.yaml, mooring/hysy981.yaml]
description: HYSY-981, 1500 m riser, hydro-pneumatic tensioner, 8-line taut mooring
platform:
  vertical_load: 0.0           # platform-only stand-in: the coupled solver applies the loads
tensioner:
  model: hysteretic            # the paper's model
  n_cylinders: 3               # calibrated to the paper: the only count reaching 6.17 MN
                               # inside the stroke (docs/theory.md#operating-point)
  n_failed: 0
  cylinder_radius: 0.0         # all cylinders on the moonpool axis
  platform_connection: [0.0, 0.0, 8.0]  # [m] body frame; z calibrated so the relative
                                        # displacement is about 6.3 m at rest (paper figures)
  nominal_tension: 6.17 MN     # calibrated to the paper (mean tension of Figs 9-16)
  operating_point: {mode: stroke}       # Table 1 pressures, static stroke solved (-2.981 m)
  cylinder: {piston_diameter: 560 mm, rod_diameter: 230 mm, stroke_limit: 7.62 m}  # Table 1
  end_stop: {stiffness: 5.0e7, damping: 1.0e6, travel: 0.5}  # assumed (docs/theory.md#end-stops)
  hp_gas: {volume: 9380 L, pressure: 11.2 MPa}   # Table 1
  lp_gas: {volume: 2250 L, pressure: 0.1 MPa}    # Table 1
  gas_exponent: 1.4                              # Table 1
  friction:                                      # paper Sec. 3.1
    stribeck: true
    viscous: true
    pressure: true
    stribeck_velocity: 0.05
    pressure_drop: 2 bar
    coulomb_ratio: 0.5
    viscous_coefficient: 65818
    viscous_exponent: 1.0
riser:
  length: 1500                 # [m] Table 4 (wellhead to tension ring, unstretched)
  outer_diameter: 0.5334       # [m] Table 4
  inner_diameter: 0.508        # [m] Table 4
  density: 7850                # [kg/m3] Table 4
  youngs_modulus: 2.07e11      # [Pa] assumed (docs/theory.md#lumped-mass-model)
  internal_fluid_density: 1025 # [kg/m3] seawater (docs/theory.md#lumped-mass-model)
  n_elements: 100
  grading: graded              # 1.3 m elements in the top 15 m (the bending moment peaks
                               # 8 m below the pinned flex joint, inside sqrt(EI/T) ~ 5 m),
                               # 5 m at the wellhead, 21 m between (resolves the lateral
                               # string waves): converged to 0.5 % on doubling
                               # (docs/validation.md#stick-slip-and-convergence)
  top_mass: 30 t               # tension ring, assumed
  damping_ratio: 0.01          # 1 % at the first axial mode (docs/theory.md#damping)
  drag_coefficient: 1.2        # docs/theory.md#hydrodynamic-loads
  added_mass_coefficient: 1.0  # docs/theory.md#hydrodynamic-loads
solver:
  integrator: imex             # riser axial part implicit (trapezoidal), docs/theory.md
  dt: auto                     # [s] the integrator's own rule: 25 ms for imex (the reference
                               # symplectic_euler takes 0.143 ms: its explicit bending dashpots
                               # on the 1.3 m top elements)
  duration: 1000.0             # [s] the paper's runs
output:
  dt: 0.1                      # [s] stored samples; statistics use every step
  transient: 800.0             # [s] statistics over 800-1000 s: the paper's plot window
fatigue:                       # riser fatigue (docs/fatigue.md); computed from the solver's
                               # per-step series
  sn_curve: D                  # DNV-RP-C203 curve D: girth welds (assumed detail class)
  environment: seawater_cp     # seawater with cathodic protection
  scf: 1.0                     # assumed (no weld misalignment given)
  locations:
    - {name: riser_top, elevation: 1490}   # [m] 10 m below the tension ring
    - {name: wellhead, elevation: 0}       # at the lower flex joint
