"""The one table of output channels: name -> (SI units, long name, dimensions)
(docs/user-guide.md#outputs).

HDF5 datasets take their ``units`` and ``long_name`` attributes from here (DESIGN rule 6),
and their dimension names: a channel's first dimension is its time axis, the others name
what its columns are (``element``, ``node``, ``cylinder``). :data:`COORDINATES` describes
the coordinate variable of each dimension and the auxiliary coordinates beside it;
:meth:`tensim.result.Result.coordinates` finds their values (``Result.time``, or an array
of ``Result.static`` named by :data:`COORDINATE_SOURCES`, or derived). A new axis (for
example a per-step series on its own ``fatigue_time``) needs only a row here and its values
in ``Result.static`` under the dimension's name. Numbered families (``mooring_tension_1``
...) are matched by prefix.
"""

from __future__ import annotations

TIME = ("time",)

CHANNELS: dict[str, tuple[str, str, tuple[str, ...]]] = {
    "time": ("s", "simulated time", TIME),
    "stroke": (
        "m",
        "tensioner stroke from mid-stroke, positive platform up relative to riser",
        TIME,
    ),
    "stroke_rate": ("m/s", "tensioner stroke rate", TIME),
    "tension": ("N", "tensioner force, all cylinders", TIME),
    "riser_top_tension": ("N", "riser top tension, from the top element", TIME),
    "hydraulic_force": ("N", "tensioner hydraulic (gas) force, all cylinders", TIME),
    "friction_stribeck": ("N", "tensioner Stribeck friction, all cylinders", TIME),
    "friction_viscous": ("N", "tensioner viscous friction, all cylinders", TIME),
    "friction_pressure": ("N", "tensioner pressure-dependent friction, all cylinders", TIME),
    "end_stop_force": ("N", "tensioner end-stop force, all cylinders", TIME),
    "hp_pressure": ("Pa", "high-pressure gas pressure", TIME),
    "lp_pressure": ("Pa", "low-pressure gas pressure", TIME),
    "relative_displacement": ("m", "tensioner connection height above the riser top node", TIME),
    "wave_elevation": ("m", "wave elevation at the platform centre", TIME),
    "surge": ("m", "platform surge", TIME),
    "sway": ("m", "platform sway", TIME),
    "heave": ("m", "platform heave", TIME),
    "roll": ("rad", "platform roll", TIME),
    "pitch": ("rad", "platform pitch", TIME),
    "yaw": ("rad", "platform yaw", TIME),
    "riser_top_z": ("m", "riser top node elevation", TIME),
    "riser_bottom_tension": ("N", "riser effective tension at the wellhead", TIME),
    "flex_joint_angle_upper": ("rad", "upper flex-joint angle", TIME),
    "flex_joint_angle_lower": ("rad", "lower flex-joint angle", TIME),
    "cylinder_stroke": ("m", "stroke of each cylinder", ("time", "cylinder")),
    "riser_effective_tension": (
        "N",
        "riser effective tension of each element",
        ("time", "element"),
    ),
    "riser_bending_moment": ("N m", "riser bending moment at each node", ("time", "node")),
    # time-independent arrays (Result.static, HDF5 group static/)
    "riser_node_z": ("m", "riser node height z at rest (static equilibrium)", ("node",)),
    "riser_node_elevation": (
        "m",
        "riser node elevation: unstretched arc length above the wellhead",
        ("node",),
    ),
    # emergency disconnect, after release (docs/theory.md#emergency-disconnect)
    "lmrp_clearance": ("m", "LMRP height above its latched position (after release)", TIME),
    "lmrp_z": ("m", "LMRP (riser bottom node) height z, per release sub-step", TIME),
    "ring_z": ("m", "tension-ring (riser top node) height z, per release sub-step", TIME),
    "lmrp_velocity": ("m/s", "LMRP vertical velocity, up positive (after release)", TIME),
    "valve_area": ("m2", "anti-recoil valve area of each cylinder (after release)", TIME),
    "valve_pressure_drop": ("Pa", "anti-recoil valve pressure drop, accumulator to rod side", TIME),
    "mud_level": ("m", "elevation of the internal fluid's free level in the riser", TIME),
    "ring_velocity": ("m/s", "tension-ring vertical velocity, up positive (after release)", TIME),
    "release_energy": (
        "J",
        "mechanical energy of riser, LMRP, tensioner gas and mud column minus its value at release",
        TIME,
    ),
    "release_work": ("J", "work done on the released system since release (energy balance)", TIME),
    # per-step series and fatigue outputs (docs/fatigue.md#outputs)
    "probe_effective_tension": (
        "N",
        "effective tension at the fatigue locations",
        ("time", "location"),
    ),
    "probe_bending_moment": (
        "N m",
        "signed bending moment at the fatigue locations",
        ("time", "location"),
    ),
    "probe_elevation": (
        "m",
        "fatigue location elevation above the wellhead, unstretched",
        ("location",),
    ),
    "probe_z": (
        "m",
        "fatigue location static depth, negative below the mean water level",
        ("location",),
    ),
    "location": ("1", "fatigue location index, in the order of fatigue.locations", ("location",)),
    "theta": (
        "rad",
        "angle around the riser wall from the tension side of a positive moment",
        ("theta",),
    ),
    "tension_cycles": ("1", "rainflow cycles of the tensioner tension per range bin", ("bin",)),
    "tension_cycle_range": ("N", "tension cycle-range bin edges", ("bin_edge",)),
}

