"""The compiled core: the protocol loop over RK4 steps (:mod:`shipsim.engine.step`) with
stop conditions located inside the step, the batch loop and the self-propulsion roots. Python
decides what to run; this module only computes. Nothing here creates Python objects.
"""

from __future__ import annotations

import math

import numpy as np
from numba import prange

from shipsim.components import machinery as MA
from shipsim.components import rudder as RU
from shipsim.engine import layout as Lo
from shipsim.engine.laws import heading_assist, rudder_feedback, speed_order, update_memory, wrap
from shipsim.engine.rhs import derivatives_called, derivatives_plain
from shipsim.engine.state import (
    I_AZ1,
    I_DELTA,
    I_N,
    I_N2,
    I_PSI,
    I_R,
    I_TS1,
    I_U,
    I_V,
    I_WF,
    I_X,
    I_Y,
    N_AUX,
    N_STATE,
)
from shipsim.engine.step import _actuator_gain, _split, rk4
from shipsim.models._jit import jit, jit_inline
from shipsim.models.actuator import clamped_lag_switch

_PAR = {"cache": True, "parallel": True, "nogil": True}


@jit_inline
def stop_function(code: int, s: np.ndarray, psi0: float, value: float, sign: float) -> float:
    """g(state) whose sign change from negative to >= 0 ends a step (layout STOP_* codes)."""
    if code == Lo.STOP_HEADING:
        return sign * (s[I_PSI] - psi0) - value
    if code == Lo.STOP_ABS_HEADING:
        return abs(s[I_PSI] - psi0) - value
    U = math.sqrt(s[I_U] * s[I_U] + s[I_V] * s[I_V])
    if code == Lo.STOP_SPEED_BELOW:
        return value - U
    if code == Lo.STOP_SPEED_ABOVE:
        return U - value
    if code == Lo.STOP_SURGE_BELOW:
        return value - s[I_U]
    return -1.0


@jit_inline
def _ramp_rate(target: float, current: float, rate: float, h: float) -> tuple[float, float]:
    """Rate [unit/s] towards ``target`` at most ``rate``, and the time the ramp ends (may lie
    beyond h; infinite when there is no ramp)."""
    gap = target - current
    if gap == 0.0 or rate <= 0.0:
        return 0.0, math.inf
    return (rate if gap > 0.0 else -rate), abs(gap) / rate


@jit
def _locate(s: np.ndarray, t: float, h: float, g0: float, g1: float, code: int, psi0: float,
            value: float, sign: float, P: np.ndarray, ctrl: np.ndarray, out: np.ndarray,
            work: np.ndarray, aux: np.ndarray) -> float:
    """Find the step length in (0, h] at which the stop function crosses zero.

    Illinois regula falsi on the step length, each trial a fresh RK4 step from ``s`` (so the
    state at the event is integrated, not interpolated); ``out`` holds the state at the event.
    """
    lo = 0.0
    hi = h
    glo = g0
    ghi = g1
    side = 0
    theta = h
    for _ in range(30):
        theta = lo + (hi - lo) * (-glo) / (ghi - glo)
        rk4(s, t, theta, P, ctrl, out, work, aux)  # (on a plain vessel == _rk4_plain)
        g = stop_function(code, out, psi0, value, sign)
        if abs(g) < 1e-11 * (1.0 + abs(value)) or hi - lo < 1e-12 * h:
            break
        if g < 0.0:
            lo = theta
            glo = g
            if side == -1:
                ghi *= 0.5
            side = -1
        else:
            hi = theta
            ghi = g
            if side == 1:
                glo *= 0.5
            side = 1
    return theta


@jit_inline
def _diverged(s: np.ndarray, P: np.ndarray) -> bool:
    for i in range(N_STATE):
        if not math.isfinite(s[i]):
            return True
    return (abs(s[I_U]) > P[Lo.P_ULIM] or abs(s[I_V]) > P[Lo.P_ULIM]
            or abs(s[I_R]) > P[Lo.P_RLIM])


