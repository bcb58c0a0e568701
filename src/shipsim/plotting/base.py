"""What every shipsim figure shares: the display units and style, a new Agg figure, the
atomic save, the dataset helpers, and the plan-view hull outline (re-exported by
:mod:`shipsim.plotting.figures`). matplotlib is imported inside the functions."""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from shipsim._io import atomic_path
from shipsim.engine.state import AUX_FIELDS, STATE_FIELDS
from shipsim.units import ms_to_knots, rad_to_deg, rps_to_rpm

if TYPE_CHECKING:
    import xarray as xr
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

_DEG_PER_RAD: float = rad_to_deg(1.0)  # [deg/rad], from shipsim.units
_KN_PER_MS: float = ms_to_knots(1.0)  # [kn/(m/s)], from shipsim.units
_RPM_PER_RPS: float = rps_to_rpm(1.0)  # [rpm/(rev/s)], from shipsim.units
_KN_PER_N: float = 1.0e-3  # [kN/N], SI prefix kilo (not in shipsim.units; local)

#: SI unit of a variable -> (display unit, factor display/SI).
_DISPLAY_UNITS: dict[str, tuple[str, float]] = {
    "rad": ("deg", _DEG_PER_RAD), "rad/s": ("deg/s", _DEG_PER_RAD), "m/s": ("kn", _KN_PER_MS),
    "1/s": ("rpm", _RPM_PER_RPS), "N": ("kN", _KN_PER_N), "N m": ("kN m", _KN_PER_N),
}

#: Units assumed when a variable carries no ``units`` attribute (SI, from shipsim.engine.state).
_SI_UNITS: dict[str, str] = {
    **{name: unit for name, unit, _ in STATE_FIELDS},
    **{name: unit for name, unit, _ in AUX_FIELDS},
    "U": "m/s", "beta": "rad", "delta_order": "rad",
}

_GREEK = {"alpha", "beta", "delta", "psi", "chi", "phi"}

#: Report style, applied while a figure is drawn (sizes in pt).
_STYLE: Any = {
    "font.size": 9.0, "axes.titlesize": 10.0, "axes.labelsize": 9.0, "legend.fontsize": 8.0,
    "xtick.labelsize": 8.0, "ytick.labelsize": 8.0, "lines.linewidth": 1.4,
    "axes.grid": True, "grid.color": "0.85", "grid.linewidth": 0.6,
}
_COLOURS = ("#1f4e79", "#c0392b", "#2e8b57", "#8e44ad", "#d68910", "#5d6d7e")
_SAVE_DPI = 200.0  # [dots per inch] for raster output; report quality at 6-7 in width
_SAVE_FORMATS = {".png": "png", ".pdf": "pdf", ".svg": "svg"}


def _style() -> Any:
    """A matplotlib ``rc_context`` with the report style."""
    import matplotlib

    return matplotlib.rc_context(_STYLE)


