"""Standard-manoeuvre metrics from the time series of a simulated run (pure numpy).

Definitions follow IMO Resolution MSC.137(76) (2002) "Standards for Ship Manoeuvrability",
§4.2 (terminology) and §5.3 (criteria), and MSC/Circ.1053 (explanatory notes); keys [MSC137] and
[MSCCirc1053] in docs/references.md. Every track quantity refers to the midship point.

Inputs are 1-D arrays sampled at strictly increasing, possibly irregular, times ``t`` [s]:
``x, y`` [m] earth position of the midship point (x along the original course, y to
starboard), ``psi`` [rad] unwrapped heading (positive to starboard), ``u, v`` [m/s] body
velocities of the midship point, ``r`` [rad/s] yaw rate, ``delta`` [rad] rudder angle.

Interpolation: the heading between two samples is the cubic Hermite polynomial through the two
samples with slopes dpsi/dt = r (exact for a steady turn). Positions between samples are
integrated from the kinematics dx/dt = u cos psi - v sin psi, dy/dt = u sin psi + v cos psi
(u, v linear in time, psi Hermite; 8-point Gauss-Legendre), plus a linear correction so that
both end samples are matched exactly. Heading crossings, heading extrema and positions at
those instants are therefore interpolated, never taken from the nearest sample.

All inputs and outputs are SI except the ``*_json`` helpers and :func:`imo_criteria`, which
produce the CLI's JSON contract (lengths over L_pp, angles in degrees).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from shipsim.metrics.interp import (
    _arc_length,
    _crossings,
    _fd_derivative,
    _hermite_at,
    _kinematic_xy,
    _maxima,
)
from shipsim.metrics.results import (
    ImoLimits,
    Side,
    SpiralMetrics,
    TurningMetrics,
    ZigzagMetrics,
)
from shipsim.units import deg_to_rad, rad_to_deg

# the result types (shipsim.metrics.results) stay importable from here
__all__ = ["INITIAL_TURNING_HEADING", "ImoLimits", "Side", "SpiralMetrics", "TurningMetrics",
           "ZigzagMetrics", "check_zigzag_run", "imo_criteria", "imo_limits", "spiral_metrics",
           "turning_json", "turning_metrics", "zigzag_json", "zigzag_metrics"]

FloatArray = NDArray[np.float64]

#: Heading change [rad] at which the initial turning ability is measured (MSC.137(76) §5.3).
INITIAL_TURNING_HEADING: float = deg_to_rad(10.0)
_TEN_DEG: float = deg_to_rad(10.0)  # [rad] 10/10 zig-zag and initial-turning rudder (§4.2, §5.3)
_TWENTY_DEG: float = deg_to_rad(20.0)  # [rad] 20/20 zig-zag angles (MSC.137(76) §4.2)
_ANGLE_TOL: float = deg_to_rad(0.01)  # [rad] tolerance when checking nominal zig-zag angles



# --------------------------------------------------------------------------- input checks
def _series(name: str, a: ArrayLike, n: int) -> FloatArray:
    arr = np.asarray(a, dtype=float)
    if arr.ndim != 1 or arr.size != n:
        raise ValueError(f"{name} must be a 1-D array of {n} samples (like t), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} contains non-finite values")
    return arr


def _time_base(t: ArrayLike, t0: float) -> FloatArray:
    tt = np.asarray(t, dtype=float)
    if tt.ndim != 1 or tt.size < 3 or not np.all(np.isfinite(tt)):
        raise ValueError("t must be a finite 1-D array of at least 3 samples")
    if np.any(np.diff(tt) <= 0.0):
        raise ValueError("t must be strictly increasing")
    if not tt[0] <= t0 <= tt[-1]:
        raise ValueError(f"t0 = {t0} s lies outside the run [{tt[0]}, {tt[-1]}] s")
    return tt


def _positive(**values: float) -> None:
    for name, val in values.items():
        if not (math.isfinite(val) and val > 0.0):
            raise ValueError(f"{name} must be a positive finite number, got {val}")


def _check_unwrapped(psi: FloatArray) -> None:
    if psi.size > 1 and np.max(np.abs(np.diff(psi))) > math.pi:
        raise ValueError("psi jumps by more than pi between samples: pass the unwrapped heading")


# --------------------------------------------------------------------------- interpolation
def _side(sign: float) -> Side:
    return "starboard" if sign > 0 else "port"


def _turn_sign(t: FloatArray, dpsi: FloatArray, t0: float) -> float:
    after = t >= t0
    k = int(np.argmax(np.abs(np.where(after, dpsi, 0.0))))
    if abs(dpsi[k]) < 1e-9:
        raise ValueError("the heading does not change after t0: no manoeuvre to measure")
    return 1.0 if dpsi[k] > 0 else -1.0


def _require_crossing(
    t: FloatArray, f: FloatArray, fd: FloatArray, level: float, t0: float, what: str
) -> float:
    found = _crossings(t, f, fd, level, upward=True, after=t0)
    if not found:
        reached = rad_to_deg(float(np.max(f[t >= t0])))
        raise ValueError(
            f"run too short: the heading change never reached {rad_to_deg(level):.0f} deg after "
            f"t0 (maximum {reached:.1f} deg), so {what} cannot be computed"
        )
    return found[0]


def _time_mean(ts: FloatArray, vals: FloatArray) -> float:
    return float(np.sum(0.5 * (vals[1:] + vals[:-1]) * np.diff(ts)) / (ts[-1] - ts[0]))


def _circle_diameter(px: FloatArray, py: FloatArray) -> float:
    """Diameter of the algebraic (Kasa) least-squares circle through the points."""
    X, Y = px - px.mean(), py - py.mean()
    A = np.column_stack([X, Y, np.ones_like(X)])
    sol = np.linalg.lstsq(A, X * X + Y * Y, rcond=None)[0]
    cx, cy = 0.5 * sol[0], 0.5 * sol[1]
    return 2.0 * math.sqrt(max(float(sol[2] + cx * cx + cy * cy), 0.0))


def _steady_turn(
    t: FloatArray, xy: tuple[FloatArray, FloatArray], psi: FloatArray, r: FloatArray,
    uv: tuple[FloatArray, FloatArray], f: FloatArray, fd: FloatArray, *, L: float, U0: float,
) -> tuple[float, float, float, float, float, float]:
    """(diameter, u/U0, |v|/U0, |drift|, r', speed loss) over the last 360 deg of the run."""
    total = float(f[-1])
    if total < 3.0 * math.pi - 1e-9:
        raise ValueError(
            f"turning run too short for the steady-turn values: the heading change at the end is "
            f"{rad_to_deg(total):.1f} deg, at least 540 deg are needed (360 deg averaging window "
            f"after the 180 deg transient)"
        )
    ts = _crossings(t, f, fd, total - 2.0 * math.pi, upward=True, after=t[0])[-1]
    inside = t > ts
    if np.count_nonzero(inside) < 3:
        raise ValueError("too few samples in the last 360 deg of the turn to fit the circle")

    def window(a: FloatArray, start: float) -> FloatArray:  # value at ts, then samples after
        return np.concatenate([[start], a[inside]])

    tw, u, v, rw = (window(a, float(np.interp(ts, t, a))) for a in (t, uv[0], uv[1], r))
    xs, ys = _kinematic_xy(t, xy, psi, r, uv, ts)
    speed = np.hypot(u, v)
    return (_circle_diameter(window(xy[0], xs), window(xy[1], ys)), _time_mean(tw, u) / U0,
            abs(_time_mean(tw, v)) / U0, abs(_time_mean(tw, np.arctan2(-v, u))),
            _time_mean(tw, np.abs(rw) * L / speed), 1.0 - _time_mean(tw, speed) / U0)


def turning_metrics(
    t: ArrayLike, x: ArrayLike, y: ArrayLike, psi: ArrayLike, u: ArrayLike, v: ArrayLike,
    r: ArrayLike, *, L: float, U0: float, t0: float,
) -> TurningMetrics:
    """Turning-circle metrics of a run (IMO MSC.137(76) §4.2.2-4.2.4).

    Advance (§4.2.3): distance travelled in the direction of the original course by the midship
    point from the position at the rudder order to the position at which the heading has changed
    90 deg. Transfer: distance perpendicular to the original course at that moment. Tactical
    diameter (§4.2.4): distance perpendicular to the original heading at the 180 deg heading
    change. The original course is psi(t0) and the reference position is the midship position
    at t0 (both interpolated if t0 is not a sample); the turn may go to either side.

    Steady turn: time means over the last 360 deg of heading change of the run, which must cover
    at least 540 deg after t0; the steady diameter is that of the least-squares (Kasa algebraic)
    circle fitted to the midship track over the same window (exactly 2 V/|r| for a steady turn).

    Args:
        t, x, y, psi, u, v, r: time series (see module docstring), SI units.
        L: ship length between perpendiculars L_pp [m] (for r' = |r| L / V).
        U0: approach speed [m/s] (reference for u/U0, v/U0 and the speed loss).
        t0: time of the rudder order [s].

    Raises:
        ValueError: inconsistent inputs, or a run too short to reach the 90 deg or 180 deg
            heading change or to cover 540 deg (the message says which quantity is missing).
    """
    tt = _time_base(t, t0)
    n = tt.size
    xs, ys, ps, us, vs, rs = (
        _series(name, a, n)
        for name, a in (("x", x), ("y", y), ("psi", psi), ("u", u), ("v", v), ("r", r))
    )
    _positive(L=L, U0=U0)
    _check_unwrapped(ps)
    psi0 = _hermite_at(tt, ps, rs, t0)
    x0, y0 = _kinematic_xy(tt, (xs, ys), ps, rs, (us, vs), t0)
    sign = _turn_sign(tt, ps - psi0, t0)
    f, fd = sign * (ps - psi0), sign * rs
    t90 = _require_crossing(tt, f, fd, 0.5 * math.pi, t0, "advance, transfer and time_90")
    t180 = _require_crossing(tt, f, fd, math.pi, t0, "tactical diameter and time_180")
    cos0, sin0 = math.cos(psi0), math.sin(psi0)
    x90, y90 = _kinematic_xy(tt, (xs, ys), ps, rs, (us, vs), t90)
    x180, y180 = _kinematic_xy(tt, (xs, ys), ps, rs, (us, vs), t180)
    diam, d_u, d_v, drift, r_prime, loss = _steady_turn(
        tt, (xs, ys), ps, rs, (us, vs), f, fd, L=L, U0=U0)
    return TurningMetrics(
        side=_side(sign), advance=(x90 - x0) * cos0 + (y90 - y0) * sin0,
        transfer=abs(-(x90 - x0) * sin0 + (y90 - y0) * cos0),
        tactical_diameter=abs(-(x180 - x0) * sin0 + (y180 - y0) * cos0),
        time_90=t90 - t0, time_180=t180 - t0, steady_diameter=diam, steady_u_over_U0=d_u,
        steady_v_over_U0=d_v, steady_drift=drift, steady_r_prime=r_prime, speed_loss=loss,
    )


# --------------------------------------------------------------------------- zig-zag
def _executes(
    t: FloatArray, f: FloatArray, fd: FloatArray, t0: float, heading: float
) -> list[float]:
    """[t0, 2nd, 3rd, 4th, 5th execute] as far as reached; f: deviation towards the 1st side."""
    times = [t0]
    for j in range(4):
        upward = j % 2 == 0
        found = _crossings(t, f, fd, heading if upward else -heading, upward=upward,
                           after=times[-1])
        if not found:
            break
        times.append(found[0])
    return times


def _overshoot(
    t: FloatArray, f: FloatArray, fd: FloatArray, executes: list[float], k: int, heading: float
) -> tuple[float, float]:
    """(overshoot [rad], time of 1st extremum [s]) after execute k+1 (k = 1, 2, 3), else NaN."""
    if len(executes) <= k:
        return math.nan, math.nan
    direction = 1.0 if k % 2 == 1 else -1.0
    end = executes[k + 1] if len(executes) > k + 1 else float(t[-1])
    peaks = _maxima(t, direction * f, direction * fd, start=executes[k], end=end)
    if not peaks:
        return math.nan, math.nan
    return max(p[1] for p in peaks) - heading, peaks[0][0]


def _zigzag_sign(t: FloatArray, dpsi: FloatArray, t0: float, heading: float) -> float:
    """+1 / -1: side of the first sample after t0 beyond the check heading."""
    beyond = np.flatnonzero((t >= t0) & (np.abs(dpsi) >= heading))
    if beyond.size == 0:
        reached = rad_to_deg(float(np.max(np.abs(dpsi[t >= t0]))))
        raise ValueError(
            f"zig-zag run never reached the check heading {rad_to_deg(heading):.1f} deg after t0 "
            f"(maximum {reached:.2f} deg): no 2nd execute")
    return 1.0 if dpsi[beyond[0]] > 0 else -1.0


def _check_rudder_sign(
    t: FloatArray, delta: FloatArray, t0: float, t_e2: float, sign: float, rudder: float
) -> None:
    leg = (t > t0) & (t < t_e2)
    if np.any(leg):
        mean = float(np.mean(delta[leg]))
        if abs(mean) > 0.25 * rudder and mean * sign < 0:
            raise ValueError(
                "the rudder in the first zig-zag leg has the opposite sign of the heading change: "
                "check the sign convention (positive delta turns the ship to starboard)"
            )


def check_zigzag_run(t: FloatArray, psi: FloatArray, delta: FloatArray, t_e2: float,
                     sign: float, rudder: float) -> None:
    """The checks :func:`zigzag_metrics` makes beyond locating the executes (for the compiled
    reducer's results, first execute at t[0]): an unwrapped heading, and a first leg whose
    rudder has the sign of the heading change. Raises ValueError as zigzag_metrics does."""
    _check_unwrapped(psi)
    _check_rudder_sign(t, delta, float(t[0]), t_e2, sign, rudder)


def zigzag_metrics(
    t: ArrayLike, psi: ArrayLike, delta: ArrayLike, *, t0: float, rudder: float, heading: float,
    x: ArrayLike, y: ArrayLike, L: float, r: ArrayLike | None = None,
) -> ZigzagMetrics:
    """Zig-zag metrics of a run (IMO MSC.137(76) §4.2.5-4.2.9, MSC/Circ.1053 §1.3.2).

    psi0 = psi(t0) is the original heading. The first execute (rudder order) is at t0; the side
    is the sign of the heading change. The 2nd execute is the first crossing of psi - psi0 =
    +-heading on that side, the 3rd the next crossing of the opposite check heading, and so on.
    First/second/third overshoot: the additional heading deviation beyond the check heading
    following the 2nd/3rd/4th execute, i.e. the largest deviation at a heading extremum before
    the next execute (or the end of the run) minus ``heading``; NaN if not reached. The period
    is the time from the 2nd to the 4th execute. Initial turning ability (§5.3): track length of
    the midship point from t0 until |psi - psi0| = 10 deg (independent of the zig-zag angles;
    an IMO criterion only with 10 deg rudder), computed as the arc length of the Hermite
    interpolant of the track (slopes from 4th-order finite differences of x, y).

    Args:
        t, psi, delta: time [s], unwrapped heading [rad], rudder angle [rad] series. delta is used
            only to check the sign convention of the first leg.
        t0: time of the first execute [s].
        rudder, heading: zig-zag magnitudes [rad] (e.g. deg_to_rad(10) each).
        x, y: midship track [m].
        L: ship length L_pp [m]; checked only (all lengths in the result are in m).
        r: optional yaw rate [rad/s]; used as dpsi/dt for the Hermite interpolation of the heading.
            If omitted, dpsi/dt comes from 4th-order finite differences of psi.

    Raises:
        ValueError: inconsistent inputs, a run that never reaches the check heading, or a rudder
            whose sign contradicts the heading change in the first leg.
    """
    tt = _time_base(t, t0)
    n = tt.size
    ps, ds, xs, ys = (_series(nm, a, n) for nm, a in (("psi", psi), ("delta", delta), ("x", x),
                                                        ("y", y)))
    _positive(rudder=rudder, heading=heading, L=L)
    _check_unwrapped(ps)
    rates = _fd_derivative(tt, ps) if r is None else _series("r", r, n)
    psi0 = _hermite_at(tt, ps, rates, t0)
    dpsi = ps - psi0
    sign = _zigzag_sign(tt, dpsi, t0, heading)
    f, fd = sign * dpsi, sign * rates
    executes = _executes(tt, f, fd, t0, heading)
    if len(executes) < 2:
        raise ValueError("zig-zag run ends before the 2nd execute could be located")
    _check_rudder_sign(tt, ds, t0, executes[1], sign, rudder)
    (os1, t_check), (os2, _), (os3, _) = (_overshoot(tt, f, fd, executes, k, heading)
                                          for k in (1, 2, 3))
    t10 = _crossings(tt, f, fd, INITIAL_TURNING_HEADING, upward=True, after=t0)
    return ZigzagMetrics(
        side=_side(sign), rudder=float(rudder), heading=float(heading),
        execute_times=tuple(executes), overshoot_1=os1, overshoot_2=os2, overshoot_3=os3,
        initial_turning_time=executes[1] - t0, time_to_check_yaw=t_check - executes[1],
        period=executes[3] - executes[1] if len(executes) > 3 else math.nan,
        initial_turning_ability=_arc_length(tt, xs, ys, t0, t10[0]) if t10 else math.nan,
    )


# --------------------------------------------------------------------------- spiral
def spiral_metrics(delta: ArrayLike, r_prime: ArrayLike) -> SpiralMetrics:
    """Hysteresis loop of a direct (Dieudonné) or reverse (Bech) spiral test.

    Input: steady rudder angles delta [rad] and the steady r' = r L / V [-] reached at each; an
    unstable ship may appear twice at the same delta, once on each branch (r' > 0 and r' < 0).

    Algorithm: the starboard branch is the set of points with r' > 0, the port branch those with
    r' < 0 (r' = 0 belongs to neither). The loop spans delta from the smallest rudder angle at
    which a starboard turn was still observed, d_lo = min delta(r' > 0), to the largest at which
    a port turn was observed, d_hi = max delta(r' < 0). loop_width = d_hi - d_lo if positive,
    else 0 (stable ship: r' changes sign once, monotonically). loop_height = max r' - min r' over
    the points with d_lo <= delta <= d_hi (+-1e-9 rad; both branches, with the jumps' end points),
    0 without a loop. Resolution is that of the rudder-angle steps of the test.

    Raises:
        ValueError: arrays of different length, non-finite values, or no points on one side.
    """
    d = np.asarray(delta, dtype=float)
    rp = np.asarray(r_prime, dtype=float)
    if d.ndim != 1 or d.shape != rp.shape or d.size < 2:
        raise ValueError("delta and r_prime must be 1-D arrays of the same length (>= 2)")
    if not (np.all(np.isfinite(d)) and np.all(np.isfinite(rp))):
        raise ValueError("delta and r_prime must be finite")
    if not (np.any(rp > 0) and np.any(rp < 0)):
        raise ValueError("a spiral needs steady turns to both sides (points with r' > 0 and < 0)")
    order = np.lexsort((rp, d))
    d_lo, d_hi = float(np.min(d[rp > 0])), float(np.max(d[rp < 0]))
    width = height = 0.0
    if d_hi > d_lo:
        width = d_hi - d_lo
        tol = 1e-9  # [rad] the same commanded angle on both branches may differ by rounding
        loop = rp[(d >= d_lo - tol) & (d <= d_hi + tol)]
        height = float(loop.max() - loop.min())
    return SpiralMetrics(
        delta=tuple(float(a) for a in d[order]),
        r_prime=tuple(float(a) for a in rp[order]),
        loop_width=width,
        loop_height=height,
    )


# --------------------------------------------------------------------------- IMO criteria
def imo_limits(L: float, V: float) -> ImoLimits:
    """MSC.137(76) §5.3 limits (SI) for L_pp L [m] and approach/test speed V [m/s].

    The overshoot limits depend on L/V [s] and are continuous at L/V = 10 s and 30 s.
    """
    _positive(L=L, V=V)
    lv = L / V
    if lv < 10.0:
        first, second = 10.0, 25.0
    elif lv < 30.0:
        first, second = 5.0 + 0.5 * lv, 17.5 + 0.75 * lv
    else:
        first, second = 20.0, 40.0
    return ImoLimits(
        L=L, V=V, L_over_V=lv, advance=4.5 * L, tactical_diameter=5.0 * L,
        initial_turning_ability=2.5 * L, zigzag_10_first_overshoot=deg_to_rad(first),
        zigzag_10_second_overshoot=deg_to_rad(second),
        zigzag_20_first_overshoot=deg_to_rad(25.0),  # MSC.137(76) §5.3: 20/20 first <= 25 deg
    )


def _entry(values: Sequence[float], limit: float, unit: str) -> dict[str, Any]:
    if not values:
        raise ValueError("empty list of results for an IMO criterion")
    if not all(math.isfinite(val) for val in values):
        return {"value": None, "limit": float(limit), "unit": unit, "pass": None, "margin": None}
    worst = float(max(values))
    return {"value": worst, "limit": float(limit), "unit": unit, "pass": bool(worst <= limit),
            "margin": float(limit - worst)}


def _check_zigzag(
    name: str, ms: Sequence[ZigzagMetrics], angle: float, *, rudder_only: bool
) -> None:
    for m in ms:
        bad = abs(m.rudder - angle) > _ANGLE_TOL or (
            not rudder_only and abs(m.heading - angle) > _ANGLE_TOL)
        if bad:
            raise ValueError(
                f"{name}: got a {rad_to_deg(m.rudder):.1f}/{rad_to_deg(m.heading):.1f} deg "
                f"zig-zag, expected {rad_to_deg(angle):.0f} deg")


def imo_criteria(
    *, L: float, V: float, turning: Sequence[TurningMetrics] | None = None,
    zigzag_10: Sequence[ZigzagMetrics] | None = None,
    zigzag_20: Sequence[ZigzagMetrics] | None = None,
    initial_turning: Sequence[ZigzagMetrics] | None = None,
) -> dict[str, dict[str, Any]]:
    """Check MSC.137(76) §5.3 criteria; the JSON-contract dict (lengths over L, angles in deg).

    Each list holds the runs to the sides tested (normally starboard and port); the worst case
    (largest value) is judged. Entries (only for the lists given): 'advance' (<= 4.5 L),
    'tactical_diameter' (<= 5 L), 'initial_turning_ability' (<= 2.5 L; zig-zags with 10 deg
    rudder), 'zigzag_10_first_overshoot', 'zigzag_10_second_overshoot' (limits from L/V, see
    :func:`imo_limits`), 'zigzag_20_first_overshoot' (<= 25 deg). Each entry is {'value',
    'limit', 'unit' ('L' or 'deg'), 'pass', 'margin' = limit - value (positive passes)}; if a
    run did not reach the quantity (NaN), value, pass and margin are None. 'conditions' records
    'L_m', 'V_ms' (the approach speed used for L/V; MSC.137(76) specifies the test speed, at
    least 90 % of the speed at 85 % MCR) and 'L_over_V_s'.

    Args:
        L: ship length L_pp [m]. V: approach (test) speed [m/s].
        turning: turning-circle results (35 deg rudder). zigzag_10, zigzag_20: 10/10 and 20/20
            zig-zag results. initial_turning: zig-zag results with 10 deg rudder whose
            initial_turning_ability is judged.

    Raises:
        ValueError: empty lists, or zig-zags whose angles do not match the test.
    """
    lim = imo_limits(L, V)
    out: dict[str, dict[str, Any]] = {"conditions": {
        "L_m": float(L), "V_ms": float(V), "L_over_V_s": lim.L_over_V,
        "speed": "V_ms is the approach speed used for L/V (IMO: the test speed)"}}
    if turning is not None:
        out["advance"] = _entry([m.advance / L for m in turning], lim.advance / L, "L")
        out["tactical_diameter"] = _entry(
            [m.tactical_diameter / L for m in turning], lim.tactical_diameter / L, "L")
    if initial_turning is not None:
        _check_zigzag("initial_turning", initial_turning, _TEN_DEG, rudder_only=True)
        out["initial_turning_ability"] = _entry(
            [m.initial_turning_ability / L for m in initial_turning],
            lim.initial_turning_ability / L, "L")
    if zigzag_10 is not None:
        _check_zigzag("zigzag_10", zigzag_10, _TEN_DEG, rudder_only=False)
        for key, attr, limit in (("first", "overshoot_1", lim.zigzag_10_first_overshoot),
                                 ("second", "overshoot_2", lim.zigzag_10_second_overshoot)):
            out[f"zigzag_10_{key}_overshoot"] = _entry(
                [rad_to_deg(getattr(m, attr)) for m in zigzag_10], rad_to_deg(limit), "deg")
    if zigzag_20 is not None:
        _check_zigzag("zigzag_20", zigzag_20, _TWENTY_DEG, rudder_only=False)
        out["zigzag_20_first_overshoot"] = _entry(
            [rad_to_deg(m.overshoot_1) for m in zigzag_20],
            rad_to_deg(lim.zigzag_20_first_overshoot), "deg")
    return out


# --------------------------------------------------------------------------- JSON helpers
def _json_float(val: float) -> float | None:
    return float(val) if math.isfinite(val) else None


def turning_json(m: TurningMetrics, *, L: float) -> dict[str, str | float | None]:
    """CLI JSON form of a turning result: lengths over L_pp [-], angles [deg], times [s]."""
    _positive(L=L)
    vals = {"advance_L": m.advance / L, "transfer_L": abs(m.transfer) / L,
            "tactical_diameter_L": abs(m.tactical_diameter) / L, "time_90_s": m.time_90,
            "time_180_s": m.time_180, "steady_diameter_L": m.steady_diameter / L,
            "steady_u_over_U0": m.steady_u_over_U0, "steady_v_over_U0": abs(m.steady_v_over_U0),
            "steady_drift_deg": rad_to_deg(abs(m.steady_drift)),
            "steady_r_prime": abs(m.steady_r_prime)}
    return {"side": m.side, **{key: _json_float(val) for key, val in vals.items()}}


def zigzag_json(m: ZigzagMetrics, *, L: float) -> dict[str, str | float | None]:
    """CLI JSON form of a zig-zag result: angles [deg], times [s], lengths / L_pp; NaN -> None."""
    _positive(L=L)
    vals = {f"overshoot_{k}_deg": rad_to_deg(getattr(m, f"overshoot_{k}")) for k in (1, 2, 3)}
    vals |= {"initial_turning_time_s": m.initial_turning_time,
             "time_to_check_yaw_s": m.time_to_check_yaw, "period_s": m.period,
             "initial_turning_ability_L": m.initial_turning_ability / L}
    return {"side": m.side, **{key: _json_float(val) for key, val in vals.items()}}
