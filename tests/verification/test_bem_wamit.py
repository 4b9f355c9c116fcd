"""Capytaine (tensim's mesh of the MSS semisub) against WAMIT's semisub.1 / .3 / .hst.

Geometry from data/mss-semisub/README.md: pontoons 115 m long with semicircular ends
(radius 9 m, read from semisub_low.gdf), y = 22..40 m, z = -21..-11 m; circular columns of
radius 8.8 m at x, y = +-31 m; infinite depth. 4 m panels (1360 hull panels + 240 lid
panels) keep the run near 10 s; at 3 m the largest difference drops from 3.8 % to 2.4 %, so
the 5 % criterion (docs/validation.md#platform-capytaine-and-wamit) is met with margin for mesh
convergence, not by luck.
"""

from __future__ import annotations

import numpy as np
import pytest
from mss_semisub import WAMIT_G, WAMIT_RHO

from tensim.physics.bem import BemSettings, run_bem

PERIODS = np.array([5.0, 6.0, 8.0, 10.0, 12.0, 15.0, 20.0, 30.0])  # WAMIT grid points
DOFS = {"surge": 0, "heave": 2, "pitch": 4}


@pytest.fixture(scope="session")
def capytaine_mss(mss_hull):
    settings = BemSettings(
        omega=2 * np.pi / PERIODS, heading=np.array([0.0]), panel_size=4.0, rho=WAMIT_RHO, g=WAMIT_G
    )
    return run_bem(mss_hull, settings)


def _on_grid(db, omega):
    idx = [int(np.argmin(np.abs(db.omega - w))) for w in omega]
    assert np.allclose(db.omega[idx], omega, rtol=1e-9)
    return idx


@pytest.mark.parametrize("quantity", ["added_mass", "radiation_damping"])
@pytest.mark.parametrize("dof", list(DOFS))
def test_radiation_coefficients(capytaine_mss, wamit_mss, quantity, dof):
    i = DOFS[dof]
    band = (PERIODS >= 5) & (PERIODS <= 25)
    cap = getattr(capytaine_mss, quantity)[:, i, i]
    idx = _on_grid(wamit_mss, capytaine_mss.omega)
    wam = getattr(wamit_mss, quantity)[idx, i, i]
    sel = (wamit_mss.periods >= 5) & (wamit_mss.periods <= 25)
    scale = np.max(np.abs(getattr(wamit_mss, quantity)[sel, i, i]))
    in_band = band[np.argsort(-PERIODS)]  # database frequencies ascend
    assert np.max(np.abs(cap - wam)[in_band]) <= 0.05 * scale


@pytest.mark.parametrize("dof", list(DOFS))
def test_excitation(capytaine_mss, wamit_mss, dof):
    i = DOFS[dof]
    cap = capytaine_mss.excitation[:, 0, i]
    idx = _on_grid(wamit_mss, capytaine_mss.omega)
    wam = wamit_mss.excitation[idx, 0, i]
    sel = (wamit_mss.periods >= 5) & (wamit_mss.periods <= 25)
    scale = np.max(np.abs(wamit_mss.excitation[sel, 0, i]))
    in_band = (capytaine_mss.periods >= 5) & (capytaine_mss.periods <= 25)
    assert np.max(np.abs(cap - wam)[in_band]) <= 0.05 * scale
    big = in_band & (np.abs(wam) > 0.2 * scale)
    phase = np.degrees(np.angle(cap[big] / wam[big]))
    assert np.max(np.abs(phase)) <= 10.0


def test_heave_hydrostatic_stiffness(capytaine_mss, wamit_mss):
    assert capytaine_mss.hydrostatic_stiffness[2, 2] == pytest.approx(
        wamit_mss.hydrostatic_stiffness[2, 2], rel=0.01
    )


def test_infinite_frequency_added_mass_heave(capytaine_mss, wamit_mss):
    """Not required by the issue; 2 % (4 m panels: 1.4 %) is the agreement seen here."""
    assert capytaine_mss.added_mass_infinite[2, 2] == pytest.approx(
        wamit_mss.added_mass_infinite[2, 2], rel=0.02
    )


@pytest.mark.parametrize("source", ["capytaine", "wamit"])
def test_long_wave_heave_force_in_phase_with_crest(capytaine_mss, wamit_mss, source):
    """At 30 s the heave force is the hydrostatic force of the crest: phase 0 (< 5 deg)."""
    db = capytaine_mss if source == "capytaine" else wamit_mss
    x = db.excitation_at(np.array([2 * np.pi / 30.0]), np.array([0.0]))[0]
    assert abs(np.degrees(np.angle(x[2]))) < 5.0
    # surge force leads the crest by 90 deg (fluid acceleration under a crest at x = 0)
    assert np.degrees(np.angle(x[0])) == pytest.approx(90.0, abs=5.0)
