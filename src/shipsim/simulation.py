"""Simulation: joins a vessel, a manoeuvre and solver options, and runs them.

Nothing is computed until :meth:`Simulation.run` (labelled :class:`~shipsim.result.Result`) or
:meth:`Simulation.run_raw` (plain arrays from the compiled engine). The approach condition is
steady straight motion at ``speed`` with the propeller at its self-propulsion rate for that
speed (found by root finding and reported), unless ``rpm`` fixes the rate; in that case the
approach speed is still ``speed`` and the ship may accelerate or slow down.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np

from shipsim import __version__, grounding, units
from shipsim._memo import BoundedMemo
from shipsim.components import depth as shallow_water
from shipsim.engine import layout as Lo
from shipsim.engine.core import BoundModel, RawRun, bind, check_run, integrate, spectral_radius
from shipsim.engine.state import AUX_FIELDS, I_N, I_U, I_WF
from shipsim.environment import CALM, Environment
from shipsim.errors import CapabilityError, InputError, StepWarning
from shipsim.manoeuvres.standard import (
    FuelOrder,
    Manoeuvre,
    PropellerOrder,
    RudderOrder,
    ThrusterOrder,
)
from shipsim.result import Result
from shipsim.squat import DEFAULT_METHOD, METHODS, squat
from shipsim.vessel.loader import Vessel, load_vessel

__all__ = ["OperatingPoint", "Simulation", "SolverOptions", "StepWarning", "check_capabilities",
           "check_limits", "check_orders", "operating_point", "simulate"]

#: Relative tolerance on the nominal speed of a perturbation model without propeller (the
#: Mariner's U_0 is 15.0016 kn; 15 kn is that speed).
NOMINAL_SPEED_TOLERANCE: float = 1e-3

#: Relative slack on a vessel's limits: an order equal to the limit up to the rounding of the
#: vessel file is valid (35 deg is 0.6108652 rad; the files give 0.610865).
_SLACK = 1e-5


@dataclass(frozen=True, kw_only=True)
class SolverOptions:
    """Integrator settings. ``dt`` [s]: RK4 step; None = the vessel's default step
    (BoundModel.default_step at the approach speed), which is reported in the result.
    ``control_period`` [s]: how often the manoeuvre's feedback laws (autopilots, the yaw-rate
    law, yaw keeping by thrusters, speed control) read the state, holding their orders in
    between as a digital controller does; None = the vessel's default step, also when a
    smaller ``dt`` is given (a finer step then refines the integration, not the controller).
    Both are reported in the result's attributes."""

    dt: float | None = None
    method: str = "rk4"
    control_period: float | None = None

    def __post_init__(self) -> None:
        if self.method != "rk4":
            raise ValueError(f"method = {self.method!r}: only 'rk4' (fixed-step, compiled) is "
                             "available in the engine; scipy solvers serve as test references")
        for name in ("dt", "control_period"):
            v = getattr(self, name)
            if v is not None and not (v > 0.0 and math.isfinite(v)):
                raise ValueError(f"{name} = {v!r}: expected a positive time in seconds")


#: Bound models of the last few (vessel, environment) pairs [count]: repeated runs of one
#: vessel (a user's loop, the console, the API by name) bind it once. A BoundModel is
#: immutable (P read-only); shipsim's choice of size, a few kB each.
BOUND_CACHE_SIZE = 32
_BOUND: BoundedMemo[tuple[int, Environment], BoundModel] = BoundedMemo(BOUND_CACHE_SIZE)


def _bound(vessel: Vessel, environment: Environment) -> BoundModel:
    """``bind(vessel, environment)``, kept for this vessel object (by identity: the cached
    model holds the vessel, so its id cannot be reused while the entry lives) and this
    (immutable, hashable) environment."""
    key = (id(vessel), environment)
    model = _BOUND.get(key)
    if model is not None and model.vessel is vessel:
        return model
    model = bind(vessel, environment)
    _BOUND.put(key, model)
    return model


