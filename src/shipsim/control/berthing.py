"""Automatic berthing (seed 001 Fig. 12; docs/harbour.md): a designated course to a point off
the berth, a speed schedule down to rest, a final lateral approach to the quay and a hold
alongside, flown by one controller that coordinates rudder, propeller(s) and side thrusters.

Geometry (earth frame of the run, x_0 along the original course, y_0 to starboard): the berth
is the target midship position (x_B, y_B) [m] and heading psi_B [rad]; the quay line runs
parallel to psi_B at 0.5 B + FENDER from the berth point on the berthing ``side``. The
designated course is a cubic Hermite curve from the start pose to the *off-berth point*, the
berth moved STANDOFF_B beams away from the quay, reaching it on the berth heading; it is
sampled into waypoints. A reference point moves along it at the approach speed and slows with
a constant deceleration (the schedule U_ref = min(U_0, sqrt(2 a d)), d the course left) to rest
at the off-berth point. Then the reference moves sideways to the berth on a minimum-jerk
profile (peak lateral speed LATERAL_SPEED) and holds there.

Control, every ``control_dt`` seconds (outside the compiled loop, as control/dp.py): the
position, heading and velocity errors against the reference (ground frame, turned into the
body frame) give a demanded body acceleration, a PID per axis with natural period
``period`` and damping ``zeta`` plus the reference's own acceleration; the force the
actuators must give is that acceleration times the bound model's inertia (with the
centripetal terms of the equations of motion) less the present non-actuator force (hull,
wind; computed from :func:`shipsim.control.allocation.total_force`); bounded least squares
(:func:`shipsim.control.allocation.allocate`, Gauss-Newton re-linearised) shares it over
the thrusters, the shaft(s) and the rudder(s). ``engine.advance`` then runs the ship for one
control interval with those orders.

Success (the issue's criteria, :data:`TOLERANCES`): heading within 3 deg of the berth's, the
midship point within 5 m of the berth, speed over ground below 0.1 m/s, and the lateral speed
towards the quay when the side first comes within the fender distance of the quay line
("contact", with CONTACT_TOLERANCE) below 0.15 m/s; a run that never reaches the fenders is
not alongside.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from shipsim import units
from shipsim.control.allocation import (
    Actuator,
    ActuatorSet,
    actuator_columns,
    allocate,
    total_force,
)
from shipsim.control.berthing_cli import berth_command
from shipsim.control.dp import _stitch
from shipsim.control.linearise import actuator_inputs
from shipsim.engine import layout as Lo
from shipsim.engine.bind import bind
from shipsim.engine.core import BoundModel, RawRun, advance
from shipsim.engine.state import I_DELTA, I_N, I_N2, I_PSI, I_R, I_TS1, I_U, I_V, I_X, I_Y
from shipsim.environment import Environment
from shipsim.plotting.berthing import plot_berthing
from shipsim.vessel.loader import Vessel, load_vessel

__all__ = ["FENDER", "TOLERANCES", "Berth", "BerthingRun", "berth_command",
           "berthing", "default_berth", "plot_berthing"]

Side = Literal["starboard", "port"]

#: Fender distance [m] between the ship's side and the quay line when alongside (the issue).
FENDER: float = 1.0
#: Success tolerances (the issue): heading [deg], position [m], speed over ground [m/s],
#: lateral speed at contact [m/s].
TOLERANCES: Mapping[str, float] = {"heading_deg": 3.0, "position_m": 5.0, "speed_mps": 0.1,
                                   "contact_lateral_speed_mps": 0.15}
#: "Within the fender distance" counts from FENDER + 0.1 m: a ship settling exponentially on
#: its berth would otherwise reach the fender distance only after an infinite time (shipsim's
#: choice).
CONTACT_TOLERANCE: float = 0.1
#: Default approach speed [m/s]: 2 kn, seed 001 Fig. 12's advance speed.
APPROACH_SPEED: float = units.knots_to_ms(2.0)
#: Off-berth point: 1.0 B from the berth, away from the quay (shipsim's choice: room for the
#: hull to swing on the final heading before the lateral approach).
STANDOFF_B: float = 1.0
#: Deceleration distance to rest [L_pp] (constant deceleration a = U_0^2 / (2 D)): 1 L
#: (shipsim's choice; at 2 kn a = 0.0037 m/s^2 for the research vessel, the shafts stop the
#: ship in 280 s).
DECELERATION_L: float = 1.0
#: Peak lateral speed of the final approach [m/s]; the minimum-jerk profile arrives with zero
#: speed (shipsim's choice, under the 0.15 m/s contact limit).
LATERAL_SPEED: float = 0.2
#: Controller: natural period [s], damping, integral time [periods] of each axis (slow
#: against the 3 s thruster lag, fast enough to follow the course at 2 kn; shipsim's choice).
PERIOD: float = 80.0
ZETA: float = 1.0
TI_PERIODS: float = 4.0
#: Largest crab angle [rad] of the approach (heading into the current): 30 deg.
MAX_CRAB: float = math.radians(30.0)
#: Moment arm of the allocation [L_pp]: 0.1 L weighs a yaw-moment error 5 times more than
#: the allocation's usual L/2, so that a saturated ship keeps its heading first and gives up
#: sway (a ship turned across wind and current loses far more; shipsim's choice).
ARM_L: float = 0.1
#: Hold alongside: the criteria must hold for SETTLE_S [s]; give up HOLD_MAX_S after the end
#: of the lateral approach.
SETTLE_S: float = 30.0
HOLD_MAX_S: float = 600.0
#: Number of waypoints the designated course is reported by.
N_WAYPOINTS: int = 8


@dataclass(frozen=True, kw_only=True)
class Berth:
    """Target midship position ``x``, ``y`` [m] and heading ``heading`` [rad] alongside; the
    quay on ``side`` at 0.5 B + FENDER from the berth point."""

    x: float
    y: float
    heading: float
    side: Side = "starboard"

    def __post_init__(self) -> None:
        if self.side not in ("starboard", "port"):
            raise ValueError(f"Berth.side = {self.side!r}: expected 'starboard' or 'port'")
        for k in ("x", "y", "heading"):
            if not math.isfinite(getattr(self, k)):
                raise ValueError(f"Berth.{k}: expected a finite number")

    @property
    def normal(self) -> np.ndarray:
        """Unit vector (earth frame) from the berth point towards the quay."""
        s = 1.0 if self.side == "starboard" else -1.0
        return s * np.array([-math.sin(self.heading), math.cos(self.heading)])

    @property
    def tangent(self) -> np.ndarray:
        return np.array([math.cos(self.heading), math.sin(self.heading)])

    def quay_offset(self, B: float) -> float:
        """Distance [m] of the quay line from the berth point."""
        return 0.5 * B + FENDER


def default_berth(vessel: Vessel, *, heading: float = 0.0, side: Side = "starboard") -> Berth:
    """The issue's default: 3 L ahead and 1 L to ``side`` of a ship starting at the origin on
    ``heading`` [rad], berth heading as at the start."""
    L = vessel.L_pp
    s = 1.0 if side == "starboard" else -1.0
    c, sn = math.cos(heading), math.sin(heading)
    return Berth(x=3 * L * c - s * L * sn, y=3 * L * sn + s * L * c, heading=heading, side=side)


@dataclass(frozen=True)
class _Course:
    """Arc-length-parametrised designated course."""

    s: np.ndarray
    xy: np.ndarray
    heading: np.ndarray
    curvature: np.ndarray

    @property
    def length(self) -> float:
        return float(self.s[-1])

    def at(self, s: float) -> tuple[np.ndarray, float, float]:
        s = min(max(s, 0.0), self.length)
        p = np.array([np.interp(s, self.s, self.xy[:, 0]), np.interp(s, self.s, self.xy[:, 1])])
        h = float(np.interp(s, self.s, np.unwrap(self.heading)))
        return p, h, float(np.interp(s, self.s, self.curvature))


def _course(p0: np.ndarray, h0: float, p1: np.ndarray, h1: float, n: int = 400) -> _Course:
    """Cubic Hermite curve p0 -> p1 with unit tangents on h0, h1 scaled by the chord."""
    chord = float(np.hypot(*(p1 - p0)))
    t0 = chord * np.array([math.cos(h0), math.sin(h0)])
    t1 = chord * np.array([math.cos(h1), math.sin(h1)])
    tau = np.linspace(0.0, 1.0, n)[:, None]
    h00, h10 = 2 * tau**3 - 3 * tau**2 + 1, tau**3 - 2 * tau**2 + tau
    h01, h11 = -2 * tau**3 + 3 * tau**2, tau**3 - tau**2
    xy = h00 * p0 + h10 * t0 + h01 * p1 + h11 * t1
    d1 = (6 * tau**2 - 6 * tau) * p0 + (3 * tau**2 - 4 * tau + 1) * t0 \
        + (-6 * tau**2 + 6 * tau) * p1 + (3 * tau**2 - 2 * tau) * t1
    d2 = (12 * tau - 6) * p0 + (6 * tau - 4) * t0 + (-12 * tau + 6) * p1 + (6 * tau - 2) * t1
    speed = np.hypot(d1[:, 0], d1[:, 1])
    curv = (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.maximum(speed, 1e-12) ** 3
    seg = np.hypot(*np.diff(xy, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    return _Course(s=s, xy=xy, heading=np.arctan2(d1[:, 1], d1[:, 0]), curvature=curv)


def _wrap(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


@dataclass(frozen=True)
class BerthingRun:
    """A berthing run: the stitched engine run, the berth, the course's waypoints (earth
    frame [m]), the phase of each control step, the actuators used and the metrics."""

    raw: RawRun
    berth: Berth
    waypoints: np.ndarray
    course: np.ndarray
    reference: np.ndarray
    phases: tuple[str, ...]
    actuators: tuple[str, ...]
    metrics: dict[str, Any]
    vessel: Vessel = field(repr=False)


def _allocate(model: BoundModel, s: np.ndarray, demand: np.ndarray, names: tuple[str, ...],
              arm: float, iterations: int) -> tuple[dict[str, float], np.ndarray]:
    """Bounded least squares over the actuators ``names`` only (others held at 0), the
    columns re-linearised at each answer; a 2 %-of-range secant step, so that a shaft at
    n = 0 (thrust ~ n|n|, zero slope) still gets a usable column. Returns the commands and
    the residual (X, Y, N) of the last linearisation."""
    inputs = {i.name: i for i in actuator_inputs(model)}
    best: tuple[dict[str, float], np.ndarray] | None = None
    starts: list[dict[str, float]] = [{}]
    if "n" in names and "n_2" in names:  # the two senses of a split-shaft side force
        hi = float(inputs["n"].upper)
        starts += [{"n": 0.5 * hi, "n_2": -0.5 * hi}, {"n": -0.5 * hi, "n_2": 0.5 * hi}]
    arm_w = np.array([1.0, 1.0, 1.0 / arm])
    for start in starts:
        st = s.copy()
        for name, val in start.items():
            st[inputs[name].index] = val
        cmd: dict[str, float] = {}
        residual = np.zeros(3)
        for _ in range(iterations):
            full = actuator_columns(model, st, rel_step=0.02)
            acts: tuple[Actuator, ...] = tuple(a for a in full.actuators if a.name in names)
            alloc = allocate(demand, ActuatorSet(actuators=acts, force=full.force),
                             moment_arm=arm)
            cmd = dict(alloc.commands)
            residual = np.array(alloc.residual)
            for name, val in cmd.items():
                st[inputs[name].index] = val
        if best is None or np.linalg.norm(arm_w * residual) < np.linalg.norm(arm_w * best[1]):
            best = (cmd, residual)
        if np.all(np.abs(best[1]) <= 0.02 * np.maximum(np.abs(demand), 1.0)):
            break  # met: no other start needed
    assert best is not None
    return best


def _gap_and_lateral(vessel: Vessel, berth: Berth, states: np.ndarray,
                     ground: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Gap [m] between the hull's quay-side extreme and the quay line, and the ground speed
    towards the quay [m/s], at each sample."""
    from shipsim.plotting.figures import hull_outline

    hx, hy = hull_outline(vessel.L_pp, vessel.particulars["B"])
    nrm = berth.normal
    bp = np.array([berth.x, berth.y])
    c, sn = np.cos(states[:, I_PSI])[:, None], np.sin(states[:, I_PSI])[:, None]
    ex = states[:, I_X][:, None] + c * hx - sn * hy
    ey = states[:, I_Y][:, None] + sn * hx + c * hy
    reach = ((ex - bp[0]) * nrm[0] + (ey - bp[1]) * nrm[1]).max(axis=1)
    return berth.quay_offset(vessel.particulars["B"]) - reach, ground @ nrm


