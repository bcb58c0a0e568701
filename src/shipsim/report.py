"""``shipsim demo``: the standard manoeuvres of one vessel, written as a report folder.

The folder holds ``report.md`` (conditions, the vessel's sources and caveats, metrics, the IMO
MSC.137(76) table with margins), ``metrics.json``, one PNG figure and one NetCDF time series
per run, and the short manoeuvring booklet of :mod:`shipsim.booklet` (turning at full and
half ahead, stopping, zig-zags, acceleration: ``booklet.html``, ``booklet.json``,
``pilot_card.png``, ``wheelhouse_poster.png``; ``shipsim booklet`` writes the whole one).
Every file is written
atomically (temporary file, then rename), so an interrupted demo never leaves a half-written
file; existing files are replaced only when their new version is complete.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from shipsim import units
from shipsim._io import atomic_path
from shipsim.engine.core import (
    FAST_MODE_MARGIN,
    SHAFT_TRANSIENT_SPEED,
    SHAFT_TRANSIENT_TAUS,
    STEPS_PER_LU,
)
from shipsim.environment import Environment
from shipsim.manoeuvres.harbour import backing, lateral_shift, short_turn, stopping
from shipsim.manoeuvres.standard import Manoeuvre, Side, turning_circle, zigzag
from shipsim.metrics import standard as mt
from shipsim.result import Result
from shipsim.simulation import Simulation
from shipsim.vessel.loader import Vessel, load_vessel

__all__ = ["demo", "standard_runs"]


def standard_runs(max_angle: float | None = None) -> dict[str, Manoeuvre]:
    """The IMO MSC.137(76) manoeuvres, each to both sides: 35 deg turning circles and the
    10/10 and 20/20 zig-zags, keyed by a file-name stem; with ``max_angle`` [rad] (a vessel
    whose rudder stops short of an angle) each rudder angle is at most the vessel's limit,
    as the CLI's defaults are (the stems keep the standard's names)."""
    lim = math.inf if max_angle is None else max_angle
    runs: dict[str, Manoeuvre] = {}
    sides: tuple[Side, Side] = ("starboard", "port")
    for side in sides:
        runs[f"turning_35_{side}"] = turning_circle(rudder=min(math.radians(35), lim),
                                                    side=side)
    for a in (10, 20):
        if math.radians(a) > lim * (1.0 + 1e-6):
            continue  # the rudder cannot reach it: no such zig-zag (the report says so)
        for side in sides:
            ang = min(math.radians(a), lim)
            runs[f"zigzag_{a}_{a}_{side}"] = zigzag(rudder=ang, heading=ang, side=side)
    return runs


def harbour_runs(vessel: Vessel) -> dict[str, tuple[Manoeuvre, float | None]]:
    """Harbour manoeuvres the vessel can do (seed 001), keyed by file stem, with the approach
    speed [m/s] (None: the design speed; 0: from rest): a crash stop and backing from rest
    for a four-quadrant propeller with an astern rate, a lateral shift with two thrusters,
    a short turn on twin screws."""
    runs: dict[str, tuple[Manoeuvre, float | None]] = {}
    prop = vessel.propeller
    if prop.model == "four-quadrant" and (prop.get("n_astern") or 0.0) > 0.0:
        runs["crash_stop"] = (stopping(), None)
        runs["backing"] = (backing(), 0.0)
    if len(vessel.thrusters) == 2:
        runs["lateral_shift_starboard"] = (lateral_shift(side="starboard"), 0.0)
    if (prop.get("shafts") or 1.0) == 2.0 and prop.get("n_astern"):
        rate = 0.5 * min(prop["n_astern"], prop["n_max"])
        runs["short_turn_twin"] = (short_turn(mode="twin", rate=rate), 0.0)
    return runs


def _write_text(path: Path, text: str) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")


def demo(*, vessel: str, out: Path, depth: float | None = None) -> Path:
    """Run :func:`standard_runs` on ``vessel`` at its design approach speed and self-propulsion
    rate (in water of ``depth`` [m]: the speed that rate holds there; None: deep water);
    write the report folder ``out``; return it. A run that grounds withholds the verdicts."""
    out.mkdir(parents=True, exist_ok=True)
    results: dict[str, Result] = {}
    first: Simulation | None = None
    v = load_vessel(vessel)
    plan: dict[str, tuple[Manoeuvre, float | None]] = {
        stem: (man, None) for stem, man in standard_runs(v.rudder["max_angle"]).items()}
    plan.update(harbour_runs(v))
    for stem, (man, speed) in plan.items():
        sim = Simulation(v, man, speed=speed, environment=Environment(depth=depth))
        first = first or sim
        res = sim.run()
        results[stem] = res
        res.to_netcdf(out / f"{stem}.nc")
        res.plot(save=out / f"{stem}.png")
    assert first is not None
    per_run = {k: {kk: vv for kk, vv in r.metrics().items() if kk != "imo"}
               for k, r in results.items()}
    grounded = [k for k, r in results.items() if r.grounding is not None]
    if grounded:  # no verdict on a grounded run
        imo_out = {"withheld": f"grounded: {', '.join(grounded)}"}
        _write_text(out / "metrics.json", json.dumps({"imo": imo_out, "runs": per_run},
                                                     indent=2))
        _write_text(out / "report.md", _markdown(first, per_run, {}, [], depth))
        return out
    raw: dict[str, Any] = {k: results[k].standard_metrics() for k in standard_runs(
        v.rudder["max_angle"])}
    L, V = first.model.vessel.L_pp, first.approach_speed
    imo = mt.imo_criteria(
        L=L, V=V, turning=[raw["turning_35_starboard"], raw["turning_35_port"]],
        zigzag_10=[raw["zigzag_10_10_starboard"], raw["zigzag_10_10_port"]],
        zigzag_20=([raw["zigzag_20_20_starboard"], raw["zigzag_20_20_port"]]
                   if "zigzag_20_20_starboard" in raw else None),
        initial_turning=[raw["zigzag_10_10_starboard"], raw["zigzag_10_10_port"]])
    _write_text(out / "metrics.json", json.dumps({"imo": imo, "runs": per_run}, indent=2))
    booklet = (_short_booklet(vessel, out) if depth is None else [
        "The short booklet is written for deep water only: make one in this depth "
        f"with shipsim booklet --vessel {vessel} --depths {depth:g}.", ""])
    _write_text(out / "report.md", _markdown(first, per_run, imo, booklet, depth))
    return out


def _short_booklet(vessel: str, out: Path) -> list[str]:
    """Write the short booklet into ``out``; the report's lines about it."""
    from shipsim.booklet.build import collect
    from shipsim.booklet.output import write_all

    data = collect(vessel, out=out, short=True)
    files = write_all(data, out, pdf=False)
    lines = ["## Manoeuvring booklet (short)", "",
             f"Pilot card `{files['pilot_card_png'].name}`, wheelhouse poster "
             f"`{files['wheelhouse_poster_png'].name}`, booklet `{files['html'].name}` (numbers "
             f"in `{files['json'].name}`, each case with the command that reproduces it). "
             "`shipsim booklet` adds the Williamson turn, course keeping in wind, the minimum "
             "speed for course keeping, thrusters and depths.", "",
             f"![wheelhouse poster]({files['wheelhouse_poster_png'].name})", ""]
    missing = [u for u in data.ctx.unavailable if u.section != "short booklet"]
    if missing:
        lines += ["Not provided:", ""] + [f"- {u.section}: {u.what}: {u.reason}"
                                          for u in missing] + [""]
    return lines