@dataclass(frozen=True)
class Simulation:
    """A vessel (or its name/path), a manoeuvre and the approach condition.

    ``speed``: approach speed [m/s], default the vessel's design approach speed U_0 (0: start
    at rest, for vessels with a propeller; in shallow water, ``environment.depth``, the speed
    the deep-water self-propulsion rate at U_0 holds there, see
    :func:`shallow_approach_speed`); ``rate``: propeller rate [1/s] held during the
    approach, default the self-propulsion rate at ``speed``; ``fuel``: fuel flow [kg/s] of a
    vessel with a propulsion plant, default the flow that holds ``speed`` steady;
    ``environment``: current and wind (:class:`~shipsim.environment.Environment`, default
    calm), acting from t = 0; the approach rate balances the surge force with them acting
    (a beam wind then starts the ship drifting and turning);
    ``options``: :class:`SolverOptions`; ``squat_method``: the :mod:`shipsim.squat` method of
    the squat, trim and under-keel clearance along a run in shallow water (and of its
    grounding, :mod:`shipsim.grounding`).
    """

    vessel: Vessel | str
    manoeuvre: Manoeuvre
    speed: float | None = field(default=None, kw_only=True)
    rate: float | None = field(default=None, kw_only=True)
    fuel: float | None = field(default=None, kw_only=True)
    environment: Environment = field(default=CALM, kw_only=True)
    options: SolverOptions = field(default_factory=SolverOptions, kw_only=True)
    formulation: str | None = field(default=None, kw_only=True)
    squat_method: str = field(default=DEFAULT_METHOD, kw_only=True)

    def __post_init__(self) -> None:
        if self.squat_method not in METHODS:
            raise InputError(f"squat method {self.squat_method!r}: expected one of "
                             f"{', '.join(METHODS)}")

    @cached_property
    def model(self) -> BoundModel:
        """The vessel (in the chosen formulation) bound to the compiled engine with the
        run's current and wind, after checking that it can do the manoeuvre."""
        v = self.vessel if isinstance(self.vessel, Vessel) else load_vessel(self.vessel)
        v = v.with_formulation(self.formulation)
        check_capabilities(v, self.manoeuvre, self.environment)
        return _bound(v, self.environment)

    @cached_property
    def approach_speed(self) -> float:
        """Approach speed U_0 [m/s] used."""
        v = self.model.vessel
        U = v.U_0 if self.speed is None else self.speed
        if not (U >= 0.0 and math.isfinite(U)):
            raise ValueError(f"speed = {U!r} m/s: the approach speed must be >= 0")
        if v.propeller.model == "none":
            if abs(U - v.U_0) > NOMINAL_SPEED_TOLERANCE * v.U_0:
                raise InputError(
                    f"speed = {units.ms_to_knots(U):.4g} kn: {v.name} is a perturbation model "
                    "without propeller, valid only about its nominal speed U_0 = "
                    f"{units.ms_to_knots(v.U_0):.6g} kn (within "
                    f"{100 * NOMINAL_SPEED_TOLERANCE:g} %); give that speed or none")
            return v.U_0  # within the tolerance: the model's own speed
        if self._holds_deep_rate:
            return shallow_approach_speed(self.model)
        return U

    @property
    def _holds_deep_rate(self) -> bool:
        """In shallow water with no speed, rate or fuel given, a rate-ordered ship keeps the
        engine setting of its deep-water approach (the self-propulsion rate at U_0) and
        approaches at the speed that rate holds in the shallow water."""
        v = self.model.vessel
        return (self.environment.depth is not None and self.speed is None
                and self.rate is None and self.fuel is None
                and v.propeller.model != "none" and v.machinery is None)

    @cached_property
    def approach_state(self) -> np.ndarray:
        """The engine state at t = 0 (straight motion; steady unless rate or fuel are given)."""
        m, U = self.model, self.approach_speed
        check_depth(m.vessel, self.environment, U, self.squat_method)
        for name, val in (("rate", self.rate), ("fuel", self.fuel)):
            if val is not None and not (val >= 0.0 and math.isfinite(val)):
                raise ValueError(f"{name} = {val!r}: must be a finite value >= 0")
        plant = m.vessel.machinery is not None
        if self.fuel is not None and not plant:
            raise CapabilityError(f"fuel: {m.vessel.name} has no propulsion plant; give rate")
        if self.rate is not None and m.vessel.propeller.model == "none":
            raise CapabilityError(f"rate: {m.vessel.name} {_MISSING['propeller']}; a "
                                  "propeller rate cannot be given")
        check_limits(m, rate=self.rate, fuel=self.fuel)
        if self.rate is None and self.fuel is None:
            return m.steady_state(U) if U > 0.0 else m.straight_state(0.0, 0.0)
        if self.rate is not None:
            n = self.rate
        else:
            n = m.self_propulsion_rate(U) if U > 0.0 else 0.0
        if plant and self.fuel is None:
            return m.straight_state(U, n, fuel=m.steady_fuel(U, n) if U > 0.0 else 0.0)
        return m.straight_state(U, n, fuel=self.fuel or 0.0)

    @cached_property
    def approach_rate(self) -> float:
        """Propeller rate n_0 [1/s] at the start (self-propulsion unless given)."""
        return float(self.approach_state[I_N])

    @cached_property
    def approach_fuel(self) -> float | None:
        """Fuel flow [kg/s] at the start for a vessel with a plant (None otherwise)."""
        if self.model.vessel.machinery is None:
            return None
        return float(self.approach_state[I_WF])

    @cached_property
    def dt(self) -> float:
        """RK4 step [s] used. A step given beyond RK4's stability limit for the bound model's
        fastest mode at the approach is refused; one beyond STEP_WARN_FACTOR times the
        default (which keeps every metric within 0.1 % on halving) gets a StepWarning."""
        m = self.model
        default = m.default_step(self.approach_speed)
        dt = self.options.dt
        if dt is None:
            return default
        U = self.approach_speed if self.approach_speed > 0.0 else m.vessel.U_0
        lam = _fastest_rate(m, U)
        if lam > 0.0 and dt * lam > RK4_STABILITY:
            raise InputError(f"dt = {dt:g} s: beyond RK4's stability limit "
                             f"{RK4_STABILITY / lam:.3g} s for {m.vessel.name} at "
                             f"{units.ms_to_knots(U):.3g} kn (fastest mode {lam:.3g} 1/s); "
                             f"try a smaller step, e.g. the default {default:.3g} s")
        if dt > STEP_WARN_FACTOR * default:
            warnings.warn(StepWarning(
                f"dt = {dt:g} s is {dt / default:.3g} times the default step {default:.3g} s "
                f"of {m.vessel.name} (the step that keeps the metrics within 0.1 % on "
                "halving): expect the metrics to be off"), stacklevel=2)
        return dt

    @cached_property
    def _protocol(self) -> tuple[np.ndarray, np.ndarray]:
        """The manoeuvre's orders checked against the vessel and packed (steps_i, steps_f);
        the compiled engine only reads them, so a repeated run reuses them."""
        m = self.model
        U_ref = self.approach_speed if self.approach_speed > 0.0 else m.vessel.U_0
        check_orders(m, self.manoeuvre)
        si, sf = self.manoeuvre.pack(L=m.vessel.L_pp, U0=U_ref, n0=self.approach_rate,
                                     fuel0=self.approach_fuel,
                                     thrusters=tuple(name for name, _ in m.vessel.thrusters))
        sf[:, Lo.S_CTRL_PERIOD] = self.control_period
        return si, sf

    @cached_property
    def control_period(self) -> float:
        """Sampling period [s] of the manoeuvre's feedback laws (SolverOptions)."""
        if self.options.control_period is not None:
            return float(self.options.control_period)
        return float(self.model.default_step(self.approach_speed))

    @cached_property
    def _capacity(self) -> int:
        """The packed protocol and step checked once (engine.core.check_run): the record
        buffer's starting length."""
        si, sf = self._protocol
        return check_run(self.model, si, sf, self.dt)

    def run_raw(self) -> RawRun:
        """Run the compiled engine only; plain arrays, no labels (for speed-critical loops)."""
        si, sf = self._protocol
        return integrate(self.model, self.approach_state, si, sf, dt=self.dt,
                         capacity=self._capacity)

    def run(self) -> Result:
        """Run and return the labelled, immutable :class:`Result`."""
        raw = self.run_raw()
        model = self.model
        extra, event = None, None
        if self.environment.depth is not None:  # squat, trim and UKC along it; grounding
            raw, series, event = grounding.evaluate(
                raw, grounding.squat_input(model.vessel, self.environment.depth), self.squat_method)
            extra = {k: (x, *grounding.VARIABLES[k]) for k, x in series.items()}

        def forces() -> np.ndarray:  # the component forces along the run, when first asked
            return model.forces(raw.states, raw.t)

        v = self.model.vessel
        prov = self._provenance(event)
        mach = v.machinery
        return Result.from_raw(raw, forces, provenance=prov, info=dict(self.manoeuvre.info),
                               aux_names=self.model.aux_names,
                               engine_state=self.model.engine_state,
                               gear_ratio=mach["gear_ratio"] if mach is not None else None,
                               shafts=int(v.propeller.get("shafts") or 1),
                               thrusters=tuple(name for name, _ in v.thrusters),
                               roll="roll" in v.capabilities,
                               azimuths={name: float(t["angle"]) for name, t in v.thrusters
                                         if t.get("slew_rate") is not None},
                               extra=extra)

    def _provenance(self, event: grounding.Grounding | None) -> dict[str, Any]:
        """The result's provenance: vessel (file, hash, formulation, models, capabilities,
        references), integrator and step, manoeuvre, approach condition, environment, and in
        shallow water the depth, squat method and under-keel clearance (and the grounding
        ``event``, if any)."""
        v = self.model.vessel
        given = self.rate is not None or self.fuel is not None
        prov: dict[str, Any] = {
            "shipsim_version": __version__,
            "vessel": v.name, "vessel_title": v.title, "vessel_file": v.path,
            "vessel_sha256": v.sha256, "vessel_sources": v.sources,
            "formulation": v.formulation, "variant": v.variant or "none",
            **{f"model_{fam}": name for fam, name in v.models.items()},
            "capabilities": ", ".join(v.capabilities),
            "references": ", ".join(v.references),
            "integrator": "rk4 fixed step, actuator ramps exact, events located in-step",
            "dt_s": self.dt,
            "control_period_s": self.control_period,
            "manoeuvre": self.manoeuvre.name, "manoeuvre_kind": self.manoeuvre.kind,
            "U_0": self.approach_speed, "n_0": self.approach_rate,
            "n_0_source": "given" if given else (
                "at rest" if self.approach_speed == 0.0 else "self-propulsion point"),
            "L_pp": v.L_pp, "B": v.particulars["B"],
            "max_rudder": v.rudder["max_angle"],
        }
        if self.approach_fuel is not None:
            prov["W_f_0"] = self.approach_fuel
        env = self.environment
        prov.update({"current_speed": env.current_speed,
                     "current_direction": env.current_direction,
                     "wind_speed": env.wind_speed, "wind_direction": env.wind_direction,
                     "gust_spectrum": env.gust_spectrum or "none",
                     "gust_seed": env.gust_seed})
        if env.depth is not None:  # deep water keeps today's provenance
            prov.update(self._depth_provenance(env.depth, event))
        return prov

    def _depth_provenance(self, depth: float,
                          event: grounding.Grounding | None) -> dict[str, Any]:
        """Shallow-water provenance: depth, h/d, the shallow-water model and its references,
        the squat method, squat and UKC at U_0, the grounding event's attributes."""
        v = self.model.vessel
        sq = squat(grounding.squat_input(v, depth), self.approach_speed, self.squat_method)
        out: dict[str, Any] = {}
        if self._holds_deep_rate:
            out["U_0_source"] = ("speed held in this depth by the deep-water "
                                 "self-propulsion rate at the vessel's U_0")
        out.update({"water_depth": depth, "h_over_d": depth / v.particulars["d"],
                    "model_shallow_water": shallow_water.describe(v),
                    "references": ", ".join((*v.references,
                                             *shallow_water.references(vessel=v))),
                    "squat_method": self.squat_method, "squat_m_at_U_0": sq,
                    "squat_references": ", ".join(
                        (*METHODS[self.squat_method].references, "Tuck1966", "Hooft1974")),
                    "ukc_m_at_U_0": depth - v.particulars["d"] - sq,
                    **(event.attrs() if event is not None else {})})
        return out


