"""Manoeuvres as protocols: steps of control laws with stop conditions.

A :class:`Manoeuvre` is a tuple of :class:`Step` s; each step names a rudder law, an engine
law and the condition that ends it. The standard manoeuvres are factories over these objects
(:func:`turning_circle`, :func:`zigzag`, :func:`direct_spiral`, :func:`reverse_spiral`,
:func:`pull_out`, :func:`acceleration`), and a user composes her own from the same pieces::

    Manoeuvre(name="hard over and back", kind="custom", steps=(
        Step(rudder=RudderOrder(angle=0.61), until=HeadingChange(angle=1.57)),
        Step(rudder=RudderOrder(angle=0.0), until=AfterTime(duration=600.0)),
    ))

All angles in rad, times in s, speeds in m/s, propeller rates in 1/s. Times that scale with the
ship may be given in ship lengths travelled at the approach speed (``*_LU`` fields): the
duration in seconds is then ``value * L_pp / U_0``, resolved when the manoeuvre is packed for a
vessel and approach speed.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from shipsim.engine import layout as Lo
from shipsim.manoeuvres import laws as control_laws
from shipsim.manoeuvres.laws import (
    HeadingAutopilot,
    SpeedControl,
    StateFeedbackRudder,
    TrackFollowing,
)
from shipsim.manoeuvres.orders import (
    DEFAULT_TIMEOUT_LU,
    AbsHeadingChange,
    AfterTime,
    EngineLaw,
    FuelOrder,
    HeadingAssistThruster,
    HeadingChange,
    HeadingKeepingThruster,
    HoldPropeller,
    HoldRudder,
    HoldThrusters,
    PropellerOrder,
    RudderLaw,
    RudderOrder,
    Side,
    SpeedAbove,
    SpeedBelow,
    StopCondition,
    SurgeBelow,
    ThrusterLaw,
    ThrusterOrder,
    TwinPropellerOrder,
    YawKeepingThrusters,
    YawRateControl,
)

# the laws and stop conditions (shipsim.manoeuvres.orders) and the feedback laws
# (shipsim.manoeuvres.laws) stay importable from here, with the protocols and factories
__all__ = [
    "AbsHeadingChange", "AfterTime", "CAPABILITY_ORDER", "DEFAULT_TIMEOUT_LU", "EngineLaw",
    "FuelOrder", "HeadingAssistThruster", "HeadingAutopilot", "HeadingChange",
    "HeadingKeepingThruster", "HoldPropeller", "HoldRudder", "HoldThrusters", "Manoeuvre",
    "PropellerOrder", "RudderLaw", "RudderOrder", "SPIRAL_ANGLES_DEG", "Side", "SpeedAbove",
    "SpeedBelow", "SpeedControl", "StateFeedbackRudder", "Step", "StopCondition", "SurgeBelow",
    "ThrusterLaw", "ThrusterOrder", "TrackFollowing", "TwinPropellerOrder", "YawKeepingThrusters",
    "YawRateControl", "acceleration", "direct_spiral", "pull_out", "reverse_spiral",
    "turning_circle", "zigzag"
]


#: Magnitude [1/s] standing for "the vessel's largest astern rate": the engine clips any order
#: to [-n_astern, n_max].
_FULL_ASTERN = 1e6

#: Rate [kg/s^2] standing for an instantaneous fuel step (ramp_time = 0): the ramp then ends
#: within 1e-9 s, where the engine splits the step.
_STEP_RATE = 1e12



@dataclass(frozen=True, kw_only=True)
class Step:
    """One step of a protocol: a rudder law and an engine law until a stop condition."""

    rudder: RudderLaw = field(default_factory=HoldRudder)
    engine: EngineLaw = field(default_factory=HoldPropeller)
    until: StopCondition
    thrusters: ThrusterLaw = field(default_factory=HoldThrusters)
    label: str = ""


@dataclass(frozen=True, kw_only=True)
class Manoeuvre:
    """A named protocol. ``kind`` selects the metrics computed on its result ('turning_circle',
    'zigzag', 'direct_spiral', 'reverse_spiral', 'pull_out', 'acceleration', 'custom');
    ``info`` records its defining options (SI) for provenance and metrics."""

    name: str
    kind: str
    steps: tuple[Step, ...]
    info: Mapping[str, Any] = field(default_factory=dict)
    #: Capabilities (components.registry.CAPABILITIES) a vessel must have to run it; the
    #: simulation checks them before running. Engine orders add theirs (see ``needs``).
    requires: frozenset[str] = frozenset()

    def __post_init__(self) -> None:
        object.__setattr__(self, "info", MappingProxyType(dict(self.info)))  # read-only copy
        object.__setattr__(self, "steps", tuple(self.steps))
        object.__setattr__(self, "requires", frozenset(self.requires))

    @property
    def needs(self) -> tuple[str, ...]:
        """Every capability the protocol needs: its own and those its orders imply
        (an astern or rate order, a fuel order, a second shaft, thrusters), in the order
        they are checked."""
        need = set(self.requires)
        for st in self.steps:
            eng = st.engine
            if isinstance(eng, PropellerOrder | TwinPropellerOrder | SpeedControl):
                need.update(("propeller", "rate_orders"))
                if _astern(eng):
                    need.add("reversing")
            elif isinstance(eng, FuelOrder):
                need.update(("propeller", "fuel_orders"))
            if isinstance(eng, TwinPropellerOrder):
                need.add("twin_screw")
            if not isinstance(st.thrusters, HoldThrusters):
                need.add("thrusters")
        return tuple(c for c in CAPABILITY_ORDER if c in need) + tuple(
            sorted(need - set(CAPABILITY_ORDER)))

    def pack(self, *, L: float, U0: float, n0: float, fuel0: float | None = None,
             thrusters: tuple[str, ...] = ()) -> tuple[np.ndarray, np.ndarray]:
        """Resolve ship-scaled values for length L [m], approach speed U0 [m/s] and approach
        propeller rate n0 [1/s], and pack the steps for the compiled engine. ``fuel0``
        [kg/s]: the approach fuel flow of a vessel with a propulsion plant (None: the vessel
        has none); it decides which engine orders are valid (FuelOrder with a plant,
        PropellerOrder without); ``thrusters``: the vessel's thruster names, in order."""
        if not (U0 > 0.0 and math.isfinite(U0)):
            raise ValueError(f"U0 = {U0!r}: the reference speed must be positive [m/s]")
        T = L / U0
        si = np.zeros((len(self.steps), Lo.N_SI), dtype=np.int64)
        sf = np.zeros((len(self.steps), Lo.N_SF))
        for i, st in enumerate(self.steps):
            _pack_rudder(st.rudder, si[i], sf[i], T)
            _pack_engine(st.engine, si[i], sf[i], n0, fuel0)
            _pack_thrusters(st.thrusters, si[i], sf[i], thrusters)
            _pack_stop(st.until, si[i], sf[i], T, U0)
        return si, sf


