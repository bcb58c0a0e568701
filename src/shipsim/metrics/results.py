"""The result types of the standard-manoeuvre metrics (SI units; computed by
:mod:`shipsim.metrics.standard`, which re-exports them): turning circle, zig-zag, spiral, and
the MSC.137(76) §5.3 limits."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

Side = Literal["starboard", "port"]


@dataclass(frozen=True)
class TurningMetrics:
    """Turning-circle results (MSC.137(76) §4.2), SI units, measured from the rudder order t0.

    Attributes:
        side: 'starboard' or 'port', from the sign of the heading change after t0.
        advance: [m] distance travelled along the original course (psi(t0)) by the midship
            point from the rudder order to the 90 deg heading change (signed; positive for any
            ordinary turn).
        transfer: [m] magnitude of the distance perpendicular to the original course at 90 deg.
        tactical_diameter: [m] magnitude of the distance perpendicular to the original course
            at the 180 deg heading change.
        time_90, time_180: [s] time from t0 to the 90 / 180 deg heading change.
        steady_diameter: [m] diameter of the least-squares (Kasa algebraic) circle fitted to the
            midship track over the last 360 deg of heading change of the run.
        steady_u_over_U0: [-] time mean of u over that window, over U0.
        steady_v_over_U0: [-] magnitude of the time mean of v over that window, over U0.
        steady_drift: [rad] magnitude of the time mean of beta = atan2(-v, u).
        steady_r_prime: [-] time mean of |r| L / V, V = sqrt(u^2 + v^2) instantaneous.
        speed_loss: [-] 1 - V_steady / U0, V_steady the time mean of V over the window.
    """

    side: Side
    advance: float
    transfer: float
    tactical_diameter: float
    time_90: float
    time_180: float
    steady_diameter: float
    steady_u_over_U0: float
    steady_v_over_U0: float
    steady_drift: float
    steady_r_prime: float
    speed_loss: float


@dataclass(frozen=True)
class ZigzagMetrics:
    """Zig-zag results (MSC.137(76) §4.2.5-4.2.9, MSC/Circ.1053 §1.3.2), SI units.

    Executes: the 1st execute is the rudder order at t0; the n-th execute (n >= 2) is the
    (n-1)-th crossing of the check heading psi - psi0 = +-heading, alternating sides, starting
    on the side of the first turn.

    Attributes:
        side: 'starboard' or 'port', direction of the first execute (sign of the heading change).
        rudder, heading: [rad] nominal zig-zag magnitudes (as given, e.g. 10 deg / 10 deg).
        execute_times: [s] absolute times of the executes found (t0 first; at most five).
        overshoot_1, overshoot_2, overshoot_3: [rad] largest heading deviation beyond the check
            heading, at a heading extremum (yaw rate zero) between the 2nd/3rd/4th execute and
            the next execute (or the end of the run); NaN if not reached.
        initial_turning_time: [s] from t0 to the 2nd execute.
        time_to_check_yaw: [s] from the 2nd execute to the first heading extremum after it
            (first zero of the yaw rate); NaN if the run ended first.
        period: [s] from the 2nd to the 4th execute (a full cycle: the same check heading
            crossed in the same direction); NaN if not reached.
        initial_turning_ability: [m] track length of the midship point from t0 until
            |psi - psi0| = 10 deg, whatever the zig-zag angles (an IMO quantity only with 10 deg
            rudder); NaN if the heading change never reached 10 deg.
    """

    side: Side
    rudder: float
    heading: float
    execute_times: tuple[float, ...]
    overshoot_1: float
    overshoot_2: float
    overshoot_3: float
    initial_turning_time: float
    time_to_check_yaw: float
    period: float
    initial_turning_ability: float


@dataclass(frozen=True)
class SpiralMetrics:
    """Spiral-test results: steady points sorted by (delta, r') and the hysteresis loop.

    Attributes:
        delta: [rad] steady rudder angles, ascending (ties ordered by r').
        r_prime: [-] steady non-dimensional yaw rate r L / V at those rudder angles.
        loop_width: [rad] width in delta of the hysteresis loop (0 for a stable ship).
        loop_height: [-] r' range (max - min) of the points inside the loop (0 if no loop).
    """

    delta: tuple[float, ...]
    r_prime: tuple[float, ...]
    loop_width: float
    loop_height: float


@dataclass(frozen=True)
class ImoLimits:
    """MSC.137(76) §5.3 limits in SI units for ship length L [m] and approach speed V [m/s].

    Fields: L [m], V [m/s], L_over_V [s]; advance, tactical_diameter, initial_turning_ability
    [m] = 4.5 L, 5 L, 2.5 L; zigzag_10_first_overshoot [rad] = 10 deg if L/V < 10 s, 20 deg if
    L/V >= 30 s, else (5 + 0.5 L/V) deg; zigzag_10_second_overshoot [rad] = 25 deg, 40 deg,
    else (17.5 + 0.75 L/V) deg; zigzag_20_first_overshoot [rad] = 25 deg.
    """

    L: float
    V: float
    L_over_V: float
    advance: float
    tactical_diameter: float
    initial_turning_ability: float
    zigzag_10_first_overshoot: float
    zigzag_10_second_overshoot: float
    zigzag_20_first_overshoot: float
