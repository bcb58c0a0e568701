"""Default RK4 steps of a chunk's cases, the Jacobians of a vessel's speeds in one compiled call.

``BoundModel.default_step`` bounds the step by the bound model's fastest mode
(``BoundModel.fastest_mode``: the largest eigenvalue of a forward-difference Jacobian at the
steady straight run at the case's speed), which costs a Python root and 15 Python calls of
the right-hand side per distinct speed: a quarter of the set-up and engine time of a study of
a thruster vessel (issue 14). For a vessel with fast states but no propulsion plant, the
steady points come from the chunk's self-propulsion roots (already computed, the same roots
as ``BoundModel.self_propulsion_rate``), the Jacobians from :func:`_jacobians` (the same
forward differences as ``BoundModel.jacobian``) and the eigenvalues from one stacked
``numpy.linalg.eigvals``.

Every chunk checks the first speed of each vessel against ``BoundModel.default_step`` itself
and uses the single-run method for all its cases when the two differ by a bit, so a change to
the default step elsewhere cannot make a study's step differ from its single runs; vessels
with a plant (their steady point needs the fuel root too), without fast states, or at speeds
below U_0 / 100 (where the steady point is taken at U_0) always use the single-run method.
"""

from __future__ import annotations

import numpy as np

from shipsim.engine import kernel as _kernel
from shipsim.engine import layout as Lo
from shipsim.engine.core import (
    FAST_MODE_MARGIN,
    JACOBIAN_REL_STEP,
    RK4_STABILITY_LIMIT,
    STEPS_PER_LU,
    BoundModel,
)
from shipsim.engine.state import I_N, I_N2, I_U, N_STATE, STATE_FIELDS
from shipsim.models._jit import jit

__all__ = ["default_steps"]


def default_steps(model: BoundModel, U: np.ndarray, rates: np.ndarray) -> np.ndarray:
    """``model.default_step(U[i])`` [s] for every speed U [m/s]; ``rates`` are the
    self-propulsion rates [1/s] at U (NaN where the propeller cannot hold U)."""
    U = np.asarray(U, dtype=np.float64)
    single = np.array([model.default_step(float(u)) for u in U[:1]])
    if (U.size < 2 or not model.has_fast_states or model.vessel.machinery is not None
            or model.vessel.propeller.model == "none"):
        return np.concatenate([single, [model.default_step(float(u)) for u in U[1:]]])
    out = _batch(model, U, np.asarray(rates, dtype=np.float64))
    if out[0] != single[0]:  # the default step changed under this module: as single runs
        return np.concatenate([single, [model.default_step(float(u)) for u in U[1:]]])
    return out


def _typical(model: BoundModel) -> np.ndarray:
    """Typical magnitude of each state (the perturbation floor of BoundModel.jacobian)."""
    U0, L = float(model.vessel.U_0), float(model.vessel.L_pp)
    n_max = float(model.P[Lo.P_NMAX]) or 1.0
    scale = {"u": U0, "v": U0, "r": U0 / L, "x": L, "y": L, "psi": 1.0, "delta": 1.0,
             "n": n_max, "W_f": float(model.P[Lo.P_WFMAX]) or 1.0, "n_2": n_max,
             "T_S1": 1e4, "T_S2": 1e4, "phi": 1.0, "p": U0 / L}
    return np.array([scale.get(name, 1.0) for name, _, _ in STATE_FIELDS])


def _batch(model: BoundModel, U: np.ndarray, rates: np.ndarray) -> np.ndarray:
    U_ref = np.maximum(U, float(model.vessel.U_0))
    h = model.vessel.L_pp / U_ref / STEPS_PER_LU
    rate = np.zeros(U.size)
    slow = U <= 0.01 * model.vessel.U_0
    held = np.isfinite(rates) & ~slow
    if np.any(held):
        S = np.zeros((int(held.sum()), N_STATE))
        S[:, I_U] = U[held]
        S[:, I_N] = rates[held]
        if model.P[Lo.P_NSHAFT] == 2.0:
            S[:, I_N2] = rates[held]
        J = np.empty((S.shape[0], N_STATE, N_STATE))
        _jacobians(S, model.P, _typical(model), JACOBIAN_REL_STEP, J)
        leave_out = model.exact_states()  # as BoundModel.fastest_mode
        keep = np.array([i for i in range(N_STATE) if i not in leave_out])
        ev = np.linalg.eigvals(J[:, keep[:, None], keep[None, :]])
        mag = np.where(np.isfinite(ev), np.abs(ev), 0.0)
        rate[held] = np.max(mag, axis=1)
    limited = rate > 0.0
    h[limited] = np.minimum(h[limited], FAST_MODE_MARGIN * RK4_STABILITY_LIMIT / rate[limited])
    for i in np.flatnonzero(slow):  # the steady point at U_0: as a single run
        h[i] = model.default_step(float(U[i]))
    return h


@jit
def _jacobians(S: np.ndarray, P: np.ndarray, typical: np.ndarray, rel: float,
               out: np.ndarray) -> None:
    """out[c] = d(derivative)/d(state) at S[c], forward differences with the steps of
    BoundModel.jacobian (rel times max(|s_j|, typical_j))."""
    for c in range(S.shape[0]):
        s = S[c].copy()
        f0 = _kernel.state_derivative(s, P)
        for j in range(N_STATE):
            e = rel * max(abs(s[j]), typical[j])
            p = s.copy()
            p[j] += e
            f = _kernel.state_derivative(p, P)
            for i in range(N_STATE):
                out[c, i, j] = (f[i] - f0[i]) / e
