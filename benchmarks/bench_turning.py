#!/usr/bin/env python
"""Benchmark: KVLCC2 full scale, 35 deg starboard turning circle, 1500 s of ship time.

Usage: python benchmarks/bench_turning.py [--json] [--repeat N] [--clock wall|cpu]

Three runs of the same case, measured in the same process (each warmed up once, then timed
N times; the best and the median wall-clock times are reported):

(a) shipsim with default settings: ``Simulation(vessel, man).run_raw()`` (compiled engine only,
    returns (t, states) arrays) is ``shipsim_ms``; ``Simulation(vessel, man).run()`` (the whole
    public-API call including building the Result) is ``shipsim_api_ms``.
(b) scipy ``solve_ivp`` RK45, rtol 1e-6, atol 1e-6, dense output, around the plain-Python
    right-hand side of tests/reference/plain_mmg.py (what a competent user would write without
    shipsim): ``solve_ivp_ms``.
(c) the shipmmg package (0.0.11), ``shipmmg.mmg_3dof.simulate``, RK45 rtol 1e-6, atol 1e-6, fed
    the same parameter set as (b) (shipmmg ships no full-scale KVLCC2 set; its only KVLCC2
    numbers are the L7 model in a docstring example): ``peer_ms``, null if not importable.

The turning indices (advance and tactical diameter over L_pp) of all three are reported so that
a reader can see they ran the same case; (b) and (c) differ by the modelling choices of shipmmg
listed in ``PEER_NOTES``.

Figures of the whole call and per step (same process; ``vessels`` in the JSON names the vessel of
each figure):

- ``api_by_name_ms``: ``shipsim.simulate("kvlcc2", turning_circle(35 deg))`` by name plus
  ``.metrics()``, warm (the built-in kvlcc2, the vessel of ``shipsim_ms``).
- ``per_step_us``: the compiled engine alone on the plain MMG KVLCC2 (tests/data/kvlcc2-mmg.toml:
  MMG hull, K_T(J) propeller, MMG rudder inflow), best time over its RK4 steps;
  ``hand_kernel_per_step_us``: a hand-written numba RK4 of the same plain MMG model (parameters
  in an array, written below, :func:`_hand_run`) with the same step; its turning indices are
  reported (``*_hand``) beside the engine's on the fixture (``*_mmg``).
  ``hand_kernel2_per_step_us``: a second, independent hand kernel (:func:`_hand2_run`),
  written again from plain_mmg's equations on a tuple state with pre-combined constants
  (the inverse mass matrix, force scales), the faster of the two; indices ``*_hand2``.
  The fixture takes the engine's plain-vessel path (engine.rhs.is_plain). Measured on the
  shared 2-core machine, eight runs of ``--json --repeat 7`` (five ``--clock cpu``, three
  wall; load 2-6): per_step_us / hand_kernel_per_step_us 1.06-1.21 (target <= 1.25; 1.43
  before the plain path), per_step_us / hand_kernel2_per_step_us 1.23-1.44; after the
  inlined plain step (session 7, docs/performance.md) 1.00-1.01 and 1.18-1.20.
- ``destroyer_ms``: the built-in destroyer, 35 deg turn from 25 kn at default settings
  (``Simulation.run_raw``), and ``destroyer_dt_s``, its default step.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numba
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "reference"))
import plain_mmg as pm  # noqa: E402

T_END = 1500.0  # s, ship time
RUDDER_DEG = 35.0  # deg, starboard
RTOL = ATOL = 1e-6  # solve_ivp tolerances for (b) and (c)
PEER_DT = 0.1  # s, sampling of the rudder/propeller time series shipmmg interpolates

PEER_PARAMS = ("shipsim's KVLCC2 full-scale set (tests/reference/plain_mmg.kvlcc2_full_params, "
               "kvlcc2.md) passed to shipmmg.mmg_3dof.simulate")
PEER_NOTES = (
    "shipmmg uses the wake model w_P = w_P0 exp(-4 beta_P^2), not YY15's C_1/C_2 wake change",
    "shipmmg computes U and beta from v - x_G r (v_m is the midship sway), and v' from v",
    "shipmmg integrates delta as a state driven by the derivative of a natural cubic spline "
    f"through the rudder samples (here every {PEER_DT} s)",
    "shipmmg issue #31 (x_R left non-dimensional in N_R) does not apply: in 0.0.11 x_R and x_H "
    "are arguments in metres and x_R = -160 m, x_H = -148.48 m are passed",
    "with x_G = 0, w_P0 = 0, C_2 = 1 shipmmg and plain_mmg agree to ~1e-8 at rtol 1e-9 "
    "(tests/test_reference_mmg.py)",
)


#: The clock of :func:`timed`: wall time (``--clock wall``, the default), or the CPU time of
#: the calling thread (``--clock cpu``: every run here is single-threaded, so on an idle
#: machine the two agree; on a shared one the CPU time leaves out the time other processes
#: hold the core).
CLOCK: dict[str, Callable[[], float]] = {"wall": time.perf_counter, "cpu": time.thread_time}
_clock: Callable[[], float] = time.perf_counter


def timed(fn: Callable[[], Any], repeat: int) -> tuple[float, float, Any]:
    """Best and median time [ms] of ``fn()`` over ``repeat`` runs after one warm-up (the
    clock chosen with ``--clock``)."""
    out = fn()
    times = []
    for _ in range(repeat):
        t0 = _clock()
        out = fn()
        times.append(1e3 * (_clock() - t0))
    return min(times), statistics.median(times), out


def bench_shipsim(repeat: int) -> dict[str, Any]:
    """(a) shipsim through its public API; {'shipsim_error': ...} if that is not available."""
    try:
        import shipsim

        vessel = shipsim.load_vessel("kvlcc2")
        man = shipsim.turning_circle(rudder=math.radians(RUDDER_DEG), side="starboard",
                                     duration=T_END)
        sim = shipsim.Simulation(vessel, man)
        best, median, raw = timed(sim.run_raw, repeat)
        api_best, api_median, res = timed(lambda: shipsim.Simulation(vessel, man).run(), repeat)
        metrics = res.metrics()
        from shipsim.engine.state import STATE_INDEX
    except Exception as exc:  # report and carry on with (b) and (c); exit status 2 in main()
        traceback.print_exc(file=sys.stderr)
        return {"shipsim_error": f"shipsim public API not available yet: {exc!r}"}
    # run_raw returns a RawRun (t, states (k, N_STATE), dt, ...); a bare (t, states) also works
    t, states = (raw.t, raw.states) if hasattr(raw, "states") else raw
    t, states = np.asarray(t), np.asarray(states)
    dt = float(getattr(raw, "dt", np.median(np.diff(t))))
    return {
        "shipsim_ms": best, "shipsim_median_ms": median,
        "shipsim_api_ms": api_best, "shipsim_api_median_ms": api_median,
        "advance_L_shipsim": metrics.get("advance_L"),
        "tactical_diameter_L_shipsim": metrics.get("tactical_diameter_L"),
        "n_steps": int(math.ceil((t[-1] - t[0]) / dt - 1e-9)),
        "n_samples": int(t.shape[0]),
        "dt_s": dt,
        "U_0_shipsim": float(states[0, STATE_INDEX["u"]]),
        "n_P_shipsim": float(states[0, STATE_INDEX["n"]]),
    }


MMG_FIXTURE = Path(__file__).resolve().parents[1] / "tests" / "data" / "kvlcc2-mmg.toml"
DESTROYER_SPEED_KN = 25.0

# slots of the hand kernel's parameter array (plain_mmg names)
_HAND_KEYS = ("L_pp", "d", "rho", "x_G", "R_0", "X_vv", "X_vr", "X_rr", "X_vvvv",
              "Y_v", "Y_r", "Y_vvv", "Y_vvr", "Y_vrr", "Y_rrr",
              "N_v", "N_r", "N_vvv", "N_vvr", "N_vrr", "N_rrr",
              "D_P", "x_P_prime", "t_P", "w_P0", "k_0", "k_1", "k_2", "C_1", "C_2_pos", "C_2_neg",
              "A_R", "f_alpha", "t_R", "a_H", "epsilon", "kappa", "l_R_prime",
              "gamma_R_pos", "gamma_R_neg", "max_rate")
_HK = {k: i for i, k in enumerate(_HAND_KEYS)}
# derived slots appended after the primary ones
_H_M, _H_MX, _H_MY, _H_IZ, _H_JZ, _H_ETA, _H_ARM = range(len(_HAND_KEYS), len(_HAND_KEYS) + 7)


def _hand_params(params: dict) -> np.ndarray:
    """plain_mmg parameters -> float64 array for the hand kernel (derived masses appended)."""
    g = pm.derived(params)
    L = params["L_pp"]
    extra = [g["m"], g["m_x"], g["m_y"], g["I_zG"], g["J_z"], g["eta"],
             params["x_R_prime"] * L + params["a_H"] * params["x_H_prime"] * L]
    return np.array([float(params[k]) for k in _HAND_KEYS] + extra)


@numba.njit(cache=True, fastmath=False)
def _hand_rhs(p: np.ndarray, s: np.ndarray, delta: float, n: float, out: np.ndarray) -> None:
    """YY15 MMG right-hand side of [u, v_m, r, x, y, psi] (same equations as plain_mmg.rhs)."""
    u, vm, r, psi = s[0], s[1], s[2], s[5]
    L, d, rho, xG = p[0], p[1], p[2], p[3]
    U = math.sqrt(u * u + vm * vm)
    beta = math.atan2(-vm, u)
    vp = vm / U
    rp = r * L / U
    Xp = p[4 + 0] * -1.0 + p[5] * vp * vp + p[6] * vp * rp + p[7] * rp * rp + p[8] * vp ** 4
    t1, t2, t3, t4, t5, t6 = vp, rp, vp * vp * vp, vp * vp * rp, vp * rp * rp, rp * rp * rp
    Yp = p[9] * t1 + p[10] * t2 + p[11] * t3 + p[12] * t4 + p[13] * t5 + p[14] * t6
    Np = p[15] * t1 + p[16] * t2 + p[17] * t3 + p[18] * t4 + p[19] * t5 + p[20] * t6
    q = 0.5 * rho * L * d * U * U
    X_H, Y_H, N_H = q * Xp, q * Yp, q * L * Np
    D = p[21]
    beta_P = beta - p[22] * rp
    C_2 = p[29] if beta_P > 0.0 else p[30]
    omw = (1.0 - p[24]) * (1.0 + (1.0 - math.exp(-p[28] * abs(beta_P))) * (C_2 - 1.0))
    J = u * omw / (n * D)
    K_T = p[25] + p[26] * J + p[27] * J * J
    T = rho * n * n * D ** 4 * K_T
    X_P = (1.0 - p[23]) * T
    eta = p[_H_ETA]
    race = 1.0 + p[36] * (math.sqrt(1.0 + 8.0 * K_T / (math.pi * J * J)) - 1.0)
    u_R = p[35] * omw * u * math.sqrt(eta * race * race + (1.0 - eta))
    beta_R = beta - p[37] * rp
    gamma_R = p[39] if beta_R < 0.0 else p[38]
    v_R = U * gamma_R * beta_R
    alpha_R = delta - math.atan2(v_R, u_R)
    F_N = 0.5 * rho * p[31] * (u_R * u_R + v_R * v_R) * p[32] * math.sin(alpha_R)
    X = X_H + X_P - (1.0 - p[33]) * F_N * math.sin(delta)
    Y = Y_H - (1.0 + p[34]) * F_N * math.cos(delta)
    N = N_H - p[_H_ARM] * F_N * math.cos(delta)
    m, mx, my, Iz, Jz = p[_H_M], p[_H_MX], p[_H_MY], p[_H_IZ], p[_H_JZ]
    out[0] = (X + (m + my) * vm * r + xG * m * r * r) / (m + mx)
    a11, a12, a22 = m + my, xG * m, Iz + xG * xG * m + Jz
    b1 = Y - (m + mx) * u * r
    b2 = N - xG * m * u * r
    det = a11 * a22 - a12 * a12
    out[1] = (a22 * b1 - a12 * b2) / det
    out[2] = (a11 * b2 - a12 * b1) / det
    c, sn = math.cos(psi), math.sin(psi)
    out[3] = u * c - vm * sn
    out[4] = u * sn + vm * c
    out[5] = r


@numba.njit(cache=True)
def _hand_delta(t: float, ordered: float, rate: float) -> float:
    return min(ordered, rate * t)


@numba.njit(cache=True)
def _hand_run(p: np.ndarray, s0: np.ndarray, n: float, ordered: float, dt: float,
              t_end: float, out: np.ndarray) -> int:
    """Fixed-step RK4 of the turn (rudder ramp at the stage times), every step recorded in
    ``out`` (k, 7: t and the six states); returns the number of samples."""
    rate = p[40]
    s = s0.copy()
    k1, k2, k3, k4, tmp = (np.empty(6), np.empty(6), np.empty(6), np.empty(6), np.empty(6))
    t = 0.0
    i = 0
    out[0, 0] = t
    out[0, 1:] = s
    while t < t_end - 1e-9:
        h = min(dt, t_end - t)
        _hand_rhs(p, s, _hand_delta(t, ordered, rate), n, k1)
        for j in range(6):
            tmp[j] = s[j] + 0.5 * h * k1[j]
        dm = _hand_delta(t + 0.5 * h, ordered, rate)
        _hand_rhs(p, tmp, dm, n, k2)
        for j in range(6):
            tmp[j] = s[j] + 0.5 * h * k2[j]
        _hand_rhs(p, tmp, dm, n, k3)
        for j in range(6):
            tmp[j] = s[j] + h * k3[j]
        _hand_rhs(p, tmp, _hand_delta(t + h, ordered, rate), n, k4)
        for j in range(6):
            s[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        t += h
        i += 1
        out[i, 0] = t
        out[i, 1:] = s
    return i + 1


def _hand2_consts(params: dict) -> tuple[float, ...]:
    """The second hand kernel's constants, pre-combined (plain_mmg names): hull force scales,
    thrust scale, the inverse of the sway-yaw mass matrix, rudder scales."""
    g = pm.derived(params)
    L, d, rho, D = params["L_pp"], params["d"], params["rho"], params["D_P"]
    m, xG = g["m"], params["x_G"]
    a11, a12, a22 = m + g["m_y"], xG * m, g["I_zG"] + xG * xG * m + g["J_z"]
    det = a11 * a22 - a12 * a12
    k = params
    return (0.5 * rho * L * d, L, -k["R_0"], k["X_vv"], k["X_vr"], k["X_rr"], k["X_vvvv"],
            k["Y_v"], k["Y_r"], k["Y_vvv"], k["Y_vvr"], k["Y_vrr"], k["Y_rrr"],
            k["N_v"], k["N_r"], k["N_vvv"], k["N_vvr"], k["N_vrr"], k["N_rrr"],
            k["x_P_prime"], 1.0 - k["w_P0"], k["C_1"], k["C_2_pos"] - 1.0, k["C_2_neg"] - 1.0,
            D, k["k_0"], k["k_1"], k["k_2"], rho * D ** 4, 1.0 - k["t_P"],
            k["epsilon"], k["kappa"], g["eta"], k["l_R_prime"], k["gamma_R_pos"],
            k["gamma_R_neg"], 0.5 * rho * k["A_R"] * k["f_alpha"], -(1.0 - k["t_R"]),
            -(1.0 + k["a_H"]), -(g["x_R"] + k["a_H"] * g["x_H"]),
            m + g["m_y"], xG * m, 1.0 / (m + g["m_x"]), m + g["m_x"],
            a22 / det, -a12 / det, a11 / det)


@numba.njit(cache=True, fastmath=False, inline="always")
def _hand2_f(c: tuple, u: float, v: float, r: float, psi: float, delta: float, n: float
             ) -> tuple[float, float, float, float, float, float]:
    """YY15 MMG derivatives of (u, v_m, r, x, y, psi), written again from plain_mmg's equations
    on scalars and a tuple of pre-combined constants (no arrays): the second hand kernel."""
    U2 = u * u + v * v
    U = math.sqrt(U2)
    beta = math.atan2(-v, u)
    vp = v / U
    rp = r * c[1] / U
    vv, rr = vp * vp, rp * rp
    q = c[0] * U2
    XH = q * (c[2] + c[3] * vv + c[4] * vp * rp + c[5] * rr + c[6] * vv * vv)
    YH = q * (c[7] * vp + c[8] * rp + c[9] * vv * vp + c[10] * vv * rp + c[11] * vp * rr
              + c[12] * rr * rp)
    NH = q * c[1] * (c[13] * vp + c[14] * rp + c[15] * vv * vp + c[16] * vv * rp
                     + c[17] * vp * rr + c[18] * rr * rp)
    bP = beta - c[19] * rp
    omw = c[20] * (1.0 + (1.0 - math.exp(-c[21] * abs(bP))) * (c[22] if bP > 0.0 else c[23]))
    uP = omw * u
    J = uP / (n * c[24])
    KT = c[25] + (c[26] + c[27] * J) * J
    T = c[28] * n * n * KT
    race = 1.0 + c[31] * (math.sqrt(1.0 + 8.0 * KT / (math.pi * J * J)) - 1.0)
    uR = c[30] * uP * math.sqrt(c[32] * race * race + 1.0 - c[32])
    bR = beta - c[33] * rp
    vR = U * (c[35] if bR < 0.0 else c[34]) * bR
    FN = c[36] * (uR * uR + vR * vR) * math.sin(delta - math.atan2(vR, uR))
    sd, cd = math.sin(delta), math.cos(delta)
    X = XH + c[29] * T + c[37] * FN * sd
    Y = YH + c[38] * FN * cd
    N = NH + c[39] * FN * cd
    b1 = Y - c[43] * u * r
    b2 = N - c[41] * u * r
    cp, sp = math.cos(psi), math.sin(psi)
    return ((X + c[40] * v * r + c[41] * r * r) * c[42], c[44] * b1 + c[45] * b2,
            c[45] * b1 + c[46] * b2, u * cp - v * sp, u * sp + v * cp, r)


@numba.njit(cache=True, fastmath=False)
def _hand2_run(c: tuple, u0: float, n: float, ordered: float, rate: float, dt: float,
               t_end: float, out: np.ndarray) -> int:
    """Fixed-step RK4 of the turn on a tuple state (rudder ramp min(ordered, rate t) at the
    stage times), every step recorded in ``out`` (k, 7); returns the number of samples."""
    s = (u0, 0.0, 0.0, 0.0, 0.0, 0.0)
    t = 0.0
    i = 0
    out[0, 0] = t
    for j in range(6):
        out[0, j + 1] = s[j]
    while t < t_end - 1e-9:
        h = min(dt, t_end - t)
        d0 = min(ordered, rate * t)
        dm = min(ordered, rate * (t + 0.5 * h))
        k1 = _hand2_f(c, s[0], s[1], s[2], s[5], d0, n)
        k2 = _hand2_f(c, s[0] + 0.5 * h * k1[0], s[1] + 0.5 * h * k1[1],
                      s[2] + 0.5 * h * k1[2], s[5] + 0.5 * h * k1[5], dm, n)
        k3 = _hand2_f(c, s[0] + 0.5 * h * k2[0], s[1] + 0.5 * h * k2[1],
                      s[2] + 0.5 * h * k2[2], s[5] + 0.5 * h * k2[5], dm, n)
        k4 = _hand2_f(c, s[0] + h * k3[0], s[1] + h * k3[1], s[2] + h * k3[2],
                      s[5] + h * k3[5], min(ordered, rate * (t + h)), n)
        s = (s[0] + h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
             s[1] + h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
             s[2] + h / 6.0 * (k1[2] + 2.0 * k2[2] + 2.0 * k3[2] + k4[2]),
             s[3] + h / 6.0 * (k1[3] + 2.0 * k2[3] + 2.0 * k3[3] + k4[3]),
             s[4] + h / 6.0 * (k1[4] + 2.0 * k2[4] + 2.0 * k3[4] + k4[4]),
             s[5] + h / 6.0 * (k1[5] + 2.0 * k2[5] + 2.0 * k3[5] + k4[5]))
        t += h
        i += 1
        out[i, 0] = t
        for j in range(6):
            out[i, j + 1] = s[j]
    return i + 1


def _indices_from_samples(t: np.ndarray, x: np.ndarray, y: np.ndarray, psi: np.ndarray,
                          L: float) -> tuple[float, float]:
    """Advance and tactical diameter over L from samples (linear interpolation in psi)."""
    out = []
    for target, arr in ((0.5 * math.pi, x), (math.pi, y)):
        j = int(np.nonzero(np.abs(psi) >= target)[0][0])
        f = (target - abs(psi[j - 1])) / (abs(psi[j]) - abs(psi[j - 1]))
        out.append(float(arr[j - 1] + f * (arr[j] - arr[j - 1])) / L)
    return out[0], out[1]


def bench_per_step(params: dict, repeat: int) -> dict[str, Any]:
    """The engine on the plain MMG KVLCC2 fixture against the hand kernel, per RK4 step."""
    import shipsim

    vessel = shipsim.load_vessel(MMG_FIXTURE)
    man = shipsim.turning_circle(rudder=math.radians(RUDDER_DEG), side="starboard",
                                 duration=T_END)
    sim = shipsim.Simulation(vessel, man)
    best, _, raw = timed(sim.run_raw, repeat)
    dt = float(raw.dt)
    n_steps = int(math.ceil((raw.t[-1] - raw.t[0]) / dt - 1e-9))
    res = sim.run()
    m = res.metrics()
    p = _hand_params(params)
    s0 = np.array([params["U_0"], 0.0, 0.0, 0.0, 0.0, 0.0])
    n_hand = int(math.ceil(T_END / dt)) + 2
    buf = np.empty((n_hand, 7))
    ordered = math.radians(RUDDER_DEG)

    def hand() -> int:
        return int(_hand_run(p, s0, sim.approach_rate, ordered, dt, T_END, buf))

    hbest, _, k = timed(hand, repeat)
    adv, td = _indices_from_samples(buf[:k, 0], buf[:k, 4], buf[:k, 5], buf[:k, 6],
                                    params["L_pp"])
    c2 = _hand2_consts(params)
    buf2 = np.empty_like(buf)

    def hand2() -> int:
        return int(_hand2_run(c2, params["U_0"], sim.approach_rate, ordered, params["max_rate"],
                              dt, T_END, buf2))

    h2best, _, k2 = timed(hand2, repeat)
    adv2, td2 = _indices_from_samples(buf2[:k2, 0], buf2[:k2, 4], buf2[:k2, 5], buf2[:k2, 6],
                                      params["L_pp"])
    return {"per_step_us": 1e3 * best / n_steps, "mmg_engine_ms": best, "n_steps_mmg": n_steps,
            "dt_mmg_s": dt, "hand_kernel_ms": hbest,
            "hand_kernel_per_step_us": 1e3 * hbest / (k - 1), "n_steps_hand": k - 1,
            "advance_L_mmg": m.get("advance_L"),
            "tactical_diameter_L_mmg": m.get("tactical_diameter_L"),
            "advance_L_hand": adv, "tactical_diameter_L_hand": td,
            "hand_kernel2_ms": h2best, "hand_kernel2_per_step_us": 1e3 * h2best / (k2 - 1),
            "advance_L_hand2": adv2, "tactical_diameter_L_hand2": td2}


def bench_api_by_name(repeat: int) -> dict[str, Any]:
    """``shipsim.simulate("kvlcc2", ...)`` by name plus ``.metrics()``, warm."""
    import shipsim

    man = shipsim.turning_circle(rudder=math.radians(RUDDER_DEG), side="starboard",
                                 duration=T_END)
    best, median, m = timed(lambda: shipsim.simulate("kvlcc2", man).metrics(), repeat)
    return {"api_by_name_ms": best, "api_by_name_median_ms": median,
            "advance_L_api": m.get("advance_L")}


def bench_destroyer(repeat: int) -> dict[str, Any]:
    """The destroyer's 35 deg turn from 25 kn at default settings (compiled run alone)."""
    import shipsim

    man = shipsim.turning_circle(rudder=math.radians(RUDDER_DEG), side="starboard",
                                 duration=T_END)
    sim = shipsim.Simulation("destroyer", man, speed=shipsim.units.knots_to_ms(DESTROYER_SPEED_KN))
    best, median, raw = timed(sim.run_raw, repeat)
    m = sim.run().metrics()
    return {"destroyer_ms": best, "destroyer_median_ms": median, "destroyer_dt_s": float(raw.dt),
            "n_steps_destroyer": int(math.ceil((raw.t[-1] - raw.t[0]) / raw.dt - 1e-9)),
            "advance_L_destroyer": m.get("advance_L"),
            "tactical_diameter_L_destroyer": m.get("tactical_diameter_L")}


