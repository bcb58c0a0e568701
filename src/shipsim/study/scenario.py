"""A scenario: one vessel, one manoeuvre and an environment (wind, current, gusts); a study
varies it ("a scenario plus a grid"). Everything is SI: angles in rad, speeds in m/s, times
in s. Scenario files with control laws for single runs are :mod:`shipsim.scenario`.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from shipsim.environment import Environment as EngineEnvironment
from shipsim.manoeuvres.standard import Manoeuvre, turning_circle, zigzag
from shipsim.vessel.loader import Vessel, load_vessel

__all__ = ["ENVIRONMENT_FIELDS", "Environment", "ManoeuvreSpec", "NotAvailableError",
           "Scenario", "apply_parameters"]


class NotAvailableError(NotImplementedError):
    """A study parameter that is designed in but that the engine cannot simulate (kept for
    parameters reserved for later; the environment is available since the harbour issue)."""


#: Environment parameters of the format, each (name, unit, meaning); gust_seed turns on
#: Davenport gusts about the wind speed (shipsim.environment).
ENVIRONMENT_FIELDS: tuple[tuple[str, str, str], ...] = (
    ("wind_speed", "m/s", "true wind speed"),
    ("wind_direction", "rad", "direction the wind comes from, clockwise from north"),
    ("current_speed", "m/s", "current speed"),
    ("current_direction", "rad", "direction the current sets towards, clockwise from north"),
    ("gust_seed", "1", "seed of the random gust series"),
    ("depth", "m", "water depth (absent: deep water); the shallow-water corrections"),
)
ENVIRONMENT_NAMES: tuple[str, ...] = tuple(f[0] for f in ENVIRONMENT_FIELDS)


def not_available(name: str) -> str:
    """The message for a parameter the engine does not have."""
    return f"{name}: not available in this engine"


@dataclass(frozen=True, kw_only=True)
class Environment:
    """Wind [m/s, rad from], current [m/s, rad towards], gust seed and water depth [m] of a
    study's scenario; None: absent (calm, deep water)."""

    wind_speed: float | None = None
    wind_direction: float | None = None
    current_speed: float | None = None
    current_direction: float | None = None
    gust_seed: int | None = None
    depth: float | None = None

    def engine(self, **case: float) -> EngineEnvironment:
        """The engine's Environment with a case's values (same names) taking precedence."""
        v = {n: case.get(n, getattr(self, n)) for n in ENVIRONMENT_NAMES}
        seed = v["gust_seed"]
        return EngineEnvironment(
            wind_speed=float(v["wind_speed"] or 0.0),
            wind_direction=float(v["wind_direction"] or 0.0),
            current_speed=float(v["current_speed"] or 0.0),
            current_direction=float(v["current_direction"] or 0.0),
            gust_spectrum="davenport" if seed is not None else None,
            gust_seed=int(seed) if seed is not None else 0,
            depth=None if v["depth"] is None else float(v["depth"]))


#: Manoeuvre kinds a study can run, each option -> (unit, lo, hi, default) in SI; strings
#: list their choices. Ranges: rudder and check heading as the factories accept them.
MANOEUVRE_OPTIONS: Mapping[str, Mapping[str, tuple[Any, ...]]] = MappingProxyType({
    "turning_circle": MappingProxyType({
        "rudder": ("rad", 1e-6, math.pi / 2, math.radians(35.0)),
        "side": ("starboard", "port"),
        "duration": ("s", 1.0, 1e6, None),
        "heading_change": ("rad", 1e-3, 20 * math.pi, None)}),
    "zigzag": MappingProxyType({
        "rudder": ("rad", 1e-6, math.pi / 2, math.radians(10.0)),
        "heading": ("rad", 1e-6, math.pi / 2, None),
        "side": ("starboard", "port"),
        "executes": ("1", 2, 50, 5)}),
})


@dataclass(frozen=True, kw_only=True)
class ManoeuvreSpec:
    """A manoeuvre kind and its options (SI), from which each case's Manoeuvre is built."""

    kind: str
    options: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "options", MappingProxyType(dict(self.options)))
        problems = check_manoeuvre(self.kind, self.options)
        if problems:
            raise ValueError("; ".join(problems))

    def build(self, **overrides: float) -> Manoeuvre:
        """The manoeuvre with some numeric options replaced (e.g. ``rudder`` of a case)."""
        opts: dict[str, Any] = {**self.options, **overrides}
        if self.kind == "turning_circle":
            return turning_circle(rudder=float(opts.get("rudder", math.radians(35.0))),
                                  side=opts.get("side", "starboard"),
                                  heading_change=opts.get("heading_change"),
                                  duration=opts.get("duration"))
        rudder = float(opts.get("rudder", math.radians(10.0)))
        return zigzag(rudder=rudder, heading=float(opts.get("heading", rudder)),
                      side=opts.get("side", "starboard"), executes=int(opts.get("executes", 5)))


