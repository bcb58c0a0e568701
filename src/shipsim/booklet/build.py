"""Plan and run every case of the booklet (IMO A.601(15) Appendix 2-4 as far as the vessel's
data allow) and collect them, with the IMO MSC.137(76) verdicts and what cannot be provided.

Engine settings come from the vessel's ``[telegraph]`` (the steady speed at each from the
bound model); the IMO verdicts from the standard tests at the vessel's design approach speed
U_0 (the test speed of the vessel file: 35 deg turning circles, 10/10 and 20/20 zig-zags, the
full astern crash stop), each a case of its own.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from shipsim import __version__, units
from shipsim._io import atomic_path
from shipsim.booklet import depth as depthmod
from shipsim.booklet import keeping
from shipsim.booklet import thrusters as thrustmod
from shipsim.booklet import wind as windmod
from shipsim.booklet.cases import (
    Case,
    Context,
    Setting,
    ahead_settings,
    turning_extras,
    williamson_extras,
)
from shipsim.booklet.williamson import scenario_text, williamson_turn
from shipsim.engine.core import bind
from shipsim.engine.state import I_N
from shipsim.environment import Environment
from shipsim.errors import CapabilityError
from shipsim.manoeuvres.harbour import stopping
from shipsim.manoeuvres.standard import (
    DEFAULT_TIMEOUT_LU,
    FuelOrder,
    Manoeuvre,
    Side,
    acceleration,
    turning_circle,
    zigzag,
)
from shipsim.metrics import standard as mt
from shipsim.result import IMO_STOPPING_L
from shipsim.simulation import check_capabilities
from shipsim.vessel.loader import Vessel, load_vessel

__all__ = ["BookletData", "collect"]

SIDES: tuple[Side, Side] = ("starboard", "port")
#: Turning circles are run at these telegraph settings (when the vessel has them).
TURNING_SETTINGS = ("full_ahead", "half_ahead", "slow_ahead")
#: IMO MSC.137(76) rudder angle of the turning test [deg].
IMO_RUDDER_DEG = 35.0
#: Acceleration from rest lasts this many ship lengths at the full-ahead speed.
ACCELERATION_LU = 80.0
#: Fuel ramp [s] of a plant vessel's acceleration from rest (the CLI's --fuel-ramp).
FUEL_RAMP_S = 10.0


@dataclass
class BookletData:
    """Everything the booklet shows: vessel, settings, cases by section, IMO verdicts,
    wind limits, what is missing, and where the scenario files of the cases were written."""

    vessel: Vessel
    name: str
    formulation: str | None
    settings: dict[str, Setting]
    ctx: Context
    imo: dict[str, Any]
    depths: tuple[float, ...]
    out: Path
    rudder_deg: float
    wind_limits: list[dict[str, Any]] = field(default_factory=list)
    short: bool = False

    @property
    def cases(self) -> list[Case]:
        return self.ctx.cases

    def section(self, name: str) -> list[Case]:
        return self.ctx.section(name)

    def steps(self) -> tuple[float, float]:
        dts = [c.dt_s for c in self.cases if c.dt_s is not None]
        return (min(dts), max(dts)) if dts else (math.nan, math.nan)

    def verdict_line(self) -> str:
        """The IMO MSC.137(76) verdicts in one line."""
        parts = []
        for key, e in self.imo.items():
            if key == "conditions":
                continue
            verdict = "n/a" if e.get("pass") is None else ("pass" if e["pass"] else "FAIL")
            parts.append(f"{key.replace('_', ' ')} {verdict}")
        return "IMO MSC.137(76): " + (", ".join(parts) if parts else "no criterion computed")

    def provenance_line(self) -> str:
        """Model, formulation, step and version, as every page names them."""
        v = self.vessel
        lo, hi = self.steps()
        step = (f"RK4 step {lo:.3g} s" if math.isclose(lo, hi) else
                f"RK4 step {lo:.3g}-{hi:.3g} s (each case's default step)")
        models = ", ".join(f"{fam} {name}" for fam, name in v.models.items())
        return (f"{v.name}: {models}; formulation {v.formulation}; {step}; "
                f"shipsim {__version__}")

    def as_json(self) -> dict[str, Any]:
        v = self.vessel
        sections = SHORT_SECTIONS if self.short else SECTIONS
        return {
            "booklet": "manoeuvring booklet after IMO Res. A.601(15) Appendix 2-4",
            "shipsim_version": __version__,
            "vessel": {"name": v.name, "title": v.title, "file": v.path, "sha256": v.sha256,
                       "sources": v.sources, "notes": v.notes,
                       "formulation": v.formulation, "models": v.models,
                       "particulars": dict(v.particulars),
                       "capabilities": list(v.capabilities),
                       "max_rudder_deg": math.degrees(float(v.rudder["max_angle"]))},
            "computed": {"provenance": self.provenance_line(),
                         "integrator": "rk4 fixed step (per case dt_s)",
                         "water": "deep water" + ("; shallow-water pages at " + ", ".join(
                f"{d:g}" for d in self.depths) + " m" if self.depths else "")},
            "telegraph": {k: {"speed_kn": s.speed_kn, "rpm": s.rpm, "fuel": s.fuel_lbh}
                          for k, s in self.settings.items()},
            "sections": {name: [c.as_json() for c in self.section(name)] for name in sections},
            "imo": self.imo,
            "wind_criterion": {"static": windmod.CRITERION, "held": keeping.HELD_CRITERION},
            "unavailable": [u.as_json() for u in self.ctx.unavailable],
            "depths_m": list(self.depths),
        }


#: Every section in booklet order, and the short booklet of ``shipsim demo`` (the sections
#: whose runs need no scenario file beside the booklet).
SECTIONS = ("turning", "stopping", "zigzag", "acceleration", "williamson", "wind", "min_speed",
            "thrusters", "depth_turning", "squat")
SHORT_SECTIONS = ("turning", "stopping", "zigzag", "acceleration")


def collect(vessel: str | Path, *, formulation: str | None = None, out: Path,
            depths: Sequence[float] = (), short: bool = False) -> BookletData:
    """Run every case the vessel can do (``short``: only SHORT_SECTIONS, at the telegraph's
    full and half ahead); scenario files of the cases go to ``out/cases``."""
    name = str(vessel)
    v = load_vessel(name).with_formulation(formulation)
    ctx = Context(vessel=v, name=name, formulation=formulation)
    settings, problems = ahead_settings(v)
    for p in problems:
        ctx.skip("engine settings", "telegraph", p)
    rudder_deg = round(math.degrees(float(v.rudder["max_angle"])), 2)
    data = BookletData(vessel=v, name=name, formulation=formulation, settings=settings,
                       ctx=ctx, imo={}, depths=tuple(depths), out=out, rudder_deg=rudder_deg,
                       short=short)
    _turning(ctx, settings, rudder_deg, short=short)
    _stopping(ctx, settings)
    _zigzag(ctx)
    _acceleration(ctx, settings)
    data.imo = _imo(ctx)
    if short:
        ctx.skip("short booklet", "Williamson turn, wind, minimum speed, thrusters, depths",
                 "not in the short booklet of shipsim demo: run shipsim booklet")
        return data
    _williamson(data)
    _wind(data)
    depthmod.depth_sections(data)
    thrustmod.thrusters_section(data, _scenario_vessel(data))
    return data


def _need_settings(ctx: Context, section: str, settings: dict[str, Setting],
                   wanted: Sequence[str]) -> list[Setting]:
    got = [settings[k] for k in wanted if k in settings]
    for k in wanted:
        if k not in settings:
            reason = ("the vessel has no telegraph setting " + k.replace("_", " ")
                      if settings or ctx.vessel.telegraph else
                      next((u.reason for u in ctx.unavailable if u.section == "engine settings"),
                           "no engine settings"))
            ctx.skip(section, k.replace("_", " "), reason)
    return got


def _turning(ctx: Context, settings: dict[str, Setting], rudder_deg: float, *,
             short: bool = False) -> None:
    wanted = TURNING_SETTINGS[:2] if short else TURNING_SETTINGS
    for s in _need_settings(ctx, "turning", settings, wanted):
        for side in SIDES:
            ctx.run("turning", f"{s.label}, {side}",
                    turning_circle(rudder=units.deg_to_rad(rudder_deg), side=side),
                    command="turning-circle", setting=s, side=side,
                    extra=["--rudder", repr(rudder_deg), "--side", side],
                    derive=turning_extras)
    for side in SIDES:  # IMO test: 35 deg at the design approach speed, self-propulsion
        ctx.run("turning", f"IMO test speed, {side}",
                turning_circle(rudder=units.deg_to_rad(IMO_RUDDER_DEG), side=side),
                command="turning-circle", side=side,
                extra=["--rudder", repr(IMO_RUDDER_DEG), "--side", side],
                derive=turning_extras)


def _stopping(ctx: Context, settings: dict[str, Setting]) -> None:
    plan = [(s, "crash-stop") for s in _need_settings(ctx, "stopping", settings,
                                                      ("full_ahead", "half_ahead"))]
    if "full_ahead" in settings:
        plan.append((settings["full_ahead"], "stop-engine"))
    for s, kind in plan:
        what = "crash stop" if kind == "crash-stop" else "stop engine"
        ctx.run("stopping", f"{what} from {s.label}", stopping(kind=kind),  # type: ignore[arg-type]
                command="crash-stop", setting=s,
                extra=[] if kind == "crash-stop" else ["--kind", kind])
    ctx.run("stopping", "crash stop, IMO test speed", stopping(),
            command="crash-stop", extra=[])


def _zigzag(ctx: Context) -> None:
    for a in (10.0, 20.0):
        for side in SIDES:
            ctx.run("zigzag", f"{a:g}/{a:g} {side}",
                    zigzag(rudder=units.deg_to_rad(a), heading=units.deg_to_rad(a), side=side),
                    command="zigzag", side=side,
                    extra=["--rudder", repr(a), "--heading", repr(a), "--side", side])


def _acceleration(ctx: Context, settings: dict[str, Setting]) -> None:
    got = _need_settings(ctx, "acceleration", settings, ("full_ahead",))
    if not got:
        return
    full = got[0]
    v = ctx.vessel
    D = float(round(ACCELERATION_LU * v.L_pp / units.knots_to_ms(full.speed_kn) / 10.0) * 10)
    if full.fuel_lbh is not None:
        ramp = f"0:{full.fuel_lbh!r}:{FUEL_RAMP_S!r}"
        man = acceleration(engine=FuelOrder(flow=units.lbh_to_kgs(full.fuel_lbh),
                                            ramp_time=FUEL_RAMP_S), duration=D)
        ctx.run("acceleration", "from rest to full ahead (fuel ramped)", man,
                command="acceleration", speed=0.0, fuel=units.lbh_to_kgs(0.0),
                extra=["--fuel-ramp", ramp, "--duration", repr(D)])
        return
    assert full.rpm is not None
    ctx.run("acceleration", "from rest, shaft at full ahead from t = 0",
            acceleration(to_fraction=1.0, duration=D), command="acceleration",
            speed=0.0, rate=units.rpm_to_rps(full.rpm),
            speed_arg=["--speed", repr(0.0), "--rpm", repr(full.rpm)],
            extra=["--to-fraction", repr(1.0), "--duration", repr(D)])


def shaft_rpm(v: Vessel, s: Setting) -> float:
    """The shaft rate [rpm] of a setting (for a plant: the steady rate at its fuel flow)."""
    if s.rpm is not None:
        return s.rpm
    st = bind(v).steady_for_fuel(units.lbh_to_kgs(float(s.fuel_lbh or 0.0)))
    return units.rps_to_rpm(float(st[I_N]))


def _scenario_vessel(data: BookletData) -> str | None:
    """The vessel as a scenario file names it (absolute for a file); None if a scenario
    cannot express the run (scenario files carry no formulation)."""
    if data.formulation is not None and data.formulation != data.vessel.default_formulation:
        return None
    p = Path(data.name)
    return str(p.resolve()) if p.suffix == ".toml" and p.exists() else data.name


def _williamson(data: BookletData) -> None:
    ctx, v = data.ctx, data.vessel
    got = _need_settings(ctx, "williamson", data.settings, ("full_ahead",))
    if not got:
        return
    full = got[0]
    rpm = shaft_rpm(v, full)
    speed = units.knots_to_ms(full.speed_kn)
    timeout = DEFAULT_TIMEOUT_LU * v.L_pp / speed
    where = _scenario_vessel(data)
    for side in SIDES:
        man = williamson_turn(rudder=units.deg_to_rad(data.rudder_deg), side=side,
                              timeout=timeout)
        case = ctx.run("williamson", f"Williamson turn from full ahead, first to {side}", man,
                       command="run", side=side, speed=speed, rate=units.rpm_to_rps(rpm),
                       extra=[], derive=williamson_extras)
        if case is None:
            continue
        case.setting, case.rpm, case.speed_kn = full.name, rpm, full.speed_kn
        if where is None:
            case.command = None
            case.derived["command_note"] = "scenario files name no formulation"
            continue
        path = data.out / "cases" / f"williamson_{side}.toml"
        write_text(path, scenario_text(vessel=where, rudder_deg=data.rudder_deg, side=side,
                                   speed_kn=full.speed_kn, rpm=rpm, timeout=timeout))
        case.command = ["run", str(path), "--json"]


def _wind(data: BookletData) -> None:
    ctx, v = data.ctx, data.vessel
    try:  # the wind's own need (windage), as a run in wind checks it
        check_capabilities(v, Manoeuvre(name="course keeping in wind", kind="custom",
                                        steps=()), Environment(wind_speed=1.0))
    except CapabilityError as exc:
        ctx.skip("wind", "course keeping in wind", str(exc))
        ctx.skip("min_speed", "minimum speed for course keeping", "needs a wind to keep "
                 "course against (in calm water the model holds its course at any shaft "
                 f"rate), and {exc}")
        return
    got = _need_settings(ctx, "wind", data.settings, ("slow_ahead",))
    if not got:
        ctx.skip("min_speed", "minimum speed for course keeping", "needs the slow-ahead wind "
                 "limits (the worst wind direction)")
        return
    where = _scenario_vessel(data)
    keeping.wind_section(data, where, got[0].name, shaft_rpm(v, got[0]))
    keeping.min_speed_section(data, where)


def _imo(ctx: Context) -> dict[str, Any]:
    """MSC.137(76) verdicts from the test-speed cases (worst side judged)."""
    v = ctx.vessel
    turn = [c.result.standard_metrics() for c in ctx.section("turning")
            if c.label.startswith("IMO") and c.result is not None]
    zz: dict[float, list[Any]] = {10.0: [], 20.0: []}
    for c in ctx.section("zigzag"):
        if c.result is not None:
            zz[10.0 if c.label.startswith("10/") else 20.0].append(c.result.standard_metrics())
    kw: dict[str, Any] = {}
    if len(turn) == 2:
        kw["turning"] = turn
    if len(zz[10.0]) == 2:
        kw["zigzag_10"] = kw["initial_turning"] = zz[10.0]
    if len(zz[20.0]) == 2:
        kw["zigzag_20"] = zz[20.0]
    out = mt.imo_criteria(L=v.L_pp, V=v.U_0, **kw)
    stop = [c for c in ctx.section("stopping") if c.label.endswith("IMO test speed")]
    if stop and stop[0].metrics.get("stopped"):
        reach = float(stop[0].metrics["track_reach_L"])
        out["stopping_track_reach"] = {"value": reach, "limit": IMO_STOPPING_L, "unit": "L",
                                       "pass": reach <= IMO_STOPPING_L,
                                       "margin": IMO_STOPPING_L - reach}
    return out


def write_text(path: Path, text: str) -> None:
    """Write ``text`` atomically (its folder made if missing)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
