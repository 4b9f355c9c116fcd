# Free heave decay of the HYSY-981 platform alone (no riser, no mooring): released 1 m above
# its equilibrium at 19 m draft in calm water. The riser and mooring vertical loads are kept
# as the constant `platform.vertical_load` of cases/hull/hysy981.yaml.
name: platform_decay
extends: hull/hysy981.yaml
waves: {kind: none}
platform:
  initial_offset: [0, 0, 1.0, 0, 0, 0]   # [m, rad]
solver: {dt: 0.05, duration: 300}
output: {dt: 0.1}
