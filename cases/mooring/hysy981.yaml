# HYSY-981 spread mooring (Wang & Liu 2018, Tables 5 and 6; docs/theory.md#mooring).
# Extended by cases/hysy981_base.yaml; `tensim mooring cases/mooring/hysy981.yaml` runs alone.
name: hysy981_mooring
description: >-
  HYSY-981 taut-leg mooring, 8 lines of 90 m wire + 1944.7 m polyester + 90 m wire in
  1500 m of water at 1.5 MN pretension (layout assumed, see the comments).
environment:
  water_depth: 1500            # [m] paper Table 3
  water_density: 1025          # [kg/m3] docs/theory.md#conventions
  gravity: 9.80665             # [m/s2] docs/theory.md#conventions
mooring:
  # Assumed (docs/theory.md#taut-leg-lines): 15 % of the polyester MBL; the anchor radius follows from the
  # span solved at this fairlead tension (1531.8 m span, anchor radius 1578.8 m).
  pretension: 1.5 MN
  # Assumed fairlead radius: the pontoon centrelines are 58.56 m apart (published), the
  # four columns (about 17 m square, assumed) taken on a square of the same spacing, so the
  # column centres lie 41.4 m from the platform centre; the fairleads sit on the columns'
  # outer faces, about half a column width further out along the lines.
  fairlead_radius: 47.0        # [m] assumed
  fairlead_z: -15.0            # [m] body frame, on the columns 15 m below the surface (assumed)
  anchor_depth: 1500           # [m] the seabed the anchors and line lengths are laid out for
  line_types:
    wire_polyester_wire:
      segments:                # from the anchor to the fairlead (paper Tables 5 and 6)
        - name: lower_wire
          length: 90 m
          diameter: 140 mm
          mass_per_length: 97 kg/m
          material_density: 7850   # [kg/m3] steel wire rope: w = 827.0 N/m
          axial_stiffness: 1.74e9  # EA [N]
          mbl: 1.69e7              # [N] paper's 1.693e10 N read as an exponent typo
        - name: polyester
          length: 1944.7 m
          diameter: 175 mm
          mass_per_length: 23 kg/m
          material_density: 1380   # [kg/m3] polyester: w = 58.0 N/m
          axial_stiffness: 3.0e8   # EA [N]
          mbl: 1.0e7               # [N] paper's 1.0e10 N read as an exponent typo
        - name: upper_wire
          length: 90 m
          diameter: 140 mm
          mass_per_length: 97 kg/m
          material_density: 7850
          axial_stiffness: 1.74e9
          mbl: 1.69e7
  # Assumed layout: lines spread at 45 deg (paper), starting at 22.5 deg (two per column).
  lines:
    - {line_type: wire_polyester_wire, azimuth_deg: 22.5}
    - {line_type: wire_polyester_wire, azimuth_deg: 67.5}
    - {line_type: wire_polyester_wire, azimuth_deg: 112.5}
    - {line_type: wire_polyester_wire, azimuth_deg: 157.5}
    - {line_type: wire_polyester_wire, azimuth_deg: 202.5}
    - {line_type: wire_polyester_wire, azimuth_deg: 247.5}
    - {line_type: wire_polyester_wire, azimuth_deg: 292.5}
    - {line_type: wire_polyester_wire, azimuth_deg: 337.5}
  # Fairlead-force tables: nominal span +- 60 m (platform offsets up to about 55 m) and
  # fairlead height +- 12 m (heave plus roll/pitch of about 8 deg at 47 m radius).
  table: {horizontal_margin: 60.0, vertical_margin: 12.0, span_points: 81, height_points: 13}