#: RK4's stability limit on the negative real axis: h |lambda| <= 2.785 [-].
RK4_STABILITY: float = 2.785
#: A user's step beyond this multiple of the default step gets a StepWarning (the default
#: keeps every metric within 0.1 % on halving, tests/test_convergence.py; twice it is still
#: within the halving check of the slow suite).
STEP_WARN_FACTOR: float = 2.0


def _fastest_rate(m: BoundModel, U: float) -> float:
    """|lambda_max| [1/s] of the bound model at steady straight motion at U (the hull and
    every state RK4 integrates: not the BoundModel.exact_states, stable at any step) and the
    engine's own fastest-mode estimate; 0 where no steady point exists."""
    rate = m.fastest_mode(U)
    try:
        return max(rate, spectral_radius(m.jacobian(m.steady_state(U)), m.exact_states()))
    except (ValueError, ArithmeticError, np.linalg.LinAlgError):
        return rate


def simulate(vessel: Vessel | str, manoeuvre: Manoeuvre, *, speed: float | None = None,
             rate: float | None = None, fuel: float | None = None,
             environment: Environment = CALM, dt: float | None = None,
             formulation: str | None = None) -> Result:
    """One call: ``simulate("kvlcc2", turning_circle(rudder=math.radians(35)))``."""
    return Simulation(vessel, manoeuvre, speed=speed, rate=rate, fuel=fuel,
                      environment=environment, options=SolverOptions(dt=dt),
                      formulation=formulation).run()