@jit_inline
def _record(k: int, t: float, s: np.ndarray, step: int, orders: np.ndarray, t_out: np.ndarray,
            s_out: np.ndarray, step_out: np.ndarray, ord_out: np.ndarray) -> None:
    t_out[k] = t
    for i in range(N_STATE):
        s_out[k, i] = s[i]
    step_out[k] = step
    for i in range(Lo.N_ORD):
        ord_out[k, i] = orders[i]


@jit_inline
def _thruster_orders(code: int, fpar: np.ndarray, s: np.ndarray, psi0: float,
                     P: np.ndarray, orders: np.ndarray) -> None:
    """Thruster orders [N] into orders[3:5]: fixed fractions of T_max, or a common side-force
    fraction with PD yaw keeping (bow ordered f - c, stern f + c, c = k_p (psi - psi_0) +
    k_d r, each clipped to +-1 of T_max; thruster 1 is taken as the forward one), or
    (THR_HEADING_KEEP) the first thruster alone keeping the initial heading, -sgn(x_S) c with
    c = k_p wrap(psi - psi_0) + k_d r, the second at its fixed fraction."""
    if code == Lo.LAW_HOLD:
        return
    if code == Lo.THR_HEADING_ASSIST:  # set by the protocol loop with the heading error
        return
    c = 0.0
    if code == Lo.THR_YAW_KEEP:
        c = fpar[Lo.S_THR_KP] * (s[I_PSI] - psi0) + fpar[Lo.S_THR_KD] * s[I_R]
    elif code == Lo.THR_HEADING_KEEP:
        c = fpar[Lo.S_THR_KP] * wrap(s[I_PSI] - psi0) + fpar[Lo.S_THR_KD] * s[I_R]
    for i in range(int(P[Lo.P_NTHR])):
        b = Lo.P_THR + i * Lo.THR_SIZE
        if code == Lo.THR_HEADING_KEEP and i == 0:  # a thruster forward of midship: -c
            f = -c if P[b + Lo.TH_X] >= 0.0 else c
        elif code == Lo.THR_YAW_KEEP:
            f = fpar[Lo.S_THR1] + (-c if i == 0 else c)
        else:
            f = fpar[Lo.S_THR1 + i]
        orders[3 + i] = min(max(f, -1.0), 1.0) * P[b + Lo.TH_TMAX]


@jit_inline
def _is_feedback(rlaw: int, elaw: int, tlaw: int, plant: bool) -> bool:
    """Whether a protocol step has a law that reads the state (sampled every control
    period, layout.S_CTRL_PERIOD): a rudder autopilot or the yaw-rate law, speed control,
    yaw or heading keeping by thrusters."""
    return (rlaw == Lo.LAW_YAW_RATE or rlaw >= Lo.LAW_HEADING_PID
            or (elaw == Lo.LAW_SPEED_PI and not plant)
            or tlaw == Lo.THR_YAW_KEEP or tlaw == Lo.THR_HEADING_KEEP
            or tlaw == Lo.THR_HEADING_ASSIST)


@jit_inline
def _r_prime_error(fpar: np.ndarray, s: np.ndarray, L: float) -> float:
    """Yaw-rate error r'_c - r L/U with the instantaneous speed U (reverse-spiral law)."""
    U = math.sqrt(s[I_U] * s[I_U] + s[I_V] * s[I_V])
    return fpar[Lo.S_RUD_P0] - (s[I_R] * L / U if U > 0.0 else 0.0)


@jit_inline
def _rudder_order(code: int, fpar: np.ndarray, s: np.ndarray, current: float, integ: float,
                  dmax: float, L: float) -> float:
    if code == Lo.LAW_FIXED:
        order = fpar[Lo.S_RUD_P0]
    elif code == Lo.LAW_YAW_RATE:
        order = fpar[Lo.S_RUD_P1] * _r_prime_error(fpar, s, L) + fpar[Lo.S_RUD_P2] * integ
    else:
        order = current
    return min(max(order, -dmax), dmax)