def check_manoeuvre(kind: str, options: Mapping[str, Any], where: str = "manoeuvre") -> list[str]:
    """Problems with a manoeuvre kind and its options, one line each (empty if valid)."""
    import difflib

    if kind not in MANOEUVRE_OPTIONS:
        near = difflib.get_close_matches(str(kind), list(MANOEUVRE_OPTIONS), n=1)
        hint = f" (did you mean {near[0]!r}?)" if near else ""
        return [f"{where}.kind = {kind!r}: not a study manoeuvre{hint}; allowed: "
                f"{', '.join(MANOEUVRE_OPTIONS)}"]
    spec = MANOEUVRE_OPTIONS[kind]
    problems = []
    for key, value in options.items():
        if key not in spec:
            near = difflib.get_close_matches(key, list(spec), n=1)
            hint = f"; did you mean {near[0]!r}?" if near else f"; valid: {', '.join(spec)}"
            problems.append(f"{where}.{key}: unknown option of {kind}{hint}")
            continue
        rule = spec[key]
        if rule[0] == "starboard":
            if value not in rule:
                problems.append(f"{where}.{key} = {value!r}: expected one of {rule}")
        elif isinstance(value, bool) or not isinstance(value, int | float) or not (
                math.isfinite(value) and rule[1] <= value <= rule[2]):
            problems.append(f"{where}.{key} = {value!r}: expected a number in "
                            f"[{rule[1]:g}, {rule[2]:g}] {rule[0]}")
    if kind == "turning_circle" and {"duration", "heading_change"} <= set(options):
        problems.append(f"{where}: give at most one of duration or heading_change")
    return problems


@dataclass(frozen=True, kw_only=True)
class Scenario:
    """A vessel (built-in name or file path), a manoeuvre, the approach speed [m/s] (None: the
    vessel's design speed), the RK4 step [s] (None: the engine's default) and the
    environment (calm water only for now)."""

    vessel: str
    manoeuvre: ManoeuvreSpec
    speed: float | None = None
    dt: float | None = None
    environment: Environment = field(default_factory=Environment)

    def __post_init__(self) -> None:
        for name in ("speed", "dt"):
            val = getattr(self, name)
            if val is not None and not (isinstance(val, int | float) and math.isfinite(val)
                                        and val > 0.0):
                raise ValueError(f"scenario.{name} = {val!r}: expected a positive number (SI)")

    def base_vessel(self) -> Vessel:
        """The scenario's vessel, loaded and validated (cached per process)."""
        return _cached_vessel(self.vessel)

    def definition(self) -> dict[str, Any]:
        """Plain-data form (SI) for hashing and provenance."""
        return {"vessel": self.vessel, "manoeuvre": {"kind": self.manoeuvre.kind,
                                                     **dict(self.manoeuvre.options)},
                "speed": self.speed, "dt": self.dt,
                "environment": {n: getattr(self.environment, n) for n in ENVIRONMENT_NAMES
                                # deep water keeps the definition (and resume key) it had
                                if n != "depth" or self.environment.depth is not None}}


@functools.lru_cache(maxsize=16)
def _cached_vessel(name_or_path: str) -> Vessel:
    return load_vessel(name_or_path)


def scaled_vessel(base: Vessel, scales: tuple[tuple[str, str, float], ...]) -> Vessel:
    """``base`` with each (section, key) multiplied by its factor (via Vessel.with_changes,
    which range-checks the new values)."""
    v = base
    by_section: dict[str, dict[str, float]] = {}
    for section, key, factor in scales:
        by_section.setdefault(section, {})[key] = factor * section_value(base, section, key)
    for section, values in by_section.items():
        v = v.with_changes(section, **values)
    return v


def section_value(v: Vessel, section: str, key: str) -> float:
    """The numeric value of ``[section].key`` of a vessel (KeyError if absent or not numeric)."""
    comp = {"hull": v.hull, "propeller": v.propeller, "rudder": v.rudder}.get(section)
    table: Mapping[str, Any] = comp.params if comp is not None else getattr(v, section, {})
    value = table[key]
    if isinstance(value, bool) or not isinstance(value, float | int):
        raise KeyError(f"[{section}].{key} is not numeric")
    return float(value)


def apply_parameters(scenario: Scenario, values: Mapping[str, float],
                     built: dict[Any, Any] | None = None) -> tuple[
        tuple[tuple[str, str, float], ...], float | None, Manoeuvre, EngineEnvironment]:
    """Split one case's parameter values into (vessel scales, approach speed, manoeuvre,
    environment).

    Names: ``rudder``, ``heading`` [rad] (manoeuvre options), ``speed`` [m/s],
    ``scale.<section>.<key>`` [-] (a vessel coefficient factor), and the environment names
    of ENVIRONMENT_FIELDS. ``built``: a dict kept over the cases of a chunk, in which the
    manoeuvre and the environment (both immutable) are kept per distinct option values, so
    that cases which differ only in speed or scales share them (a manoeuvre's construction
    was most of a chunk's set-up in Python).
    """
    scales = tuple((name.split(".")[1], name.split(".")[2], float(val))
                   for name, val in values.items() if name.startswith("scale."))
    overrides = {k: float(values[k]) for k in ("rudder", "heading") if k in values}
    speed = float(values["speed"]) if "speed" in values else scenario.speed
    case_env = {k: values[k] for k in ENVIRONMENT_NAMES if k in values}
    memo: dict[Any, Any] = {} if built is None else built
    man_key = ("manoeuvre", tuple(sorted(overrides.items())))
    if man_key not in memo:
        memo[man_key] = scenario.manoeuvre.build(**overrides)
    env_key = ("environment", tuple(sorted(case_env.items())))
    if env_key not in memo:
        memo[env_key] = scenario.environment.engine(**case_env)
    return scales, speed, memo[man_key], memo[env_key]