#: What a vessel lacks, for each capability it may miss (the end of a one-line message).
_MISSING: dict[str, str] = {
    "propeller": "has no propeller (a perturbation model: its hull expansion holds the "
                 "surge force)",
    "rate_orders": "is driven by a propulsion plant: its engine order is a fuel flow, not a "
                   "shaft rate",
    "fuel_orders": "has no propulsion plant: its engine order is a shaft rate",
    "reversing": "has no reversing gear: its propeller cannot be ordered astern",
    "twin_screw": "has a single shaft",
    "thrusters": "has no side thrusters",
    "windage": "has no [windage] data (projected areas), so it cannot be run in wind",
    "low_speed": "has no hull model valid at low speed and astern in this formulation",
}


def check_capabilities(vessel: Vessel, manoeuvre: Manoeuvre,
                       environment: Environment = CALM) -> None:
    """Raise :class:`~shipsim.errors.CapabilityError` (one line) if ``vessel`` lacks a
    capability ``manoeuvre`` (or a wind in ``environment``) needs."""
    need = list(manoeuvre.needs)
    if environment.wind_speed > 0.0 and "windage" not in need:
        need.append("windage")
    have = set(vessel.capabilities)
    for cap in need:
        if cap not in have:
            form = (f" (formulation {vessel.formulation!r})"
                    if len(vessel.formulations) > 1 else "")
            raise CapabilityError(f"{vessel.name}{form}: {manoeuvre.name} needs {cap}, and "
                                  f"the vessel {_MISSING.get(cap, 'lacks it')}")