#: The states a plain vessel (rhs.is_plain) moves: surge, sway, yaw rate, position, heading,
#: rudder angle and propeller rate. The others (plant fuel flow, second shaft, thrusters,
#: roll, azimuths) have zero derivatives there, so :func:`_rk4_plain` carries them as
#: s + 0.0 (what RK4 gives them) without the stage arithmetic.
_PLAIN_MOVED = (I_U, I_V, I_R, I_X, I_Y, I_PSI, I_DELTA, I_N)
#: The others: constant along a plain run (after the first step, at s_0 + 0.0).
_PLAIN_HELD = tuple(i for i in range(N_STATE) if i not in _PLAIN_MOVED)


@jit_inline
def _rk4_plain(s: np.ndarray, t: float, h: float, P: np.ndarray, ctrl: np.ndarray,
               out: np.ndarray, work: np.ndarray) -> None:
    """:func:`rk4` for a plain vessel (rhs.is_plain), the step of run_protocol_plain: the
    same stages and sums with :func:`rhs.derivatives_plain`, so bit-identical to rk4 there.
    It writes only the moved states (``_PLAIN_MOVED``) of ``out``: the others have zero
    derivatives, RK4 gives them s + 0.0, and the plain loop sets them so once.

    A separate function rather than a flag on rk4: the flag must be a compile-time constant
    at the inlined call of the right-hand side for the compiler to drop the code tests
    (about -17 % a step on the plain MMG KVLCC2, issue 14). Inlined into the loop, with the
    first stage written out apart from the three others (same operations, same order): a
    call with seven array arguments a step, and the stage loop's first-stage branches, cost
    about 7 % of the step there (0.723 -> 0.667 us with the sums of rhs reordered, issue 14;
    this loop's compile 45 -> 81 s). Writing all four stages out gains 2.5 % more (0.650 us)
    but compiles for 174 s (docs/performance.md, seventh part)."""
    tmp = work[4]
    for i in range(N_STATE):  # stage 1's state; the states not moved keep s after it
        tmp[i] = s[i]
    ctrl[Lo.C_TIME] = t
    derivatives_plain(tmp, P, ctrl, work[0])
    for j in range(1, 4):  # stages 2 to 4: s + a h k_{j-1}, a = step._RK4_A[j]
        ah = (0.5 if j < 3 else 1.0) * h
        for i in _PLAIN_MOVED:
            tmp[i] = s[i] + ah * work[j - 1, i]
        ctrl[Lo.C_TIME] = t + ah
        derivatives_plain(tmp, P, ctrl, work[j])
    for i in _PLAIN_MOVED:
        out[i] = s[i] + h / 6.0 * (work[0, i] + 2.0 * work[1, i] + 2.0 * work[2, i]
                                   + work[3, i])


@jit
def run_protocol(s0: np.ndarray, t0: float, P: np.ndarray, h0: float, steps_i: np.ndarray,
                 steps_f: np.ndarray, t_out: np.ndarray, s_out: np.ndarray,
                 step_out: np.ndarray, ord_out: np.ndarray, step_end: np.ndarray,
                 step_flag: np.ndarray) -> tuple[int, int]:
    """Run the protocol steps from state ``s0`` at time ``t0`` [s] with step ``h0`` [s].

    Records every accepted step (and every event and ramp end) into the ``*_out`` buffers;
    ``step_end[i]`` gets the time step i ended, ``step_flag[i]`` 1 if it ended on its stop
    condition, 2 if on its time limit, 0 if not reached. The heading reference psi_0 is the
    heading at the start. Returns (status, number of records); status ST_DIVERGED leaves the
    offending state as the last record; ST_BUFFER_FULL asks the caller for larger buffers.
    Serves every vessel; :func:`run_protocol_plain` is the faster equal for a plain one.
    """
    return _protocol_loop(s0, t0, P, h0, steps_i, steps_f, t_out, s_out, step_out, ord_out,
                          step_end, step_flag, False)


@jit
def run_protocol_plain(s0: np.ndarray, t0: float, P: np.ndarray, h0: float,
                       steps_i: np.ndarray, steps_f: np.ndarray, t_out: np.ndarray,
                       s_out: np.ndarray, step_out: np.ndarray, ord_out: np.ndarray,
                       step_end: np.ndarray, step_flag: np.ndarray) -> tuple[int, int]:
    """:func:`run_protocol` for a plain vessel (the caller checks rhs.is_plain(P), once per
    run): the same loop with ``plain`` a constant, so that the compiler leaves out the tests
    and loops of what such a vessel lacks (thrusters, a second shaft, a plant, a lag gear)
    and steps with :func:`_rk4_plain`; bit-identical to run_protocol there. A separate entry
    point rather than a branch in run_protocol so that it is compiled only when a plain
    vessel first runs (the cold compile of the other vessels does not grow)."""
    return _protocol_loop(s0, t0, P, h0, steps_i, steps_f, t_out, s_out, step_out, ord_out,
                          step_end, step_flag, True)