def bench_solve_ivp(params: dict, repeat: int) -> dict[str, Any]:
    """(b) solve_ivp RK45 around plain_mmg.rhs; timing covers the solve_ivp call only."""
    best, median, sol = timed(lambda: pm.integrate_turn(params, rudder_deg=RUDDER_DEG,
                                                        t_end=T_END, rtol=RTOL, atol=ATOL),
                              repeat)
    m = pm.turning_indices(sol, params["L_pp"])
    return {"solve_ivp_ms": best, "solve_ivp_median_ms": median,
            "nfev_solve_ivp": int(sol.nfev), "n_steps_solve_ivp": len(sol.t) - 1,
            "advance_L_solve_ivp": m["advance_L"],
            "tactical_diameter_L_solve_ivp": m["tactical_diameter_L"]}


def bench_peer(params: dict, repeat: int) -> dict[str, Any]:
    """(c) shipmmg.mmg_3dof.simulate; the input time series are built outside the timing."""
    try:
        import shipmmg
        from shipmmg.mmg_3dof import simulate
    except ImportError as exc:
        return {"peer_ms": None, "peer_error": repr(exc)}
    kwargs = pm.to_shipmmg_kwargs(params)
    time_list = np.linspace(0.0, T_END, int(round(T_END / PEER_DT)) + 1)
    delta = pm.rudder_schedule(math.radians(RUDDER_DEG), params["max_rate"])
    delta_list = np.array([delta(t) for t in time_list])
    nps_list = np.full_like(time_list, params["n_P"])

    def run() -> Any:
        return simulate(**kwargs, time_list=time_list, δ_list=delta_list, nps_list=nps_list,
                        u0=params["U_0"], ρ=params["rho"], method="RK45", rtol=RTOL, atol=ATOL)

    best, median, sol = timed(run, repeat)
    m = pm.turning_indices(sol, params["L_pp"])
    return {"peer_ms": best, "peer_median_ms": median, "peer": f"shipmmg {shipmmg.__version__}",
            "peer_params": PEER_PARAMS, "peer_notes": list(PEER_NOTES),
            "nfev_peer": int(sol.nfev), "n_steps_peer": len(sol.t) - 1,
            "advance_L_peer": m["advance_L"], "tactical_diameter_L_peer": m["tactical_diameter_L"]}