PREFIXED: dict[str, tuple[str, str, tuple[str, ...]]] = {
    "mooring_tension_": ("N", "fairlead tension of mooring line", TIME),
}
#: Families named by a fatigue location (``fatigue_stress_riser_top``).
NAMED: dict[str, tuple[str, str, tuple[str, ...]]] = {
    "fatigue_stress_": ("Pa", "fatigue fibre stress at location", ("time", "theta")),
    "fatigue_damage_": ("1/h", "fatigue damage per hour at each point of location", ("theta",)),
    "stress_cycles_": (
        "1",
        "rainflow stress cycles per range bin, worst point of location",
        ("bin",),
    ),
    "stress_cycle_range_": (
        "Pa",
        "stress cycle-range bin edges, worst point of location",
        ("bin_edge",),
    ),
}

#: Coordinate variables: name -> (units, long name, dimensions). A name equal to its only
#: dimension is that dimension's coordinate; the others are auxiliary coordinates.
COORDINATES: dict[str, tuple[str, str, tuple[str, ...]]] = {
    "time": CHANNELS["time"],
    "node": CHANNELS["riser_node_elevation"],
    "element": (
        "m",
        "riser element mid-point elevation: unstretched arc length above the wellhead",
        ("element",),
    ),
    "cylinder": ("1", "cylinder number, as on drawings (1-based)", ("cylinder",)),
    "node_z": CHANNELS["riser_node_z"],
    "element_z": ("m", "riser element mid-point height z at rest", ("element",)),
}

#: Auxiliary coordinates written beside each dimension's coordinate.
AUXILIARY: dict[str, tuple[str, ...]] = {"node": ("node_z",), "element": ("element_z",)}

#: ``Result.static`` array holding a coordinate's values (default: the coordinate's name).
COORDINATE_SOURCES: dict[str, str] = {"node": "riser_node_elevation", "node_z": "riser_node_z"}

#: Coordinates derived as mid-points of another one (elements between nodes).
MIDPOINTS: dict[str, str] = {"element": "node", "element_z": "node_z"}


def _entry(name: str) -> tuple[str, str, tuple[str, ...]]:
    if name in CHANNELS:
        return CHANNELS[name]
    if name in COORDINATES:
        return COORDINATES[name]
    for prefix, (units, long_name, dims) in PREFIXED.items():
        if name.startswith(prefix) and name[len(prefix) :].isdigit():
            return units, f"{long_name} {name[len(prefix) :]}", dims
    for prefix, (units, long_name, dims) in NAMED.items():
        if name.startswith(prefix) and name[len(prefix) :].isidentifier():
            return units, f"{long_name} {name[len(prefix) :]}", dims
    raise KeyError(f"channel {name!r} is not in tensim.channels.CHANNELS")


def describe(name: str) -> tuple[str, str]:
    """(units, long_name) of a channel; raises KeyError for a channel not in the table."""
    units, long_name, _ = _entry(name)
    return units, long_name


def dimensions(name: str) -> tuple[str, ...]:
    """Dimension names of a channel or coordinate (the first of a channel is ``time``)."""
    return _entry(name)[2]
