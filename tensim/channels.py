"""The one table of output channels: name -> (SI units, long name) (docs/user-guide.md#outputs).

HDF5 datasets take their ``units`` and ``long_name`` attributes from here (DESIGN rule 6).
Numbered families (``mooring_tension_1`` ...) are matched by prefix.
"""

from __future__ import annotations

from tensim.channels_disconnect import DISCONNECT_CHANNELS

CHANNELS: dict[str, tuple[str, str]] = {
    "time": ("s", "simulated time"),
    "stroke": ("m", "tensioner stroke from mid-stroke, positive platform up relative to riser"),
    "stroke_rate": ("m/s", "tensioner stroke rate"),
    "tension": ("N", "tensioner force, all cylinders"),
    "riser_top_tension": ("N", "riser top tension, from the top element"),
    "hydraulic_force": ("N", "tensioner hydraulic (gas) force, all cylinders"),
    "friction_stribeck": ("N", "tensioner Stribeck friction, all cylinders"),
    "friction_viscous": ("N", "tensioner viscous friction, all cylinders"),
    "friction_pressure": ("N", "tensioner pressure-dependent friction, all cylinders"),
    "end_stop_force": ("N", "tensioner end-stop force, all cylinders"),
    "hp_pressure": ("Pa", "high-pressure gas pressure"),
    "lp_pressure": ("Pa", "low-pressure gas pressure"),
    "relative_displacement": ("m", "tensioner connection height above the riser top node"),
    "wave_elevation": ("m", "wave elevation at the platform centre"),
    "surge": ("m", "platform surge"),
    "sway": ("m", "platform sway"),
    "heave": ("m", "platform heave"),
    "roll": ("rad", "platform roll"),
    "pitch": ("rad", "platform pitch"),
    "yaw": ("rad", "platform yaw"),
    "riser_top_z": ("m", "riser top node elevation"),
    "riser_bottom_tension": ("N", "riser effective tension at the wellhead"),
    "flex_joint_angle_upper": ("rad", "upper flex-joint angle"),
    "flex_joint_angle_lower": ("rad", "lower flex-joint angle"),
    "cylinder_stroke": ("m", "stroke of each cylinder (time x cylinder)"),
    "riser_effective_tension": ("N", "riser effective tension (time x node)"),
    "riser_bending_moment": ("N m", "riser bending moment (time x node)"),
    "riser_node_z": ("m", "riser node elevation at rest"),
    "probe_elevation": ("m", "riser probe elevation above the wellhead, unstretched"),
    "probe_z": ("m", "riser probe elevation at rest"),
}

CHANNELS.update(DISCONNECT_CHANNELS)

PREFIXED: dict[str, tuple[str, str]] = {
    "mooring_tension_": ("N", "fairlead tension of mooring line"),
}


def describe(name: str) -> tuple[str, str]:
    """(units, long_name) of a channel; raises KeyError for a channel not in the table."""
    if name in CHANNELS:
        return CHANNELS[name]
    for prefix, (units, long_name) in PREFIXED.items():
        if name.startswith(prefix) and name[len(prefix) :].isdigit():
            return units, f"{long_name} {name[len(prefix) :]}"
    raise KeyError(f"channel {name!r} is not in tensim.channels.CHANNELS")
