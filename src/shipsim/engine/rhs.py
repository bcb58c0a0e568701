"""The compiled right-hand side: the vessel's components, each evaluated by its family's
compiled dispatcher in :mod:`shipsim.components` (which branches on the model codes of the
packed parameter array), combined with current and wind in the equations of motion. Pure
computation; no Python objects are created. :mod:`shipsim.engine.kernel` integrates it.
"""

from __future__ import annotations

import math

import numpy as np

from shipsim.components import hull as HU
from shipsim.components import machinery as MA
from shipsim.components import propeller as PR
from shipsim.components import roll as RO
from shipsim.components import rudder as RU
from shipsim.components import thrusters as TH
from shipsim.components import windage as WI
from shipsim.engine import layout as Lo
from shipsim.engine.state import (
    AUX_INDEX,
    I_AZ1,
    I_DELTA,
    I_N,
    I_N2,
    I_P,
    I_PHI,
    I_PSI,
    I_R,
    I_TS1,
    I_U,
    I_V,
    I_WF,
    I_X,
    I_Y,
)
from shipsim.models._jit import jit, jit_inline
from shipsim.models.wind import relative_wind

#: Output slots, by name (the registry declares the outputs; state.AUX_INDEX orders them).
_A_X_H = AUX_INDEX["X_H"]
_A_Y_H = AUX_INDEX["Y_H"]
_A_N_H = AUX_INDEX["N_H"]
_A_X_P = AUX_INDEX["X_P"]
_A_X_R = AUX_INDEX["X_R"]
_A_Y_R = AUX_INDEX["Y_R"]
_A_N_R = AUX_INDEX["N_R"]
_A_T = AUX_INDEX["T"]
_A_K_T = AUX_INDEX["K_T"]
_A_J_P = AUX_INDEX["J_P"]
_A_w_P = AUX_INDEX["w_P"]
_A_u_R = AUX_INDEX["u_R"]
_A_v_R = AUX_INDEX["v_R"]
_A_alpha_R = AUX_INDEX["alpha_R"]
_A_F_N = AUX_INDEX["F_N"]
_A_Q = AUX_INDEX["Q"]
_A_Q_E = AUX_INDEX["Q_E"]
_A_R_T = AUX_INDEX["R_T"]
_A_a_P = AUX_INDEX["a_P"]
_A_t_P = AUX_INDEX["t_P"]
_A_X_W = AUX_INDEX["X_W"]
_A_Y_W = AUX_INDEX["Y_W"]
_A_N_W = AUX_INDEX["N_W"]
_A_T_2 = AUX_INDEX["T_2"]
_A_X_S = AUX_INDEX["X_S"]
_A_Y_S = AUX_INDEX["Y_S"]
_A_N_S = AUX_INDEX["N_S"]
_A_Y_P = AUX_INDEX["Y_P"]
_A_N_P = AUX_INDEX["N_P"]
_A_K_H = AUX_INDEX["K_H"]
_A_K_R = AUX_INDEX["K_R"]
_A_K_E = AUX_INDEX["K_E"]
_A_K_GM = AUX_INDEX["K_GM"]


@jit
def _environment(u: float, v: float, psi: float, t: float, P: np.ndarray
                 ) -> tuple[float, float, float, float, float]:
    """Current in body axes (uc, vc) [m/s] and the wind loads (X_W, Y_W, N_W) at time t [s]
    (the wind speed with its gust components, if any)."""
    uc = 0.0
    vc = 0.0
    if P[Lo.P_CUR_V] != 0.0:
        uc = P[Lo.P_CUR_V] * math.cos(P[Lo.P_CUR_DIR] - psi)
        vc = P[Lo.P_CUR_V] * math.sin(P[Lo.P_CUR_DIR] - psi)
    if P[Lo.P_WIND_ON] == WI.NONE or P[Lo.P_WIND_V] <= 0.0:
        return uc, vc, 0.0, 0.0, 0.0
    U_w = P[Lo.P_WIND_V]
    for k in range(int(P[Lo.P_GUST_N])):
        b = Lo.P_GUST + 3 * k
        U_w += P[b] * math.cos(2.0 * math.pi * P[b + 1] * t + P[b + 2])
    V_R, gam = relative_wind(max(U_w, 0.0), P[Lo.P_WIND_DIR], psi, u + uc, v + vc)
    X_W, Y_W, N_W = WI.wind_loads(V_R, gam, P)
    return uc, vc, X_W, Y_W, N_W


