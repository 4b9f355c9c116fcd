# Emergency disconnect of the HYSY-981 riser in the regular-waves-2 sea
# (docs/theory.md#emergency-disconnect). Assumed values are marked "assumed".
name: disconnect
extends: regular2.yaml
description: LMRP release at a heave phase, anti-recoil valve closing, 1.5 sg mud column
tensioner:
  operating_point: {mode: pressure}   # mid-stroke: up-travel left for the recoil
  platform_connection: [0.0, 0.0, 11.0]  # [m] assumed: 3 m higher than the paper cases, so the
                                        # ring stays below the connection at -stroke_limit
  anti_recoil:
    open_area: 0.05                   # [m2] assumed
    min_area: 0.004                   # [m2] assumed
    discharge_coefficient: 0.6        # assumed (sharp-edged orifice)
    lag: 0.1                          # [s] assumed
    closing_time: 0.5                 # [s] assumed
    trigger: command
    oil_density: 850                  # [kg/m3] paper
    cavitation_pressure: 2 kPa        # assumed
riser:
  internal_fluid_density: 1500        # 1.5 sg mud
mud:
  model: column
  plastic_viscosity: 0.03             # [Pa s] assumed
  exit_loss: 1.0
disconnect:
  phase_deg: 0                        # mean position moving up
  settle_time: 300                    # [s] steady in the regular sea (transient_drift ~ 4e-5)
  fit_periods: 4
  ramp: 0.05                          # [s] assumed
  # no set-down yet: the gas alone holds the released riser beyond -7.62 m, so this case
  # still creeps onto the end stop (stroke_margin fails by ~6 mm); 4.5 MN re-contacts. A
  # set-down between the two is the design still to be done.
  lmrp:
    mass: 150 t                       # assumed
    volume: 19.1                      # [m3] assumed (steel)
    drag_coefficient: 1.2             # assumed
    drag_area: 16                     # [m2] assumed
  safe_clearance: 5.0                 # [m] assumed
  contact_stiffness: 1.0e8            # [N/m] assumed
solver:
  duration: 345                       # release within one period after 300 s, then 30 s
output:
  transient: 200
  dt: 0.1
