"""Output channels of an emergency disconnect (docs/theory.md#emergency-disconnect), merged
into :data:`tensim.channels.CHANNELS`: name -> (SI units, long name)."""

from __future__ import annotations

DISCONNECT_CHANNELS: dict[str, tuple[str, str]] = {
    "lmrp_clearance": ("m", "LMRP height above its latched position (after release)"),
    "lmrp_velocity": ("m/s", "LMRP vertical velocity, up positive (after release)"),
    "valve_area": ("m2", "anti-recoil valve area of each cylinder (after release)"),
    "valve_pressure_drop": ("Pa", "anti-recoil valve pressure drop, accumulator to rod side"),
    "mud_level": ("m", "elevation of the internal fluid's free level in the riser"),
    "ring_velocity": ("m/s", "tension-ring vertical velocity, up positive (after release)"),
}
