"""Binds a vessel's components into the compiled right-hand side, and drives it.

:func:`bind` packs a :class:`~shipsim.vessel.loader.Vessel` into the float64 parameter array of
:mod:`shipsim.engine.layout` and returns a :class:`BoundModel`; :func:`integrate` runs a packed
protocol on one ship, :func:`integrate_batch` on many at once (numba ``prange`` over the
cores), :func:`advance` moves one ship by a time interval under fixed orders (fast-time
studies, a live console). All three call the same compiled kernel (:mod:`shipsim.engine.kernel`).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from shipsim._memo import BoundedMemo
from shipsim.components import binding
from shipsim.components import rudder as RU
from shipsim.engine import kernel as _kernel
from shipsim.engine import layout as Lo
from shipsim.engine.bind import bind, stack_parameters
from shipsim.engine.rhs import is_plain
from shipsim.engine.state import (
    AUX_FIELDS,
    I_AZ1,
    I_AZ2,
    I_DELTA,
    I_N,
    I_N2,
    I_PSI,
    I_TS1,
    I_U,
    I_WF,
    N_AUX,
    N_STATE,
    STATE_FIELDS,
)
from shipsim.environment import CALM, Environment
from shipsim.errors import RunTooLarge, SimulationDiverged
from shipsim.vessel.loader import Vessel

__all__ = ["BoundModel", "RawRun", "SimulationDiverged", "advance", "bind", "integrate",
           "integrate_batch", "self_propulsion_rates", "STEPS_PER_LU"]

#: Default RK4 steps per ship length travelled at the approach speed, L_pp/U_0 / h. The rudder
#: and propeller ramps are integrated exactly (steps are split where a ramp ends) and stop
#: conditions are located inside the step, so the step only has to resolve the ship's own
#: dynamics; tests/test_convergence.py shows that halving it changes the turning and zig-zag
#: metrics by less than 0.1 % (0.05 deg); measured: below 2e-5 relative on every built-in
#: vessel (the error is largest for the first zig-zag overshoot).
STEPS_PER_LU: float = 10.0

#: RK4's stability limit on the negative real axis: |1 + z + z^2/2 + z^3/6 + z^4/24| <= 1 for
#: real z = h lambda in [-2.7853, 0] ([HairerWanner1996] s.IV.2). On the
#: imaginary axis the limit is 2 sqrt(2) = 2.83 and in between the region bulges beyond both,
#: so |h lambda| <= 2.7853 is stable for every mode in the left half plane.
RK4_STABILITY_LIMIT: float = 2.7853

#: Fraction of the RK4 stability limit the default step may take against the bound model's
#: fastest mode (:meth:`BoundModel.fastest_mode`): h |lambda_max| <= 0.36 * 2.7853 = 1.0, one
#: time constant of the fastest mode per step. RK4 then damps that mode by 0.375 per step
#: against exp(-1) = 0.368 exactly. Half the limit (h |lambda| = 1.39) kept the destroyer's
#: figures converged too, except the 10/10 zig-zag at 25 kn, whose time to check yaw (the
#: heading extremum 5.9 s after the execute, found from the samples) moved by 1.2e-3 on
#: halving. tests/test_convergence.py (slow) halves the default step for every built-in
#: vessel's turning circle and zig-zags; tests/test_destroyer.py (slow) every figure of
#: ``shipsim validate destroyer`` (< 0.1 %).
FAST_MODE_MARGIN: float = 0.36

#: A plant-driven run that starts below this fraction of U_0 [-] (an acceleration from rest)
#: meets the shaft's bollard transient, which the integrating factor keeps stable but not
#: accurate at the hull bound: its default step is at most SHAFT_TRANSIENT_TAUS shaft time
#: constants at bollard pull (shipsim's choice). Measured on the destroyer's acceleration from
#: rest: at the hull bound (1.74 s) time_to_25kn moved by 1.0e-3 against the 0.59 s step.
SHAFT_TRANSIENT_SPEED: float = 0.5
#: Shaft time constants [-] per default step of such a run: 1.5 (issue 14: a step of 1.5 tau
#: kept every destroyer figure converged with classical RK4), 0.89 s for the destroyer.
SHAFT_TRANSIENT_TAUS: float = 1.5

#: Relative forward-difference step of the Jacobian in :meth:`BoundModel.fastest_mode` (of
#: each state's typical magnitude): sqrt(eps_mach) ~ 1.5e-8 is the optimum of a one-sided
#: difference; 1e-7 keeps the perturbation above round-off in the shaft balance. One-sided,
#: so that a state at rest (n = 0, W_f = 0) is not differenced across the engine's torque clamp.
JACOBIAN_REL_STEP: float = 1e-7

#: Most (parameters, speed) entries kept in the memo below, oldest dropped first (shipsim's
#: choice: a study's cases bind many parameter variants; each entry holds a copy of P, ~9 kB).
FASTEST_CACHE_SIZE: int = 256
#: Fastest-mode estimates already made, by (parameter bytes, speed): a study's cases share them.
_FASTEST: BoundedMemo[tuple[bytes, float], float] = BoundedMemo(FASTEST_CACHE_SIZE)


@dataclass(frozen=True)
class BoundModel:
    """A vessel bound to the compiled right-hand side: its packed parameter array ``P``."""

    vessel: Vessel
    P: np.ndarray
    environment: Environment = CALM

    @property
    def aux_names(self) -> tuple[str, ...]:
        """The AUX_FIELDS this vessel's components define (a result records only these)."""
        own = set(binding.outputs(self.vessel))
        return tuple(name for name, _, _ in AUX_FIELDS if name in own)

    @property
    def engine_state(self) -> str:
        """The state the engine order drives: 'W_f' (fuel flow) with a plant, else 'n'."""
        return "W_f" if self.vessel.machinery is not None else "n"

    def derivative(self, state: np.ndarray) -> np.ndarray:
        """d(state)/dt [SI] with the actuators at rest, for a state laid out as state.py."""
        return _kernel.state_derivative(np.asarray(state, dtype=np.float64), self.P)

    def forces(self, states: np.ndarray, t: np.ndarray | None = None) -> np.ndarray:
        """Component forces (state.AUX_FIELDS) at each row of ``states`` (shape (k, N_STATE))
        at times ``t`` [s] (they matter only for gusty wind; default 0)."""
        s = np.ascontiguousarray(states, dtype=np.float64).reshape(-1, N_STATE)
        out = np.empty((s.shape[0], N_AUX))
        tt = (np.zeros(s.shape[0]) if t is None
              else np.ascontiguousarray(t, dtype=np.float64).reshape(-1))
        _kernel.forces_along(s, s.shape[0], self.P, out, tt)
        return out

    def straight_state(self, U: float, n: float, psi: float = 0.0,
                       fuel: float = 0.0) -> np.ndarray:
        """State of straight motion at speed U [m/s], propeller rate n [1/s], heading psi
        [rad] and fuel flow [kg/s] (plant vessels)."""
        s = np.zeros(N_STATE)
        s[I_U] = U
        s[I_N] = n
        if self.P[Lo.P_NSHAFT] == 2.0:  # twin screws: both shafts at n
            s[I_N2] = n
        s[I_PSI] = psi
        s[I_WF] = fuel
        return s

    def self_propulsion_rate(self, U: float) -> float:
        """Propeller rate n [1/s] at which straight motion at U [m/s] is steady (X = 0).

        Brent's method on du/dt(n) over (0, n_max] (xtol = rtol = 1e-12), compiled: the
        kernel's port of scipy's brentq that studies use for a batch (kernel
        .self_propulsion_rates), so a single run and a study case get the same root; raises
        ValueError if the propeller cannot hold U within its rate limit.
        """
        rates, errors = self_propulsion_rates([self], np.array([float(U)]))
        if errors[0]:
            raise ValueError(_cannot_hold(self.vessel.name, U, float(self.P[Lo.P_NMAX])))
        return float(rates[0])

    def steady_fuel(self, U: float, n: float, *, limit: float = 1.0) -> float:
        """Fuel flow W_f [kg/s] that holds the shaft at rate n [1/s] while the ship runs
        straight at U [m/s] (dn/dt = 0); ValueError beyond ``limit`` times the plant's
        fuel_max."""
        def shaft(wf: float) -> float:
            return float(self.derivative(self.straight_state(U, n, fuel=wf))[I_N])

        w_max = limit * float(self.P[Lo.P_WFMAX])
        if shaft(w_max) < 0.0:
            raise ValueError(f"{self.vessel.name}: the plant cannot hold {U:.4g} m/s within "
                             f"fuel_max = {w_max:.4g} kg/s ([machinery].fuel_max)")
        if shaft(0.0) > 0.0:
            return 0.0
        return float(brentq(shaft, 0.0, w_max, xtol=1e-14, rtol=1e-13))

    def steady_state(self, U: float) -> np.ndarray:
        """Straight motion at U [m/s] held steady: the self-propulsion rate and, with a plant,
        the fuel flow that holds it (for a vessel without propeller: U itself, n = 0)."""
        if self.vessel.propeller.model == "none":
            return self.straight_state(U, 0.0)
        n = self.self_propulsion_rate(U)
        fuel = self.steady_fuel(U, n) if self.vessel.machinery is not None else 0.0
        return self.straight_state(U, n, fuel=fuel)

    def steady_for_fuel(self, fuel: float) -> np.ndarray:
        """Steady straight motion reached with fuel flow ``fuel`` [kg/s] (plant vessels): the
        speed at which the shaft balance and the surge balance hold together."""
        if self.vessel.machinery is None:
            raise ValueError(f"{self.vessel.name}: no propulsion plant ([machinery])")

        def surge(U: float) -> float:
            n = self.self_propulsion_rate(U)
            try:
                return self.steady_fuel(U, n, limit=10.0) - fuel
            except ValueError:
                return math.inf

        U_hi = 0.5 * float(self.P[Lo.P_ULIM])
        try:
            U = float(brentq(surge, 1e-3 * self.vessel.U_0, U_hi, xtol=1e-12))
        except ValueError:
            raise ValueError(f"{self.vessel.name}: no steady speed below {U_hi:.4g} m/s for "
                             f"fuel flow {fuel:.4g} kg/s") from None
        return self.straight_state(U, self.self_propulsion_rate(U), fuel=fuel)

    def time_constants(self) -> tuple[float, ...]:
        """Time constants [s] of the fast first-order dynamics: the lag steering gear's
        1/gear_gain and the plant shaft's :meth:`shaft_time_constant`. Empty for a vessel
        whose actuators are all ramped. (Neither bounds the default step: the gear is solved
        in closed form and the shaft by an integrating factor.)"""
        out: list[float] = []
        if self.P[Lo.P_GEAR] == RU.GEAR_LAG:
            out.append(1.0 / float(self.P[Lo.P_GEAR_K]))
        tau = self.shaft_time_constant()
        if tau is not None:
            out.append(tau)
        return tuple(out)

    def shaft_time_constant(self) -> float | None:
        """A plant shaft's 1/|d(dn/dt)/dn| [s] at its stiffest point, bollard pull at full
        fuel and full engine speed (central difference); None without a plant (or at a zero
        slope)."""
        if self.vessel.machinery is None:
            return None
        n_full = float(self.P[Lo.P_GT_NN] / self.P[Lo.P_KG])
        h = 1e-4 * n_full
        up = self.straight_state(0.0, n_full + h, fuel=float(self.P[Lo.P_WFMAX]))
        dn = self.straight_state(0.0, n_full - h, fuel=float(self.P[Lo.P_WFMAX]))
        slope = (self.derivative(up)[I_N] - self.derivative(dn)[I_N]) / (2.0 * h)
        return 1.0 / abs(float(slope)) if slope != 0.0 else None

    @property
    def has_fast_states(self) -> bool:
        """Whether the vessel integrates first-order actuator states faster than its hull: a
        plant-driven shaft, a lag steering gear or side thrusters with their thrust lag."""
        return bool(self.vessel.machinery is not None or self.P[Lo.P_GEAR] == RU.GEAR_LAG
                    or self.P[Lo.P_NTHR] > 0.0)

    def jacobian(self, state: np.ndarray) -> np.ndarray:
        """d(derivative)/d(state) at ``state`` (N_STATE x N_STATE) by forward differences of
        :meth:`derivative`, each state perturbed by JACOBIAN_REL_STEP of its magnitude or of
        its typical scale (U_0, U_0/L_pp, L_pp, 1 rad, n_max, fuel_max, T_max)."""
        s = np.asarray(state, dtype=np.float64)
        U0, L = float(self.vessel.U_0), float(self.vessel.L_pp)
        n_max = float(self.P[Lo.P_NMAX]) or 1.0
        scale = {"u": U0, "v": U0, "r": U0 / L, "x": L, "y": L, "psi": 1.0, "delta": 1.0,
                 "n": n_max, "W_f": float(self.P[Lo.P_WFMAX]) or 1.0, "n_2": n_max,
                 "T_S1": 1e4, "T_S2": 1e4, "phi": 1.0, "p": U0 / L}
        typical = np.array([scale.get(name, 1.0) for name, _, _ in STATE_FIELDS])
        f0 = self.derivative(s)
        J = np.empty((N_STATE, N_STATE))
        for j in range(N_STATE):
            e = JACOBIAN_REL_STEP * max(abs(float(s[j])), float(typical[j]))
            p = s.copy()
            p[j] += e
            J[:, j] = (self.derivative(p) - f0) / e
        return J

    def exact_states(self) -> tuple[int, ...]:
        """Indices of the states the engine does not integrate by classical RK4, so that
        they cannot bound the step: a lag steering gear's angle and the thrusters' thrust
        (closed form at the stage times, models.actuator), a plant's shaft rate (integrating
        factor, step._rk4_shaft) and the azimuth steering angles (ramped exactly)."""
        out = [I_AZ1, I_AZ2]
        if self.P[Lo.P_GEAR] == RU.GEAR_LAG:
            out.append(I_DELTA)
        if self.P[Lo.P_NTHR] > 0.0:
            out += [I_TS1, I_TS1 + 1]
        if self.vessel.machinery is not None:
            out.append(I_N)
        return tuple(out)

    def fastest_mode(self, U: float) -> float:
        """Rate [1/s] of the bound model's fastest mode at steady straight motion at U [m/s]
        (where the vessel can hold U): the largest |eigenvalue| of :meth:`jacobian` without
        the :meth:`exact_states` (the actuators solved in closed form and a plant's shaft
        rate, integrated by an integrating factor: each stable at any step). Below U_0/100
        the straight point is taken at U_0 (a perturbation hull model is singular at rest).
        Memoised by (parameters, U).

        0 for a vessel without fast actuator states (no plant, lag gear or side thruster):
        its modes are the hull's, which scale with U/L_pp and which the L/U bound of
        :meth:`default_step` resolves (h |lambda_max| = 0.27 to 0.34 for the built-in vessels
        at their design speed). For the others it checks that what remains coupled to the
        actuators is not faster than that."""
        if not self.has_fast_states:
            return 0.0
        key = (self.P.tobytes(), float(U))
        hit = _FASTEST.get(key)
        if hit is not None:
            return hit
        rate = 0.0
        try:
            state = self.steady_state(U if U > 0.01 * self.vessel.U_0 else self.vessel.U_0)
        except ValueError:  # beyond the propeller's or the plant's reach: no steady point
            state = None
        if state is not None:
            rate = spectral_radius(self.jacobian(state), self.exact_states())
        _FASTEST.put(key, rate)  # bounded: a study binds many variants
        return rate

    def default_step(self, U: float) -> float:
        """Default RK4 step [s]: (L_pp / U_ref) / STEPS_PER_LU with U_ref = max(U, U_0) at
        speed U [m/s], and at most FAST_MODE_MARGIN of RK4's stability limit against the
        :meth:`fastest_mode` (h |lambda_max| <= 1.0), which leaves out the actuators solved
        in closed form and a plant's shaft rate (:meth:`exact_states`).

        The low-speed form: the hull's rates scale with U / L_pp, so L/U/10 resolves them at
        the speed the run starts with; below the service speed U_0 the bound is taken at U_0,
        because a run that starts slowly (berthing, a lateral shift or a crash stop from rest,
        an acceleration) may reach U_0 under its own orders, and L/U itself grows without
        bound as U falls to 0. The step is therefore continuous in U and never larger than
        at U_0; at rest it is the step at U_0 (as before). The actuator lags (lag gear,
        thruster thrust) are solved in closed form and a plant's shaft rate by an integrating
        factor, so none bounds it; a plant-driven run from below SHAFT_TRANSIENT_SPEED U_0
        is capped at SHAFT_TRANSIENT_TAUS shaft time constants (accuracy, not stability)."""
        U_ref = max(U, float(self.vessel.U_0))
        h = self.vessel.L_pp / U_ref / STEPS_PER_LU
        rate = self.fastest_mode(U)
        if rate > 0.0:
            h = min(h, FAST_MODE_MARGIN * RK4_STABILITY_LIMIT / rate)
        if self.vessel.machinery is not None and U < SHAFT_TRANSIENT_SPEED * self.vessel.U_0:
            tau = self.shaft_time_constant()
            if tau is not None:
                h = min(h, SHAFT_TRANSIENT_TAUS * tau)
        return h