@jit_inline
def _protocol_loop(s0: np.ndarray, t0: float, P: np.ndarray, h0: float, steps_i: np.ndarray,
                   steps_f: np.ndarray, t_out: np.ndarray, s_out: np.ndarray,
                   step_out: np.ndarray, ord_out: np.ndarray, step_end: np.ndarray,
                   step_flag: np.ndarray, plain: bool) -> tuple[int, int]:
    """:func:`run_protocol`'s loop; ``plain`` a compile-time constant (run_protocol_plain)."""
    cap = t_out.shape[0]
    s = s0.copy()
    s_new = np.empty(N_STATE)
    work = np.empty((5, N_STATE))
    aux = np.empty(0)  # the loop does not read the component forces: rhs skips writing them
    ctrl = np.zeros(Lo.N_CTRL)
    orders = np.zeros(Lo.N_ORD)  # rudder, engine, second shaft, thruster 1, thruster 2
    mem = np.zeros(Lo.N_CMEM)  # controller integrators (_control.py)
    az_ord = np.zeros(Lo.N_THR)  # steering-angle orders of steerable azimuth thrusters [rad]
    daz = np.zeros(Lo.N_THR)
    h_az = np.zeros(Lo.N_THR)
    for j in range(Lo.N_THR):
        az_ord[j] = s0[I_AZ1 + j]
    if plain:  # the held states of s_new: s + 0.0 once, what every RK4 step gives them
        for j in _PLAIN_HELD:
            s_new[j] = s0[j] + 0.0
    psi0 = s0[I_PSI]
    dmax = P[Lo.P_DMAX]
    lag = not plain and P[Lo.P_GEAR] == RU.GEAR_LAG
    plant = not plain and P[Lo.P_SHAFT] == MA.PLANT
    twin = not plain and P[Lo.P_NSHAFT] == 2.0
    n_thr = 0 if plain else int(P[Lo.P_NTHR])
    ie = I_WF if plant else I_N  # the state the engine order drives
    e_max = P[Lo.P_WFMAX] if plant else P[Lo.P_NMAX]
    e_min = 0.0 if plant else -P[Lo.P_NAST]
    e_rate = P[Lo.P_WFRATE] if plant else P[Lo.P_NRATE]
    t = t0
    orders[0] = s[I_DELTA]
    orders[1] = s[ie]
    orders[2] = s[I_N2]
    k = 0
    _record(k, t, s, 0, orders, t_out, s_out, step_out, ord_out)
    k += 1
    if plain:  # and of s: only the moved states are copied back after each step
        for j in _PLAIN_HELD:
            s[j] = s_new[j]
    for i in range(steps_i.shape[0]):
        rlaw = steps_i[i, Lo.S_RUDDER_LAW]
        code = steps_i[i, Lo.S_STOP]
        fpar = steps_f[i]
        value = fpar[Lo.S_STOP_VALUE]
        sign = fpar[Lo.S_STOP_SIGN]
        if steps_i[i, Lo.S_ENGINE_LAW] == Lo.LAW_FIXED:
            orders[1] = min(max(fpar[Lo.S_ENG_P0], e_min), e_max)
            e_rate = fpar[Lo.S_ENG_P1] if fpar[Lo.S_ENG_P1] > 0.0 else (
                P[Lo.P_WFRATE] if plant else P[Lo.P_NRATE])
        law2 = steps_i[i, Lo.S_ENGINE2_LAW]
        if law2 == Lo.ENG2_SAME and not plant:
            orders[2] = orders[1]
        elif law2 == Lo.LAW_FIXED:
            orders[2] = min(max(fpar[Lo.S_ENG2_P0], -P[Lo.P_NAST]), P[Lo.P_NMAX])
        tlaw = steps_i[i, Lo.S_THR_LAW]
        for j in range(n_thr):  # azimuth orders (bit j: thruster j ordered)
            if (steps_i[i, Lo.S_THR_AZ_MASK] >> j) & 1:  # steering from the mounted angle
                az_ord[j] = fpar[Lo.S_THR_AZ1 + j] - P[Lo.P_THR + j * Lo.THR_SIZE + Lo.TH_ANGLE]
        elaw = steps_i[i, Lo.S_ENGINE_LAW]
        if elaw == Lo.LAW_SPEED_PI:
            e_rate = P[Lo.P_NRATE]
        t_stop = t + fpar[Lo.S_MAX_DURATION]
        feedback = _is_feedback(rlaw, elaw, tlaw, plant)
        period = fpar[Lo.S_CTRL_PERIOD] if fpar[Lo.S_CTRL_PERIOD] > 0.0 else h0
        t_sample = t  # the next instant a feedback law reads the state
        integ = 0.0
        for j in range(Lo.N_CMEM):
            mem[j] = 0.0
        hold_r = False
        hold_e = False
        flag = 2
        while t_stop - t > 1e-9 * h0:
            if not feedback or t_sample - t <= 1e-9 * h0:  # the laws read the state
                if rlaw >= Lo.LAW_HEADING_PID:
                    orders[0], hold_r = rudder_feedback(rlaw, fpar, s, mem, dmax)
                else:
                    orders[0] = _rudder_order(rlaw, fpar, s, orders[0], integ, dmax,
                                              P[Lo.P_L])
                if tlaw == Lo.THR_HEADING_ASSIST and n_thr > 0:
                    orders[3] = heading_assist(rlaw, fpar, s, mem) * P[Lo.P_THR + Lo.TH_TMAX]
                if elaw == Lo.LAW_SPEED_PI and not plant:
                    orders[1], hold_e = speed_order(fpar, s, mem, e_min, e_max)
                    if twin and law2 == Lo.ENG2_SAME:
                        orders[2] = orders[1]
                if n_thr > 0:  # (no thruster: the orders are not written)
                    _thruster_orders(tlaw, fpar, s, psi0, P, orders)
                t_sample = t + period
            if k == 1:  # the first orders apply from the start: record them there
                for j in range(Lo.N_ORD):
                    ord_out[0, j] = orders[j]
            h = min(h0, t_stop - t)
            if feedback:  # a step ends where the laws next read the state
                h = min(h, t_sample - t)
            if lag:
                dd, h_d = 0.0, math.inf
                g, R = _actuator_gain(P, -1)  # split where the gear leaves its rate limit
                h = min(h, _split(clamped_lag_switch(s[I_DELTA], orders[0], g, R), h0))
            else:
                dd, h_d = _ramp_rate(orders[0], s[I_DELTA], P[Lo.P_DRATE], h)
            for j in range(n_thr):  # and where a thruster leaves its rate limit
                g, R = _actuator_gain(P, j)
                h = min(h, _split(clamped_lag_switch(s[I_TS1 + j], orders[3 + j], g, R), h0))
            dn, h_n = _ramp_rate(orders[1], s[ie], e_rate, h)
            if twin:
                dn2, h_n2 = _ramp_rate(orders[2], s[I_N2], P[Lo.P_NRATE], h)
            else:
                dn2, h_n2 = 0.0, math.inf
            h = min(h, h_d, h_n, h_n2)
            for j in range(n_thr):  # steerable azimuths, ramped exactly
                daz[j], h_az[j] = _ramp_rate(az_ord[j], s[I_AZ1 + j],
                                             P[Lo.P_THR + j * Lo.THR_SIZE + Lo.TH_SLEW], h)
                h = min(h, h_az[j])
                ctrl[Lo.C_DAZ1 + j] = daz[j]
            ctrl[Lo.C_DDELTA] = dd
            ctrl[Lo.C_DENG] = dn
            ctrl[Lo.C_DORD] = orders[0]
            ctrl[Lo.C_DENG2] = dn2
            ctrl[Lo.C_THR1] = orders[3]
            ctrl[Lo.C_THR2] = orders[4]
            if plain:
                _rk4_plain(s, t, h, P, ctrl, s_new, work)
            else:
                rk4(s, t, h, P, ctrl, s_new, work, aux)
            if h_d <= h:  # the rudder ramp ends exactly at the end of this step
                s_new[I_DELTA] = orders[0]
            if h_n <= h:
                s_new[ie] = orders[1]
            if h_n2 <= h:
                s_new[I_N2] = orders[2]
            for j in range(n_thr):
                if h_az[j] <= h:
                    s_new[I_AZ1 + j] = az_ord[j]
            if _diverged(s_new, P):  # before any event search: a blow-up is never an event
                if k < cap:
                    _record(k, t + h, s_new, i, orders, t_out, s_out, step_out, ord_out)
                    k += 1
                step_end[i] = t + h
                return Lo.ST_DIVERGED, k
            event = False
            if code != Lo.STOP_TIME:
                g0 = stop_function(code, s, psi0, value, sign)
                g1 = stop_function(code, s_new, psi0, value, sign)
                if g1 >= 0.0:
                    if g0 < 0.0:
                        h = _locate(s, t, h, g0, g1, code, psi0, value, sign, P, ctrl, s_new,
                                    work, aux)
                        g = stop_function(code, s_new, psi0, value, sign)
                        if _diverged(s_new, P) or g < -1e-6 * (1.0 + abs(value)):
                            _record(k - 1 if k >= cap else k, t + h, s_new, i, orders,
                                    t_out, s_out, step_out, ord_out)
                            step_end[i] = t + h
                            return Lo.ST_DIVERGED, min(k + 1, cap)
                    event = True
            if rlaw == Lo.LAW_YAW_RATE:
                integ += 0.5 * h * (_r_prime_error(fpar, s, P[Lo.P_L])
                                    + _r_prime_error(fpar, s_new, P[Lo.P_L]))
            update_memory(rlaw, elaw, fpar, s, s_new, h, mem, hold_r, hold_e)
            t = t + h
            if plain:
                for j in _PLAIN_MOVED:
                    s[j] = s_new[j]
            else:
                for j in range(N_STATE):
                    s[j] = s_new[j]
            if k >= cap:
                return Lo.ST_BUFFER_FULL, k
            _record(k, t, s, i, orders, t_out, s_out, step_out, ord_out)
            k += 1
            if event:
                flag = 1
                break
        step_end[i] = t
        step_flag[i] = flag
    return Lo.ST_OK, k