def _ground_velocity(states: np.ndarray, env: Environment) -> np.ndarray:
    c, sn = np.cos(states[:, I_PSI]), np.sin(states[:, I_PSI])
    u, v = states[:, I_U], states[:, I_V]
    vx = u * c - v * sn + env.current_speed * math.cos(env.current_direction)
    vy = u * sn + v * c + env.current_speed * math.sin(env.current_direction)
    return np.stack([vx, vy], axis=1)


def berthing(vessel: str | Vessel, *, berth: Berth | None = None, side: Side = "starboard",
             environment: Environment | None = None, bow_thruster: bool = True,
             speed: float = APPROACH_SPEED, lateral_speed: float | None = None,
             control_dt: float = 2.0, dt: float = 0.5,
             period: float = PERIOD, max_time: float = 3600.0) -> BerthingRun:
    """Automatic berthing of ``vessel`` from a steady straight run at ``speed`` [m/s]
    (default 2 kn) on heading 0 at the origin to ``berth`` (default :func:`default_berth`
    on ``side``), in ``environment`` (calm by default); ``bow_thruster=False`` leaves the
    thrusters forward of midship unused. ``lateral_speed`` [m/s]: peak speed of the final
    lateral approach (default LATERAL_SPEED, half that without the bow thruster, whose
    weaker sway control overshoots). ``control_dt`` [s] control period, ``dt`` [s] RK4
    step (explicit: the thrusters' 3-s lag needs a short one), ``period`` [s] the natural
    period of the position/heading loop, ``max_time`` [s] a bound on the whole run."""
    v = load_vessel(vessel) if isinstance(vessel, str) else vessel
    env = environment if environment is not None else Environment()
    b = berth if berth is not None else default_berth(v, side=side)
    model = bind(v, env)
    names = _actuator_names(model, bow_thruster)
    thr_names = [t for t, _ in v.thrusters]
    s = np.array(model.steady_state(speed) if speed > 0.0 else model.straight_state(0.0, 0.0),
                 dtype=np.float64)
    if lateral_speed is None:
        lateral_speed = LATERAL_SPEED if bow_thruster else 0.5 * LATERAL_SPEED
    plan = _plan(model, env, b, s, lateral_speed=lateral_speed, period=period)
    ref = _Reference(u_ref=plan.speed)
    integ = np.zeros(3)
    settled_since: float | None = None
    runs: list[RawRun] = []
    phases: list[str] = []
    ref_log: list[tuple[float, float, float]] = []
    t = 0.0
    while t < max_time - 1e-9:
        target = _reference(plan, ref, s, t)
        ref_log.append((float(target[0][0]), float(target[0][1]), target[1]))
        demand, e = _force_demand(model, plan, env, s, target, integ)
        cmd, residual = _allocate(model, s, demand, names, ARM_L * v.L_pp, 3)
        # anti-windup: integrate only the axes the actuators could meet (within 5 %)
        h = min(control_dt, max_time - t)
        met = np.abs(residual) <= 0.05 * np.maximum(np.abs(demand), 1.0)
        integ += h * e * met
        raw = advance(model, s, duration=h, dt=min(dt, h), t0=t,
                      rudder_order=cmd.get("delta", 0.0), rate_order=cmd.get("n", 0.0),
                      rate_order_2=cmd.get("n_2"),
                      thruster_orders=tuple(cmd.get(n, 0.0) for n in thr_names))
        if ref.phase == "approach":
            ref.s_ref += ref.u_ref * h
        runs.append(raw)
        phases.append(ref.phase)
        s = raw.states[-1].copy()
        t = float(raw.t[-1])
        if ref.phase == "hold":
            settled_since = _settled_since(v, b, env, s, t, settled_since)
            if (settled_since is not None and t - settled_since >= SETTLE_S) \
                    or t - ref.t_hold0 > HOLD_MAX_S:
                break
    run = _stitch(runs)
    return BerthingRun(raw=run, berth=b, waypoints=plan.waypoints, course=plan.course.xy,
                       reference=np.array(ref_log), phases=tuple(phases), actuators=names,
                       metrics=_run_metrics(model, b, env, run, settled_since, names), vessel=v)