def shallow_approach_speed(model: BoundModel) -> float:
    """Speed [m/s] that the deep-water self-propulsion rate at U_0 holds in the (shallow)
    water ``model`` is bound with: the default approach speed in shallow water (the same
    engine setting, the ship slower). U_0 itself if that rate holds U_0 or more there."""
    from scipy.optimize import brentq

    v = model.vessel
    n0 = bind(v).self_propulsion_rate(v.U_0)

    def surge(U: float) -> float:
        return float(model.derivative(model.straight_state(U, n0))[I_U])

    if surge(v.U_0) >= 0.0:
        return v.U_0
    return float(brentq(surge, 1e-3 * v.U_0, v.U_0, xtol=1e-12, rtol=1e-12))


def check_depth(vessel: Vessel, environment: Environment, speed: float,
                method: str = DEFAULT_METHOD) -> None:
    """Raise :class:`~shipsim.errors.InputError` (one line) if the water is shallower than
    the draught plus the squat at ``speed`` [m/s] (squat ``method``, open water): the ship
    would touch the bottom before the manoeuvre starts."""
    h = environment.depth
    if h is None:
        return
    d = float(vessel.particulars["d"])
    try:
        sq = squat(grounding.squat_input(vessel, h), speed, method)
    except ValueError as exc:
        raise InputError(f"depth {h:g} m at {units.ms_to_knots(speed):.4g} kn: {exc}") from None
    if h <= d + sq:
        raise InputError(f"depth {h:g} m: less than {vessel.name}'s draught {d:g} m plus its "
                         f"squat {sq:.3g} m at {units.ms_to_knots(speed):.4g} kn "
                         f"({method}); no under-keel clearance")


