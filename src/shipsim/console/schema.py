"""The console's order messages: a JSON-Schema (draft 2020-12) dict and its validator.

Every message the page sends over the websocket is one JSON object with a ``type``; all
quantities are SI (rad, 1/s, kg/s, m/s), the page converts for display with factors the
server sends from :mod:`shipsim.units`. Ranges that depend on the vessel (largest rudder
angle, largest propeller rate) are filled in by :func:`order_schema` from the vessel data,
so an out-of-range value is a schema error like a wrong type.

:func:`validate` checks a decoded message against the schema and returns the list of
problems (empty: valid). It interprets exactly the subset of JSON Schema used here
(``type``, ``properties``, ``required``, ``additionalProperties: false``, ``const``,
``enum``, ``items``/``minItems``/``maxItems``, ``minimum``/``maximum``/``exclusiveMaximum``,
``maxLength``, ``oneOf`` of messages
keyed by ``type`` and ``oneOf`` of required fields, alone or in an ``allOf``);
tests/test_console_schema.py cross-checks it with the ``jsonschema`` package.
:func:`decode` parses text strictly (no NaN/Infinity literals, objects only).
"""

from __future__ import annotations

import json
import math
from typing import Any

#: The console listens on the loopback interface only unless told otherwise.
DEFAULT_HOST: str = "127.0.0.1"
#: Default TCP port (unassigned by IANA in the dynamic-free 8000-8999 range; shipsim's choice).
DEFAULT_PORT: int = 8765
#: Default tick [s] of wall time: 20 Hz, twice the 10 Hz the issue asks for the state stream
#: (here, not in runner.py, so that ``shipsim --help`` need not import the engine).
TICK: float = 0.05

__all__ = ["MAX_SPEEDUP", "MAX_THRUSTERS", "MIN_SPEEDUP", "MessageError", "decode",
           "order_schema", "validate"]

#: Speed-up range of the real-time runner [-]: 0.1x (slow motion) to 100x. Above 100x a
#: 20 Hz tick is 5 s of ship time, beyond which the zero-order-hold autopilot would act on a
#: stale heading for large ships (time constant L_pp/U_0 ~ 20-40 s).
MIN_SPEEDUP: float = 0.1
MAX_SPEEDUP: float = 100.0
#: Thruster indices accepted [-] (0 .. MAX_THRUSTERS - 1); no built-in vessel has one yet.
MAX_THRUSTERS: int = 8
#: Wind speed range [m/s]: 0 .. 70 m/s (above hurricane force 12, 32.7 m/s; WMO Beaufort).
MAX_WIND: float = 70.0
#: Current speed range [m/s]: 0 .. 5 m/s (about 10 kn, above the strongest tidal streams).
MAX_CURRENT: float = 5.0
#: Largest fuel-flow order [kg/s] accepted by the schema; the plant clips to its own limit.
MAX_FUEL_FLOW: float = 10.0
#: Optional client message id echoed in replies: a string of at most this many characters.
MAX_ID_LENGTH: int = 64

_TWO_PI = 2.0 * math.pi


class MessageError(ValueError):
    """A message that is not valid JSON text or not a JSON object."""


def _num(lo: float, hi: float, unit: str, doc: str, *, open_hi: bool = False) -> dict[str, Any]:
    key = "exclusiveMaximum" if open_hi else "maximum"
    return {"type": "number", "minimum": lo, key: hi, "description": f"{doc} [{unit}]"}


def _message(kind: str, doc: str, props: dict[str, Any], required: list[str],
             **extra: Any) -> dict[str, Any]:
    id_prop = {"type": "string", "maxLength": MAX_ID_LENGTH,
               "description": "optional message id, echoed in the reply"}
    return {"type": "object", "description": doc,
            "properties": {"type": {"const": kind}, "id": id_prop, **props},
            "required": ["type", *required], "additionalProperties": False, **extra}