@jit
def forces_along(s_out: np.ndarray, n: int, P: np.ndarray, aux_out: np.ndarray,
                 t_out: np.ndarray) -> None:
    """Component forces (AUX_FIELDS) at the first ``n`` recorded states, at times t_out."""
    ds = np.empty(N_STATE)
    aux = np.empty(N_AUX)
    ctrl = np.zeros(Lo.N_CTRL)
    for k in range(n):
        ctrl[Lo.C_DORD] = s_out[k, I_DELTA]
        ctrl[Lo.C_TIME] = t_out[k]
        derivatives_called(s_out[k], P, ctrl, ds, aux)
        for j in range(N_AUX):
            aux_out[k, j] = aux[j]


@jit
def state_derivative(s: np.ndarray, P: np.ndarray) -> np.ndarray:
    """d(state)/dt with the actuators at rest; for root finding and linearisation."""
    ds = np.empty(N_STATE)
    aux = np.empty(0)  # forces not needed
    ctrl = np.zeros(Lo.N_CTRL)
    ctrl[Lo.C_DORD] = s[I_DELTA]
    derivatives_called(s, P, ctrl, ds, aux)
    return ds


def _run_batch(S0: np.ndarray, t0: float, P: np.ndarray, h0: np.ndarray, steps_i: np.ndarray,
               steps_f: np.ndarray, t_out: np.ndarray, s_out: np.ndarray, step_out: np.ndarray,
               ord_out: np.ndarray, step_end: np.ndarray, step_flag: np.ndarray,
               status: np.ndarray, count: np.ndarray) -> None:
    """Run case c of a batch with its own state, vessel parameters, step and protocol."""
    for c in prange(S0.shape[0]):
        st, k = run_protocol(S0[c], t0, P[c], h0[c], steps_i[c], steps_f[c], t_out[c],
                             s_out[c], step_out[c], ord_out[c], step_end[c], step_flag[c])
        status[c] = st
        count[c] = k