def ratio(num: float | None, den: float | None) -> float | None:
    return None if num is None or den is None else num / den


def print_table(r: dict[str, Any]) -> None:
    def f(x: Any, fmt: str) -> str:
        width = fmt.split(".")[0].rstrip("dfe")
        return format(x, fmt) if x is not None else format("-", ">" + width)

    print(f"KVLCC2 full scale, {RUDDER_DEG:g} deg starboard turn, {T_END:g} s of ship time, "
          f"U_0 {r['U_0']:.6g} m/s, n {r['n_P']:.4f} rps (self-propulsion)")
    print(f"{'run':34s} {'best ms':>9s} {'median ms':>10s} {'x/shipsim':>10s} {'nfev':>6s} "
          f"{'advance/L':>10s} {'TD/L':>7s}")
    rows = [
        ("(a) shipsim run_raw (engine)", "shipsim_ms", "shipsim", None),
        ("    shipsim Simulation().run()", "shipsim_api_ms", None, None),
        ("(b) solve_ivp RK45 + plain Python", "solve_ivp_ms", "solve_ivp", "nfev_solve_ivp"),
        (f"(c) {r.get('peer', 'shipmmg')} RK45", "peer_ms", "peer", "nfev_peer"),
    ]
    for label, key, tag, nfev in rows:
        adv = r.get(f"advance_L_{tag}") if tag else None
        td = r.get(f"tactical_diameter_L_{tag}") if tag else None
        median = r.get(key.replace("_ms", "_median_ms"))
        print(f"{label:34s} {f(r.get(key), '9.2f')} {f(median, '10.2f')}"
              f" {f(ratio(r.get(key), r.get('shipsim_ms')), '10.1f')}"
              f" {f(r.get(nfev) if nfev else None, '6d')} {f(adv, '10.4f')} {f(td, '7.4f')}")
    if r.get("api_by_name_ms") is not None:
        print(f"simulate('kvlcc2') + metrics(): {r['api_by_name_ms']:.2f} ms "
              f"({r['api_by_name_ratio']:.2f} x shipsim_ms)")
        print(f"per RK4 step (plain MMG KVLCC2): engine {r['per_step_us']:.3f} us, hand kernel "
              f"{r['hand_kernel_per_step_us']:.3f} us ({r['per_step_ratio']:.2f} x), tuple hand "
              f"kernel {r['hand_kernel2_per_step_us']:.3f} us ({r['per_step_ratio_hand2']:.2f} x); "
              "indices "
              f"engine {r['advance_L_mmg']:.4f}/{r['tactical_diameter_L_mmg']:.4f}, hand "
              f"{r['advance_L_hand']:.4f}/{r['tactical_diameter_L_hand']:.4f}")
        print(f"destroyer {DESTROYER_SPEED_KN:g} kn turn: {r['destroyer_ms']:.2f} ms "
              f"({r['destroyer_ratio']:.1f} x shipsim_ms), dt {r['destroyer_dt_s']:.4g} s, "
              f"{r['n_steps_destroyer']} steps")
    if r.get("n_steps") is not None:
        print(f"shipsim: {r['n_steps']} RK4 steps of {r['dt_s']:g} s ({r['n_samples']} samples), "
              f"U_0 {r['U_0_shipsim']:.6g} m/s, n {r['n_P_shipsim']:.8g} rps")
    for line in [r.get("shipsim_error"), *r.get("warnings", [])]:
        if line:
            print(f"shipsim: {line}")
    if r.get("peer_ms") is not None:
        print(f"peer parameters: {r['peer_params']}")
        for note in r["peer_notes"]:
            print(f"  - {note}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    ap.add_argument("--repeat", type=int, default=7, help="timed repeats after warm-up")
    ap.add_argument("--clock", choices=sorted(CLOCK), default="wall",
                    help="wall time, or the calling thread's CPU time (a shared machine)")
    args = ap.parse_args(argv)
    global _clock
    _clock = CLOCK[args.clock]
    params = pm.kvlcc2_full_params()
    r: dict[str, Any] = {"case": "kvlcc2 full scale, 35 deg starboard, 1500 s",
                         "U_0": params["U_0"], "n_P": params["n_P"], "rtol": RTOL, "atol": ATOL,
                         "repeat": args.repeat, "clock": args.clock, "shipsim_ms": None,
                         "shipsim_api_ms": None}
    r.update(bench_shipsim(args.repeat))
    if "shipsim_error" not in r:
        r.update(bench_api_by_name(args.repeat))
        r.update(bench_per_step(params, args.repeat))
        r.update(bench_destroyer(args.repeat))
        r["vessels"] = {
            "shipsim_ms": "built-in kvlcc2 (complete ship: harbour hull, four-quadrant "
                          "propeller)",
            "api_by_name_ms": "built-in kvlcc2", "per_step_us": "tests/data/kvlcc2-mmg.toml "
            "(plain MMG KVLCC2)", "hand_kernel_per_step_us": "plain MMG KVLCC2 (plain_mmg "
            "parameters, hand-written numba RK4 in this script)",
            "hand_kernel2_per_step_us": "plain MMG KVLCC2 (plain_mmg parameters, second "
            "hand-written numba RK4 on a tuple state in this script)",
            "destroyer_ms": f"built-in destroyer, {DESTROYER_SPEED_KN:g} kn"}
        r["api_by_name_ratio"] = ratio(r["api_by_name_ms"], r["shipsim_ms"])
        r["per_step_ratio"] = ratio(r["per_step_us"], r["hand_kernel_per_step_us"])
        r["per_step_ratio_hand2"] = ratio(r["per_step_us"], r["hand_kernel2_per_step_us"])
        r["destroyer_ratio"] = ratio(r["destroyer_ms"], r["shipsim_ms"])
    r.update(bench_solve_ivp(params, args.repeat))
    r.update(bench_peer(params, args.repeat))
    for key in ("U_0", "n_P"):
        theirs = r.get(f"{key}_shipsim")
        if theirs is not None and abs(theirs - params[key]) > 1e-5 * params[key]:
            r.setdefault("warnings", []).append(
                f"shipsim {key} = {theirs:.8g} differs from the reference's {params[key]:.8g}")
    for key in ("advance_L", "tactical_diameter_L"):
        a, b = r.get(f"{key}_shipsim"), r[f"{key}_solve_ivp"]
        if a is not None and abs(a - b) > 0.01 * b:
            r.setdefault("warnings", []).append(
                f"shipsim {key} = {a:.4f} differs from the reference's {b:.4f} by "
                f"{100 * (a - b) / b:+.1f} % (the two did not run the same case)")
    r["ratio"] = ratio(r["solve_ivp_ms"], r["shipsim_ms"])
    r["peer_ratio"] = ratio(r.get("peer_ms"), r["shipsim_ms"])
    if args.json:
        print(json.dumps(r, indent=2))
    else:
        print_table(r)
    if "shipsim_error" in r:
        print(r["shipsim_error"], file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