def check_limits(model: BoundModel, *, rate: float | None = None,
                 fuel: float | None = None) -> None:
    """Raise :class:`~shipsim.errors.InputError` (one line) for a propeller rate [1/s] beyond
    the vessel's n_max or a fuel flow [kg/s] beyond its plant's fuel_max: orders beyond a
    limit are errors, not clipped."""
    v = model.vessel
    n_max = float(model.P[Lo.P_NMAX])
    if rate is not None and rate > n_max * (1.0 + _SLACK):
        raise InputError(f"rate = {rate:.6g} 1/s ({units.rps_to_rpm(rate):.6g} rpm): beyond "
                         f"{v.name}'s limit n_max = {n_max:.6g} 1/s "
                         f"({units.rps_to_rpm(n_max):.6g} rpm, [propeller].n_max)")
    if fuel is not None and v.machinery is not None:
        w_max = float(model.P[Lo.P_WFMAX])
        if fuel > w_max * (1.0 + _SLACK):
            raise InputError(f"fuel = {fuel:.6g} kg/s ({units.kgs_to_lbh(fuel):.6g} lb/h): "
                             f"beyond {v.name}'s plant limit fuel_max = {w_max:.6g} kg/s "
                             f"({units.kgs_to_lbh(w_max):.6g} lb/h, [machinery].fuel_max)")


def check_orders(model: BoundModel, manoeuvre: Manoeuvre) -> None:
    """Raise :class:`~shipsim.errors.InputError` for a fixed order of ``manoeuvre`` beyond the
    vessel's limits: a rudder angle beyond [rudder].max_angle, a propeller rate beyond
    n_max, a fuel flow beyond fuel_max (feedback laws are limited by the engine), an
    azimuth order to a thruster that is not steerable (no slew_rate)."""
    v = model.vessel
    max_angle = float(v.rudder["max_angle"])
    steerable = [name for name, t in v.thrusters if t.get("slew_rate") is not None]
    for i, st in enumerate(manoeuvre.steps, start=1):
        where = f"{manoeuvre.name}, step {i}{f' ({st.label})' if st.label else ''}"
        if isinstance(st.thrusters, ThrusterOrder):
            alias = {f"#{k + 1}": name for k, (name, _) in enumerate(v.thrusters)}
            fixed = [alias.get(k, k) for k in st.thrusters.angles
                     if alias.get(k, k) not in steerable]
            if fixed:
                raise InputError(f"{where}: azimuth order to {', '.join(map(repr, fixed))}: "
                                 f"{v.name} can steer only {steerable or 'none'} "
                                 "([thrusters.NAME] kind = 'azimuth' with a slew_rate)")
        if isinstance(st.rudder, RudderOrder) and abs(st.rudder.angle) > max_angle * (1 + _SLACK):
            raise InputError(f"{where}: rudder {units.rad_to_deg(abs(st.rudder.angle)):.4g} deg "
                             f"is beyond {v.name}'s maximum rudder angle "
                             f"{units.rad_to_deg(max_angle):.4g} deg ([rudder].max_angle)")
        try:
            if isinstance(st.engine, PropellerOrder) and st.engine.rate is not None:
                check_limits(model, rate=st.engine.rate)
            if isinstance(st.engine, FuelOrder) and st.engine.flow is not None:
                check_limits(model, fuel=st.engine.flow)
        except InputError as exc:
            raise InputError(f"{where}: {exc}") from None


