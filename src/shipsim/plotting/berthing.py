"""The plan view of an automatic berthing run (:func:`shipsim.control.berthing.berthing`;
re-exported there): course, waypoints, track, hull outlines, berth and quay line."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from shipsim.engine.state import I_PSI, I_X, I_Y
from shipsim.plotting.base import _finish, _new_figure, _style, hull_outline

if TYPE_CHECKING:
    from shipsim.control.berthing import BerthingRun

__all__ = ["plot_berthing"]


def plot_berthing(run: BerthingRun, *, save: str | Path | None = None,
                  n_outlines: int = 10) -> Any:
    """Plan view of a berthing run: the designated course and its waypoints, the midship
    track, hull outlines along it, the berth outline and the quay line (y_0 to the right,
    x_0 up, metres)."""
    v, b = run.vessel, run.berth
    st = run.raw.states
    hx, hy = hull_outline(v.L_pp, v.particulars["B"])
    with _style():
        fig = _new_figure(7.0, 7.0)
        ax = fig.add_subplot(1, 1, 1)
        ax.plot(run.course[:, 1], run.course[:, 0], "--", color="0.5", lw=1.0,
                label="designated course")
        ax.plot(run.waypoints[:, 1], run.waypoints[:, 0], "o", color="0.5", ms=4)
        ax.plot(st[:, I_Y], st[:, I_X], color="C0", lw=1.5, label="midship track")
        idx = np.unique(np.linspace(0, len(st) - 1, n_outlines).astype(int))
        for i in idx:
            c, sn = math.cos(st[i, I_PSI]), math.sin(st[i, I_PSI])
            ax.plot(st[i, I_Y] + sn * hx + c * hy, st[i, I_X] + c * hx - sn * hy,
                    color="C0", lw=0.7)
        c, sn = math.cos(b.heading), math.sin(b.heading)
        ax.plot(b.y + sn * hx + c * hy, b.x + c * hx - sn * hy, color="C3", lw=1.2,
                ls=":", label="berth")
        q = np.array([b.x, b.y]) + b.quay_offset(v.particulars["B"]) * b.normal
        ends = np.array([q - 1.0 * v.L_pp * b.tangent, q + 1.0 * v.L_pp * b.tangent])
        ax.plot(ends[:, 1], ends[:, 0], color="k", lw=3.0, label="quay line")
        m = run.metrics
        ax.set_title(f"{v.name}: berthing, "
                     f"{'alongside' if m['alongside'] else 'NOT alongside'} "
                     f"after {m['time_s']:.0f} s")
        ax.set_xlabel("y_0 [m]")
        ax.set_ylabel("x_0 [m]")
        ax.set_aspect("equal", adjustable="datalim")
        ax.legend(loc="best", framealpha=0.9)
    return _finish(fig, save)
