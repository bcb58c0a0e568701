"""Shaft family: what drives the propeller shaft. A rate-ordered shaft (no [machinery]
section) follows the ordered rate at the propeller's n_rate; a gas-turbine plant turns the
fuel-flow order into engine torque and the shaft rate follows the shaft equation."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Final

import numpy as np

from shipsim.components.registry import (
    Family,
    Output,
    Variant,
    add_family,
    num,
    numlist,
    register,
    text,
)
from shipsim.engine import layout as Lo
from shipsim.models._jit import jit_inline
from shipsim.models.machinery import gas_turbine_torque, shaft_acceleration

if TYPE_CHECKING:
    from shipsim.vessel.loader import Vessel

#: Codes of the shaft family (P[P_SHAFT]).
RATE: Final = 1
PLANT: Final = 2
#: Torque-limit rules of the gas turbine (P[P_GT_RULE]).
LIMIT_MIN: Final = 1
LIMIT_ANALOG: Final = 2

add_family(Family("shaft", "machinery", "model", Lo.P_SHAFT,
                  "what drives the propeller shaft", absent="rate-ordered"))

_GAS_TURBINE: Final = (
    num("gear_ratio", "1", 1.0, 100.0, "reduction gear k_g = engine speed / shaft speed"),
    num("inertia", "kg m^2", 1.0, 1e9, "drive-train inertia referred to propeller speed"),
    num("friction_fraction", "1", 0.0, 0.5, "shaft friction as a fraction of engine torque"),
    num("speed_norm", "1/s", 0.1, 1000.0, "engine-speed norm of the map, x = n_E / norm"),
    num("fuel_norm", "kg/s", 1e-3, 100.0, "fuel-flow norm of the map, w = W_f / norm"),
    num("torque_norm", "N m", 1.0, 1e8, "torque norm of the map, q = Q_E / norm"),
    numlist("map_A", "1", -10.0, 10.0, "A(w) = A0 + A1 w + A2 w^2 (slope of q in x)", 3, True),
    numlist("map_QE1", "1", -10.0, 10.0, "QE1(w) = B0 + B1 w (q at x = 0)", 2, True),
    num("torque_limit", "N m", 1.0, 1e8, "largest engine torque"),
    text("limit_rule", "'min': Q_E = min(map, limit); 'analog': the report's switch (limit "
         "when w > limit_fuel_threshold and x < breakpoint_slope (w - threshold))",
         ("min", "analog")),
    num("limit_fuel_threshold", "1", 0.0, 2.0, "analog rule: fuel fraction threshold",
        required=False),
    num("breakpoint_slope", "1", 0.0, 10.0, "analog rule: breakpoint slope", required=False),
    num("fuel_max", "kg/s", 1e-3, 100.0, "largest fuel-flow order"),
    num("fuel_rate", "kg/s^2", 1e-4, 1e3, "rate of change of the fuel flow for orders that "
        "give no ramp of their own"),
)


def _pack_rate(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    return None  # the rate limits are the propeller's (n_max, n_rate, n_astern)


def _pack_gas_turbine(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray,
                      index: int) -> None:
    P[Lo.P_KG], P[Lo.P_ISHAFT] = c["gear_ratio"], c["inertia"]
    P[Lo.P_ETA_SH] = 1.0 - c["friction_fraction"]
    P[Lo.P_GT_NN], P[Lo.P_GT_WN], P[Lo.P_GT_QN] = (c["speed_norm"], c["fuel_norm"],
                                                   c["torque_norm"])
    P[Lo.P_GT_A0:Lo.P_GT_A2 + 1] = c["map_A"]
    P[Lo.P_GT_B0:Lo.P_GT_B1 + 1] = c["map_QE1"]
    P[Lo.P_GT_QLIM] = c["torque_limit"]
    P[Lo.P_GT_RULE] = LIMIT_ANALOG if c["limit_rule"] == "analog" else LIMIT_MIN
    # the analog rule's switch (packed whenever given; the 'min' rule does not read it)
    P[Lo.P_GT_WTH] = c.get("limit_fuel_threshold") or 0.0
    P[Lo.P_GT_BPS] = c.get("breakpoint_slope") or 0.0
    P[Lo.P_WFMAX], P[Lo.P_WFRATE] = c["fuel_max"], c["fuel_rate"]
    # a plant-driven shaft: the rate limits bound the divergence check only
    P[Lo.P_NMAX] = 10.0 * c["speed_norm"] / c["gear_ratio"]


def _rate_capabilities(vessel: Vessel, c: Mapping[str, Any]) -> tuple[str, ...]:
    if vessel.propeller.model == "none":
        return ()
    astern = vessel.propeller.get("n_astern") or 0.0
    return ("rate_orders",) + (("reversing",) if astern > 0.0 else ())


def _plant_capabilities(vessel: Vessel, c: Mapping[str, Any]) -> tuple[str, ...]:
    return ("fuel_orders",)


register(Variant(
    "shaft", "rate-ordered", RATE, (), _pack_rate,
    "the shaft rate follows the order at the propeller's n_rate (no [machinery] section)",
    capabilities=_rate_capabilities))
register(Variant(
    "shaft", "gas-turbine", PLANT, _GAS_TURBINE, _pack_gas_turbine,
    "gas turbine with a steady-state torque map, reduction gear and shaft inertia (Brown & "
    "Alvestad 1974 eqs. 6, 13, B-1..B-5); the fuel flow is the order",
    references=("BrownAlvestad1974",),
    outputs=(Output("Q_E", "N m", "engine output torque (propulsion plant)"),),
    capabilities=_plant_capabilities,
    physics=("machinery.gas_turbine_torque", "machinery.shaft_acceleration")))


# ---- compiled dispatch (called by engine.rhs) ----------------------------------------
@jit_inline
def shaft_rate(n: float, W_f: float, Q: float, ordered_rate: float,
               P: np.ndarray, plain: bool) -> tuple[float, float]:
    """dn/dt [1/s^2] and the engine torque Q_E [N m]: a rate-ordered shaft follows its order
    (``ordered_rate``, the ramp rate); a plant's shaft the shaft equation with the engine's
    torque at fuel flow W_f [kg/s] against the propeller torque Q [N m]. ``plain`` (a
    compile-time constant, engine.rhs.is_plain): known to be a rate-ordered shaft."""
    if plain or P[Lo.P_SHAFT] != PLANT:
        return ordered_rate, 0.0
    k_g = P[Lo.P_KG]
    Q_E = gas_turbine_torque(k_g * n, W_f, P[Lo.P_GT_NN], P[Lo.P_GT_WN], P[Lo.P_GT_QN],
                             P[Lo.P_GT_A0], P[Lo.P_GT_A1], P[Lo.P_GT_A2], P[Lo.P_GT_B0],
                             P[Lo.P_GT_B1], P[Lo.P_GT_QLIM], P[Lo.P_GT_RULE] == LIMIT_ANALOG,
                             P[Lo.P_GT_WTH], P[Lo.P_GT_BPS])
    return shaft_acceleration(Q_E, Q, k_g, P[Lo.P_ETA_SH], P[Lo.P_ISHAFT]), Q_E
