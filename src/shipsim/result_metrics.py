"""The metrics of a :class:`~shipsim.result.Result` by manoeuvre kind: the dict that
:meth:`Result.metrics` returns and the CLI prints (lengths over L_pp, angles in degrees,
magnitudes with a ``side``, the IMO MSC.137(76) verdicts where a criterion applies)."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np

from shipsim.metrics import standard as mt
from shipsim.metrics.interp import (
    _crossings,
    _fd_derivative,
    _hermite_at,
    _time_at_distance,
)
from shipsim.units import KNOT, ms_to_knots

if TYPE_CHECKING:
    from shipsim.result import Result

__all__ = ["ACCELERATION_FRACTION", "BACKING_MARKS_L", "IMO_STOPPING_L", "IMO_STOPPING_MAX_L",
           "METRICS_BY_KIND", "PULL_OUT_STABLE_FRACTION", "SHEER_NONE_RAD", "TIME_TO_KN_STEP"]

#: Rudder angle [rad] of the IMO turning-circle manoeuvre (MSC.137(76) 4.2.2: 35 deg, or the
#: largest angle permissible at the test speed).
_IMO_TURNING_RUDDER = math.radians(35.0)


def _validity(res: Result, t_end: float | None) -> str | None:
    """Why no verdict may be given on a turning or zig-zag run (None: valid): the ship must
    move ahead at the execute and until the last event the metrics use, and its state must
    be finite."""
    t, u = res["time"], res["u"]
    if not np.all(np.isfinite(u)):
        return "non-finite state"
    if not u[0] > 0.0:
        return f"not moving ahead at the execute (u = {u[0]:.4g} m/s)"
    upto = u if t_end is None else u[t <= t_end]
    if upto.size and not np.all(upto > 0.0):
        k = int(np.argmax(upto <= 0.0))
        return f"moving astern during the manoeuvre (u = {upto[k]:.4g} m/s at t = {t[k]:.4g} s)"
    return None


def _over_ground(res: Result, fn: Any, L: float) -> dict[str, Any] | str:
    """The same metrics on the track over ground (keys as the main ones, no verdict)."""
    try:
        m = res.standard_metrics(over_ground=True)
    except ValueError as exc:
        return f"not available: {exc}"
    d = fn(m, L=L)
    d.pop("side", None)
    return d


def _turning(res: Result) -> dict[str, Any]:
    a = res.attrs
    L, U0 = float(a["L_pp"]), float(a["U_0"])
    t, u = res["time"], res["u"]
    if not u[0] > 0.0 or not np.all(np.isfinite(u)):
        why = _validity(res, None)
        return {"imo": {}, "imo_withheld": f"no turning metrics: {why}"}
    try:
        m = res.standard_metrics()
    except ValueError as exc:
        return {"imo": {}, "imo_withheld": f"no turning metrics: {exc}"}
    assert isinstance(m, mt.TurningMetrics)
    out: dict[str, Any] = mt.turning_json(m, L=L)
    if float(a.get("current_speed", 0.0)) > 0.0:
        out["over_ground"] = _over_ground(res, mt.turning_json, L)
    why = _validity(res, float(t[0]) + m.time_180)
    rudder = float(a.get("manoeuvre_rudder", 0.0))
    max_rudder = float(a.get("max_rudder", math.inf))
    applied = min(rudder, max_rudder)
    imo_turn = abs(applied - _IMO_TURNING_RUDDER) < 1e-9 or abs(applied - max_rudder) < 1e-9
    out["imo"] = _imo(L=L, V=U0, turning=[m]) if imo_turn and why is None else {}
    if imo_turn and why is not None:
        out["imo_withheld"] = why
    return out


def _imo(**kw: Any) -> dict[str, Any]:
    """MSC.137(76) criteria, each entry also stating the speed V [m/s] and L/V [s] used."""
    table = mt.imo_criteria(**kw)
    cond = table.pop("conditions")
    return {name: {**e, "V_ms": cond["V_ms"], "L_over_V_s": cond["L_over_V_s"]}
            for name, e in table.items()}


def _zigzag(res: Result) -> dict[str, Any]:
    a = res.attrs
    L, U0 = float(a["L_pp"]), float(a["U_0"])
    u = res["u"]
    if not u[0] > 0.0 or not np.all(np.isfinite(u)):
        return {"imo": {}, "imo_withheld": f"no zig-zag metrics: {_validity(res, None)}"}
    try:
        m = res.standard_metrics()
    except ValueError as exc:
        return {"imo": {}, "imo_withheld": f"no zig-zag metrics: {exc}"}
    assert isinstance(m, mt.ZigzagMetrics)
    out: dict[str, Any] = mt.zigzag_json(m, L=L)
    if float(a.get("current_speed", 0.0)) > 0.0:
        out["over_ground"] = _over_ground(res, mt.zigzag_json, L)
    deg = round(float(np.degrees(a["manoeuvre_rudder"])), 6)
    hdg = round(float(np.degrees(a["manoeuvre_heading"])), 6)
    kw: dict[str, Any] = {}
    if deg == 10.0:
        kw["initial_turning"] = [m]
        if hdg == 10.0:
            kw["zigzag_10"] = [m]
    if deg == 20.0 and hdg == 20.0:
        kw["zigzag_20"] = [m]
    ends = [e for e in m.execute_times if math.isfinite(e)]
    why = _validity(res, ends[-1] if ends else None)
    out["imo"] = _imo(L=L, V=U0, **kw) if kw and why is None else {}
    if kw and why is not None:
        out["imo_withheld"] = why
    return out


def _step_ends(res: Result, name: str) -> np.ndarray:
    """Value of variable ``name`` at the last sample of each protocol step."""
    step = res["step"]
    vals = res[name]
    last = np.array([np.nonzero(step == i)[0][-1] for i in range(int(step.max()) + 1)])
    return np.asarray(vals[last])


def _spiral(res: Result) -> dict[str, Any]:
    delta = _step_ends(res, "delta")
    rp = _step_ends(res, "r_prime")
    if res.attrs.get("manoeuvre_kind") == "reverse_spiral":
        # delta(r') is single-valued; an unstable ship needs rudder against the turn near
        # r' = 0. Loop width = max{delta : r' < 0} - min{delta : r' > 0} (0 if stable), the
        # width the direct spiral's hysteresis loop would have.
        neg, pos = delta[rp < 0], delta[rp > 0]
        width = max(0.0, float(neg.max() - pos.min())) if neg.size and pos.size else 0.0
        height = float(np.ptp(rp[(delta >= pos.min()) & (delta <= neg.max())])) if width else 0.0
    else:
        m = mt.spiral_metrics(delta, rp)
        width, height = float(m.loop_width), float(m.loop_height)
    return {"delta_deg": [float(np.degrees(d)) for d in delta],
            "r_prime": [float(x) for x in rp],
            "loop_width_deg": float(np.degrees(width)),
            "loop_height_r_prime": height}


#: A pull-out counts as stable when the residual r' after midships is below this fraction of
#: the r' before [-]: shipsim's threshold (ITTC 7.5-04-02-01 describes the test, gives no
#: number); the residual itself is reported.
PULL_OUT_STABLE_FRACTION: float = 0.05
#: Fraction of the speed change at which acceleration/deceleration time and distance are taken.
ACCELERATION_FRACTION: float = 0.9


def _pull_out(res: Result) -> dict[str, Any]:
    rp = _step_ends(res, "r_prime")
    return {"r_prime_before": float(abs(rp[0])), "r_prime_residual": float(abs(rp[-1])),
            "stable": bool(abs(rp[-1]) < PULL_OUT_STABLE_FRACTION * max(abs(rp[0]), 1e-12))}


def _acceleration(res: Result) -> dict[str, Any]:
    """Start and end speed, the time and the distance along the initial course to 90 % of
    the speed change, and the times to the 5-kn levels; instants on the cubic Hermite
    interpolant between samples (slopes from 5-point differences), not the next sample."""
    t, U, x = (np.asarray(res[k], dtype=float) for k in ("time", "U", "x"))
    U0, U1 = float(U[0]), float(U[-1])
    target = U0 + ACCELERATION_FRACTION * (U1 - U0)
    tc = _first_crossing(t, U, target, rising=U1 >= U0)
    L = float(res.attrs["L_pp"])
    if tc is None:  # no speed change: the end of the run
        tc, xc = float(t[-1]), float(x[-1])
    else:
        xc = _hermite_at(t, x, _fd_derivative(t, x), tc)
    return {"U_start_kn": ms_to_knots(U0), "U_end_kn": ms_to_knots(U1),
            "time_to_90pct_s": float(tc - t[0]), "distance_to_90pct_L": float((xc - x[0]) / L),
            "time_to_kn": _time_to_knots(t, U)}


def _first_crossing(t: np.ndarray, f: np.ndarray, level: float, *, rising: bool
                    ) -> float | None:
    """First time [s] the Hermite interpolant of f (5-point slopes) reaches level."""
    times = _crossings(t, f, _fd_derivative(t, f), level, upward=rising, after=float(t[0]))
    return times[0] if times else None


#: Speeds [kn] are reported in acceleration runs at these steps: the first time each multiple
#: of TIME_TO_KN_STEP between the start and the end speed is crossed.
TIME_TO_KN_STEP: float = 5.0
#: A level is reported only if it lies at least this far [kn] from the start speed: a level
#: within it (15 kn from a 15.0017 kn approach) is the approach speed itself, and its
#: crossing time, on a speed curve that leaves the start with zero slope, would be set by
#: the rounding of the approach (shipsim's choice).
TIME_TO_KN_MARGIN: float = 0.1


def _time_to_knots(t: np.ndarray, U: np.ndarray) -> dict[str, float]:
    """First time [s] (on the Hermite interpolant between samples) at which the speed crosses
    each multiple of TIME_TO_KN_STEP knots between the start and the end speed, at least
    TIME_TO_KN_MARGIN from the start speed."""
    kn = np.asarray(U, dtype=float) / KNOT
    lo, hi = sorted((float(kn[0]), float(kn[-1])))
    out: dict[str, float] = {}
    rising = bool(kn[-1] >= kn[0])
    for level in np.arange(np.ceil(lo / TIME_TO_KN_STEP) * TIME_TO_KN_STEP, hi + 1e-12,
                           TIME_TO_KN_STEP):
        if abs(level - kn[0]) < TIME_TO_KN_MARGIN:
            continue
        tc = _first_crossing(t, kn, float(level), rising=rising)
        if tc is not None:
            out[f"{level:g}"] = float(tc - t[0])
    return out


#: IMO MSC.137(76) 5.3.3: track reach in the full astern stopping test at most 15 L; an
#: Administration may modify it for ships of large displacement, but never beyond 20 L.
IMO_STOPPING_L: float = 15.0
IMO_STOPPING_MAX_L: float = 20.0


#: Below this heading change [rad] (0.01 deg) a stopping run has no sheer ("none"): twin
#: screws turning outward cancel their side forces (shipsim's resolution, far above the
#: 1e-16 rad round-off of a symmetric run and far below any single-screw sheer).
SHEER_NONE_RAD: float = math.radians(0.01)


def _stopping(res: Result) -> dict[str, Any]:
    """Track reach (distance run along the track), head reach (advance along the original
    course), lateral deviation and heading change at the end of the manoeuvre (the headway
    gone, u = 0, located in the step; a stop-engine run: the speed down to its stop speed),
    the time to stop, the side the bow swung to (``sheer_side``: a single right-handed
    screw going astern swings it to starboard) and the IMO track-reach verdicts (15 L and
    20 L, full astern only). A run that ends without stopping says so (``stopped`` false
    and ``reason``) and carries no reach and no verdict."""
    t, x, y, u, psi = res["time"], res["x"], res["y"], res["u"], res["psi"]
    L = float(res.attrs["L_pp"])
    stopped = bool(res["step_flag"][0] == 1)
    info = res.attrs
    out: dict[str, Any] = {"stopped": stopped, "min_u_mps": float(np.min(u))}
    if not stopped:
        out["reason"] = (f"the headway was not gone after {t[-1] - t[0]:.0f} s (the run's "
                         "time limit): no reach is reported")
        return out
    dpsi = float(psi[-1] - psi[0])
    out.update({
        "track_reach_L": float(np.sum(np.hypot(np.diff(x), np.diff(y)))) / L,
        "head_reach_L": float(x[-1] - x[0]) / L,
        "lateral_deviation_L": float(abs(y[-1] - y[0])) / L,
        "lateral_side": "starboard" if y[-1] >= y[0] else "port",
        "heading_change_deg": abs(math.degrees(dpsi)),
        "sheer_side": ("none" if abs(dpsi) < SHEER_NONE_RAD
                       else "starboard" if dpsi > 0.0 else "port"),
        "time_to_stop_s": float(t[-1] - t[0]),
    })
    if "manoeuvre_stop_speed" in info:
        out["stop_speed_kn"] = float(info["manoeuvre_stop_speed"]) * 3600.0 / 1852.0
    if info.get("manoeuvre_stopping") == "crash-stop":
        reach = out["track_reach_L"]
        out["imo_stopping_pass"] = bool(reach <= IMO_STOPPING_L)
        out["imo_stopping_pass_20L"] = bool(reach <= IMO_STOPPING_MAX_L)
    return out


def _lateral_shift(res: Result) -> dict[str, Any]:
    """Lateral speed reached (sway over the ground at the end, and its largest value) and the
    largest yaw deviation from the initial heading."""
    v, psi = res["v"], res["psi"]
    return {"lateral_speed_final_mps": float(abs(v[-1])),
            "lateral_speed_max_mps": float(np.max(np.abs(v))),
            "lateral_distance_L": float(abs(res["y"][-1] - res["y"][0])) / float(
                res.attrs["L_pp"]),
            "max_yaw_deviation_deg": math.degrees(float(np.max(np.abs(psi - psi[0]))))}


#: Distances astern [ship lengths] at which a backing run reports its heading deviation.
BACKING_MARKS_L: tuple[float, ...] = (1.0, 2.0, 3.0)


def _backing(res: Result) -> dict[str, Any]:
    """Heading deviation [deg] when the ship has gone 1, 2 and 3 ship lengths astern (the
    Hermite track's arc length; the heading's Hermite interpolant with slope r at that
    instant; None if not reached), and the astern speed reached."""
    t, x, y, psi, r = (np.asarray(res[k], dtype=float) for k in ("time", "x", "y", "psi", "r"))
    L = float(res.attrs["L_pp"])
    out: dict[str, Any] = {}
    for mark in BACKING_MARKS_L:
        tm = _time_at_distance(t, x, y, mark * L)
        out[f"heading_deviation_{mark:g}L_deg"] = (
            None if tm is None else math.degrees(_hermite_at(t, psi, r, tm) - float(psi[0])))
    out["astern_speed_final_mps"] = float(-res["u"][-1])
    out["time_s"] = float(t[-1] - t[0])
    return out


def _short_turn(res: Result) -> dict[str, Any]:
    """Time to a 180 deg heading change and the turning diameter: the largest distance of
    the track from its start across the original course (the transfer at 180 deg)."""
    L = float(res.attrs["L_pp"])
    done = bool(res["step_flag"][0] == 1)
    return {"turned_180": done,
            "time_180_s": float(res["time"][-1] - res["time"][0]) if done else None,
            "diameter_L": float(np.max(np.abs(res["y"] - res["y"][0]))) / L if done else None,
            "advance_max_L": float(np.max(res["x"] - res["x"][0])) / L}


def _harbour_track(res: Result) -> dict[str, Any]:
    """Figures of a low-speed harbour manoeuvre (azimuth thrusters, parallel shift): the
    midship point's displacement in the axes of the initial heading (``advance_m`` ahead,
    ``transfer_m`` to starboard) and the mean transfer speed over the run, the largest
    distance from the start, the heading change (positive to starboard) and the largest
    deviation from the initial heading, and the final surge, sway (positive to starboard)
    and yaw rate."""
    t, x, y, psi = res["time"], res["x"], res["y"], res["psi"]
    dx, dy = x - x[0], y - y[0]
    c, s = math.cos(float(psi[0])), math.sin(float(psi[0]))
    T = float(t[-1] - t[0])
    transfer = float(-dx[-1] * s + dy[-1] * c)
    return {"duration_s": T, "advance_m": float(dx[-1] * c + dy[-1] * s),
            "transfer_m": transfer, "transfer_speed_mean_mps": transfer / T if T > 0 else 0.0,
            "max_excursion_m": float(np.max(np.hypot(dx, dy))),
            "heading_change_deg": math.degrees(float(psi[-1] - psi[0])),
            "max_yaw_deviation_deg": math.degrees(float(np.max(np.abs(psi - psi[0])))),
            "surge_final_mps": float(res["u"][-1]), "sway_final_mps": float(res["v"][-1]),
            "yaw_rate_final_deg_s": math.degrees(float(res["r"][-1]))}


def _custom(res: Result) -> dict[str, Any]:
    """Generic figures of any run: where and how it ended, the largest excursion from the
    original course line (|y|) and the largest drift angle."""
    u, v = res["u"], res["v"]
    beta = np.degrees(np.arctan2(-v, np.where(np.hypot(u, v) > 0, u, 1.0)))
    return {"duration_s": float(res["time"][-1] - res["time"][0]),
            "final_x_m": float(res["x"][-1]), "final_y_m": float(res["y"][-1]),
            "final_heading_deg": math.degrees(float(res["psi"][-1])),
            "final_speed_kn": ms_to_knots(float(res["U"][-1])),
            "max_abs_y_m": float(np.max(np.abs(res["y"] - res["y"][0]))),
            "max_drift_deg": float(np.max(np.abs(beta)))}


#: The metrics function of each manoeuvre kind (``manoeuvre_kind`` attribute).
METRICS_BY_KIND: dict[str, Callable[[Result], dict[str, Any]]] = {
    "custom": _custom, "stopping": _stopping, "lateral_shift": _lateral_shift,
    "backing": _backing, "short_turn": _short_turn, "turning_circle": _turning,
    "harbour_track": _harbour_track, "zigzag": _zigzag,
    "direct_spiral": _spiral, "reverse_spiral": _spiral, "pull_out": _pull_out,
    "acceleration": _acceleration}