def _actuator_names(model: BoundModel, bow_thruster: bool) -> tuple[str, ...]:
    """The actuators the controller orders (shipsim.control.linearise.actuator_inputs);
    without ``bow_thruster`` not the thrusters forward of midship."""
    names = tuple(a.name for a in actuator_inputs(model))
    if not bow_thruster:
        names = tuple(n for n in names if not any(n == t and float(d["x"]) > 0.0
                                                  for t, d in model.vessel.thrusters))
    return names


def _run_metrics(model: BoundModel, b: Berth, env: Environment, run: RawRun,
                 settled_since: float | None, names: tuple[str, ...]) -> dict[str, Any]:
    """The run's metrics (:func:`_metrics`); a ship not alongside also says why it could not
    hold the berth, where the actuators cannot meet wind and current there."""
    metrics = _metrics(model.vessel, b, env, run, settled_since, names)
    if not metrics["alongside"]:
        hold = _holding_check(model, b, env, names)
        if hold:
            metrics["reason"] = hold + "; " + metrics["reason"]
    return metrics


@dataclass(frozen=True)
class _Plan:
    """What stays fixed through a berthing run: the designated course to the off-berth
    point ``off`` [m] and its waypoints, the speed over ground at the start ``speed``
    [m/s] and the deceleration ``decel`` [m/s^2] of the schedule, the current's velocity
    ``cur`` [m/s], the lateral approach (distance ``lat_dist`` [m] in ``lat_T`` [s]), the
    PID gains per axis (``kp`` [1/s^2], ``kd`` [1/s], ``ki`` [1/s^3]), the sway-yaw inertia
    matrix ``M`` and the length L [m]."""

    berth: Berth
    course: _Course
    waypoints: np.ndarray
    off: np.ndarray
    speed: float
    decel: float
    cur: np.ndarray
    lat_dist: float
    lat_T: float
    kp: float
    kd: float
    ki: float
    M: np.ndarray
    L: float