def _compile_batch():  # type: ignore[no-untyped-def]
    from numba import njit

    return njit(**_PAR)(_run_batch)


run_batch = _compile_batch()


@jit
def _surge_at(U: float, n: float, P: np.ndarray, s: np.ndarray, ds: np.ndarray,
              aux: np.ndarray, ctrl: np.ndarray) -> float:
    """du/dt of straight motion at speed U [m/s] and propeller rate n [1/s] (both shafts at
    n on a twin-screw vessel), actuators at rest: BoundModel.self_propulsion_rate's surge."""
    for i in range(N_STATE):
        s[i] = 0.0
    s[I_U] = U
    s[I_N] = n
    if P[Lo.P_NSHAFT] == 2.0:
        s[I_N2] = n
    for i in range(Lo.N_CTRL):
        ctrl[i] = 0.0
    derivatives_called(s, P, ctrl, ds, aux)
    return ds[I_U]


@jit
def _brentq_surge(U: float, a: float, b: float, fa: float, fb: float, P: np.ndarray,
                  s: np.ndarray, ds: np.ndarray, aux: np.ndarray, ctrl: np.ndarray,
                  xtol: float, rtol: float) -> float:
    """Brent's root of the surge balance in n on [a, b] (fa, fb of opposite signs): a
    line-by-line port of scipy's brentq.c (100 iterations), so that a batch of roots equals
    scipy.optimize.brentq's one by one."""
    xpre, xcur, fpre, fcur = a, b, fa, fb
    xblk, fblk, spre, scur = 0.0, 0.0, 0.0, 0.0
    if fpre == 0.0:
        return xpre
    if fcur == 0.0:
        return xcur
    for _ in range(100):
        if fpre != 0.0 and fcur != 0.0 and (math.copysign(1.0, fpre)
                                            != math.copysign(1.0, fcur)):
            xblk, fblk = xpre, fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = (xtol + rtol * abs(xcur)) / 2.0
        sbis = (xblk - xcur) / 2.0
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2.0 * abs(stry) < min(abs(spre), 3.0 * abs(sbis) - delta):
                spre, scur = scur, stry
            else:
                spre, scur = sbis, sbis
        else:
            spre, scur = sbis, sbis
        xpre, fpre = xcur, fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0.0 else -delta
        fcur = _surge_at(U, xcur, P, s, ds, aux, ctrl)
    return xcur


