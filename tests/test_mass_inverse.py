"""The equations of motion's constant inverses that binding stores in P (engine.bind
._invert_masses; the right-hand side multiplies by them instead of dividing, issue 14).

Expected values: the definition of an inverse, 1/M_u * M_u = 1 and A^-1 A = I for the 3-DOF
sway-yaw matrix A = [[A11, A12], [A21, A22]] (layout.py), to a few units of round-off; and
the same after the shallow-water corrections, which change A after the hull's packing."""

from __future__ import annotations

import numpy as np
import pytest

import shipsim
from shipsim.engine import layout as Lo
from shipsim.environment import Environment


def _check(P: np.ndarray) -> None:
    assert P[Lo.P_IMU] * P[Lo.P_MU] == pytest.approx(1.0, rel=1e-15)
    A = np.array([[P[Lo.P_A11], P[Lo.P_A12]], [P[Lo.P_A21], P[Lo.P_A22]]])
    inv = np.array([[P[Lo.P_IA11], P[Lo.P_IA12]], [P[Lo.P_IA21], P[Lo.P_IA22]]])
    # A's rows differ in unit (kg, kg m, kg m^2): compare the product with I entry by entry,
    # each against the size of the terms that form it
    prod = inv @ A
    scale = np.abs(inv) @ np.abs(A)
    assert np.all(np.abs(prod - np.eye(2)) <= 1e-13 * scale)


@pytest.mark.parametrize("name", ["kvlcc2", "kvlcc2-model", "kcs", "esso-osaka", "destroyer",
                                  "mariner", "research-vessel", "son-nomoto-container"])
def test_bound_inverses_invert_the_mass_terms(name: str) -> None:
    _check(shipsim.bind(shipsim.load_vessel(name)).P)


def test_the_inverses_follow_the_shallow_water_masses() -> None:
    """In shallow water (depth 1.5 draughts) the added masses grow; the stored inverses are
    those of the corrected terms, not of the deep-water ones."""
    vessel = shipsim.load_vessel("kvlcc2")
    deep = shipsim.bind(vessel).P
    shallow = shipsim.bind(vessel, Environment(depth=1.5 * vessel.particulars["d"])).P
    assert shallow[Lo.P_A11] > deep[Lo.P_A11]
    _check(shallow)
    assert shallow[Lo.P_IA22] != deep[Lo.P_IA22]


def test_a_singular_matrix_binds_to_inf_without_a_warning() -> None:
    """A singular sway-yaw matrix (A11 A22 = A12 A21) and M_u = 0 give inf/nan inverses and
    no RuntimeWarning (the run then ends as diverged, as the per-evaluation division did)."""
    import warnings

    from shipsim.engine.bind import _invert_masses

    P = np.zeros(Lo.N_P)
    P[Lo.P_A11], P[Lo.P_A12], P[Lo.P_A21], P[Lo.P_A22] = 2.0, 1.0, 4.0, 2.0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _invert_masses(P)
    assert not np.isfinite(P[Lo.P_IMU])
    assert not np.any(np.isfinite(P[[Lo.P_IA11, Lo.P_IA12, Lo.P_IA21, Lo.P_IA22]]))
