"""The riser model of a case's riser section (docs/theory.md#lumped-mass-model): element
lengths, masses, stiffnesses, damping and wetted loads of :class:`tensim.physics.riser.RiserModel`
from a validated :class:`tensim.case.riser_schema.RiserSection`, vertical, unstretched and at
rest.
"""

from __future__ import annotations

import math

import numpy as np

from tensim.case.riser_schema import RiserSection
from tensim.physics.riser import (
    RiserModel,
    _lump,
    _lump_mean,
    axial_bar_mode,
    element_lengths,
    wetted,
)


def _module_cover(section: RiserSection, arc_mid: np.ndarray) -> np.ndarray:
    """1 where an element's midpoint lies in the buoyancy-module zone, else 0."""
    modules = section.buoyancy
    if modules is None:
        return np.zeros_like(arc_mid)
    from_top = section.length - arc_mid
    start = modules.distance_from_top
    return ((from_top >= start) & (from_top <= start + modules.covered_length)).astype(float)


def _mass_and_diameter(section: RiserSection, arc: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per element: mass per length [kg/m] (steel + contents + modules), Morison diameter [m]."""
    area_out = math.pi / 4.0 * section.outer_diameter**2
    area_in = math.pi / 4.0 * section.inner_diameter**2
    mass = section.density * (area_out - area_in) + section.internal_fluid_density * area_in
    n = arc.size - 1
    diameter = np.full(n, section.outer_diameter)
    mass_per_length = np.full(n, mass)
    modules = section.buoyancy
    if modules is not None:
        cover = _module_cover(section, 0.5 * (arc[1:] + arc[:-1]))
        module_area = math.pi / 4.0 * (modules.outer_diameter**2 - section.outer_diameter**2)
        mass_per_length += cover * modules.density * module_area
        diameter = np.where(cover > 0.0, modules.outer_diameter, section.outer_diameter)
    return mass_per_length, diameter


def build_riser(
    section: RiserSection,
    water_depth: float,
    water_density: float,
    gravity: float,
    top_stiffness: float = 0.0,
) -> RiserModel:
    """The riser model of a validated section, vertical and unstretched, at rest.

    water_depth [m], water_density [kg/m3], gravity [m/s2]. ``top_stiffness`` [N/m] (the
    tensioner's linear stiffness, e.g. ``n gas_stiffness(s0)``) only sets the mode at which
    the Rayleigh damping is ``damping_ratio``: the first mode of the axial bar
    (:func:`axial_bar_mode`), ``beta = 2 zeta / (w_1 e_1)`` with ``e_1`` the riser's share
    of that mode's strain energy (the tensioner spring is undamped). The wetted length is
    that of the rest position below the mean free surface (:func:`wetted` updates it for
    another shape).
    """
    lengths = element_lengths(section.length, section.n_elements, section.grading)
    arc = np.concatenate([[0.0], np.cumsum(lengths)])
    z = -water_depth + section.wellhead_height + arc
    mass_per_length, diameter = _mass_and_diameter(section, arc)
    area_out = math.pi / 4.0 * section.outer_diameter**2
    area_in = math.pi / 4.0 * section.inner_diameter**2
    ea = np.full(lengths.size, section.youngs_modulus * (area_out - area_in))
    ei = (
        section.youngs_modulus
        * math.pi
        / 64.0
        * (section.outer_diameter**4 - section.inner_diameter**4)
    )
    bend = np.empty(lengths.size + 1)
    bend[1:-1] = ei / (0.5 * (lengths[1:] + lengths[:-1]))
    bend[0], bend[-1] = section.flex_joint_stiffness_lower, section.flex_joint_stiffness_upper
    node_mass = _lump(mass_per_length * lengths)
    node_mass[-1] += section.top_mass
    omega_1, share = axial_bar_mode(
        float(ea[0]),
        float(mass_per_length.mean()),
        section.length,
        section.top_mass,
        top_stiffness,
    )
    beta = 2.0 * section.damping_ratio / (omega_1 * share)
    model = RiserModel(
        node_x=np.zeros(arc.size),
        node_z=z,
        arc_length=arc,
        rest_length=lengths,
        axial_stiffness=ea,
        bending_stiffness=ei,
        bend_stiffness=bend,
        axial_damping=beta * ea / lengths,
        bend_damping=beta * bend,
        mass_per_length=mass_per_length,
        node_mass=node_mass,
        added_mass=np.zeros(arc.size),
        mass_coupling=np.zeros(lengths.size),
        hydro_diameter=_lump_mean(diameter, lengths),
        hydro_length=np.zeros(arc.size),
        node_weight=np.zeros(arc.size),
        drag_coefficient=section.drag_coefficient,
        added_mass_coefficient=section.added_mass_coefficient,
        axial_drag_coefficient=section.axial_drag_coefficient,
        flex_lower=section.flex_joint_stiffness_lower,
        flex_upper=section.flex_joint_stiffness_upper,
        rayleigh_beta=beta,
        top_mass=section.top_mass,
        inner_diameter=section.inner_diameter,
        outer_diameter=section.outer_diameter,
        water_density=water_density,
        internal_fluid_density=section.internal_fluid_density,
        gravity=gravity,
    )
    return wetted(model, z, diameter, 0.0)