@jit
def self_propulsion_rates(P: np.ndarray, U: np.ndarray, out: np.ndarray,
                          status: np.ndarray) -> None:
    """Self-propulsion rates n [1/s] (X = 0 in straight motion) of a batch: case c with
    parameters P[c] at speed U[c]. status[c]: 0 the root (Brent on (1e-6 n_max, n_max],
    xtol = rtol = 1e-12), 1 the propeller cannot hold U below n_max (out NaN), 2 the ship
    is faster than U even at 1e-6 n_max (out that rate): BoundModel.self_propulsion_rate
    case by case."""
    s = np.empty(N_STATE)
    ds = np.empty(N_STATE)
    aux = np.empty(0)  # forces not needed
    ctrl = np.zeros(Lo.N_CTRL)
    for c in range(U.shape[0]):
        Pc = P[c]
        n_max = Pc[Lo.P_NMAX]
        lo = 1e-6 * n_max
        f_hi = _surge_at(U[c], n_max, Pc, s, ds, aux, ctrl)
        if f_hi < 0.0:
            out[c] = math.nan
            status[c] = 1
            continue
        f_lo = _surge_at(U[c], lo, Pc, s, ds, aux, ctrl)
        if f_lo > 0.0:
            out[c] = lo
            status[c] = 2
            continue
        out[c] = _brentq_surge(U[c], lo, n_max, f_lo, f_hi, Pc, s, ds, aux, ctrl,
                               1e-12, 1e-12)
        status[c] = 0
