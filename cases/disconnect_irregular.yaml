# Emergency disconnect of the HYSY-981 riser in the irregular sea (P-M, Hs 5 m, Tz 10 s)
# (docs/theory.md#emergency-disconnect): the valve, set-down and LMRP of disconnect.yaml,
# released at a time; several instants per seed share one connected state:
#   tensim sweep cases/disconnect_irregular.yaml --param disconnect.time --values 440:700:20
#   (add --param waves.seed --values 1,2,3 for seeds). Assumed values are marked "assumed".
name: disconnect_irregular
extends: irregular.yaml
description: LMRP release in an irregular sea, anti-recoil valve closing, 1.5 sg mud column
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
  time: 600                           # [s] release instant (sweep it: several per seed)
  settle_time: 400                    # [s] connected state cached here, shared by the instants
  ramp: 0.05                          # [s] assumed
  # the set-down designed in disconnect.yaml (docs/theory.md#disconnect-design)
  set_down: {tension: 5.0 MN, duration: 30}
  lmrp:
    mass: 150 t                       # assumed
    volume: 19.1                      # [m3] assumed (steel)
    drag_coefficient: 1.2             # assumed
    drag_area: 16                     # [m2] assumed
  safe_clearance: 5.0                 # [m] assumed
  contact_stiffness: 1.0e8            # [N/m] assumed
solver:
  duration: 900                       # the latest swept instant (700 s) plus 200 s
output:
  transient: 300
  dt: 0.1