def spectral_radius(J: np.ndarray, leave_out: tuple[int, ...]) -> float:
    """Largest |eigenvalue| [1/s] of the Jacobian J without the rows and columns leave_out
    (0 if none is finite)."""
    keep = np.array([i for i in range(J.shape[0]) if i not in leave_out])
    ev = np.linalg.eigvals(J[np.ix_(keep, keep)])
    ev = ev[np.isfinite(ev)]
    return float(np.max(np.abs(ev))) if ev.size else 0.0


def _cannot_hold(name: str, U: float, n_max: float) -> str:
    return (f"{name}: the propeller cannot hold {U:.4g} m/s below its limit n_max = "
            f"{n_max:.4g} 1/s ([propeller].n_max)")


def self_propulsion_rates(models: list[BoundModel], U: np.ndarray) -> tuple[np.ndarray,
                                                                            list[str]]:
    """:meth:`BoundModel.self_propulsion_rate` of many (model, speed) pairs in one compiled
    call (the same Brent iteration as scipy's brentq, so the same roots): the rates [1/s]
    (NaN where the propeller cannot hold the speed) and, per pair, '' or the ValueError
    message self_propulsion_rate raises."""
    U = np.ascontiguousarray(U, dtype=np.float64)
    out = np.empty(U.shape[0])
    status = np.empty(U.shape[0], dtype=np.int64)
    if U.shape[0]:
        _kernel.self_propulsion_rates(stack_parameters([m.P for m in models]), U, out,
                                      status)
    errors = ["" if status[i] != 1 else
              "ValueError: " + _cannot_hold(m.vessel.name, float(U[i]), float(m.P[Lo.P_NMAX]))
              for i, m in enumerate(models)]
    return out, errors


