"""Binding a vessel into the compiled model's parameter array (``engine.bind``).

Each component's fields are packed by its registry entry (:mod:`shipsim.components`); this
module adds what is not a component of the ship: the environment (current, wind, gusts; a
water depth applies the shallow-water corrections of :mod:`shipsim.components.depth` to the
packed coefficients) and the divergence limits. Everything here runs once per run, in Python.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from shipsim.components import binding, depth
from shipsim.components import windage as WI
from shipsim.engine import layout as Lo
from shipsim.environment import CALM, Environment
from shipsim.vessel.loader import Vessel

if TYPE_CHECKING:
    from shipsim.engine.core import BoundModel

#: A run is declared diverged beyond these multiples of the approach speed (speed) and of
#: U_0/L_pp (yaw rate); no displacement ship reaches them.
DIVERGENCE_SPEED_FACTOR: float = 5.0
DIVERGENCE_YAW_FACTOR: float = 10.0


class BindError(ValueError):
    """A vessel and an environment that cannot be bound together (e.g. wind on a vessel
    without windage)."""


def bind(vessel: Vessel, environment: Environment | None = None) -> BoundModel:
    """Pack ``vessel``'s components (and the current and wind of ``environment``, default
    calm) into the compiled model's parameter array."""
    part = vessel.particulars
    L, rho = part["L_pp"], part["rho"]
    P = np.zeros(Lo.N_P)
    P[Lo.P_L], P[Lo.P_D], P[Lo.P_RHO] = L, part["d"], rho
    P[Lo.P_M] = rho * part["displacement"]
    P[Lo.P_XG] = part["x_G"]
    P[Lo.P_WAKE_MODE], P[Lo.P_TDED_MODE] = Lo.WAKE_YY15, Lo.TDED_CONST
    P[Lo.P_RES_MODE] = Lo.RES_NONE
    binding.pack(vessel, P)
    P[Lo.P_NTHR] = len(vessel.thrusters)
    bad = binding.check_codes(P)
    if bad:  # a registry entry that does not set its family's code: a bug in shipsim
        raise AssertionError(f"{vessel.path}: unbound component codes: {'; '.join(bad)}")
    if environment is not None and environment.depth is not None:
        depth.apply(vessel, P, environment.depth)
    _pack_environment(vessel, environment or CALM, P)
    U0 = vessel.U_0
    P[Lo.P_ULIM] = DIVERGENCE_SPEED_FACTOR * U0
    P[Lo.P_RLIM] = DIVERGENCE_YAW_FACTOR * U0 / L
    _invert_masses(P)
    P.setflags(write=False)
    from shipsim.engine.core import BoundModel

    return BoundModel(vessel=vessel, P=P, environment=environment or CALM)


def _invert_masses(P: np.ndarray) -> None:
    """The constant inverses of the equations of motion (layout.py): 1/M_u and the inverse of
    the 3-DOF sway-yaw matrix [[A11, A12], [A21, A22]], formed once here, after every writer
    of those terms (the hull's packing, the roll coupling, the shallow-water corrections). The
    right-hand side multiplies by them instead of dividing: three divisions fewer on the
    longest chain of every evaluation (issue 14). A 4-DOF vessel eliminates its roll row per
    evaluation and solves with its own determinant. A singular matrix gives inf or nan here
    without a warning, as the division in the right-hand side did before: the run then ends
    as a diverged run with its one-line message."""
    with np.errstate(divide="ignore", invalid="ignore"):
        det = P[Lo.P_A11] * P[Lo.P_A22] - P[Lo.P_A12] * P[Lo.P_A21]
        P[Lo.P_IMU] = 1.0 / P[Lo.P_MU]
        P[Lo.P_IA11], P[Lo.P_IA12] = P[Lo.P_A22] / det, -P[Lo.P_A12] / det
        P[Lo.P_IA21], P[Lo.P_IA22] = -P[Lo.P_A21] / det, P[Lo.P_A11] / det


def _pack_environment(vessel: Vessel, env: Environment, P: np.ndarray) -> None:
    P[Lo.P_CUR_V], P[Lo.P_CUR_DIR] = env.current_speed, env.current_direction
    P[Lo.P_WIND_V], P[Lo.P_WIND_DIR] = env.wind_speed, env.wind_direction
    P[Lo.P_RHO_AIR] = env.air_density
    if env.gust_spectrum is not None and env.wind_speed > 0.0:
        a, f, phi = env.gust_components()
        P[Lo.P_GUST_N] = len(a)
        rows = np.stack([a, f, phi], axis=1).ravel()
        P[Lo.P_GUST:Lo.P_GUST + rows.size] = rows
    if P[Lo.P_WIND_ON] == WI.NONE and env.wind_speed > 0.0:
        raise BindError(f"{vessel.path}: wind given but the vessel has no [windage] section "
                        "(projected areas for the wind loads); run without wind")


def stack_parameters(vectors: Sequence[np.ndarray]) -> np.ndarray:
    """Parameter vectors P (one per bound model) stacked into rows, read-only as each
    BoundModel.P is: numba compiles a function once per argument type, and a writable array is
    another type than a read-only one, so a batch of writable rows would compile the whole
    engine a second time (as long again as the first run's compile)."""
    P = np.stack(list(vectors))
    P.setflags(write=False)
    return P