#: Faults an instructor can set (``fault`` message ``kind``; shipsim.engine.faults):
#: ``shaft`` and ``thruster`` name theirs with ``name``.
FAULTS: tuple[str, ...] = ("rudder", "engine", "shaft", "thruster", "steering_pump")
#: Gust spectra the instructor can give with a wind order (shipsim.Environment).
GUSTS: tuple[str, ...] = ("none", "davenport", "harris", "api")
#: Most traffic ships, and waypoints per ship [-] (a message stays under MAX_MESSAGE).
MAX_TRAFFIC: int = 8
MAX_WAYPOINTS: int = 32
#: Largest traffic-ship speed [m/s] (40 kn, above a fast ferry's service speed).
MAX_TRAFFIC_SPEED: float = 20.6
#: Largest reposition offset [m] from the origin accepted.
MAX_POSITION: float = 1.0e6
#: Largest thruster force [N] the schema accepts; each thruster's own T_max is checked too.
MAX_THRUST: float = 1.0e7


def order_schema(*, max_rudder: float, max_rate: float, min_rate: float = 0.0,
                 max_fuel: float = MAX_FUEL_FLOW, replay: bool = False) -> dict[str, Any]:
    """The schema of the order messages for a vessel whose rudder turns to ``max_rudder``
    [rad] each side, whose propeller turns from ``min_rate`` (negative: astern) to
    ``max_rate`` [1/s] and whose plant takes up to ``max_fuel`` [kg/s]; ``replay`` adds the
    ``replay`` message (play, pause, seek) of :mod:`shipsim.console.replay`."""
    messages = [*_ship_orders(max_rudder=max_rudder, max_rate=max_rate, min_rate=min_rate,
                              max_fuel=max_fuel),
                *_environment_orders(), *_instructor_orders(), *_session_orders()]
    if replay:
        messages.append(_message(
            "replay", "replay: play, pause or seek (to t) the recording",
            {"action": {"enum": ["play", "pause", "seek"]},
             "t": _num(-1.0e9, 1.0e9, "s", "recording time to seek to (clamped)")},
            ["action"]))
    return {"$schema": "https://json-schema.org/draft/2020-12/schema",
            "title": "shipsim console order", "oneOf": messages}


def _ship_orders(*, max_rudder: float, max_rate: float, min_rate: float,
                 max_fuel: float) -> list[dict[str, Any]]:
    """Own ship's orders: rudder, autopilot, engine (rate or fuel flow), thruster; the
    vessel's limits bound them (see :func:`order_schema`)."""
    return [
    _message("rudder", "rudder order (switches the autopilot off)",
             {"order": _num(-max_rudder, max_rudder, "rad",
                            "rudder order, positive to starboard")}, ["order"]),
    _message("autopilot", "engage (holding 'heading', or the present heading) or "
             "disengage the heading autopilot",
             {"engaged": {"type": "boolean"},
              "heading": _num(0.0, _TWO_PI, "rad", "set heading", open_hi=True)},
             ["engaged"]),
    _message("engine", "engine order: propeller rate, or fuel flow on a gas-turbine plant",
             {"rate": _num(min_rate, max_rate, "1/s",
                           "propeller-rate order, negative astern"),
              "fuel_flow": _num(0.0, max_fuel, "kg/s", "fuel-flow order"),
              "shaft": {"type": "string", "maxLength": 32,
                        "description": "one shaft by name (default: every shaft)"}}, [],
             oneOf=[{"required": ["rate"]}, {"required": ["fuel_flow"]}]),
    _message("thruster", "thruster order: one thruster by index or name; thrust as a "
             "fraction of its T_max or force [N]",
             {"index": {"type": "integer", "minimum": 0, "maximum": MAX_THRUSTERS - 1},
              "name": {"type": "string", "maxLength": 32, "description": "thruster name"},
              "thrust": _num(-1.0, 1.0, "1", "thrust as a fraction of the maximum, "
                             "positive to starboard"),
              "force": _num(-MAX_THRUST, MAX_THRUST, "N", "thrust, positive to "
                            "starboard (at most the thruster's T_max)")}, [],
             allOf=[{"oneOf": [{"required": ["index"]}, {"required": ["name"]}]},
                    {"oneOf": [{"required": ["thrust"]}, {"required": ["force"]}]}]),
    ]