@dataclass(frozen=True)
class RawRun:
    """What the compiled engine returns: plain arrays, no labels.

    ``t`` [s] (k,), ``states`` (k, N_STATE), ``step`` (k,) index of the protocol step each
    sample belongs to, ``orders`` (k, 2) rudder order [rad] and propeller-rate order [1/s],
    ``step_end`` time [s] each step ended, ``step_flag`` 1 stop condition met, 2 time limit.
    """

    t: np.ndarray
    states: np.ndarray
    step: np.ndarray
    orders: np.ndarray
    step_end: np.ndarray
    step_flag: np.ndarray
    dt: float


#: Bytes one recorded sample takes: time, state, step index and orders in the record buffer,
#: and the component forces computed along it afterwards.
SAMPLE_BYTES: int = 8 * (2 + N_STATE + Lo.N_ORD + N_AUX)


def max_record_bytes() -> int:
    """The memory cap [bytes] of one run's recorded output: 2 GiB, or the environment variable
    ``SHIPSIM_MAX_RECORD_GIB`` [GiB]. A run whose output would exceed it is refused
    (:class:`~shipsim.errors.RunTooLarge`) before it is allocated."""
    text = os.environ.get("SHIPSIM_MAX_RECORD_GIB", "")
    try:
        gib = float(text) if text else 2.0
    except ValueError:
        gib = 2.0
    return int(gib * 2**30) if math.isfinite(gib) and gib > 0.0 else 2 * 2**30