#: The order in which missing capabilities are reported (the most basic first).
CAPABILITY_ORDER: tuple[str, ...] = ("propeller", "reversing", "rate_orders", "fuel_orders",
                                     "twin_screw", "thrusters", "windage", "low_speed")


def _astern(eng: object) -> bool:
    """True if an engine order asks for an astern rate."""
    if isinstance(eng, PropellerOrder):
        return bool(eng.full_astern or (eng.rate is not None and eng.rate < 0.0)
                    or (eng.fraction is not None and eng.fraction < 0.0))
    if isinstance(eng, TwinPropellerOrder):
        return eng.starboard < 0.0 or eng.port < 0.0
    return False


def _pack_rudder(law: RudderLaw, si: np.ndarray, sf: np.ndarray, T: float) -> None:
    if isinstance(law, HeadingAutopilot | StateFeedbackRudder | TrackFollowing):
        control_laws.pack_rudder(law, si, sf)
        return
    if isinstance(law, RudderOrder):
        if not math.isfinite(law.angle):
            raise ValueError(f"RudderOrder.angle = {law.angle!r}: expected a finite angle [rad]")
        si[Lo.S_RUDDER_LAW] = Lo.LAW_FIXED
        sf[Lo.S_RUD_P0] = law.angle
    elif isinstance(law, YawRateControl):
        for key in ("r_prime", "k_p", "k_i"):
            val = getattr(law, key)
            if val is not None and not math.isfinite(val):
                raise ValueError(f"YawRateControl.{key} = {val!r}: expected a finite number")
        si[Lo.S_RUDDER_LAW] = Lo.LAW_YAW_RATE
        sf[Lo.S_RUD_P0] = law.r_prime
        k_p = 1.0 if law.k_p is None else law.k_p
        sf[Lo.S_RUD_P1] = k_p
        sf[Lo.S_RUD_P2] = k_p / (2.0 * T) if law.k_i is None else law.k_i
    else:
        si[Lo.S_RUDDER_LAW] = Lo.LAW_HOLD


