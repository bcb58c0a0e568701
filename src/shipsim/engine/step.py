"""One RK4 step of the bound right-hand side: the classical stages with the actuator ramps
exact (the protocol loop splits steps where a ramp ends), the first-order actuators (lag
steering gear, thruster thrust) set to their closed form at the stage times
(:mod:`shipsim.models.actuator`), and a plant's shaft rate advanced by an integrating factor.
Called by the protocol loop (:mod:`shipsim.engine.kernel`). Pure computation.
"""

from __future__ import annotations

import math

import numpy as np

from shipsim.components import machinery as MA
from shipsim.components import rudder as RU
from shipsim.engine import layout as Lo
from shipsim.engine.rhs import derivatives, derivatives_called
from shipsim.engine.state import I_DELTA, I_N, I_TS1, N_STATE
from shipsim.models._jit import jit, jit_inline
from shipsim.models.actuator import clamped_lag_value

#: RK4 stage weights: the stage states s + a_j h k_{j-1} (a = 0, 1/2, 1/2, 1) at t + a_j h.
_RK4_A = (0.0, 0.5, 0.5, 1.0)


@jit
def rk4(s: np.ndarray, t: float, h: float, P: np.ndarray, ctrl: np.ndarray, out: np.ndarray,
        work: np.ndarray, aux: np.ndarray) -> None:
    """One classical Runge-Kutta step of size h [s] from ``s`` into ``out``.

    ``work`` is a (5, N_STATE) scratch array; ``ctrl`` the control vector (layout C_*). The
    actuator ramp rates are constant within the step (the caller splits steps where a ramp
    ends), so the ramps are integrated exactly and the inputs at the stage times are exact:
    the scheme keeps fourth order. The first-order actuators (a lag steering gear, the
    thrusters' thrust) follow an order held over the step and do not depend on the ship, so
    they are set to their closed-form values at the stage times (:func:`_exact_actuators`);
    a plant's shaft rate is integrated by an integrating factor (:func:`_rk4_shaft`). The
    four stages share one call site of the right-hand side, which is inlined there (one copy
    of it in the step).
    """
    tmp = work[4]
    if P[Lo.P_SHAFT] == MA.PLANT:
        _rk4_shaft(s, t, h, P, ctrl, out, work, aux)
        return
    for j in range(4):
        ah = _stage_state(s, h, work, j, tmp)
        if j > 0:
            _exact_actuators(s, ah, P, ctrl, tmp)
        ctrl[Lo.C_TIME] = t + ah if j > 0 else t
        derivatives(tmp, P, ctrl, work[j], aux)
    _rk4_sum(s, h, work, out)
    _exact_actuators(s, h, P, ctrl, out)


@jit_inline
def _stage_state(s: np.ndarray, h: float, work: np.ndarray, j: int, tmp: np.ndarray
                 ) -> float:
    """RK4 stage j's state s + a_j h k_{j-1} into ``tmp`` (s itself for j = 0, with the
    stage derivatives k in ``work``); returns a_j h."""
    a = _RK4_A[j]
    if j == 0:
        for i in range(N_STATE):
            tmp[i] = s[i]
    else:
        for i in range(N_STATE):
            tmp[i] = s[i] + a * h * work[j - 1, i]
    return a * h


@jit_inline
def _rk4_sum(s: np.ndarray, h: float, work: np.ndarray, out: np.ndarray) -> None:
    """out = s + h/6 (k_1 + 2 k_2 + 2 k_3 + k_4), the stage derivatives in ``work``."""
    for i in range(N_STATE):
        out[i] = s[i] + h / 6.0 * (work[0, i] + 2.0 * work[1, i] + 2.0 * work[2, i]
                                   + work[3, i])


@jit_inline
def _split(t_switch: float, h0: float) -> float:
    """A step boundary at an actuator's switch time t_switch [s] (models.actuator eq. 2), or
    none (inf) if it is within SPLIT_FLOOR h0 of the step's start: the closed form is exact
    across a switch anyway; the split keeps the ship's states smooth within a step, and a
    switch met again by round-off after a split must not make a step of zero length."""
    return t_switch if t_switch > SPLIT_FLOOR * h0 else math.inf


#: Fraction of the step [-] below which an actuator's switch time does not split a step
#: (:func:`_split`; shipsim's choice: far above round-off, far below any physical interval).
SPLIT_FLOOR: float = 1e-6


@jit_inline
def _actuator_gain(P: np.ndarray, i: int) -> tuple[float, float]:
    """(gain [1/s], rate limit [unit/s]) of first-order actuator i in eq. (1) of
    :mod:`shipsim.models.actuator`: -1 the lag steering gear (g = K, R = K E), 0.. the side
    thrusters (g = 1/T_S, or inf for a pure rate limit T_S = 0)."""
    if i < 0:
        return P[Lo.P_GEAR_K], P[Lo.P_GEAR_K] * P[Lo.P_GEAR_E]
    b = Lo.P_THR + i * Lo.THR_SIZE
    lag = P[b + Lo.TH_LAG]
    return (1.0 / lag if lag > 0.0 else math.inf), P[b + Lo.TH_RATE]


