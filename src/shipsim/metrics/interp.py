"""Interpolation helpers of :mod:`shipsim.metrics.standard` (pure numpy): cubic Hermite heading
between samples with slope r, its roots and extrema, kinematic position integration between
samples (8-point Gauss-Legendre) and arc length. See the metrics module docstring."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

# Gauss-Legendre rule mapped to [0, 1] (8 nodes: exact for polynomials of degree <= 15).
_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)
_GL_S: FloatArray = 0.5 * (_GL_X + 1.0)
_GL_W01: FloatArray = 0.5 * _GL_W


def _hermite_coeffs(
    t: FloatArray, f: FloatArray, fd: FloatArray, k: Any
) -> tuple[Any, Any, Any, Any]:
    """Coefficients (a, b, c, d) of f = a s^3 + b s^2 + c s + d, s = (t - t_k)/h on interval k."""
    h = t[k + 1] - t[k]
    p0, p1, m0, m1 = f[k], f[k + 1], h * fd[k], h * fd[k + 1]
    return 2 * p0 + m0 - 2 * p1 + m1, -3 * p0 - 2 * m0 + 3 * p1 - m1, m0, p0


def _interval(t: FloatArray, tau: float) -> int:
    k = int(np.searchsorted(t, tau, side="right")) - 1
    return min(max(k, 0), t.size - 2)


def _hermite_at(t: FloatArray, f: FloatArray, fd: FloatArray, tau: float) -> float:
    k = _interval(t, tau)
    a, b, c, d = _hermite_coeffs(t, f, fd, k)
    s = (tau - t[k]) / (t[k + 1] - t[k])
    return float(((a * s + b) * s + c) * s + d)


def _first_root01(coeffs: Sequence[float]) -> float | None:
    """Smallest real root in [0, 1] of the polynomial (highest power first), Newton-polished."""
    c = np.asarray(coeffs, dtype=float)
    roots = np.roots(c)
    real = roots.real[np.abs(roots.imag) <= 1e-6]
    real = real[(real >= -1e-9) & (real <= 1.0 + 1e-9)]
    if real.size == 0:
        return None
    s = float(np.clip(real.min(), 0.0, 1.0))
    dc = np.polyder(c)
    for _ in range(2):
        slope = float(np.polyval(dc, s))
        if slope != 0.0:
            s_new = s - float(np.polyval(c, s)) / slope
            if 0.0 <= s_new <= 1.0:
                s = s_new
    return s


def _fd_derivative(t: FloatArray, f: FloatArray) -> FloatArray:
    """df/dt at the samples from the local 5-point interpolating polynomial (4th order)."""
    n = t.size
    if n < 2:  # one sample: no slope to take
        return np.zeros_like(f, dtype=float)
    if n < 5:
        return np.gradient(f, t)
    idx = np.clip(np.arange(n) - 2, 0, n - 5)[:, None] + np.arange(5)
    scale = t[idx[:, -1]] - t[idx[:, 0]]
    off = (t[idx] - t[:, None]) / scale[:, None]  # node offsets from each sample, O(1)
    coef = np.linalg.solve(off[:, :, None] ** np.arange(5), f[idx][:, :, None])[:, :, 0]
    return coef[:, 1] / scale


def _crossings(
    t: FloatArray, f: FloatArray, fd: FloatArray, level: float, *, upward: bool, after: float
) -> list[float]:
    """Times >= after at which the Hermite interpolant of f crosses level (up- or downward)."""
    g = f - level
    cand = (g[:-1] < 0) & (g[1:] >= 0) if upward else (g[:-1] > 0) & (g[1:] <= 0)
    cand &= t[1:] >= after
    out: list[float] = []
    for k in np.flatnonzero(cand):
        a, b, c, d = _hermite_coeffs(t, f, fd, k)
        s = _first_root01((a, b, c, d - level))
        if s is None:  # cannot happen for a sign change; linear fallback for safety
            s = float(-g[k] / (g[k + 1] - g[k]))
        tau = float(t[k] + s * (t[k + 1] - t[k]))
        if tau >= after:
            out.append(tau)
    return out


def _maxima(
    t: FloatArray, f: FloatArray, fd: FloatArray, *, start: float, end: float
) -> list[tuple[float, float]]:
    """(time, value) of the local maxima of the Hermite interpolant of f in [start, end]."""
    cand = (fd[:-1] > 0) & (fd[1:] <= 0) & (t[1:] >= start) & (t[:-1] <= end)
    out: list[tuple[float, float]] = []
    for k in np.flatnonzero(cand):
        a, b, c, d = _hermite_coeffs(t, f, fd, k)
        s = _first_root01((3 * a, 2 * b, c))
        if s is None:
            continue
        tau = float(t[k] + s * (t[k + 1] - t[k]))
        if start <= tau <= end:
            out.append((tau, float(((a * s + b) * s + c) * s + d)))
    return out


def _kinematic_xy(
    t: FloatArray, xy: tuple[FloatArray, FloatArray], psi: FloatArray, r: FloatArray,
    uv: tuple[FloatArray, FloatArray], tau: float,
) -> tuple[float, float]:
    """Midship position at time tau integrated from the kinematics (see module docstring)."""
    x, y = xy
    u, v = uv
    k = _interval(t, tau)
    h = t[k + 1] - t[k]
    coeffs = _hermite_coeffs(t, psi, r, k)

    def travel(s_end: float) -> tuple[float, float]:
        s = s_end * _GL_S
        ps = np.polyval(coeffs, s)
        us = u[k] + (u[k + 1] - u[k]) * s
        vs = v[k] + (v[k + 1] - v[k]) * s
        w = s_end * h * _GL_W01
        return (float(w @ (us * np.cos(ps) - vs * np.sin(ps))),
                float(w @ (us * np.sin(ps) + vs * np.cos(ps))))

    s_tau = (tau - t[k]) / h
    ix, iy = travel(s_tau)
    fx, fy = travel(1.0)
    return (float(x[k] + ix + s_tau * (x[k + 1] - x[k] - fx)),
            float(y[k] + iy + s_tau * (y[k + 1] - y[k] - fy)))


def _arc_length(t: FloatArray, x: FloatArray, y: FloatArray, ta: float, tb: float) -> float:
    """Length [m] of the Hermite track through (x, y) between ta and tb (slopes from 5-pt FD)."""
    xd, yd = _fd_derivative(t, x), _fd_derivative(t, y)
    ka, kb = _interval(t, ta), _interval(t, tb)
    k = np.arange(ka, kb + 1)
    h = t[k + 1] - t[k]
    lo = np.where(k == ka, (ta - t[k]) / h, 0.0)
    hi = np.where(k == kb, (tb - t[k]) / h, 1.0)
    s = lo[:, None] + (hi - lo)[:, None] * _GL_S[None, :]
    speed2 = np.zeros_like(s)
    for f, fd in ((x, xd), (y, yd)):
        a, b, c, _ = _hermite_coeffs(t, f, fd, k)
        speed2 += ((3 * a[:, None] * s + 2 * b[:, None]) * s + c[:, None]) ** 2
    ds_dt = np.sqrt(speed2) / h[:, None]
    return float(np.sum(h * (hi - lo) * (ds_dt @ _GL_W01)))


# --------------------------------------------------------------------------- turning circle


def _speed_on(t: FloatArray, xy: tuple[FloatArray, FloatArray],
              slopes: tuple[FloatArray, FloatArray], k: Any, s: Any) -> Any:
    """|d(x, y)/dt| [m/s] of the Hermite track on intervals k at fractions s (broadcast)."""
    speed2 = 0.0
    for f, fd in zip(xy, slopes, strict=True):
        a, b, c, _ = _hermite_coeffs(t, f, fd, k)
        speed2 = speed2 + ((3 * a * s + 2 * b) * s + c) ** 2
    return np.sqrt(speed2) / (t[k + 1] - t[k])


def _time_at_distance(t: FloatArray, x: FloatArray, y: FloatArray, dist: float) -> float | None:
    """First time [s] at which the Hermite track through (x, y) (slopes from 5-pt FD) has run
    ``dist`` [m] from its start; None if it never does. Interval lengths by 8-point
    Gauss-Legendre, the point within the interval by bisection on its partial length."""
    if t.size < 2:
        return None if dist > 0.0 else float(t[0])
    xy = (x, y)
    slopes = (_fd_derivative(t, x), _fd_derivative(t, y))
    k = np.arange(t.size - 1)
    h = t[1:] - t[:-1]
    seg = h * (_speed_on(t, xy, slopes, k[:, None], _GL_S[None, :]) @ _GL_W01)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    if cum[-1] < dist:
        return None
    j = int(np.clip(np.searchsorted(cum, dist, side="right") - 1, 0, t.size - 2))
    rem = dist - cum[j]

    def part(s: float) -> float:  # length from t[j] to t[j] + s h[j]
        return float(s * h[j] * (_speed_on(t, xy, slopes, j, s * _GL_S) @ _GL_W01))

    lo, hi = 0.0, 1.0
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        if part(mid) < rem:
            lo = mid
        else:
            hi = mid
    return float(t[j] + 0.5 * (lo + hi) * h[j])