def _by_name(given: Mapping[str, float], names: tuple[str, ...],
             what: str) -> dict[str, float]:
    """Thruster orders keyed by name ('#1', '#2' resolved); ValueError for an unknown one."""
    alias = {f"#{i + 1}": name for i, name in enumerate(names)}
    out = {alias.get(k, k): v for k, v in given.items()}
    unknown = [k for k in out if k not in names]
    if unknown:
        raise ValueError(f"{what}: unknown thruster(s) {unknown}; the vessel has {list(names)}")
    return out


def _finite_law(law: object, *keys: str) -> None:
    """ValueError naming the law and field when a gain or order is not finite."""
    for key in keys:
        if not math.isfinite(getattr(law, key)):
            raise ValueError(f"{type(law).__name__}.{key}: expected a finite number")


def _pack_thrusters(law: ThrusterLaw, si: np.ndarray, sf: np.ndarray,
                    names: tuple[str, ...]) -> None:
    if isinstance(law, HoldThrusters):
        si[Lo.S_THR_LAW] = Lo.LAW_HOLD
        return
    if not names:
        raise ValueError(f"{type(law).__name__}: this vessel has no side thrusters "
                         "([thrusters] section)")
    if isinstance(law, ThrusterOrder):
        orders = _by_name(law.orders, names, "ThrusterOrder")
        si[Lo.S_THR_LAW] = Lo.LAW_FIXED
        for i, name in enumerate(names):
            f = float(orders.get(name, 0.0))
            if not (math.isfinite(f) and -1.0 <= f <= 1.0):
                raise ValueError(f"ThrusterOrder[{name!r}] = {f!r}: expected a fraction -1..1")
            sf[Lo.S_THR1 + i] = f
        angles = _by_name(law.angles, names, "ThrusterOrder.angles")
        for i, name in enumerate(names):
            if name in angles:
                a = float(angles[name])
                if not (math.isfinite(a) and abs(a) <= math.pi):
                    raise ValueError(f"ThrusterOrder.angles[{name!r}] = {a!r}: expected an "
                                     "angle -pi..pi [rad]")
                si[Lo.S_THR_AZ_MASK] |= 1 << i
                sf[Lo.S_THR_AZ1 + i] = a
        return
    if isinstance(law, HeadingKeepingThruster):
        _finite_law(law, "k_p", "k_d", "second")
        if not -1.0 <= law.second <= 1.0:
            raise ValueError(f"HeadingKeepingThruster.second = {law.second!r}: expected -1..1")
        si[Lo.S_THR_LAW] = Lo.THR_HEADING_KEEP
        sf[Lo.S_THR_KP], sf[Lo.S_THR_KD], sf[Lo.S_THR2] = law.k_p, law.k_d, law.second
        return
    if isinstance(law, HeadingAssistThruster):
        _finite_law(law, "k_p", "k_d")
        si[Lo.S_THR_LAW] = Lo.THR_HEADING_ASSIST
        sf[Lo.S_THR_KP], sf[Lo.S_THR_KD] = law.k_p, law.k_d
        return
    if len(names) != 2:
        raise ValueError("YawKeepingThrusters: needs two thrusters (forward one first)")
    _finite_law(law, "side", "k_p", "k_d")
    if not -1.0 <= law.side <= 1.0:
        raise ValueError(f"YawKeepingThrusters.side = {law.side!r}: expected -1..1")
    si[Lo.S_THR_LAW] = Lo.THR_YAW_KEEP
    sf[Lo.S_THR1], sf[Lo.S_THR_KP], sf[Lo.S_THR_KD] = law.side, law.k_p, law.k_d


