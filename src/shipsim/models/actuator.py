"""First-order actuators with a rate limit, solved in closed form over a step.

A lag steering gear (Brown & Alvestad 1974, Fig. 1-B: d delta/dt = K clamp(delta_c - delta,
+-E)) and a side thruster's thrust (models.thruster.first_order_lag: a first-order lag with
time constant T_S and a rate limit R) are both

    dx/dt = clip(g (x_c - x), -R, R)                                          (1)

with gain g [1/s] (g = K, R = K E for the gear; g = 1/T_S for the thruster, g = inf for a
pure rate limit) and a command x_c that the protocol loop holds over a step. Eq. (1) does not
depend on the ship's state, so its solution from x(0) = x_0 is exact and closed:

    |e_0| > R/g, e_0 = x_c - x_0:  x(t) = x_0 + sgn(e_0) R t          for t <= t_s,
                                   x(t) = x_c - sgn(e_0) (R/g) exp(-g (t - t_s)) after,
                                   t_s = (|e_0| - R/g) / R;                     (2)
    |e_0| <= R/g:                  x(t) = x_c - e_0 exp(-g t).                  (3)

The engine sets these states to eq. (2)/(3) at every RK4 stage time (engine.kernel), as it
does for the exact rudder and engine ramps, so the actuator's time constant does not bound
the step and the switch from the rate limit to the exponential (a kink of eq. (1)) is exact.
"""

from __future__ import annotations

import math

from shipsim.models._jit import jit_inline


@jit_inline
def clamped_lag_value(x0: float, x_order: float, gain: float, rate_max: float,
                      tau: float) -> float:
    """x(tau) of eq. (1) from x(0) = x0 (eqs. 2-3), exact.

    Args:
        x0: the state at the start [unit].
        x_order: the command x_c, held over the interval [unit].
        gain: g [1/s] > 0; math.inf for a pure rate limit (a ramp that stops at the order).
        rate_max: R [unit/s] > 0; math.inf for no rate limit (gain finite).
        tau: time from the start [s], >= 0.
    """
    e0 = x_order - x0
    a = abs(e0)
    if a == 0.0 or tau <= 0.0:
        return x0
    sg = 1.0 if e0 > 0.0 else -1.0
    e_lim = rate_max / gain  # 0 for a pure rate limit, inf without one
    if a > e_lim:
        t_s = (a - e_lim) / rate_max
        if tau <= t_s:
            return x0 + sg * rate_max * tau
        if e_lim == 0.0:
            return x_order
        return x_order - sg * e_lim * math.exp(-gain * (tau - t_s))
    return x_order - e0 * math.exp(-gain * tau)


@jit_inline
def clamped_lag_switch(x0: float, x_order: float, gain: float, rate_max: float) -> float:
    """Time t_s [s] at which eq. (1) leaves its rate limit (eq. 2; for a pure rate limit,
    reaches the order); math.inf when it does not start on it."""
    a = abs(x_order - x0)
    e_lim = rate_max / gain
    if a > e_lim:
        return (a - e_lim) / rate_max
    return math.inf
