"""Report figures from a simulation result (an :class:`xarray.Dataset`).

Every function returns a :class:`matplotlib.figure.Figure`; none calls ``plt.show()``.
matplotlib is imported inside the functions. Figures are built on an Agg canvas directly
(``Figure`` + ``FigureCanvasAgg``, no pyplot): headless whatever backend is set, no global
state changed, nothing left in pyplot's registry. To draw a track into your own (e.g.
interactive) figure, pass ``ax=`` to :func:`plot_trajectory`.

``save=path`` writes the figure (format from the suffix: .png, .pdf, .svg) atomically: to a
temporary file in the same folder, then :func:`os.replace`.

Dataset layout (see :mod:`shipsim.engine.state`): coordinate ``time`` [s]; variables u, v, r, x, y,
psi, delta, n, U, beta, forces X_H ... N_R, optional ``delta_order``; each with
``attrs['units']`` in SI. Attributes used: ``vessel``, ``manoeuvre``, ``manoeuvre_kind``,
``L_pp`` [m], ``B`` [m], ``U_0`` [m/s], ``zigzag_heading`` [rad], ``t_order`` [s] (optional).

Display units come from :mod:`shipsim.units` (its scalar functions give the linear factors,
``rad_to_deg(1.0)`` ...); it has no force conversion, so N -> kN uses the SI prefix locally.
Track plots are drawn as on a chart: y (starboard) to the right, x (original course) up.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from shipsim.plotting.base import (
    _COLOURS,
    _DEG_PER_RAD,
    _attr_float,
    _display,
    _finish,
    _new_figure,
    _require,
    _root_figure,
    _style,
    _symbol,
    _time,
    _title,
    hull_outline,
)
from shipsim.units import rad_to_deg

if TYPE_CHECKING:
    import xarray as xr
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure, SubFigure

__all__ = ["DEFAULT_TIME_SERIES", "hull_outline", "plot_forces", "plot_result", "plot_spiral",
           "plot_time_series", "plot_trajectory", "plot_zigzag"]

#: Default panels of :func:`plot_time_series`, top to bottom.
DEFAULT_TIME_SERIES: tuple[str, ...] = ("U", "beta", "r", "delta", "psi", "n")

_MIN_OUTLINE_GAP = 0.75  # [L_pp] closest midship spacing of two drawn outlines (legibility)


def _order_index(ds: xr.Dataset) -> int:
    """Sample index of the rudder order: attrs ``t_order`` [s] if set; else the earlier of the
    first sample where ``delta_order`` departs from its initial value and the last one before
    ``delta`` moves (tolerance 1e-9 rad; the rudder cannot move before the order); else 0."""
    t = _time(ds)
    if "t_order" in ds.attrs:
        return int(np.clip(np.searchsorted(t, float(ds.attrs["t_order"])), 0, t.size - 1))
    found = [t.size - 1]
    for name, shift in (("delta_order", 0), ("delta", 1)):
        if name in ds:
            d = np.asarray(ds[name].values, dtype=float)
            moved = np.flatnonzero(np.abs(d - d[0]) > 1e-9)
            found += [max(int(moved[0]) - shift, 0)] if moved.size else []
    return min(found) if len(found) > 1 else 0


def _crossing(t: np.ndarray, dpsi: np.ndarray, level: float) -> float | None:
    """First time at which |dpsi| reaches ``level`` (linear interpolation), or None."""
    a = np.abs(dpsi)
    above = np.flatnonzero(a >= level)
    if not above.size or above[0] == 0:
        return float(t[0]) if above.size else None
    i = int(above[0])
    return float(np.interp(level, a[i - 1:i + 1], t[i - 1:i + 1]))


def _outline_times(t: np.ndarray, x: np.ndarray, y: np.ndarray, count: int) -> np.ndarray:
    """``count`` instants evenly spaced in distance run along the track, both ends included."""
    if count <= 0:
        return np.empty(0)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(y)))])
    if count == 1 or s[-1] <= 0.0:
        return t[:1]
    return np.interp(np.linspace(0.0, s[-1], count), s, t)


def _draw_hulls(ax: Axes, ds: xr.Dataset, L: float, B: float, count: int) -> None:
    """Hull outlines to scale at ``count`` instants, rotated by psi, placed at (x, y).

    An outline whose midship point falls within 0.75 L_pp of one already drawn (a second
    loop of a turning circle) is skipped.
    """
    from matplotlib.patches import Polygon

    t = _time(ds)
    x, y, psi = (np.asarray(ds[k].values, dtype=float) for k in ("x", "y", "psi"))
    hx, hy = hull_outline(L, B)
    drawn: list[tuple[float, float]] = []
    for ti in _outline_times(t, x, y, count):
        xi, yi, pi = np.interp(ti, t, x), np.interp(ti, t, y), np.interp(ti, t, psi)
        if any(math.hypot(xi - xd, yi - yd) < _MIN_OUTLINE_GAP * L for xd, yd in drawn):
            continue  # a later loop passing an earlier outline: skip rather than overprint
        c, s = math.cos(pi), math.sin(pi)
        earth_x = xi + hx * c - hy * s
        earth_y = yi + hx * s + hy * c
        ax.add_patch(Polygon(np.column_stack([earth_y / L, earth_x / L]), closed=True,
                             facecolor="#d6e4f0", edgecolor="0.25", linewidth=0.7,
                             zorder=2, label=None if drawn else "hull to scale"))
        drawn.append((xi, yi))


def _dimension(ax: Axes, p0: tuple[float, float], p1: tuple[float, float], text: str,
               *, vertical: bool, offset: tuple[float, float]) -> None:
    """Double-headed dimension line from p0 to p1 (axes data) with a label beside it."""
    ax.annotate("", xy=p1, xytext=p0, zorder=4, arrowprops={
        "arrowstyle": "<|-|>", "color": "0.15", "lw": 0.8, "shrinkA": 0.0, "shrinkB": 0.0,
        "mutation_scale": 8.0})
    mid = (0.5 * (p0[0] + p1[0]), 0.5 * (p0[1] + p1[1]))
    ax.annotate(text, xy=mid, xytext=offset, textcoords="offset points", ha="center",
                va="center", rotation=90.0 if vertical else 0.0, fontsize=8.0, zorder=5,
                bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": "none", "alpha": 0.85})


def _metric(metrics: Mapping[str, float], key: str) -> float | None:
    value = metrics.get(key)
    return abs(float(value)) if value is not None and math.isfinite(float(value)) else None


def _annotate_turning(ax: Axes, ds: xr.Dataset, i0: int, metrics: Mapping[str, float]) -> None:
    """Advance, transfer and tactical diameter as dimension lines from the rudder-order point.

    Lengths come from ``metrics`` (in L_pp); the heights of the 90 deg and 180 deg points
    are read off the track. Dimensions sit on the side away from the turn.
    """
    L, t = _attr_float(ds, "L_pp"), _time(ds)
    x, y = (np.asarray(ds[k].values, dtype=float) / L for k in ("x", "y"))
    dpsi = np.asarray(ds["psi"].values, dtype=float) - float(ds["psi"][i0])
    side = 1.0 if dpsi[-1] >= 0.0 else -1.0  # +1 starboard turn
    x0, y0 = x[i0], y[i0]
    advance, transfer, tactical = (_metric(metrics, k) for k in
                                   ("advance_L", "transfer_L", "tactical_diameter_L"))
    if advance is not None:
        y_dim = y0 - side * 0.45
        _dimension(ax, (y_dim, x0), (y_dim, x0 + advance), f"advance {advance:.2f} L",
                   vertical=True, offset=(-side * 9.0, 0.0))
        ax.plot([y_dim - side * 0.08, y0], [x0 + advance] * 2, ls=":", c="0.3", lw=0.7)
        ax.plot([y_dim - side * 0.08, y0], [x0] * 2, ls=":", c="0.3", lw=0.7)
        if transfer is not None:
            _dimension(ax, (y0, x0 + advance), (y0 + side * transfer, x0 + advance),
                       f"transfer {transfer:.2f} L", vertical=False, offset=(0.0, 8.0))
    if tactical is not None:
        t180 = _crossing(t, dpsi, math.pi)
        if t180 is not None:
            x180 = float(np.interp(t180, t, x))
        else:  # the record stops short of 180 deg: put the line through the widest point
            x180 = float(x[int(np.argmax(np.abs(y - y0)))])
        _dimension(ax, (y0, x180), (y0 + side * tactical, x180),
                   f"tactical diameter {tactical:.2f} L", vertical=False, offset=(0.0, -8.0))


def _draw_trajectory(ax: Axes, ds: xr.Dataset, *, n_outlines: int,
                     metrics: Mapping[str, float] | None, title: bool = True) -> None:
    _require(ds, ("x", "y", "psi"))
    L, B = _attr_float(ds, "L_pp"), _attr_float(ds, "B")
    x, y = (np.asarray(ds[k].values, dtype=float) / L for k in ("x", "y"))
    i0 = _order_index(ds)
    _draw_hulls(ax, ds, L, B, n_outlines)
    ax.plot(y, x, color=_COLOURS[0], lw=1.5, zorder=3, label="midship track")
    ax.axvline(y[i0], color="0.45", ls="--", lw=0.8, zorder=1, label="original course")
    t0 = float(_time(ds)[i0])
    ax.plot([y[i0]], [x[i0]], ls="none", marker="o", ms=6.0, mfc=_COLOURS[1], mec="white",
            mew=0.8, zorder=6, label=f"rudder order (t = {t0:.0f} s)")
    if metrics:
        _annotate_turning(ax, ds, i0, metrics)
    ax.set_xlabel("y / L_pp")
    ax.set_ylabel("x / L_pp")
    ax.set_aspect("equal", adjustable="datalim")
    ax.margins(0.06)
    ax.legend(loc="best", framealpha=0.9)
    if title and _title(ds):
        ax.set_title(_title(ds))


def plot_trajectory(ds: xr.Dataset, *, ax: Axes | None = None, n_outlines: int = 12,
                    metrics: Mapping[str, float] | None = None,
                    save: str | os.PathLike[str] | None = None) -> Figure:
    """Figure of the midship track with the hull drawn to scale along it (one axes).

    Horizontal axis y / L_pp (to starboard, right), vertical x / L_pp (original course, up),
    equal aspect. The hull outline (:func:`hull_outline` with attrs ``L_pp``, ``B``) is drawn
    at ``n_outlines`` instants evenly spaced in distance run (first and last sample included),
    rotated by psi; an instant whose midship point lies within 0.75 L_pp of an outline
    already drawn (e.g. on a second loop) is skipped. The rudder-order point is marked
    (attrs ``t_order``; else the first change of ``delta_order`` or ``delta``).

    Args:
        ds: simulation result with x, y, psi [m, m, rad] and attrs L_pp, B [m].
        ax: axes to draw into (its figure is returned); a new figure if None.
        n_outlines: number of hull outlines (0 for none).
        metrics: turning-circle keys ``advance_L``, ``transfer_L``, ``tactical_diameter_L``
            [L_pp]; those present are drawn as dimension lines.
        save: path to write the figure to (.png, .pdf, .svg), atomically.
    """
    with _style():
        if ax is None:
            fig: Figure = _new_figure(6.0, 6.0)
            ax = fig.add_subplot()
        _draw_trajectory(ax, ds, n_outlines=n_outlines, metrics=metrics)
    return _finish(_root_figure(ax), save)


def _series_names(ds: xr.Dataset, variables: Sequence[str] | None) -> tuple[str, ...]:
    """Panels to draw: ``variables`` (all required) or the defaults present in ``ds``."""
    if variables is None:
        names = tuple(n for n in DEFAULT_TIME_SERIES if n in ds)
        if not names:
            raise KeyError(f"dataset has none of the default panels {DEFAULT_TIME_SERIES}")
        return names
    names = tuple(variables)
    if not names:
        raise ValueError("variables must name at least one data variable")
    _require(ds, names)
    return names


def _speed_ratio_axis(ax: Axes, ds: xr.Dataset, factor: float) -> None:
    """Right-hand U / U_0 scale on a speed panel drawn in display units (factor display/SI)."""
    u0 = float(ds.attrs.get("U_0", float("nan")))
    if not (math.isfinite(u0) and u0 > 0.0):
        return
    u0_display = u0 * factor

    def to_ratio(speed: Any) -> Any:
        return np.asarray(speed, dtype=float) / u0_display

    def to_speed(ratio: Any) -> Any:
        return np.asarray(ratio, dtype=float) * u0_display

    sec = ax.secondary_yaxis("right", functions=(to_ratio, to_speed))
    sec.set_ylabel("$U / U_0$ [-]")


def _draw_time_series(fig: Figure | SubFigure, ds: xr.Dataset,
                      names: Sequence[str]) -> list[Axes]:
    t = _time(ds)
    axes = list(fig.subplots(len(names), 1, sharex=True, squeeze=False)[:, 0])
    for k, (ax, name) in enumerate(zip(axes, names, strict=True)):
        series = _display(ds, name)
        ax.plot(t, series.values, color=_COLOURS[k % len(_COLOURS)], label=_symbol(name))
        if name == "delta" and "delta_order" in ds:
            order = _display(ds, "delta_order")
            ax.plot(t, order.values, color="0.35", ls="--", lw=1.0, label="order")
            ax.legend(loc="best", ncols=2)
        if name == "U" and series.unit == "kn":
            _speed_ratio_axis(ax, ds, series.factor)
        ax.set_ylabel(series.label)
        ax.set_xlim(t[0], t[-1])
    axes[-1].set_xlabel("t [s]")
    fig.align_ylabels(axes)
    return axes


def plot_time_series(ds: xr.Dataset, *, variables: Sequence[str] | None = None,
                     save: str | os.PathLike[str] | None = None) -> Figure:
    """Figure of stacked panels against time, one variable each, in display units.

    Conversions (via :mod:`shipsim.units`): rad -> deg, rad/s -> deg/s, m/s -> kn (speed
    ``U`` also on a right-hand U / U_0 scale when attrs ``U_0`` is set), 1/s -> rpm,
    N -> kN, N m -> kN m. The rudder panel also shows ``delta_order`` when present.

    Args:
        ds: simulation result with coordinate ``time`` [s].
        variables: data variables to draw, top to bottom (each must exist). None draws
            :data:`DEFAULT_TIME_SERIES` (U, beta, r, delta, psi, n), skipping absent ones.
        save: path to write the figure to (.png, .pdf, .svg), atomically.
    """
    names = _series_names(ds, variables)
    with _style():
        fig = _new_figure(6.5, 0.8 + 1.3 * len(names))
        _draw_time_series(fig, ds, names)
        title = _title(ds)
        if title:
            fig.suptitle(title)
    return _finish(fig, save)


def plot_zigzag(ds: xr.Dataset, *, save: str | os.PathLike[str] | None = None) -> Figure:
    """Classic zig-zag chart (one axes): heading psi and rudder angle delta [deg] vs time.

    The heading check lines +-attrs ``zigzag_heading`` [rad] (else ``manoeuvre_heading``, as
    recorded by :mod:`shipsim.result`) are drawn when given; the ordered rudder angle
    ``delta_order`` is drawn thin when present.

    Args:
        ds: simulation result with psi, delta [rad] and coordinate ``time`` [s].
        save: path to write the figure to (.png, .pdf, .svg), atomically.
    """
    _require(ds, ("psi", "delta"))
    t = _time(ds)
    check_rad = next((float(ds.attrs[k]) for k in ("zigzag_heading", "manoeuvre_heading")
                      if k in ds.attrs), None)
    with _style():
        fig = _new_figure(7.0, 4.0)
        ax = fig.add_subplot()
        ax.axhline(0.0, color="0.2", lw=0.6)
        if check_rad is not None:
            check = rad_to_deg(abs(check_rad))
            for sign in (1.0, -1.0):
                ax.axhline(sign * check, color="0.4", ls=":", lw=1.0,
                           label=f"heading check \u00b1{check:g} deg" if sign > 0 else None)
        ax.plot(t, _display(ds, "psi").values, color=_COLOURS[0], label=r"heading $\psi$")
        ax.plot(t, _display(ds, "delta").values, color=_COLOURS[1], ls="--",
                label=r"rudder angle $\delta$")
        if "delta_order" in ds:
            ax.plot(t, _display(ds, "delta_order").values, color=_COLOURS[1], lw=0.6,
                    alpha=0.6, label=r"rudder order $\delta_\mathrm{order}$")
        ax.set_xlim(t[0], t[-1])
        ax.set_xlabel("t [s]")
        ax.set_ylabel(r"$\psi$, $\delta$ [deg]")
        fig.legend(loc="outside lower center", ncols=4, frameon=False)
        title = _title(ds)
        if title:
            ax.set_title(title)
    return _finish(fig, save)


def _branches(values: np.ndarray) -> list[np.ndarray]:
    """Split run order into monotonic stretches; a reversal point belongs to both sides."""
    idx = np.arange(values.size)
    if values.size < 3:
        return [idx]
    direction = np.sign(np.diff(values))
    cuts = [0]
    current = 0.0
    for i, d in enumerate(direction):
        if d != 0.0 and current != 0.0 and d != current:
            cuts.append(i)
        if d != 0.0:
            current = d
    cuts.append(values.size - 1)
    return [idx[a:b + 1] for a, b in zip(cuts[:-1], cuts[1:], strict=True)]


def plot_spiral(delta: Sequence[float] | np.ndarray, r_prime: Sequence[float] | np.ndarray,
                *, title: str | None = None,
                save: str | os.PathLike[str] | None = None) -> Figure:
    """Spiral-test chart (one axes): steady nondimensional yaw rate r' vs rudder angle.

    Points are joined by arrows in run order; each monotonic stretch of delta (a branch,
    e.g. starboard-to-port then port-to-starboard) has its own colour and marker, so a
    hysteresis loop of a directionally unstable ship shows as two separate branches.

    Args:
        delta: rudder angles in run order [rad].
        r_prime: steady r' = r L_pp / U [-] at each rudder angle.
        title: axes title.
        save: path to write the figure to (.png, .pdf, .svg), atomically.
    """
    d = np.asarray(delta, dtype=float).ravel() * _DEG_PER_RAD
    rp = np.asarray(r_prime, dtype=float).ravel()
    if d.size != rp.size or d.size == 0:
        raise ValueError(f"delta and r_prime need the same non-zero length ({d.size}, {rp.size})")
    markers = ("o", "s", "^", "D", "v")
    with _style():
        fig = _new_figure(5.5, 4.5)
        ax = fig.add_subplot()
        ax.axhline(0.0, color="0.2", lw=0.6)
        ax.axvline(0.0, color="0.2", lw=0.6)
        for k, idx in enumerate(_branches(d)):
            colour = _COLOURS[k % len(_COLOURS)]
            way = "decreasing" if d[idx[-1]] < d[idx[0]] else "increasing"
            ax.plot(d[idx], rp[idx], ls="none", marker=markers[k % len(markers)], ms=4.5,
                    color=colour, label=rf"branch {k + 1}: $\delta$ {way}")
            for a, b in zip(idx[:-1], idx[1:], strict=True):
                ax.annotate("", xy=(d[b], rp[b]), xytext=(d[a], rp[a]), arrowprops={
                    "arrowstyle": "-|>", "color": colour, "lw": 0.9, "shrinkA": 3.0,
                    "shrinkB": 3.0, "mutation_scale": 8.0})
        ax.plot([d[0]], [rp[0]], ls="none", marker="o", ms=9.0, mfc="none", mec="0.1",
                label="start")
        ax.set_xlabel(r"$\delta$ [deg]")
        ax.set_ylabel(r"$r' = r\,L_\mathrm{pp}/U$ [-]")
        ax.legend(loc="best")
        if title:
            ax.set_title(title)
    return _finish(fig, save)


#: Panels of :func:`plot_forces`: resultant symbol and its components.
_FORCE_PANELS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("X", ("X_H", "X_P", "X_R")), ("Y", ("Y_H", "Y_R")), ("N", ("N_H", "N_R")))


def plot_forces(ds: xr.Dataset, *, save: str | os.PathLike[str] | None = None) -> Figure:
    """Figure of hull, propeller and rudder forces against time, in three panels.

    Surge X_H, X_P, X_R [kN]; sway Y_H, Y_R [kN]; yaw N_H, N_R [kN m] about midship; each
    panel also shows the sum of its components. Absent components (e.g. no propeller) are
    skipped; a panel with none of its components raises KeyError.

    Args:
        ds: simulation result with the force variables [N, N m] and coordinate ``time``.
        save: path to write the figure to (.png, .pdf, .svg), atomically.
    """
    t = _time(ds)
    for head, names in _FORCE_PANELS:
        if not any(n in ds for n in names):
            raise KeyError(f"dataset has none of the {head} components {names}")
    with _style():
        fig = _new_figure(7.0, 6.0)
        axes = fig.subplots(3, 1, sharex=True)
        for ax, (head, names) in zip(axes, _FORCE_PANELS, strict=True):
            present = [n for n in names if n in ds]
            total = np.zeros_like(t)
            for k, name in enumerate(present):
                series = _display(ds, name)
                ax.plot(t, series.values, color=_COLOURS[k], label=_symbol(name))
                total = total + series.values
            if len(present) > 1:
                ax.plot(t, total, color="0.1", lw=0.9, ls="--", label="sum")
            ax.set_ylabel(f"${head}$ [{_display(ds, present[0]).unit}]")
            ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
            ax.set_xlim(t[0], t[-1])
        axes[-1].set_xlabel("t [s]")
        fig.align_ylabels(axes)
        title = _title(ds)
        if title:
            fig.suptitle(title)
    return _finish(fig, save)


def plot_result(ds: xr.Dataset, *, metrics: Mapping[str, float] | None = None,
                save: str | os.PathLike[str] | None = None) -> Figure:
    """The default report figure for a run, chosen by attrs ``manoeuvre_kind``.

    ``'turning_circle'``: trajectory (left, with ``metrics`` dimensions if given) and the
    default time series (right) on one figure; ``'zigzag'``: :func:`plot_zigzag`; anything
    else or absent: :func:`plot_time_series` with its default panels.

    Args:
        ds: simulation result.
        metrics: turning-circle metrics for :func:`plot_trajectory` (ignored otherwise).
        save: path to write the figure to (.png, .pdf, .svg), atomically.
    """
    kind = ds.attrs.get("manoeuvre_kind")
    if kind == "zigzag":
        return plot_zigzag(ds, save=save)
    if kind != "turning_circle":
        return plot_time_series(ds, save=save)
    names = _series_names(ds, None)
    with _style():
        fig = _new_figure(12.0, max(7.0, 0.6 + 1.1 * len(names)))
        subs: Any = fig.subfigures(1, 2, width_ratios=(1.15, 1.0))
        left, right = subs[0], subs[1]
        _draw_trajectory(left.add_subplot(), ds, n_outlines=12, metrics=metrics, title=False)
        _draw_time_series(right, ds, names)
        title = _title(ds)
        if title:
            fig.suptitle(title, fontsize=11.0)
    return _finish(fig, save)