def _pack_engine(law: EngineLaw, si: np.ndarray, sf: np.ndarray, n0: float,
                 fuel0: float | None) -> None:
    if isinstance(law, SpeedControl):
        if fuel0 is not None:
            raise ValueError("SpeedControl: acts on the shaft rate; this vessel's shaft is "
                             "driven by a plant")
        control_laws.pack_engine(law, si, sf)
        return
    if isinstance(law, TwinPropellerOrder):
        if fuel0 is not None:
            raise ValueError("TwinPropellerOrder: this vessel's shaft is driven by a plant")
        for key in ("starboard", "port"):
            if not math.isfinite(getattr(law, key)):
                raise ValueError(f"TwinPropellerOrder.{key}: expected a finite rate [1/s]")
        si[Lo.S_ENGINE_LAW], si[Lo.S_ENGINE2_LAW] = Lo.LAW_FIXED, Lo.LAW_FIXED
        sf[Lo.S_ENG_P0], sf[Lo.S_ENG2_P0] = law.starboard, law.port
        return
    if isinstance(law, PropellerOrder) and fuel0 is not None:
        raise ValueError("PropellerOrder: this vessel's shaft is driven by a propulsion plant; "
                         "order its fuel flow with FuelOrder")
    if isinstance(law, FuelOrder):
        if fuel0 is None:
            raise ValueError("FuelOrder: this vessel has no propulsion plant ([machinery]); "
                             "order its propeller rate with PropellerOrder")
        order = law.flow if law.flow is not None else float(law.fraction or 0.0) * fuel0
        si[Lo.S_ENGINE_LAW] = Lo.LAW_FIXED
        sf[Lo.S_ENG_P0] = order
        if law.rate is not None:
            sf[Lo.S_ENG_P1] = law.rate
        elif law.ramp_time is not None:
            gap = abs(order - fuel0)
            sf[Lo.S_ENG_P1] = _STEP_RATE if law.ramp_time == 0.0 or gap == 0.0 else (
                gap / law.ramp_time)
        return
    if isinstance(law, PropellerOrder):
        si[Lo.S_ENGINE_LAW] = Lo.LAW_FIXED
        si[Lo.S_ENGINE2_LAW] = Lo.ENG2_SAME  # a twin-screw vessel's shafts take the order
        if law.full_astern:
            order = -_FULL_ASTERN
        else:
            order = law.rate if law.rate is not None else float(law.fraction or 0) * n0
        if not math.isfinite(order):
            raise ValueError(f"PropellerOrder: rate {order!r} 1/s: expected a finite rate "
                             "(orders beyond the vessel's n_max / n_astern are clipped)")
        sf[Lo.S_ENG_P0] = order
    else:
        si[Lo.S_ENGINE_LAW] = Lo.LAW_HOLD


def _positive(where: str, value: float, unit: str) -> float:
    if not (isinstance(value, int | float) and math.isfinite(value) and value > 0.0):
        raise ValueError(f"{where} = {value!r}: expected a positive finite number [{unit}]")
    return float(value)


def _pack_stop(stop: StopCondition, si: np.ndarray, sf: np.ndarray, T: float,
               U0: float) -> None:
    sf[Lo.S_STOP_SIGN] = 1.0
    name = type(stop).__name__
    if isinstance(stop, AfterTime):
        if (stop.duration is None) == (stop.duration_LU is None):
            raise ValueError("AfterTime: give exactly one of duration [s] or duration_LU")
        si[Lo.S_STOP] = Lo.STOP_TIME
        sf[Lo.S_MAX_DURATION] = (_positive("AfterTime.duration", stop.duration, "s")
                                 if stop.duration is not None else
                                 _positive("AfterTime.duration_LU", float(stop.duration_LU or 0),
                                           "ship lengths") * T)
        return
    limit = DEFAULT_TIMEOUT_LU * T
    if isinstance(stop, SpeedBelow) and stop.speed > 0.0:
        limit *= max(1.0, U0 / stop.speed)  # decay time to U grows as 1/U (SpeedBelow)
    sf[Lo.S_MAX_DURATION] = (limit if stop.timeout is None
                             else _positive(f"{name}.timeout", stop.timeout, "s"))
    if isinstance(stop, SurgeBelow):
        if not (math.isfinite(stop.speed) and stop.speed >= 0.0):
            raise ValueError(f"SurgeBelow.speed = {stop.speed!r}: expected a speed >= 0 [m/s]")
        si[Lo.S_STOP], sf[Lo.S_STOP_VALUE] = Lo.STOP_SURGE_BELOW, stop.speed
        return
    value = stop.speed if isinstance(stop, SpeedBelow | SpeedAbove) else stop.angle
    _positive(f"{name}.{'speed' if isinstance(stop, SpeedBelow | SpeedAbove) else 'angle'}",
              value, "m/s" if isinstance(stop, SpeedBelow | SpeedAbove) else "rad")
    if isinstance(stop, HeadingChange):
        if stop.direction not in (1, -1):
            raise ValueError("HeadingChange.direction must be +1 (starboard) or -1 (port)")
        si[Lo.S_STOP], sf[Lo.S_STOP_VALUE] = Lo.STOP_HEADING, stop.angle
        sf[Lo.S_STOP_SIGN] = float(stop.direction)
    elif isinstance(stop, AbsHeadingChange):
        si[Lo.S_STOP], sf[Lo.S_STOP_VALUE] = Lo.STOP_ABS_HEADING, stop.angle
    elif isinstance(stop, SpeedBelow):
        si[Lo.S_STOP], sf[Lo.S_STOP_VALUE] = Lo.STOP_SPEED_BELOW, stop.speed
    else:
        si[Lo.S_STOP], sf[Lo.S_STOP_VALUE] = Lo.STOP_SPEED_ABOVE, stop.speed