@jit_inline
def _exact_actuators(s: np.ndarray, tau: float, P: np.ndarray, ctrl: np.ndarray,
                     x: np.ndarray) -> None:
    """Set the lag steering gear's angle and the thrusters' thrust in ``x`` to their exact
    values tau [s] after the state ``s`` under the orders of ``ctrl`` (models.actuator eqs.
    2-3); nothing for a vessel with neither."""
    if P[Lo.P_GEAR] == RU.GEAR_LAG:
        g, R = _actuator_gain(P, -1)
        x[I_DELTA] = clamped_lag_value(s[I_DELTA], ctrl[Lo.C_DORD], g, R, tau)
    for i in range(int(P[Lo.P_NTHR])):
        g, R = _actuator_gain(P, i)
        x[I_TS1 + i] = clamped_lag_value(s[I_TS1 + i], ctrl[Lo.C_THR1 + i], g, R, tau)


#: Relative forward-difference step [-] of the shaft's own slope d(dn/dt)/dn in
#: :func:`_rk4_shaft` (of max(|n|, SHAFT_DIFF_FLOOR n_full)): sqrt(eps_mach) ~ 1.5e-8 is the
#: optimum of a one-sided difference; 1e-7 keeps it above round-off (as JACOBIAN_REL_STEP).
SHAFT_DIFF_STEP: float = 1e-7
#: Floor [-] of the difference scale as a fraction of the full shaft rate n_full = speed_norm /
#: gear_ratio, so that a shaft at rest is differenced at a finite step (shipsim's choice).
SHAFT_DIFF_FLOOR: float = 0.1


@jit
def _rk4_shaft(s: np.ndarray, t: float, h: float, P: np.ndarray, ctrl: np.ndarray,
               out: np.ndarray, work: np.ndarray, aux: np.ndarray) -> None:
    """The RK4 step of :func:`rk4` for a plant-driven shaft, with the shaft rate n integrated
    by Lawson's integrating-factor form of RK4 about the step's start ([Lawson1967];
    [HochbruckOstermann2010], Lawson methods): with
    lam = d(dn/dt)/dn at the start (one extra right-hand side, n perturbed) and z = n - n_0,
    z' = lam z + g, g = dn/dt - lam z, the factor exp(lam t) is taken exactly and RK4 applied
    to g. Every other state is the classical RK4 of :func:`rk4`. The scheme keeps fourth order
    for any lam, is exact at a steady shaft (g = 0) and is stable for any h lam <= 0, so the
    shaft's mode does not bound the step (BoundModel.fastest_mode leaves it out). lam > 0 (an
    unstable shaft balance) is taken as 0: classical RK4."""
    tmp = work[4]
    n0 = s[I_N]
    lam = 0.0
    e_half = 1.0
    e = 0.0
    # Five right-hand sides through one call site, of the right-hand side compiled once
    # (rhs.derivatives_called, not inlined: against a plant's right-hand side the call costs
    # little, and an inlined copy would add a minute to the first run's compile):
    # k = 0 stage 1; k = 1 stage 1 with n perturbed, for the shaft's own slope (into work[1],
    # which stage 2 overwrites); k = 2, 3, 4 stages 2, 3, 4.
    for k in range(5):
        j = k - 1 if k > 1 else 0  # the RK4 stage
        if k == 1:
            e = SHAFT_DIFF_STEP * max(abs(n0), SHAFT_DIFF_FLOOR * P[Lo.P_GT_NN] / P[Lo.P_KG])
            tmp[I_N] = n0 + e
        else:
            ah = _stage_state(s, h, work, j, tmp)
            if j > 0:  # stage j's shaft: n_0 + a h exp(lam (a_j - a_{j-1}) h) g_{j-1}
                tmp[I_N] = n0 + ah * (1.0 if j == 2 else e_half) * work[j - 1, I_N]
                _exact_actuators(s, ah, P, ctrl, tmp)
            ctrl[Lo.C_TIME] = t + ah if j > 0 else t
        derivatives_called(tmp, P, ctrl, work[1 if k == 1 else j], aux)
        if k == 1:
            lam = (work[1, I_N] - work[0, I_N]) / e
            if not lam < 0.0:  # also NaN
                lam = 0.0
            e_half = math.exp(0.5 * lam * h)
        elif j > 0:
            work[j, I_N] -= lam * (tmp[I_N] - n0)
    _rk4_sum(s, h, work, out)
    out[I_N] = n0 + h / 6.0 * (e_half * e_half * work[0, I_N]
                               + 2.0 * e_half * (work[1, I_N] + work[2, I_N]) + work[3, I_N])
    _exact_actuators(s, h, P, ctrl, out)