def _engine_line(sim: Simulation) -> str:
    v = sim.model.vessel
    if v.propeller.model == "none":
        return "- no propeller: a perturbation model about its nominal speed"
    src = v.operating.get("n_P")
    line = (f"- propeller at {units.rps_to_rpm(sim.approach_rate):.2f} rpm, the self-propulsion "
            "point at V found by root finding"
            + (f" (source value {units.rps_to_rpm(src):.2f} rpm)" if src is not None else ""))
    if sim.approach_fuel is not None:
        line += (f"; fuel flow held at {sim.approach_fuel:.4g} kg/s "
                 f"({units.kgs_to_lbh(sim.approach_fuel):.0f} lb/h), the flow that holds V")
    return line


def _fmt(v: Any) -> str:
    if v is None:
        return "-"
    return f"{v:.3f}" if isinstance(v, float) else str(v)


def _markdown(sim: Simulation, per_run: dict[str, dict[str, Any]],
              imo: dict[str, Any], booklet: list[str], depth: float | None = None) -> str:
    v = sim.model.vessel
    speed_note = ("the vessel's design approach speed" if depth is None else
                  "the speed its deep-water self-propulsion rate holds in this depth")
    lines = [
        f"# shipsim report: {v.name}", "", v.title, "",
        f"- vessel file: `{v.path}` (sha256 `{v.sha256[:16]}...`); sources: {v.sources}",
        f"- caveats: {v.notes or 'none stated in the vessel file'}",
        f"- L_pp = {v.L_pp:g} m, B = {v.particulars['B']:g} m, d = {v.particulars['d']:g} m",
        f"- approach speed V = {units.ms_to_knots(sim.approach_speed):.2f} kn "
        f"({sim.approach_speed:.3f} m/s), {speed_note}; IMO asks for the "
        "test speed (at least 90 % of the speed at 85 % MCR)",
        *([] if depth is None else [
            f"- water depth {depth:g} m (h/d = {depth / v.particulars['d']:.3g}): "
            f"shallow-water corrections, squat ({sim.squat_method}), trim and UKC along "
            "every run (min_ukc_m below)"]),
        _engine_line(sim),
        f"- RK4 step {sim.dt:.4g} s ({_step_note(sim)}); model: hull {v.hull.model}, "
        f"propeller {v.propeller.model}, rudder {v.rudder.model}", "",
        "## IMO MSC.137(76)", "", "| criterion | value | limit | unit | margin | verdict |",
        "|---|---|---|---|---|---|",
    ]
    for name, e in imo.items():
        if name == "conditions":
            continue
        verdict = "n/a" if e["pass"] is None else ("pass" if e["pass"] else "**FAIL**")
        lines.append(f"| {name} | {_fmt(e['value'])} | {_fmt(e['limit'])} | {e['unit']} | "
                     f"{_fmt(e['margin'])} | {verdict} |")
    if "conditions" in imo:
        c = imo["conditions"]
        lines += ["", f"L/V = {c['L_over_V_s']:.2f} s; worst side judged.", ""]
    else:
        lines += ["", "No verdict: a run grounded (its metrics say where and when).", ""]
    lines += booklet
    for stem, m in per_run.items():
        lines += [f"## {stem.replace('_', ' ')}", "", f"![{stem}]({stem}.png)", "",
                  "| quantity | value |", "|---|---|"]
        lines += [f"| {k} | {_fmt(val)} |" for k, val in m.items()]
        lines += ["", f"Time series: `{stem}.nc` (NetCDF, load with "
                  "`shipsim.Result.from_netcdf`).", ""]
    return "\n".join(lines) + "\n"


def _step_note(sim: Simulation) -> str:
    """Where the run's step comes from: given, or the vessel's default
    (BoundModel.default_step: L_pp / max(V, U_0) / STEPS_PER_LU, at most FAST_MODE_MARGIN of
    RK4's stability limit of the fastest mode not solved in closed form, and for a plant-driven
    run from below SHAFT_TRANSIENT_SPEED U_0 at most SHAFT_TRANSIENT_TAUS shaft time
    constants)."""
    if sim.options.dt is not None:
        return "given"
    note = (f"default: L_pp/max(V, U_0)/{STEPS_PER_LU:g}, at most {FAST_MODE_MARGIN:g} of "
            "RK4's stability limit of the fastest mode")
    if sim.model.vessel.machinery is not None and (
            sim.approach_speed < SHAFT_TRANSIENT_SPEED * sim.model.vessel.U_0):
        note += f" and {SHAFT_TRANSIENT_TAUS:g} shaft time constants"
    return note