@jit_inline
def is_plain(P: np.ndarray) -> bool:
    """The vessel is "plain": MMG hull (no design-speed reading), MMG K_T(J) propeller with
    the YY15 wake and a constant thrust deduction, one MMG rudder with the MMG inflow and the
    linear normal force behind a single rate-ordered shaft, a rate-limited steering gear, and
    no reversing or zero-drift side force, thrusters, roll, current or wind. For such a
    vessel every model-code test of :func:`derivatives` has a known outcome, and
    :func:`derivatives_plain` (the same code with those tests left out at compile time)
    gives bit-identical derivatives; engine.core.integrate chooses it once per run."""
    return (P[Lo.P_HULL_MODEL] == HU.MMG and not P[Lo.P_HULL_UREF] > 0.0
            and P[Lo.P_PROP_MODEL] == PR.MMG and P[Lo.P_PROP_INFLOW] != PR.INFLOW_KOBAYASHI
            and P[Lo.P_WAKE_MODE] == Lo.WAKE_YY15 and P[Lo.P_TDED_MODE] != Lo.TDED_TABLE
            and P[Lo.P_REV_ON] == 0.0 and P[Lo.P_PROP_SIDE] != PR.SIDE_ABKOWITZ
            and P[Lo.P_NSHAFT] == 1.0 and P[Lo.P_SHAFT] != MA.PLANT
            and P[Lo.P_RUD_MODEL] == RU.MMG and P[Lo.P_NRUD] == 1.0
            and P[Lo.P_RUD_INFLOW] == RU.INFLOW_MMG and P[Lo.P_RUD_LIFT] != RU.LIFT_STALL
            and P[Lo.P_GEAR] != RU.GEAR_LAG and not P[Lo.P_NTHR] > 0.0
            and P[Lo.P_ROLL_MODEL] == RO.NONE and P[Lo.P_CUR_V] == 0.0
            and (P[Lo.P_WIND_ON] == WI.NONE or not P[Lo.P_WIND_V] > 0.0))


@jit_inline
def derivatives(s: np.ndarray, P: np.ndarray, ctrl: np.ndarray, ds: np.ndarray,
                aux: np.ndarray) -> None:
    """d(state)/dt into ``ds`` and the component forces into ``aux`` (layout of state.py):
    :func:`_derivatives` for any vessel."""
    _derivatives(s, P, ctrl, ds, aux, False)


@jit
def derivatives_called(s: np.ndarray, P: np.ndarray, ctrl: np.ndarray, ds: np.ndarray,
                       aux: np.ndarray) -> None:
    """:func:`derivatives` compiled once as a function of its own, for the call sites outside
    the RK4 step (the component forces along a run, the state derivative for root finding and
    linearisation, the self-propulsion surge): there a call costs nothing against the work,
    while every inlined copy of the right-hand side adds tens of seconds to the first run's
    compile (issue 14, item 7)."""
    _derivatives(s, P, ctrl, ds, aux, False)


@jit_inline
def derivatives_plain(s: np.ndarray, P: np.ndarray, ctrl: np.ndarray, ds: np.ndarray
                      ) -> None:
    """d(state)/dt into ``ds`` of a plain vessel (:func:`is_plain`; the forces are not
    written): :func:`_derivatives` with ``plain`` a compile-time constant, so that the
    compiler leaves out every branch the plain configuration does not take."""
    _derivatives(s, P, ctrl, ds, ds[:0], True)