def _environment_orders() -> list[dict[str, Any]]:
    """The wind (optionally gusty) and the uniform current."""
    wind_from = _num(0.0, _TWO_PI, "rad", "direction the wind comes FROM, clockwise from the "
                     "earth x axis", open_hi=True)
    current_to = _num(0.0, _TWO_PI, "rad", "direction the current sets TOWARDS, clockwise "
                      "from the earth x axis", open_hi=True)
    return [
    _message("wind", "true wind (mean), optionally gusty",
             {"speed": _num(0.0, MAX_WIND, "m/s", "mean wind speed"),
              "direction": wind_from,
              "gusts": {"enum": list(GUSTS), "description": "gust spectrum about the mean "
                        "(shipsim.Environment.gust_spectrum; none: steady)"},
              "gust_seed": {"type": "integer", "minimum": 0, "maximum": 2**31 - 1,
                            "description": "seed of the gust phases"}},
             ["speed", "direction"]),
    _message("current", "uniform current",
             {"speed": _num(0.0, MAX_CURRENT, "m/s", "current speed"),
              "direction": current_to}, ["speed", "direction"]),
    ]


def _instructor_orders() -> list[dict[str, Any]]:
    """The instructor's orders: faults, traffic ships, reposition, reset."""
    position = _num(-MAX_POSITION, MAX_POSITION, "m", "earth-fixed position")
    return [
    _message("fault", "instructor: set or clear a fault",
             {"kind": {"enum": list(FAULTS)}, "active": {"type": "boolean"},
              "name": {"type": "string", "maxLength": 32,
                       "description": "the shaft or thruster (shaft, thruster faults)"}},
             ["kind", "active"]),
    _message("traffic", "instructor: add (or replace) a traffic ship following waypoints "
             "at constant speed, or remove one by name",
             {"action": {"enum": ["add", "remove"]},
              "name": {"type": "string", "maxLength": 32, "description": "its name"},
              "speed": _num(0.0, MAX_TRAFFIC_SPEED, "m/s", "speed over ground"),
              "length": _num(1.0, 500.0, "m", "length drawn on the chart"),
              "waypoints": {"type": "array", "maxItems": MAX_WAYPOINTS,
                            "items": {"type": "array", "minItems": 2, "maxItems": 2,
                                      "items": position},
                            "description": "[[x, y], ...] earth-fixed [m]; the first is "
                                           "the start"}},
             ["action", "name"]),
    _message("reposition", "instructor: move own ship (keeps its velocities)",
             {"x": position, "y": position,
              "heading": _num(0.0, _TWO_PI, "rad", "new heading", open_hi=True)},
             ["x", "y"]),
    _message("reset", "instructor: own ship back to its starting state and orders", {},
             []),
    ]


def _session_orders() -> list[dict[str, Any]]:
    """The session's orders: run or pause, speed-up, recording."""
    action = {"enum": ["start", "pause"]}
    return [
    _message("run", "start or pause the simulation clock", {"action": action}, ["action"]),
    _message("speedup", "multiple of real time",
             {"factor": _num(MIN_SPEEDUP, MAX_SPEEDUP, "1", "simulated / wall time")},
             ["factor"]),
    _message("record", "start or stop recording the session",
             {"action": {"enum": ["start", "stop"]}}, ["action"]),
    ]


def decode(text: str | bytes) -> dict[str, Any]:
    """Parse one message: strict JSON (NaN and Infinity rejected), an object at the top."""
    def no_constant(name: str) -> Any:
        raise MessageError(f"{name} is not a JSON number")

    try:
        obj = json.loads(text, parse_constant=no_constant)
    except MessageError:
        raise
    except (ValueError, RecursionError) as exc:
        raise MessageError(f"not valid JSON: {exc}") from None
    if not isinstance(obj, dict):
        raise MessageError(f"expected a JSON object, got {type(obj).__name__}")
    return obj