# ---- factories ---------------------------------------------------------------------------
def _sign(side: Side) -> int:
    if side not in ("starboard", "port"):
        raise ValueError(f"side = {side!r}: expected 'starboard' or 'port'")
    return 1 if side == "starboard" else -1


def _check_angle(name: str, value: float, hi: float = math.pi / 2) -> None:
    if not (0.0 < value <= hi) or not math.isfinite(value):
        raise ValueError(f"{name} = {value!r} rad: expected a magnitude in (0, {hi:.4g}] rad")


def turning_circle(*, rudder: float, side: Side = "starboard", heading_change: float | None =
                   None, duration: float | None = None) -> Manoeuvre:
    """Turning circle: rudder ``rudder`` [rad, magnitude] to ``side`` from a steady approach,
    propeller rate held, until the heading has changed by ``heading_change`` [rad] (default
    4 pi, two full turns, enough for the steady-turn metrics) or for ``duration`` [s]."""
    _check_angle("rudder", rudder)
    s = _sign(side)
    if duration is not None:
        until: StopCondition = AfterTime(duration=duration)
    else:
        until = AbsHeadingChange(angle=4 * math.pi if heading_change is None else heading_change)
    deg = math.degrees(rudder)
    return Manoeuvre(name=f"turning circle {deg:.4g} deg {side}", kind="turning_circle",
                     steps=(Step(rudder=RudderOrder(angle=s * rudder), until=until,
                                 label="rudder over"),),
                     info={"rudder": rudder, "side": side})


def zigzag(*, rudder: float, heading: float, side: Side = "starboard",
           executes: int = 5) -> Manoeuvre:
    """Zig-zag rudder/heading [rad, magnitudes], first execute to ``side``; ``executes``
    rudder orders in all (the default 5 gives the first three overshoots); the run ends when
    the heading crosses the check angle that would call for the next execute."""
    _check_angle("rudder", rudder)
    _check_angle("heading", heading)
    if executes < 2:
        raise ValueError(f"executes = {executes}: a zig-zag needs at least 2")
    s = _sign(side)
    steps = []
    for k in range(executes):
        sk = s if k % 2 == 0 else -s
        steps.append(Step(rudder=RudderOrder(angle=sk * rudder),
                          until=HeadingChange(angle=heading, direction=sk),
                          label=f"execute {k + 1}"))
    name = f"zig-zag {math.degrees(rudder):.4g}/{math.degrees(heading):.4g} {side}"
    return Manoeuvre(name=name, kind="zigzag", steps=tuple(steps),
                     info={"rudder": rudder, "heading": heading, "side": side})


#: Rudder angles [deg] of the default spiral, each to both sides (ITTC 7.5-04-02-01 suggests
#: steps of about 5 deg, finer near zero).
SPIRAL_ANGLES_DEG: tuple[float, ...] = (25.0, 20.0, 15.0, 10.0, 5.0, 3.0, 2.0, 1.0, 0.0)


def direct_spiral(*, angles: tuple[float, ...] | None = None, hold_LU: float = 15.0,
                  side: Side = "starboard") -> Manoeuvre:
    """Direct (Dieudonne) spiral: rudder held at each angle [rad] for ``hold_LU`` ship lengths,
    from ``side`` through zero to the other side and back. Default angles: SPIRAL_ANGLES_DEG."""
    a = tuple(math.radians(x) for x in SPIRAL_ANGLES_DEG) if angles is None else angles
    s = _sign(side)
    down = [s * x for x in a] + [-s * x for x in reversed(a) if x != 0.0]
    seq = down + down[-2::-1]  # through zero to the other side, then back
    steps = tuple(Step(rudder=RudderOrder(angle=d), until=AfterTime(duration_LU=hold_LU),
                       label=f"rudder {math.degrees(d):.3g} deg") for d in seq)
    return Manoeuvre(name="direct spiral", kind="direct_spiral", steps=steps,
                     info={"hold_LU": hold_LU, "side": side})