def _new_figure(width_in: float, height_in: float) -> Figure:
    """A constrained-layout Figure on an Agg canvas, not registered with pyplot."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width_in, height_in), layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _save(fig: Figure, path: str | os.PathLike[str]) -> None:
    """Write ``fig`` to ``path`` atomically (temporary file in the same folder, os.replace)."""
    target = Path(path)
    fmt = _SAVE_FORMATS.get(target.suffix.lower())
    if fmt is None:
        raise ValueError(f"cannot save {target}: suffix must be one of {sorted(_SAVE_FORMATS)}")
    with atomic_path(target) as tmp, open(tmp, "wb") as fh:
        fig.savefig(fh, format=fmt, dpi=_SAVE_DPI)
        fh.flush()
        os.fsync(fh.fileno())


def _finish(fig: Figure, save: str | os.PathLike[str] | None) -> Figure:
    if save is not None:
        _save(fig, save)
    return fig


def _root_figure(ax: Axes) -> Figure:
    """The top-level Figure of ``ax`` (through any SubFigure)."""
    parent: Any = ax.figure
    return parent.figure if parent.figure is not None else parent  # type: ignore[no-any-return]


def _title(ds: xr.Dataset) -> str:
    parts = [str(ds.attrs[k]) for k in ("vessel", "manoeuvre") if ds.attrs.get(k)]
    return " \u2014 ".join(parts)


def _require(ds: xr.Dataset, names: Sequence[str]) -> None:
    missing = [n for n in names if n not in ds]
    if missing:
        raise KeyError(f"dataset lacks variable(s) {missing}; has {sorted(map(str, ds))}")


def _attr_float(ds: xr.Dataset, key: str) -> float:
    if key not in ds.attrs:
        raise KeyError(f"dataset attribute {key!r} is required for this figure")
    return float(ds.attrs[key])


def _symbol(name: str) -> str:
    """Mathtext symbol for a variable name: 'beta' -> r'$\\beta$', 'X_H' -> '$X_\\mathrm{H}$'."""
    head, _, tail = name.partition("_")
    head = f"\\{head}" if head in _GREEK else head
    return f"${head}_\\mathrm{{{tail}}}$" if tail else f"${head}$"


class _Series(NamedTuple):
    """One variable converted for display: values, display unit, label, factor display/SI."""

    values: np.ndarray
    unit: str
    label: str
    factor: float


def _display(ds: xr.Dataset, name: str) -> _Series:
    """Convert variable ``name`` to its display unit (deg, deg/s, kn, rpm, kN, kN m)."""
    si_unit = str(ds[name].attrs.get("units", _SI_UNITS.get(name, "")))
    unit, factor = _DISPLAY_UNITS.get(si_unit, (si_unit, 1.0))
    values = np.asarray(ds[name].values, dtype=float) * factor
    label = f"{_symbol(name)} [{unit}]" if unit else _symbol(name)
    return _Series(values, unit, label, factor)


def _time(ds: xr.Dataset) -> np.ndarray:
    return np.asarray(ds["time"].values, dtype=float)


_BOW_FRACTION = 0.20  # forward part of L_pp over which the waterline closes to a point [-]
_STERN_FRACTION = 0.10  # aft part of L_pp over which the waterline rounds in [-]
_TRANSOM_HALF_WIDTH = 0.60  # transom half-breadth / (B/2) [-]; a typical full-form transom


def hull_outline(L: float, B: float, *, n_points: int = 24) -> tuple[np.ndarray, np.ndarray]:
    """Plan-view waterline outline of a simple hull in body axes, as a closed polygon.

    Body axes: origin at midship, x forward, y to starboard [m]. The outline spans
    x in [-L/2, L/2] and y in [-B/2, B/2] exactly: a bow closing to a point over the forward
    20 % of L (half-breadth B/2 (1 - s^2), s = 0 at the shoulder, 1 at the stem), a parallel
    middle body, and a stern rounding in over the aft 10 % to a transom of 60 % of the beam.
    The polygon starts at the stem, runs aft along the starboard side, across the transom and
    forward along the port side; its last point repeats the first.

    Args:
        L: length between perpendiculars [m], > 0.
        B: breadth [m], > 0.
        n_points: points on each curved segment (bow, stern) per side.

    Returns:
        ``(xs, ys)`` body-axis coordinates [m].
    """
    if not (L > 0.0 and B > 0.0 and math.isfinite(L) and math.isfinite(B)):
        raise ValueError(f"hull_outline needs finite L > 0 and B > 0, got L={L}, B={B}")
    if n_points < 2:
        raise ValueError(f"n_points must be >= 2, got {n_points}")
    half_l, half_b = 0.5 * L, 0.5 * B
    x_shoulder = half_l - _BOW_FRACTION * L
    x_quarter = -half_l + _STERN_FRACTION * L
    s = np.linspace(1.0, 0.0, n_points)  # stem -> shoulder
    bow_x = x_shoulder + s * (half_l - x_shoulder)
    bow_y = half_b * (1.0 - s**2)
    t = np.linspace(0.0, 1.0, n_points)  # quarter -> transom
    stern_x = x_quarter - t * (x_quarter + half_l)
    stern_y = half_b * (_TRANSOM_HALF_WIDTH + (1.0 - _TRANSOM_HALF_WIDTH) * np.sqrt(1.0 - t**2))
    star_x, star_y = np.concatenate([bow_x, stern_x]), np.concatenate([bow_y, stern_y])
    return np.concatenate([star_x, star_x[::-1]]), np.concatenate([star_y, -star_y[::-1]])
