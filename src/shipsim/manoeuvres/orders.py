"""The vocabulary of a manoeuvre's steps: the rudder, engine and thruster laws a
:class:`~shipsim.manoeuvres.standard.Step` holds and the conditions that end it (all
re-exported by :mod:`shipsim.manoeuvres.standard`, where the protocols are built and packed).

All angles in rad, times in s, speeds in m/s, propeller rates in 1/s, thrusts in N; ``*_LU``
fields are in ship lengths travelled at the approach speed."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Literal

from shipsim.manoeuvres.laws import (
    HeadingAutopilot,
    SpeedControl,
    StateFeedbackRudder,
    TrackFollowing,
)

Side = Literal["starboard", "port"]

#: Longest duration [ship lengths L_pp/U_0] of a step that waits for a heading or speed event
#: when the user gives no timeout; a step that reaches it is flagged as timed out.
DEFAULT_TIMEOUT_LU: float = 200.0


# ---- control laws ------------------------------------------------------------------------
@dataclass(frozen=True, kw_only=True)
class RudderOrder:
    """Order the rudder to ``angle`` [rad] (positive to starboard); the steering gear moves it
    at its rate limit. A Simulation refuses an angle beyond the vessel's maximum
    (:func:`shipsim.simulation.check_orders`); the compiled engine clips to it."""

    angle: float


@dataclass(frozen=True, kw_only=True)
class HoldRudder:
    """Keep the rudder order of the previous step."""


@dataclass(frozen=True, kw_only=True)
class YawRateControl:
    """PI control of the yaw rate by the rudder, for the reverse (Bech) spiral.

    delta_order = k_p e + k_i integral(e) dt with e = r'_c - r L_pp/U (U the instantaneous
    speed, so the order stays reachable as the ship slows in the turn), clipped to the maximum
    angle. ``r_prime`` is r'_c [-]. Gains: ``k_p`` [rad per unit r'] and ``k_i`` [rad per unit
    r' per s]; when None, k_p = 1 (an error of 0.1 in r' gives 0.1 rad of rudder) and
    k_i = k_p / (2 T) with the ship's time scale T = L_pp/U_0 (integral time 2 T). These
    defaults settle within the default 15 ship lengths per spiral step on the built-in
    vessels (tests/test_manoeuvres.py).
    """

    r_prime: float
    k_p: float | None = None
    k_i: float | None = None


RudderLaw = (RudderOrder | HoldRudder | YawRateControl | HeadingAutopilot | StateFeedbackRudder
             | TrackFollowing)


@dataclass(frozen=True, kw_only=True)
class PropellerOrder:
    """Order the propeller rate: ``rate`` [1/s], ``fraction`` of the approach rate, or
    ``full_astern`` (the vessel's largest astern rate, [propeller].n_astern). Negative rates
    go astern; a Simulation refuses a ``rate`` beyond n_max; otherwise the engine clips
    orders to the vessel's limits (n_max ahead, n_astern astern, 0 for a vessel with no
    astern rate; ``full_astern`` is the astern limit)."""

    rate: float | None = None
    fraction: float | None = None
    full_astern: bool = False

    def __post_init__(self) -> None:
        if (self.rate is not None) + (self.fraction is not None) + self.full_astern != 1:
            raise ValueError("PropellerOrder: give exactly one of rate [1/s], fraction [-] or "
                             "full_astern=True")


@dataclass(frozen=True, kw_only=True)
class HoldPropeller:
    """Keep the propeller-rate order (the approach rate at the start): free-running tests."""


@dataclass(frozen=True, kw_only=True)
class FuelOrder:
    """Order the fuel flow of a propulsion plant: ``flow`` [kg/s], or ``fraction`` of the
    approach flow. ``ramp_time`` [s]: the flow moves linearly from the approach flow to the
    order in this time (0 = a step); ``rate`` [kg/s^2]: at this rate; neither: at the plant's
    ``fuel_rate``. A Simulation refuses a ``flow`` above the plant's ``fuel_max``."""

    flow: float | None = None
    fraction: float | None = None
    ramp_time: float | None = None
    rate: float | None = None

    def __post_init__(self) -> None:
        if (self.flow is None) == (self.fraction is None):
            raise ValueError("FuelOrder: give exactly one of flow [kg/s] or fraction [-]")
        if self.ramp_time is not None and self.rate is not None:
            raise ValueError("FuelOrder: give at most one of ramp_time [s] or rate [kg/s^2]")
        for key in ("flow", "fraction", "ramp_time", "rate"):
            val = getattr(self, key)
            if val is not None and not (math.isfinite(val) and val >= 0.0):
                raise ValueError(f"FuelOrder.{key} = {val!r}: expected a finite value >= 0")
        if self.rate is not None and self.rate == 0.0:
            raise ValueError("FuelOrder.rate = 0: expected a positive rate [kg/s^2]")