def validate(message: Any, schema: dict[str, Any]) -> list[str]:
    """Problems of ``message`` against ``schema`` (from :func:`order_schema`); [] if valid."""
    if not isinstance(message, dict):
        return ["message: expected a JSON object"]
    kinds = {m["properties"]["type"]["const"]: m for m in schema["oneOf"]}
    kind = message.get("type")
    if not isinstance(kind, str) or kind not in kinds:
        return [f"type: {kind!r} is not one of {sorted(kinds)}"]
    return _check(message, kinds[kind], "message")


def _check(value: Any, spec: dict[str, Any], where: str) -> list[str]:
    if "const" in spec:
        return [] if value == spec["const"] else [f"{where}: expected {spec['const']!r}"]
    if "enum" in spec:
        ok = isinstance(value, str) and value in spec["enum"]
        return [] if ok else [f"{where}: {value!r} is not one of {spec['enum']}"]
    kind = spec["type"]
    if kind == "object":
        return _check_object(value, spec, where)
    if kind == "array":
        return _check_array(value, spec, where)
    if kind == "boolean":
        return [] if isinstance(value, bool) else [f"{where}: expected true or false"]
    if kind == "string":
        if not isinstance(value, str):
            return [f"{where}: expected a string"]
        n = spec.get("maxLength", math.inf)
        return [] if len(value) <= n else [f"{where}: longer than {n} characters"]
    return _check_number(value, spec, where)


def _check_array(value: Any, spec: dict[str, Any], where: str) -> list[str]:
    if not isinstance(value, list):
        return [f"{where}: expected an array"]
    lo, hi = spec.get("minItems", 0), spec.get("maxItems", math.inf)
    if not lo <= len(value) <= hi:
        return [f"{where}: {len(value)} items, expected {lo} to {hi}"]
    problems: list[str] = []
    for i, item in enumerate(value):
        problems += _check(item, spec["items"], f"{where}[{i}]")
    return problems


def _check_number(value: Any, spec: dict[str, Any], where: str) -> list[str]:
    if isinstance(value, bool) or not isinstance(value, int | float):
        return [f"{where}: expected a number"]
    if spec["type"] == "integer" and not (isinstance(value, int) or float(value).is_integer()):
        return [f"{where}: expected an integer"]
    if isinstance(value, float) and not math.isfinite(value):
        return [f"{where}: expected a finite number"]
    lo = spec.get("minimum", -math.inf)
    hi = spec.get("maximum", math.inf)
    top = spec.get("exclusiveMaximum", math.inf)
    if value < lo or value > hi or value >= top:
        upper = f"{hi:.6g}]" if "maximum" in spec else f"{top:.6g})"
        return [f"{where}: {value!r} outside [{lo:.6g}, {upper}"]
    return []


def _check_object(value: Any, spec: dict[str, Any], where: str) -> list[str]:
    if not isinstance(value, dict):
        return [f"{where}: expected an object"]
    props = spec["properties"]
    problems = [f"{where}.{k}: unknown field (allowed: {', '.join(sorted(props))})"
                for k in value if k not in props]
    problems += [f"{where}.{k}: missing" for k in spec.get("required", []) if k not in value]
    for k, v in value.items():
        if k in props:
            problems += _check(v, props[k], f"{where}.{k}")
    groups = [spec.get("oneOf", [])] + [g["oneOf"] for g in spec.get("allOf", [])]
    for group in groups:
        alternatives = [alt["required"] for alt in group]
        if alternatives and sum(all(k in value for k in alt) for alt in alternatives) != 1:
            names = " or ".join("+".join(alt) for alt in alternatives)
            problems.append(f"{where}: give exactly one of {names}")
    return problems
