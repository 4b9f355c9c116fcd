# HYSY-981 semi-submersible hull: input of `tensim hydro cases/hull/hysy981.yaml`, which
# writes cases/hydro/hysy981.nc; cases/hysy981_base.yaml extends this file.
# Sources: paper Table 3 (Wang & Liu 2018) and published HYSY-981 data (docs/theory.md#mass-and-calibration); every
# other value is "assumed" or "calibrated to the paper", with the reasoning beside it.
name: hysy981_hull
description: >-
  HYSY-981 twin-pontoon, four-column semi-submersible at 19 m draft in 1500 m of water.
environment:
  water_depth: 1500            # [m] paper Table 3
  water_density: 1025          # [kg/m3] docs/theory.md#conventions
  gravity: 9.80665             # [m/s2] docs/theory.md#conventions
platform:
  hydro_database: ../hydro/hysy981.nc
  hull:
    draft: 19.0                # [m] paper Table 3
    pontoons:
      length: 114.07           # [m] published
      width: 20.12             # [m] published
      height: 8.54             # [m] published
      spacing: 58.56           # [m] centrelines, published (breadth 78.68 m = 58.56 + 20.12)
      end_radius: 0.0          # [m] assumed: square pontoon ends
    columns:
      shape: rectangular
      length: 15.0             # [m] calibrated to the paper: heave RAO 0.22 at 10 s and
      width: 15.0              #     0.64 at 15 s (targets 0.21 / 0.70, docs/theory.md#mass-and-calibration); 17 m
                               #     columns give 0.15 / 0.52, the MSS semisub's values
      corner_radius: 3.0       # [m] assumed
      spacing_x: 70.0          # [m] calibrated to the paper (with the column size above);
                               #     centres on the pontoon centrelines (y = +-29.28 m)
    mesh:
      panel_size: 3.0          # [m] Capytaine vs WAMIT agree within 2.4 % at this size
      lid: true                # irregular-frequency removal
    bem:
      period_min: 4.0          # [s]
      period_max: 40.0         # [s]
      n_frequencies: 40        # equal frequency steps of 0.0039 Hz: K(t) resolved to ~250 s
      headings_deg: [0, 45, 90, 135, 180, 225, 270, 315]
  mass:
    # Displacement 48,290.9 m3 (49,498 t) from the exact hull geometry above; mass =
    # displacement - (riser tensioner 6.17 MN + mooring 8 x 1.11 MN vertical) / g, so the
    # platform floats at 19 m draft with the coupled case's loads (docs/theory.md#mass-and-calibration).
    mass: 47963467.0           # [kg] calibrated (balance above)
    centre_of_gravity: [0.0, 0.0, 0.0]   # [m] assumed: CoG at the waterline; metacentric
                                         # heights GM_T = 2.79 m (roll), GM_L = 9.41 m (pitch)
                                         # from the database's hydrostatics (must be > 0:
                                         # checked by tensim validate, docs/reliability.md)
    radii_of_gyration: [32.0, 34.0, 36.0] # [m] about the CoG, assumed (MSS semisub: 33/34/37.5)
  drag:
    enabled: true
    column_cd: 1.0             # assumed (docs/theory.md#viscous-drag)
    pontoon_heave_cd: 2.0      # assumed, heave-plate-like (docs/theory.md#viscous-drag)
    strip_length: 2.0          # [m]
  radiation:
    method: state_space        # agrees with the convolution within 2 % (tests); faster
    memory: 60.0               # [s]
  # Riser tensioner 6.17 MN (docs/theory.md#operating-point) + mooring 8 x 1.11 MN (docs/validation.md#mooring) vertical,
  # applied as a constant force in platform-only runs; the coupled solver computes them.
  vertical_load: 15.05 MN
