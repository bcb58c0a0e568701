"""First-order actuators with a rate limit in closed form (models.actuator) and their use in
the engine: the lag steering gear and the thrusters' thrust are set to their exact values at
the RK4 stage times, and the step is split where the rate limit ends."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import shipsim
from shipsim.models.actuator import clamped_lag_switch, clamped_lag_value

#: The destroyer's lag gear (Brown & Alvestad 1974, Fig. 1-B; vessel file): gain K [1/s] and
#: error limit E [rad]; 3.5 deg/s = K E is the report's "actual rudder rate".
K_GEAR = 0.5
E_GEAR = math.radians(7.0)


def _reference(x0: float, order: float, gain: float, rate: float, taus: np.ndarray
               ) -> np.ndarray:
    """Eq. (1) integrated by solve_ivp (RK45, rtol 1e-11) with its kink located as an event
    (the independent check of the closed form)."""
    def f(_t: float, x: np.ndarray) -> list[float]:
        return [min(rate, max(-rate, gain * (order - x[0])))]

    sol = solve_ivp(f, (0.0, float(taus[-1])), [x0], t_eval=taus, rtol=1e-11, atol=1e-13,
                    max_step=0.05)
    return np.asarray(sol.y[0])


@pytest.mark.parametrize(("x0", "order"), [(0.0, math.radians(20.0)),   # starts on the limit
                                           (math.radians(10.0), math.radians(-20.0)),
                                           (0.0, math.radians(5.0))])   # starts below it
def test_lag_gear_closed_form_matches_integration(x0: float, order: float) -> None:
    taus = np.linspace(0.0, 20.0, 81)
    exact = np.array([clamped_lag_value(x0, order, K_GEAR, K_GEAR * E_GEAR, float(t))
                      for t in taus])
    assert np.max(np.abs(exact - _reference(x0, order, K_GEAR, K_GEAR * E_GEAR, taus))) < 1e-8


def test_gear_moves_at_its_rate_limit_until_within_E_of_the_order() -> None:
    """From 0 to 20 deg: 3.5 deg/s (the report's rate) for (20 - 7) / 3.5 = 3.714 s, then the
    exponential approach, continuous at the switch (13 deg there)."""
    order = math.radians(20.0)
    t_s = clamped_lag_switch(0.0, order, K_GEAR, K_GEAR * E_GEAR)
    assert t_s == pytest.approx(13.0 / 3.5, rel=1e-12)
    assert math.degrees(clamped_lag_value(0.0, order, K_GEAR, K_GEAR * E_GEAR, 1.0)) == \
        pytest.approx(3.5, rel=1e-12)
    before = clamped_lag_value(0.0, order, K_GEAR, K_GEAR * E_GEAR, t_s - 1e-9)
    after = clamped_lag_value(0.0, order, K_GEAR, K_GEAR * E_GEAR, t_s + 1e-9)
    assert math.degrees(before) == pytest.approx(13.0, abs=1e-6)
    assert abs(after - before) < 1e-9
    # one time constant (2 s) after the switch the error is E / e
    late = clamped_lag_value(0.0, order, K_GEAR, K_GEAR * E_GEAR, t_s + 1.0 / K_GEAR)
    assert order - late == pytest.approx(E_GEAR / math.e, rel=1e-12)
    assert clamped_lag_switch(0.0, math.radians(5.0), K_GEAR, K_GEAR * E_GEAR) == math.inf


def test_thruster_lag_and_pure_rate_limit() -> None:
    """The research vessel's thrust lag (3 s, 20 kN/s; vessel file): from 0 to 64 kN the rate
    limit holds for (64 - 60) / 20 = 0.2 s; a pure rate limit (lag 0) ramps to the order and
    stays there."""
    gain, rate, order = 1.0 / 3.0, 20000.0, 64000.0
    assert clamped_lag_switch(0.0, order, gain, rate) == pytest.approx(0.2, rel=1e-12)
    taus = np.linspace(0.0, 15.0, 61)
    exact = np.array([clamped_lag_value(0.0, order, gain, rate, float(t)) for t in taus])
    assert np.max(np.abs(exact - _reference(0.0, order, gain, rate, taus))) < 1e-4  # N
    assert clamped_lag_value(0.0, order, math.inf, rate, 1.0) == pytest.approx(20000.0)
    assert clamped_lag_value(0.0, order, math.inf, rate, 3.2) == order
    assert clamped_lag_value(0.0, order, math.inf, rate, 100.0) == order


def test_destroyer_rudder_follows_the_closed_form_in_a_run() -> None:
    """A 20/20 zig-zag of the destroyer: the recorded rudder angle is the closed form of its
    lag gear, and a step ends where the gear leaves its rate limit (t = 13/3.5 s)."""
    a = math.radians(20.0)
    rudder = shipsim.load_vessel("destroyer").rudder
    K, E = rudder["gear_gain"], rudder["gear_error_limit"]  # the file's 0.5 1/s, 0.122173 rad
    res = shipsim.simulate("destroyer", shipsim.zigzag(rudder=a, heading=a))
    t = np.asarray(res["time"])
    delta = np.asarray(res["delta"])
    first = t <= 30.0  # the first leg: before the heading reaches 20 deg
    assert np.all(np.diff(delta[first]) >= 0.0)  # monotone towards the order
    t_s = (a - E) / (K * E)  # 3.714 s
    assert t_s == pytest.approx(13.0 / 3.5, rel=1e-5)
    assert np.min(np.abs(t - t_s)) < 1e-9
    expect = np.array([clamped_lag_value(0.0, a, K, K * E, float(x)) for x in t[first]])
    assert np.max(np.abs(delta[first] - expect)) < 1e-12


def test_destroyer_default_step_is_not_bound_by_its_actuators() -> None:
    """The shaft (1.69 1/s at bollard), the lag gear (0.5 1/s): neither bounds the default
    step any more; at the destroyer's service speed it is the hull bound L_pp / U_0 / 10."""
    model = shipsim.bind(shipsim.load_vessel("destroyer"))
    U0 = float(model.vessel.U_0)
    assert model.default_step(U0) == pytest.approx(model.vessel.L_pp / U0 / 10.0, rel=1e-12)