@dataclass
class _Reference:
    """The moving reference: its ``phase`` (approach, lateral, hold), the distance
    ``s_ref`` [m] run along the course at speed ``u_ref`` [m/s], and the times [s] the
    lateral approach and the hold began."""

    u_ref: float
    phase: str = "approach"
    s_ref: float = 0.0
    t_lat0: float = 0.0
    t_hold0: float = 0.0


def _plan(model: BoundModel, env: Environment, b: Berth, s: np.ndarray, *,
          lateral_speed: float, period: float) -> _Plan:
    """The designated course from the start state ``s`` to the off-berth point, leaving the
    start along the ship's course over ground (in a current not its heading), the speed
    schedule, the lateral approach's duration (minimum jerk: peak speed 1.875 d / T) and
    the controller's gains for natural ``period`` [s], damping ZETA and integral time
    TI_PERIODS periods."""
    v, P = model.vessel, model.P
    L, B = v.L_pp, v.particulars["B"]
    g0 = _ground_velocity(s[None, :], env)[0]
    speed = float(np.hypot(*g0))
    h0 = math.atan2(g0[1], g0[0]) if speed > 1e-6 else float(s[I_PSI])
    cur = env.current_speed * np.array([math.cos(env.current_direction),
                                        math.sin(env.current_direction)])
    off = np.array([b.x, b.y]) - STANDOFF_B * B * b.normal
    course = _course(np.array([s[I_X], s[I_Y]]), h0, off, b.heading)
    wp_s = np.linspace(0.0, course.length, N_WAYPOINTS)
    waypoints = np.array([course.at(x)[0] for x in wp_s])
    decel = max(speed * speed / (2.0 * DECELERATION_L * L), 1e-6)
    if speed > 0.0:
        decel = max(decel, speed * speed / (2.0 * course.length))
    lat_dist = STANDOFF_B * B
    lat_T = 1.875 * lat_dist / lateral_speed
    # gains (accelerations per error)
    w = 2.0 * math.pi / period
    kp, kd, ki = w * w, 2.0 * ZETA * w, w * w / (TI_PERIODS * period)
    M = np.array([[P[Lo.P_A11], P[Lo.P_A12]], [P[Lo.P_A21], P[Lo.P_A22]]])
    return _Plan(berth=b, course=course, waypoints=waypoints, off=off, speed=speed,
                 decel=decel, cur=cur, lat_dist=lat_dist, lat_T=lat_T, kp=kp, kd=kd, ki=ki,
                 M=M, L=L)