@dataclass(frozen=True)
class OperatingPoint:
    """Steady straight motion of a vessel (SI): speed [m/s], shaft rate [1/s], thrust [N],
    propeller torque [N m], and for a vessel with a plant the fuel flow [kg/s], engine speed
    [1/s] and engine torque [N m] (None without a plant; propeller torque None for a
    characteristic without torque)."""

    vessel: str
    speed_mps: float
    shaft_rps: float
    thrust_N: float
    propeller_torque_Nm: float | None
    fuel_flow_kg_s: float | None
    engine_rps: float | None
    engine_torque_Nm: float | None

    def as_dict(self) -> dict[str, float | str | None]:
        """The CLI's JSON keys (engine speed in rpm there: ``engine_rpm``)."""
        return {"vessel": self.vessel, "speed_mps": self.speed_mps,
                "fuel_flow_kg_s": self.fuel_flow_kg_s,
                "engine_rpm": None if self.engine_rps is None else 60.0 * self.engine_rps,
                "engine_torque_Nm": self.engine_torque_Nm, "shaft_rps": self.shaft_rps,
                "thrust_N": self.thrust_N, "propeller_torque_Nm": self.propeller_torque_Nm}


def operating_point(vessel: Vessel | str, *, speed: float | None = None,
                    fuel: float | None = None,
                    formulation: str | None = None) -> OperatingPoint:
    """The steady straight run at ``speed`` [m/s] (default U_0), or, for a vessel with a
    plant, the one reached with fuel flow ``fuel`` [kg/s]: the fuel flow (or, without a
    plant, the propeller rate) that holds it, with the plant variables."""
    v = vessel if isinstance(vessel, Vessel) else load_vessel(vessel)
    v = v.with_formulation(formulation)
    m = bind(v)
    if v.propeller.model == "none":
        raise CapabilityError(f"{v.name}: a steady run needs a propeller, and the vessel "
                              f"{_MISSING['propeller']}")
    if fuel is not None:
        if speed is not None:
            raise ValueError("operating_point: give speed or fuel, not both")
        if not (math.isfinite(fuel) and fuel > 0.0):
            raise InputError(f"fuel = {fuel!r} kg/s: expected a positive fuel flow")
        check_limits(m, fuel=fuel)
        s = m.steady_for_fuel(fuel)
    else:
        U = v.U_0 if speed is None else speed
        if not (U > 0.0 and math.isfinite(U)):
            raise ValueError(f"speed = {U!r} m/s: expected a positive speed")
        s = m.steady_state(U)
    aux = dict(zip((name for name, _, _ in AUX_FIELDS), m.forces(s[None, :])[0], strict=True))
    plant = v.machinery is not None
    k_g = v.machinery["gear_ratio"] if v.machinery is not None else 0.0
    return OperatingPoint(
        vessel=v.name, speed_mps=float(s[I_U]), shaft_rps=float(s[I_N]),
        thrust_N=float(aux["T"]),
        propeller_torque_Nm=float(aux["Q"]) if "Q" in m.aux_names else None,
        fuel_flow_kg_s=float(s[I_WF]) if plant else None,
        engine_rps=k_g * float(s[I_N]) if plant else None,
        engine_torque_Nm=float(aux["Q_E"]) if plant else None)