def _gib(n_bytes: float) -> str:
    return f"{n_bytes / 2**30:.3g} GiB"


def _capacity(steps_f: np.ndarray, h: float) -> int:
    """Record-buffer length: one sample per step plus room for ramp ends and events (a run
    that needs more reports ST_BUFFER_FULL and is rerun with a larger buffer, up to the cap)."""
    return int(np.sum(steps_f[..., Lo.S_MAX_DURATION] / h + 8.0)) + 16


def _check_size(name: str, steps_i: np.ndarray, steps_f: np.ndarray, h: float,
                cases: int = 1, limit: int | None = None) -> int:
    """The record-buffer length to allocate (at most the cap); refuses with the estimate a run
    whose fixed-duration steps alone would exceed ``limit`` (default
    :func:`max_record_bytes`)."""
    limit = max_record_bytes() if limit is None else limit
    cap_samples = max(limit // (SAMPLE_BYTES * cases), 64)
    if steps_f.ndim == 2:  # one run of a few steps: plain Python (numpy's per-call cost is
        # most of a short run's set-up otherwise)
        durations = steps_f[:, Lo.S_MAX_DURATION].tolist()
        timed_s = sum(d for d, c in zip(durations, steps_i[:, Lo.S_STOP].tolist(), strict=True)
                      if c == Lo.STOP_TIME)
        least = timed_s / h
        upper = sum(d / h + 8.0 for d in durations) + 16
    else:
        timed = steps_i[..., Lo.S_STOP] == Lo.STOP_TIME
        least = float(np.max(np.sum(np.where(timed, steps_f[..., Lo.S_MAX_DURATION], 0.0),
                                    axis=-1))) / h
        upper = float(np.max(np.sum(steps_f[..., Lo.S_MAX_DURATION] / h + 8.0, axis=-1))) + 16
    if least > cap_samples:
        need = least * SAMPLE_BYTES * cases
        raise RunTooLarge(f"{name}: the run would record {least:.3g} samples "
                          f"({_gib(need)}) at step {h:.4g} s, beyond the cap of {_gib(limit)} "
                          "(SHIPSIM_MAX_RECORD_GIB); use a larger step or a shorter duration")
    return int(min(upper, cap_samples))


def _too_large(name: str, cap: int, h: float) -> RunTooLarge:
    return RunTooLarge(f"{name}: the run needs more than {cap} samples "
                       f"({_gib(cap * SAMPLE_BYTES)}) at step {h:.4g} s, the cap "
                       f"(SHIPSIM_MAX_RECORD_GIB = {_gib(max_record_bytes())}); use a larger "
                       "step or a shorter duration")


def _diverged_message(name: str, t: float, s: np.ndarray) -> str:
    fields = ", ".join(f"{f}={s[i]:.6g} {unit}" for i, (f, unit, _) in enumerate(STATE_FIELDS))
    return (f"{name}: simulation diverged at t = {t:.6g} s (non-finite or unphysical state: "
            f"{fields}); try a smaller step or check the vessel coefficients")


def _check_protocol_shape(steps_i: np.ndarray, steps_f: np.ndarray) -> None:
    """The compiled loop reads fixed columns (layout.N_SI, N_SF): a short array would be read
    past its end, so the shapes are checked here."""
    if steps_i.shape[-1] != Lo.N_SI or steps_f.shape[-1] != Lo.N_SF:
        raise ValueError(f"protocol arrays have {steps_i.shape[-1]} int and {steps_f.shape[-1]} "
                         f"float columns; layout.N_SI = {Lo.N_SI}, N_SF = {Lo.N_SF} "
                         "(build them with Manoeuvre.pack)")


def check_run(model: BoundModel, steps_i: np.ndarray, steps_f: np.ndarray, dt: float) -> int:
    """Check a packed protocol and step ``dt`` [s] for :func:`integrate`; returns the
    record-buffer length to start with (:class:`~shipsim.errors.RunTooLarge` beyond the cap
    of :func:`max_record_bytes`)."""
    if not dt > 0.0 or not math.isfinite(dt):
        raise ValueError(f"dt = {dt!r}: the step must be a positive number of seconds")
    if not np.isfinite(steps_f).all():
        raise ValueError("protocol: non-finite step parameters (check orders and durations)")
    _check_protocol_shape(steps_i, steps_f)
    return _check_size(model.vessel.name, steps_i, steps_f, dt)


def integrate(model: BoundModel, s0: np.ndarray, steps_i: np.ndarray, steps_f: np.ndarray, *,
              dt: float, t0: float = 0.0, capacity: int | None = None) -> RawRun:
    """Run a packed protocol from state ``s0`` at time ``t0`` [s] with RK4 step ``dt`` [s].

    ``capacity``: what :func:`check_run` returned for these arrays and step (a caller that
    runs the same protocol again, like ``Simulation.run_raw``, checks it once); None checks
    them here."""
    cap = check_run(model, steps_i, steps_f, dt) if capacity is None else capacity
    s0 = np.ascontiguousarray(s0, dtype=np.float64)
    n_steps = steps_i.shape[0]
    # a plain vessel runs the specialised loop (bit-identical, faster): chosen once a run
    run = _kernel.run_protocol_plain if is_plain(model.P) else _kernel.run_protocol
    while True:
        t_out = np.empty(cap)
        s_out = np.empty((cap, N_STATE))
        step_out = np.empty(cap, dtype=np.int64)
        ord_out = np.empty((cap, Lo.N_ORD))
        step_end = np.full(n_steps, np.nan)
        step_flag = np.zeros(n_steps, dtype=np.int64)
        status, k = run(s0, t0, model.P, dt, steps_i, steps_f, t_out, s_out, step_out,
                        ord_out, step_end, step_flag)
        if status != Lo.ST_BUFFER_FULL:
            break
        cap_max = max(max_record_bytes() // SAMPLE_BYTES, 64)
        if cap >= cap_max:
            raise _too_large(model.vessel.name, cap, dt)
        cap = min(2 * cap, cap_max)
    if status == Lo.ST_DIVERGED:
        raise SimulationDiverged(_diverged_message(model.vessel.name, t_out[k - 1],
                                                   s_out[k - 1]))
    return RawRun(t=t_out[:k], states=s_out[:k], step=step_out[:k], orders=ord_out[:k],
                  step_end=step_end, step_flag=step_flag, dt=dt)


def integrate_batch(models: list[BoundModel], S0: np.ndarray, steps_i: np.ndarray,
                    steps_f: np.ndarray, *, dt: np.ndarray) -> list[RawRun | Exception]:
    """Run case c = 0..N-1 (its own vessel, state, protocol and step) in parallel.

    ``S0`` (N, N_STATE); ``steps_i`` (N, n_steps, N_SI); ``steps_f`` (N, n_steps, N_SF);
    ``dt`` (N,). A diverged case is returned as a :class:`SimulationDiverged` value, not
    raised, so one failure does not stop the batch.
    """
    _check_protocol_shape(steps_i, steps_f)
    N = S0.shape[0]
    P = stack_parameters([m.P for m in models])
    h_min = float(np.min(np.asarray(dt)))
    _check_size(models[0].vessel.name if models else "batch", steps_i, steps_f, h_min, N)
    cap = int(np.max(np.sum(steps_f[..., Lo.S_MAX_DURATION], axis=1) / np.asarray(dt)
                     + 8.0 * steps_f.shape[1])) + 16
    cap = min(cap, max(max_record_bytes() // (SAMPLE_BYTES * max(N, 1)), 64))
    n_steps = steps_i.shape[1]
    t_out = np.empty((N, cap))
    s_out = np.empty((N, cap, N_STATE))
    step_out = np.empty((N, cap), dtype=np.int64)
    ord_out = np.empty((N, cap, Lo.N_ORD))
    step_end = np.full((N, n_steps), np.nan)
    step_flag = np.zeros((N, n_steps), dtype=np.int64)
    status = np.zeros(N, dtype=np.int64)
    count = np.zeros(N, dtype=np.int64)
    _kernel.run_batch(np.ascontiguousarray(S0, dtype=np.float64), 0.0, P,
                      np.asarray(dt, dtype=np.float64), steps_i, steps_f, t_out, s_out,
                      step_out, ord_out, step_end, step_flag, status, count)
    out: list[RawRun | Exception] = []
    for c in range(N):
        k = int(count[c])
        if status[c] == Lo.ST_DIVERGED:
            out.append(SimulationDiverged(_diverged_message(models[c].vessel.name,
                                                            t_out[c, k - 1], s_out[c, k - 1])))
        elif status[c] == Lo.ST_BUFFER_FULL:  # rare: rerun alone with a growing buffer
            try:
                out.append(integrate(models[c], S0[c], steps_i[c], steps_f[c],
                                     dt=float(dt[c])))
            except (SimulationDiverged, RunTooLarge) as exc:
                out.append(exc)
        else:
            out.append(RawRun(t=t_out[c, :k], states=s_out[c, :k], step=step_out[c, :k],
                              orders=ord_out[c, :k], step_end=step_end[c],
                              step_flag=step_flag[c], dt=float(dt[c])))
    return out


def advance(model: BoundModel, state: np.ndarray, *, duration: float, rudder_order: float,
            rate_order: float, dt: float, t0: float = 0.0,
            fuel_order: float | None = None, rate_order_2: float | None = None,
            thruster_orders: tuple[float, ...] = ()) -> RawRun:
    """Advance one ship by ``duration`` [s] under a rudder order [rad] and a propeller-rate
    order [1/s], or for a vessel with a propulsion plant a fuel-flow order [kg/s] (required
    there; ``rate_order`` is then ignored). ``rate_order_2`` [1/s]: the second shaft of a
    twin-screw vessel (default: the same as ``rate_order``); ``thruster_orders`` [N]: the
    thrust of each side thruster, in the vessel's order (default: none ordered, 0). A live
    console, a DP controller or a fast-time study calls this repeatedly."""
    plant = model.vessel.machinery is not None
    if plant and fuel_order is None:
        raise ValueError(f"advance: {model.vessel.name} has a propulsion plant; give "
                         "fuel_order [kg/s]")
    if not plant and fuel_order is not None:
        raise ValueError(f"advance: {model.vessel.name} has no propulsion plant; give "
                         "rate_order [1/s], not fuel_order")
    for name, val in (("duration", duration), ("dt", dt)):
        if not (math.isfinite(val) and val > 0.0):
            raise ValueError(f"advance: {name} = {val!r}: expected a positive finite time [s]")
    for name, val in (("rudder_order", rudder_order), ("rate_order", rate_order),
                      ("fuel_order", 0.0 if fuel_order is None else fuel_order)):
        if not math.isfinite(val):
            raise ValueError(f"advance: {name} = {val!r}: expected a finite number")
    steps_i = np.zeros((1, Lo.N_SI), dtype=np.int64)
    steps_i[0, Lo.S_RUDDER_LAW] = Lo.LAW_FIXED
    steps_i[0, Lo.S_ENGINE_LAW] = Lo.LAW_FIXED
    steps_i[0, Lo.S_STOP] = Lo.STOP_TIME
    steps_f = np.zeros((1, Lo.N_SF))
    if rate_order_2 is None:
        steps_i[0, Lo.S_ENGINE2_LAW] = Lo.ENG2_SAME
    else:
        steps_i[0, Lo.S_ENGINE2_LAW] = Lo.LAW_FIXED
        steps_f[0, Lo.S_ENG2_P0] = rate_order_2
    thr = model.vessel.thrusters
    if len(thruster_orders) > len(thr):
        raise ValueError(f"advance: {len(thruster_orders)} thruster orders for "
                         f"{len(thr)} thruster(s)")
    if thruster_orders:
        steps_i[0, Lo.S_THR_LAW] = Lo.LAW_FIXED
        for i, T in enumerate(thruster_orders):
            T_max = float(thr[i][1]["T_max"])
            if not math.isfinite(T):
                raise ValueError(f"advance: thruster order {T!r}: expected a finite thrust [N]")
            steps_f[0, Lo.S_THR1 + i] = T / T_max
    steps_f[0, Lo.S_RUD_P0] = rudder_order
    steps_f[0, Lo.S_ENG_P0] = fuel_order if fuel_order is not None else rate_order
    steps_f[0, Lo.S_MAX_DURATION] = duration
    steps_f[0, Lo.S_STOP_SIGN] = 1.0
    return integrate(model, state, steps_i, steps_f, dt=dt, t0=t0)