_Target = tuple[np.ndarray, float, np.ndarray, np.ndarray, float]


def _reference(plan: _Plan, ref: _Reference, s: np.ndarray, t: float) -> _Target:
    """The reference at time ``t`` [s]: position [m], heading [rad], earth velocity [m/s]
    and acceleration [m/s^2], yaw rate [rad/s]; moves ``ref`` on to the lateral approach at
    the end of the course and to the hold at the end of the lateral approach."""
    b = plan.berth
    if ref.phase == "approach":
        speed = plan.speed
        left = plan.course.length - ref.s_ref
        ref.u_ref = u_ref = min(speed, math.sqrt(max(2.0 * plan.decel * left, 0.0)))
        p_ref, h_ref, kappa = plan.course.at(ref.s_ref)
        tang = np.array([math.cos(h_ref), math.sin(h_ref)])
        a_along = -plan.decel if u_ref < speed else 0.0
        v_ref = u_ref * tang
        a_ref = a_along * tang + u_ref * u_ref * kappa * np.array([-tang[1], tang[0]])
        r_ref = u_ref * kappa
        # crab: head along the velocity through the water, faded out with the speed
        wv = v_ref - plan.cur
        nrm = np.array([-tang[1], tang[0]])
        los = math.atan2(float((p_ref - s[[I_X, I_Y]]) @ nrm), plan.L)  # back onto the course
        crab = max(-MAX_CRAB, min(MAX_CRAB,
                                  _wrap(math.atan2(wv[1], wv[0]) - h_ref) + los))
        h_ref += crab * (u_ref / speed if speed > 0.0 else 0.0)
        if left <= 1e-3 or u_ref < 1e-3:
            ref.phase, ref.t_lat0 = "lateral", t
    if ref.phase in ("lateral", "hold"):
        lat_T, lat_dist = plan.lat_T, plan.lat_dist
        tau = min((t - ref.t_lat0) / lat_T, 1.0)
        frac = 10 * tau**3 - 15 * tau**4 + 6 * tau**5
        dfrac = (30 * tau**2 - 60 * tau**3 + 30 * tau**4) / lat_T if tau < 1.0 else 0.0
        ddfrac = (60 * tau - 180 * tau**2 + 120 * tau**3) / lat_T**2 if tau < 1.0 else 0.0
        p_ref = plan.off + frac * lat_dist * b.normal
        h_ref, r_ref = b.heading, 0.0
        v_ref = dfrac * lat_dist * b.normal
        a_ref = ddfrac * lat_dist * b.normal
        if ref.phase == "lateral" and tau >= 1.0:
            ref.phase, ref.t_hold0 = "hold", t
    return p_ref, h_ref, v_ref, a_ref, r_ref