def reverse_spiral(*, r_primes: tuple[float, ...] = (0.6, 0.4, 0.3, 0.2, 0.1, 0.05, 0.0, -0.05,
                                                     -0.1, -0.2, -0.3, -0.4, -0.6),
                   hold_LU: float = 15.0, k_p: float | None = None,
                   k_i: float | None = None) -> Manoeuvre:
    """Reverse (Bech) spiral: yaw rate held at each r' = r L_pp/U by the PI rudder law
    (:class:`YawRateControl`) for ``hold_LU`` ship lengths; the mean rudder angle needed is the
    result (valid also inside the loop of an unstable ship)."""
    steps = tuple(Step(rudder=YawRateControl(r_prime=rp, k_p=k_p, k_i=k_i),
                       until=AfterTime(duration_LU=hold_LU), label=f"r' {rp:.3g}")
                  for rp in r_primes)
    return Manoeuvre(name="reverse spiral", kind="reverse_spiral", steps=steps,
                     info={"hold_LU": hold_LU})


def pull_out(*, rudder: float, side: Side = "starboard", turn_LU: float = 20.0,
             after_LU: float = 20.0) -> Manoeuvre:
    """Pull-out: rudder to ``side`` for ``turn_LU`` ship lengths, then midships for
    ``after_LU``; a stable ship's yaw rate decays to zero, an unstable one keeps turning."""
    _check_angle("rudder", rudder)
    s = _sign(side)
    return Manoeuvre(name=f"pull-out {math.degrees(rudder):.4g} deg {side}", kind="pull_out",
                     steps=(Step(rudder=RudderOrder(angle=s * rudder),
                                 until=AfterTime(duration_LU=turn_LU), label="turn"),
                            Step(rudder=RudderOrder(angle=0.0),
                                 until=AfterTime(duration_LU=after_LU), label="midships")),
                     info={"rudder": rudder, "side": side})


def acceleration(*, to_fraction: float | None = None, engine: EngineLaw | None = None,
                 duration_LU: float | None = None, duration: float | None = None) -> Manoeuvre:
    """Straight-line acceleration or deceleration with the rudder midships.

    Give ``to_fraction`` (the propeller rate is ordered to that fraction of the approach rate,
    ramping at the vessel's rate limit) or an explicit ``engine`` order: a
    :class:`PropellerOrder`, or for a vessel with a plant a :class:`FuelOrder` (the report's
    acceleration from rest: ``FuelOrder(flow=1.26, ramp_time=10)`` with the approach at rest;
    a deceleration by cutting fuel: ``FuelOrder(flow=0.0)``). The run lasts ``duration`` [s]
    or ``duration_LU`` ship lengths (default 60 L at the reference speed).
    """
    if (to_fraction is None) == (engine is None):
        raise ValueError("acceleration: give exactly one of to_fraction or engine")
    if to_fraction is not None:
        if not 0.0 <= to_fraction <= 3.0:
            raise ValueError(f"to_fraction = {to_fraction!r}: expected a value in [0, 3]")
        engine = PropellerOrder(fraction=to_fraction)
    assert engine is not None
    if duration is None and duration_LU is None:
        duration_LU = 60.0
    until = AfterTime(duration=duration, duration_LU=duration_LU)
    info: dict[str, Any] = {"to_fraction": to_fraction} if to_fraction is not None else {}
    if isinstance(engine, FuelOrder):
        info.update({k: getattr(engine, k) for k in ("flow", "fraction", "ramp_time", "rate")
                     if getattr(engine, k) is not None})
        up = engine.flow is None or engine.flow > 0.0
        name = f"{'acceleration' if up else 'deceleration'}: fuel order"
    elif to_fraction is not None:
        name = f"{'acceleration' if to_fraction >= 1 else 'deceleration'} to {to_fraction:.3g} n_0"
    else:
        name = "acceleration: propeller order"
    return Manoeuvre(name=name, kind="acceleration",
                     steps=(Step(rudder=RudderOrder(angle=0.0), engine=engine, until=until,
                                 label="engine order"),),
                     info=info)
