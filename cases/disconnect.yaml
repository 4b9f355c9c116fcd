# Emergency disconnect of the HYSY-981 riser in the regular-waves-2 sea
# (docs/theory.md#emergency-disconnect). Assumed values are marked "assumed".
name: disconnect
extends: regular2.yaml
description: LMRP release at a heave phase, anti-recoil valve closing, 1.5 sg mud column
tensioner:
  operating_point: {mode: pressure}   # mid-stroke: up-travel left for the recoil
  platform_connection: [0.0, 0.0, 11.0]  # [m] assumed: 3 m higher than the paper cases, so the
                                        # ring stays below the connection at -stroke_limit
  anti_recoil:                        # designed here (docs/theory.md#disconnect-design)
    open_area: 0.05                   # [m2] assumed: open, about 4 kN per cylinder at 1 m/s
    min_area: 0.0015                  # [m2] designed: locks the hung-off riser to the deck
    discharge_coefficient: 0.6        # assumed (sharp-edged orifice)
    lag: 2.0                          # [s] designed: the LMRP clears 5 m before closing
    closing_time: 2.0                 # [s] designed: no compression while the ring is braked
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
  # designed: released, the riser and LMRP weigh 3.37 MN in water; without a set-down the
  # gas still pulls 4.1 MN at -7.62 m and the riser creeps onto the end stop; at 4.7 MN
  # the draining mud's wall friction pulls it back onto the BOP. 5.0 MN passes at every
  # phase (docs/theory.md#disconnect-design).
  set_down: {tension: 5.0 MN, duration: 30}
  lmrp:
    mass: 150 t                       # assumed
    volume: 19.1                      # [m3] assumed (steel)
    drag_coefficient: 1.2             # assumed
    drag_area: 16                     # [m2] assumed
  safe_clearance: 5.0                 # [m] assumed
  contact_stiffness: 1.0e8            # [N/m] assumed
solver:
  duration: 600                       # release within one period after 300 s, then the
                                      # mud column settles (about 60 s) and the riser hangs off
output:
  transient: 200
  dt: 0.1