def _force_demand(model: BoundModel, plan: _Plan, env: Environment, s: np.ndarray,
                  target: _Target, integ: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The force (X [N], Y [N], N [N m]) the actuators must give at state ``s`` to follow
    ``target``: the PID acceleration on the body-frame errors (ground-referenced
    velocities; ``integ`` the integrated errors) plus the reference's own acceleration,
    times the inertia with the centripetal terms, less the non-actuator force; and the
    errors (surge [m], sway [m], heading [rad])."""
    P = model.P
    p_ref, h_ref, v_ref, a_ref, r_ref = target
    psi = float(s[I_PSI])
    c, sn = math.cos(psi), math.sin(psi)
    rot = np.array([[c, sn], [-sn, c]])  # earth -> body
    g = _ground_velocity(s[None, :], env)[0]
    e_pos = rot @ (p_ref - s[[I_X, I_Y]])
    e_vel = rot @ (v_ref - g)
    e_psi = _wrap(h_ref - psi)
    e = np.array([e_pos[0], e_pos[1], e_psi])
    ed = np.array([e_vel[0], e_vel[1], r_ref - s[I_R]])
    a_ff = np.concatenate([rot @ a_ref, [0.0]])
    acc = a_ff + plan.kp * e + plan.kd * ed + plan.ki * integ
    full = actuator_columns(model, s, rel_step=0.02)
    other = total_force(model, s[None, :])[0] - full.force
    u, vv, r = float(s[I_U]), float(s[I_V]), float(s[I_R])
    X = P[Lo.P_MU] * acc[0] - P[Lo.P_CVR] * vv * r - P[Lo.P_CRR] * r * r - other[0]
    YN = plan.M @ acc[1:] + np.array([P[Lo.P_CUR] * u * r, P[Lo.P_CNUR] * u * r]) - other[1:]
    return np.array([X, YN[0], YN[1]]), e


def _settled_since(v: Vessel, b: Berth, env: Environment, s: np.ndarray, t: float,
                   since: float | None) -> float | None:
    """While holding: the time [s] the success criteria have held since (None: not met
    at ``t``)."""
    if _criteria(v, b, env, s):
        return t if since is None else since
    return None


def _holding_check(model: BoundModel, b: Berth, env: Environment,
                   names: tuple[str, ...]) -> str | None:
    """Why a ship cannot lie at the berth: the wind and current force on the ship at rest
    there (X, Y, N) and what the actuators ``names`` leave of it at best (None if met)."""
    s = np.array(model.straight_state(0.0, 0.0), dtype=np.float64)
    s[I_X], s[I_Y], s[I_PSI] = b.x, b.y, b.heading
    c, sn = math.cos(b.heading), math.sin(b.heading)
    cx = env.current_speed * math.cos(env.current_direction)
    cy = env.current_speed * math.sin(env.current_direction)
    s[I_U], s[I_V] = -(c * cx + sn * cy), -(-sn * cx + c * cy)  # at rest over the ground
    F = total_force(model, s[None, :])[0]
    _, res = _allocate(model, s, -F, names, ARM_L * model.vessel.L_pp, 8)
    if np.all(np.abs(res) <= 0.02 * np.maximum(np.abs(F), 1.0)):
        return None
    return (f"the actuators used ({', '.join(names)}) cannot hold the ship at rest at the "
            f"berth: wind and current give Y = {F[1] / 1e3:.0f} kN, N = {F[2] / 1e3:.0f} "
            f"kN m, the best allocation leaves {res[1] / 1e3:.0f} kN, {res[2] / 1e3:.0f} "
            "kN m")


def _errors(v: Vessel, b: Berth, env: Environment, s: np.ndarray) -> tuple[float, float, float]:
    pos = math.hypot(s[I_X] - b.x, s[I_Y] - b.y)
    head = abs(math.degrees(_wrap(float(s[I_PSI]) - b.heading)))
    spd = float(np.hypot(*_ground_velocity(s[None, :], env)[0]))
    return pos, head, spd


def _criteria(v: Vessel, b: Berth, env: Environment, s: np.ndarray) -> bool:
    pos, head, spd = _errors(v, b, env, s)
    return (pos <= TOLERANCES["position_m"] and head <= TOLERANCES["heading_deg"]
            and spd <= TOLERANCES["speed_mps"])


def _metrics(v: Vessel, b: Berth, env: Environment, run: RawRun, settled: float | None,
             names: tuple[str, ...]) -> dict[str, Any]:
    st = run.states
    ground = _ground_velocity(st, env)
    gap, lat = _gap_and_lateral(v, b, st, ground)
    hit = np.nonzero(gap <= FENDER + CONTACT_TOLERANCE)[0]
    contact = float(lat[hit[0]]) if hit.size else None
    pos, head, spd = _errors(v, b, env, st[-1])
    fr = [np.max(np.abs(st[:, I_TS1 + i])) / float(d["T_max"])
          for i, (_, d) in enumerate(v.thrusters)]
    shafts = [float(np.max(np.abs(st[:, i]))) for i in (I_N, I_N2)]
    m: dict[str, Any] = {
        "alongside": False,
        "final_position_error_m": pos,
        "final_heading_error_deg": head,
        "final_speed_mps": spd,
        "contact_lateral_speed_mps": contact,
        "time_s": float(settled if settled is not None else run.t[-1]),
        "max_rudder_deg": math.degrees(float(np.max(np.abs(st[:, I_DELTA])))),
        "max_thrust_fraction": float(max(fr)) if fr else 0.0,
        "min_quay_gap_m": float(np.min(gap)),
        "max_shaft_rate_rps": max(shafts),
        "actuators": list(names),
    }
    reasons = []
    if pos > TOLERANCES["position_m"]:
        reasons.append(f"midship point {pos:.1f} m from the berth (limit 5 m)")
    if head > TOLERANCES["heading_deg"]:
        reasons.append(f"heading {head:.1f} deg off the berth's (limit 3 deg)")
    if spd > TOLERANCES["speed_mps"]:
        reasons.append(f"speed over ground {spd:.3f} m/s (limit 0.1 m/s)")
    if contact is None:
        reasons.append(f"never reached the fenders (closest gap {np.min(gap):.1f} m to the "
                       f"quay line, fender {FENDER:g} m)")
    elif contact > TOLERANCES["contact_lateral_speed_mps"]:
        reasons.append(f"lateral speed at contact {contact:.3f} m/s (limit 0.15 m/s)")
    if float(np.min(gap)) < 0.0:
        reasons.append(f"hull crossed the quay line by {-np.min(gap):.1f} m")
    m["alongside"] = not reasons and settled is not None
    if settled is None and not reasons:
        reasons.append("criteria not held for the settling time")
    m["reason"] = "; ".join(reasons) if reasons else None
    return m