@jit_inline
def _derivatives(s: np.ndarray, P: np.ndarray, ctrl: np.ndarray, ds: np.ndarray,
                 aux: np.ndarray, plain: bool) -> None:
    """d(state)/dt into ``ds`` and the component forces into ``aux`` (layout of state.py).

    ``ctrl`` (layout C_*) holds what is fixed over a step: the rudder ramp rate and order, the
    ramp rates of the engine-order state and of a second shaft, the thruster orders [N].
    An empty ``aux`` (the integration loop, which does not read the forces) is not written.
    ``plain`` True (only for a vessel :func:`is_plain` accepts): the model-code tests are
    taken as that configuration answers them, the same operations in the same order.
    The components are chosen by the model codes in ``P`` (layout.py); the equations of
    motion are the general form of layout.py (MMG: YY15 eq. 4; Taylor: Abkowitz with the
    rigid-body terms lumped into the coefficients). u, v are velocities through the water;
    the current carries the ship over the ground.
    """
    u = s[I_U]
    v = s[I_V]
    r = s[I_R]
    psi = s[I_PSI]
    delta = s[I_DELTA]
    n = s[I_N]
    L = P[Lo.P_L]
    U = math.sqrt(u * u + v * v)
    beta = math.atan2(-v, u) if U > 0.0 else 0.0
    rp = r * L / U if U > 0.0 else 0.0
    twin = not plain and P[Lo.P_NSHAFT] == 2.0

    T, Q, K_T, J, a_P, w_P, t_P = PR.propulsion(u, v, r, n, U, beta, rp, P, 1.0, plain)
    T2 = 0.0
    K_T2 = 0.0
    w2 = w_P
    X_P = (1.0 - t_P) * T
    N_P = 0.0
    Y_P = 0.0
    if not plain and P[Lo.P_REV_ON] != 0.0:
        Y_P, N_P = PR.reversing(u, n, P[Lo.P_HAND], P)
    if not plain and P[Lo.P_PROP_SIDE] == PR.SIDE_ABKOWITZ:
        Ys, Ns = PR.side_force((1.0 - w_P) * u, n, T, P[Lo.P_HAND], P)
        Y_P += Ys
        N_P += Ns
    if twin:
        T2, Q2, K_T2, J2, a2, w2, t2 = PR.propulsion(u, v, r, s[I_N2], U, beta, rp, P, -1.0,
                                                    plain)
        X_P += (1.0 - t_P) * T2
        N_P -= (1.0 - t_P) * P[Lo.P_YP] * (T - T2)  # starboard shaft at +y_P
        if P[Lo.P_REV_ON] != 0.0:
            Y2, N2 = PR.reversing(u, s[I_N2], -P[Lo.P_HAND], P)
            Y_P += Y2
            N_P += N2
        if P[Lo.P_PROP_SIDE] == PR.SIDE_ABKOWITZ:
            Ys, Ns = PR.side_force((1.0 - w2) * u, s[I_N2], T2, -P[Lo.P_HAND], P)
            Y_P += Ys
            N_P += Ns

    X_H, Y_H, N_H, X_R, Y_R, N_R, R_T = HU.hull_forces(u, v, r, delta, P, plain)
    u_R = 0.0
    v_R = 0.0
    alpha_R = 0.0
    F_N = 0.0
    if plain or P[Lo.P_RUD_MODEL] == RU.MMG:
        if not plain and P[Lo.P_NRUD] == 2.0:
            yR = P[Lo.P_YR]
            X1, Y1, N1, u_R, v_R, alpha_R, F_N = RU.rudder_one(u, v, r, U, beta, rp, n, K_T, T,
                                                             w_P, delta, yR, P, plain)
            X2, Y2, N2, u2, v2, al2, F2 = RU.rudder_one(u, v, r, U, beta, rp, s[I_N2], K_T2,
                                                      T2, w2, delta, -yR, P, plain)
            X_R, Y_R, N_R = X1 + X2, Y1 + Y2, N1 + N2
            F_N += F2
        else:
            X_R, Y_R, N_R, u_R, v_R, alpha_R, F_N = RU.rudder_one(u, v, r, U, beta, rp, n, K_T,
                                                                T, w_P, delta, 0.0, P, plain)

    plant = not plain and P[Lo.P_SHAFT] == MA.PLANT
    ds[I_N], Q_E = MA.shaft_rate(n, s[I_WF], Q, ctrl[Lo.C_DENG], P, plain)
    ds[I_WF] = ctrl[Lo.C_DENG] if plant else 0.0
    ds[I_N2] = ctrl[Lo.C_DENG2] if twin else 0.0
    X_S = 0.0
    Y_S = 0.0
    N_S = 0.0
    if not plain and P[Lo.P_NTHR] > 0.0:
        X_S, Y_S, N_S = TH.thruster_loads(s[I_U], s[I_TS1:I_TS1 + Lo.N_THR],
                                          ctrl[Lo.C_THR1:Lo.C_THR1 + Lo.N_THR],
                                          ds[I_TS1:I_TS1 + Lo.N_THR],
                                          s[I_AZ1:I_AZ1 + Lo.N_THR], P)
    else:
        ds[I_TS1] = 0.0
        ds[I_TS1 + 1] = 0.0
    ds[I_AZ1] = ctrl[Lo.C_DAZ1]  # azimuth steering: ramped by the protocol loop (kernel)
    ds[I_AZ1 + 1] = ctrl[Lo.C_DAZ2]
    uc = 0.0
    vc = 0.0
    X_W = 0.0
    Y_W = 0.0
    N_W = 0.0
    if not plain and (P[Lo.P_CUR_V] != 0.0 or P[Lo.P_WIND_ON] != WI.NONE):
        uc, vc, X_W, Y_W, N_W = _environment(u, v, psi, ctrl[Lo.C_TIME], P)

    roll = not plain and P[Lo.P_ROLL_MODEL] != RO.NONE
    record = not plain and aux.shape[0] > 0
    K = 0.0
    if roll:  # 4-DOF: heel-induced hull forces and the roll moments (components.roll)
        X_f, Y_f, N_f, K_H, K_R, K_E, K_GM = RO.roll_loads(u, v, r, s[I_P], s[I_PHI], Y_H, Y_R,
                                                         Y_P, Y_W, Y_S, P)
        X_H += X_f
        Y_H += Y_f
        N_H += N_f
        K = K_H + K_R + K_E + K_GM
        if record:
            aux[_A_K_H] = K_H
            aux[_A_K_R] = K_R
            aux[_A_K_E] = K_E
            aux[_A_K_GM] = K_GM
    # the rudder's terms last: they come last on the evaluation's longest chain (propeller race,
    # inflow angle), so the other sums are formed while it runs (issue 14)
    X = X_H + X_P + X_W + X_S + X_R
    Y = Y_H + Y_W + Y_S + Y_P + Y_R
    N = N_H + N_W + N_S + N_P + N_R
    a11 = P[Lo.P_A11]
    a12 = P[Lo.P_A12]
    a21 = P[Lo.P_A21]
    a22 = P[Lo.P_A22]
    b1 = Y - P[Lo.P_CUR] * u * r
    b2 = N - P[Lo.P_CNUR] * u * r
    ds[I_U] = (X + P[Lo.P_CVR] * v * r + P[Lo.P_CRR] * r * r) * P[Lo.P_IMU]
    cp = math.cos(psi)
    sp = math.sin(psi)
    if roll:  # roll row eliminated: dp/dt = (K - A13 dv/dt) / I_xx (layout.py)
        a13 = P[Lo.P_A13]
        ixx = P[Lo.P_IXX]
        a11 -= a13 * a13 / ixx
        b1 -= a13 * K / ixx
        det = a11 * a22 - a12 * a21
        ds[I_V] = (b1 * a22 - a12 * b2) / det
        ds[I_R] = (a11 * b2 - a21 * b1) / det
        ds[I_P] = (K - a13 * ds[I_V]) / ixx
        ds[I_PHI] = s[I_P]
        cphi = math.cos(s[I_PHI])
        ds[I_X] = (u + uc) * cp - (v * cphi + vc) * sp
        ds[I_Y] = (u + uc) * sp + (v * cphi + vc) * cp
        ds[I_PSI] = r * cphi
    else:  # the inverse of the sway-yaw matrix, formed at binding (engine.bind)
        ds[I_V] = P[Lo.P_IA11] * b1 + P[Lo.P_IA12] * b2
        ds[I_R] = P[Lo.P_IA21] * b1 + P[Lo.P_IA22] * b2
        ds[I_P] = 0.0
        ds[I_PHI] = 0.0
        if record:
            aux[_A_K_H] = 0.0
            aux[_A_K_R] = 0.0
            aux[_A_K_E] = 0.0
            aux[_A_K_GM] = 0.0
        ds[I_X] = (u + uc) * cp - (v + vc) * sp
        ds[I_Y] = (u + uc) * sp + (v + vc) * cp
        ds[I_PSI] = r
    ds[I_DELTA] = RU.rudder_rate(delta, ctrl[Lo.C_DORD], ctrl[Lo.C_DDELTA], P, plain)
    if not record:
        return
    aux[_A_X_H] = X_H
    aux[_A_Y_H] = Y_H
    aux[_A_N_H] = N_H
    aux[_A_X_P] = X_P
    aux[_A_X_R] = X_R
    aux[_A_Y_R] = Y_R
    aux[_A_N_R] = N_R
    aux[_A_T] = T
    aux[_A_K_T] = K_T
    aux[_A_J_P] = J
    aux[_A_w_P] = w_P
    aux[_A_u_R] = u_R
    aux[_A_v_R] = v_R
    aux[_A_alpha_R] = alpha_R
    aux[_A_F_N] = F_N
    aux[_A_Q] = Q
    aux[_A_Q_E] = Q_E
    aux[_A_R_T] = R_T
    aux[_A_a_P] = a_P
    aux[_A_t_P] = t_P
    aux[_A_X_W] = X_W
    aux[_A_Y_W] = Y_W
    aux[_A_N_W] = N_W
    aux[_A_T_2] = T2
    aux[_A_X_S] = X_S
    aux[_A_Y_S] = Y_S
    aux[_A_N_S] = N_S
    aux[_A_Y_P] = Y_P
    aux[_A_N_P] = N_P