@dataclass(frozen=True, kw_only=True)
class TwinPropellerOrder:
    """Order the two shafts of a twin-screw vessel separately: ``starboard`` and ``port``
    rates [1/s] (negative astern; clipped to n_max / n_astern)."""

    starboard: float
    port: float


EngineLaw = PropellerOrder | FuelOrder | TwinPropellerOrder | SpeedControl | HoldPropeller


# ---- thruster laws -----------------------------------------------------------------------
@dataclass(frozen=True, kw_only=True)
class ThrusterOrder:
    """Order the side thrusters by name: ``orders`` maps a thruster name (or '#1', '#2' for
    the vessel's first and second) to a fraction -1..1 of its T_max (positive along its
    thrust direction, to starboard for a tunnel thruster); thrusters not named get 0.
    ``angles`` maps a steerable azimuth thruster (``slew_rate`` in its vessel-file entry) to
    the thrust direction it is turned to [rad, -pi..pi] from the bow, positive to starboard,
    reached at its slew rate; one not named keeps its angle."""

    orders: Mapping[str, float]
    angles: Mapping[str, float] = field(default_factory=dict)


@dataclass(frozen=True, kw_only=True)
class YawKeepingThrusters:
    """Lateral shift with yaw keeping: both thrusters ordered the common fraction ``side``
    (-1..1, positive to starboard) with a PD correction c = k_p (psi - psi_0) + k_d r, the
    forward thruster (the vessel's first) f - c, the aft one f + c, each clipped to +-1.
    ``k_p`` [1/rad], ``k_d`` [s/rad]; the factory
    :func:`shipsim.manoeuvres.harbour.lateral_shift` gives documented defaults."""

    side: float
    k_p: float
    k_d: float


@dataclass(frozen=True, kw_only=True)
class HeadingAssistThruster:
    """The vessel's first (bow) thruster helps the step's heading law (autopilot, state
    feedback or track following): order -(k_p e + k_d r) as a fraction of T_max, e the
    heading error of that law; ``k_p`` [1/rad], ``k_d`` [s/rad]."""

    k_p: float
    k_d: float


@dataclass(frozen=True, kw_only=True)
class HeadingKeepingThruster:
    """The vessel's first thruster (a bow thruster) keeps the heading at the start of the
    run while the other forces move the ship: order -(k_p wrap(psi - psi_0) + k_d r) as a
    fraction of T_max, the sign reversed for a thruster aft of midship; the second thruster
    at the fixed fraction ``second``. ``k_p`` [1/rad], ``k_d`` [s/rad]; the factory
    :func:`shipsim.manoeuvres.harbour.parallel_shift` gives documented defaults."""

    k_p: float
    k_d: float
    second: float = 0.0


@dataclass(frozen=True, kw_only=True)
class HoldThrusters:
    """Keep the thruster orders of the previous step (0 at the start)."""


ThrusterLaw = (ThrusterOrder | YawKeepingThrusters | HeadingAssistThruster
               | HeadingKeepingThruster | HoldThrusters)


# ---- stop conditions ---------------------------------------------------------------------
@dataclass(frozen=True, kw_only=True)
class AfterTime:
    """End the step after ``duration`` [s] or ``duration_LU`` ship lengths (give one)."""

    duration: float | None = None
    duration_LU: float | None = None


@dataclass(frozen=True, kw_only=True)
class HeadingChange:
    """End the step when the heading has changed by ``angle`` [rad] from the original course
    in ``direction`` (+1 starboard, -1 port), located inside the integration step."""

    angle: float
    direction: int
    timeout: float | None = None


@dataclass(frozen=True, kw_only=True)
class AbsHeadingChange:
    """End the step when |psi - psi_0| reaches ``angle`` [rad]."""

    angle: float
    timeout: float | None = None


@dataclass(frozen=True, kw_only=True)
class SpeedBelow:
    """End the step when the speed U drops to ``speed`` [m/s]. Default ``timeout``:
    DEFAULT_TIMEOUT_LU L/U_0 times U_0/speed (at least 1), since an unpowered ship's speed
    decays as 1/t under quadratic resistance: the time to reach ``speed`` grows as 1/speed
    (the Esso Osaka takes about 21 000 s from 8 kn to 1 kn with the engine stopped)."""

    speed: float
    timeout: float | None = None


@dataclass(frozen=True, kw_only=True)
class SpeedAbove:
    """End the step when the speed U rises to ``speed`` [m/s]."""

    speed: float
    timeout: float | None = None


@dataclass(frozen=True, kw_only=True)
class SurgeBelow:
    """End the step when the surge velocity u drops to ``speed`` [m/s] (0: the ship has
    stopped its headway, the end of a stopping manoeuvre); ``timeout`` [s] as for SpeedBelow."""

    speed: float = 0.0
    timeout: float | None = None


StopCondition = (AfterTime | HeadingChange | AbsHeadingChange | SpeedBelow | SpeedAbove
                 | SurgeBelow)
