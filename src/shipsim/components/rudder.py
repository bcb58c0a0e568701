"""Rudder families: the rudder's force split (MMG or terms of a Taylor hull), and within the
[rudder] section its inflow model (``inflow``), its force model (``lift``) and the steering
gear (``gear``), each a family of its own with its own code slot.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Final

import numpy as np

from shipsim.components.hull import OUT_RUDDER
from shipsim.components.registry import (
    Family,
    Output,
    Variant,
    add_family,
    num,
    register,
)
from shipsim.engine import layout as Lo
from shipsim.models._jit import jit_inline
from shipsim.models.propeller_reversing import (
    rudder_inflow_four_quadrant,
    rudder_inflow_slipstream,
    rudder_lateral_inflow_four_quadrant,
)
from shipsim.models.race import race_inflow, rudder_forces_stall
from shipsim.models.roll import rudder_inflow_sn82, rudder_lateral_inflow_sn82
from shipsim.models.rudder import (
    rudder_forces_mmg,
    rudder_inflow_mmg,
    rudder_lateral_inflow_mmg,
    rudder_normal_force_linear,
)

if TYPE_CHECKING:
    from shipsim.vessel.loader import Vessel

#: Codes of the rudder family (P[P_RUD_MODEL]).
MMG: Final = 1
IN_HULL: Final = 2
#: Codes of the rudder-inflow family (P[P_RUD_INFLOW]).
INFLOW_MMG: Final = 1
INFLOW_4Q: Final = 2
INFLOW_RACE: Final = 3
INFLOW_SN82: Final = 4
INFLOW_SLIPSTREAM: Final = 5
#: Codes of the rudder-force family (P[P_RUD_LIFT]).
LIFT_LINEAR: Final = 1
LIFT_STALL: Final = 2
#: Codes of the steering-gear family (P[P_GEAR]).
GEAR_RAMP: Final = 1
GEAR_LAG: Final = 2

add_family(Family("rudder", "rudder", "model", Lo.P_RUD_MODEL,
                  "the rudder and how its forces act on the hull"))
add_family(Family("rudder_inflow", "rudder", "inflow", Lo.P_RUD_INFLOW,
                  "the flow speed and angle at the rudder", default="mmg", within=("mmg",)))
add_family(Family("rudder_lift", "rudder", "lift", Lo.P_RUD_LIFT,
                  "the rudder's normal force from its inflow", default="linear",
                  within=("mmg",)))
add_family(Family("steering_gear", "rudder", "gear", Lo.P_GEAR,
                  "how the rudder angle follows the order", default="rate-limited"))

OUT_INFLOW: Final = (
    Output("u_R", "m/s", "longitudinal inflow velocity to the rudder"),
    Output("v_R", "m/s", "lateral inflow velocity to the rudder"),
    Output("alpha_R", "rad", "effective rudder inflow angle"))
OUT_FORCE: Final = (Output("F_N", "N", "rudder normal force"),)

_MMG_FIELDS: Final = (
    num("A_R", "m^2", 1e-4, 500.0, "movable rudder area (of each rudder)"),
    num("H_R", "m", 0.01, 30.0, "rudder span"),
    num("x_R_prime", "1", -0.6, -0.3, "rudder position x_R / L_pp (about -0.5)"),
    num("t_R", "1", 0.0, 0.8, "steering resistance deduction factor"),
    num("a_H", "1", 0.0, 1.0, "rudder force increase factor"),
    num("x_H_prime", "1", -0.7, 0.0, "acting point of the additional hull lateral force / L_pp"),
    num("l_R_prime", "1", -1.5, 0.0, "effective longitudinal rudder position l_R / L_pp"),
    num("gamma_R_pos", "1", 0.0, 1.5, "flow-straightening coefficient for beta_R > 0"),
    num("gamma_R_neg", "1", 0.0, 1.5, "flow-straightening coefficient for beta_R < 0"),
    num("max_angle", "rad", 0.01, 1.6, "largest rudder angle of the steering gear"),
    num("max_rate", "rad/s", 1e-4, 2.0, "largest rudder rate of the steering gear"),
    num("rudders", "1", 1.0, 2.0, "number of rudders: 1, or 2 (twin rudders at y = +-y_R, one "
        "behind each shaft of a twin-screw vessel; A_R is the area of each); absent = 1",
        required=False),
    num("y_R", "m", 0.0, 50.0, "lateral offset of twin rudders", required=False),
)
_IN_HULL_FIELDS: Final = (
    num("max_angle", "rad", 0.01, 1.6, "largest rudder angle of the steering gear"),
    num("max_rate", "rad/s", 1e-4, 2.0, "largest rudder rate of the steering gear"),
)
_EPS_KAPPA: Final = (
    num("epsilon", "1", 0.5, 1.6, "wake ratio (1 - w_R) / (1 - w_P)"),
    num("kappa", "1", 0.1, 1.0, "propeller race factor kappa"),
)


def _pack_rudder_mmg(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    L = vessel.L_pp
    P[Lo.P_DMAX], P[Lo.P_DRATE] = c["max_angle"], c["max_rate"]
    P[Lo.P_AR], P[Lo.P_HR] = c["A_R"], c["H_R"]
    P[Lo.P_XR], P[Lo.P_XH] = c["x_R_prime"] * L, c["x_H_prime"] * L
    P[Lo.P_TR], P[Lo.P_AH] = c["t_R"], c["a_H"]
    P[Lo.P_LR], P[Lo.P_GRP], P[Lo.P_GRN] = c["l_R_prime"], c["gamma_R_pos"], c["gamma_R_neg"]
    P[Lo.P_NRUD] = c.get("rudders") or 1.0
    P[Lo.P_YR] = c.get("y_R") or 0.0


def _pack_in_hull(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    P[Lo.P_DMAX], P[Lo.P_DRATE] = c["max_angle"], c["max_rate"]
    P[Lo.P_NRUD] = 1.0


def _pack_eps_kappa(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    P[Lo.P_EPS], P[Lo.P_KAPPA] = c["epsilon"], c["kappa"]


def _pack_inflow_4q(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    _pack_eps_kappa(vessel, c, P, index)
    P[Lo.P_KREV], P[Lo.P_CPR] = c["kappa_rev"], c["C_PR"]


def _pack_inflow_race(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    P[Lo.P_KRACE], P[Lo.P_APFRAC] = c["k_race"], c["ap_fraction"]


def _pack_inflow_sn82(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    _pack_eps_kappa(vessel, c, P, index)
    P[Lo.P_SNR:Lo.P_SNR + 4] = (c["gamma"], c["c_Rr"], c["c_Rrrr"], c["c_Rrrv"])


def _pack_linear(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    P[Lo.P_FA] = c["f_alpha"]


_STALL_NAMES: Final = ("aspect", "C_L_alpha", "alpha_stall", "C_D0", "C_D_90", "alpha_blend")


def _pack_stall(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    P[Lo.P_STALL:Lo.P_STALL + 6] = [c[k] for k in _STALL_NAMES]


def _pack_ramp(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    return None


def _pack_lag(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    P[Lo.P_GEAR_K], P[Lo.P_GEAR_E] = c["gear_gain"], c["gear_error_limit"]


register(Variant(
    "rudder", "mmg", MMG, _MMG_FIELDS, _pack_rudder_mmg,
    "MMG rudder: normal force from the inflow, split into surge, sway and yaw with t_R, a_H, "
    "x_H; twin rudders behind twin shafts",
    references=("YY15",), outputs=OUT_RUDDER, physics=("rudder.rudder_forces_mmg",)))
register(Variant(
    "rudder", "in-hull", IN_HULL, _IN_HULL_FIELDS, _pack_in_hull,
    "the rudder forces are terms of the hull expansion (Taylor hull); this section holds the "
    "steering gear", references=("BrownAlvestad1974",)))
register(Variant(
    "rudder_inflow", "mmg", INFLOW_MMG, _EPS_KAPPA, _pack_eps_kappa,
    "MMG inflow: u_R from the propeller race (epsilon, kappa), first quadrant",
    references=("YY15",), outputs=OUT_INFLOW,
    physics=("rudder.rudder_inflow_mmg", "rudder.rudder_lateral_inflow_mmg")))
register(Variant(
    "rudder_inflow", "four-quadrant", INFLOW_4Q, _EPS_KAPPA + (
        num("kappa_rev", "1", 0.0, 2.0, "reversed-race factor when the propeller backs"),
        num("C_PR", "1", -2.0, 2.0, "ship-speed term when backing")),
    _pack_inflow_4q,
    "seed 001 eqs. 26-28 extended to the four quadrants: the reversed race when the propeller "
    "backs (Kitagawa's form)",
    references=("Kobayashi-seed001", "Kitagawa-EssoOsaka"), outputs=OUT_INFLOW,
    physics=("propeller_reversing.rudder_inflow_four_quadrant",)))
register(Variant(
    "rudder_inflow", "race", INFLOW_RACE, (
        num("k_race", "1", 0.0, 2.0, "contraction factor of the race at the rudder"),
        num("ap_fraction", "1", 0.0, 1.0, "fraction of the rudder in the race")),
    _pack_inflow_race,
    "seed 002: actuator-disc race speed c from the ship speed and the thrust",
    references=("Abkowitz-seed002",), outputs=OUT_INFLOW, physics=("race.race_inflow",)))
register(Variant(
    "rudder_inflow", "son-nomoto", INFLOW_SN82, _EPS_KAPPA + (
        num("gamma", "1", -2.0, 2.0, "lateral inflow term in v'"),
        num("c_Rr", "1", -2.0, 2.0, "lateral inflow term in r'"),
        num("c_Rrrr", "1", -5.0, 5.0, "lateral inflow term in r'^3"),
        num("c_Rrrv", "1", -10.0, 10.0, "lateral inflow term in r'^2 v'")),
    _pack_inflow_sn82,
    "Son & Nomoto (1982) as MSS container.m: u_R = epsilon u_P sqrt(1 + 8 kappa K_T / "
    "(pi J^2)), v_R = -U (gamma v' + c_Rr r' + c_Rrrr r'^3 + c_Rrrv r'^2 v') (the gamma_R, "
    "l_R_prime fields of [rudder] are not used)",
    references=("SN82", "MSS-container"), outputs=OUT_INFLOW,
    physics=("roll.rudder_inflow_sn82", "roll.rudder_lateral_inflow_sn82")))
register(Variant(
    "rudder_inflow", "slipstream", INFLOW_SLIPSTREAM, (
        num("epsilon", "1", 0.5, 1.6, "wake ratio (1 - w_R) / (1 - w_P)"),
        num("kappa", "1", 0.01, 2.0, "the seed's slipstream factor of eq. 28 (NOT the MMG "
            "kappa: matched to it at one advance ratio, models/propeller_reversing."
            "rudder_inflow_slipstream)"),
        num("kappa_rev", "1", 0.0, 2.0, "reversed-race factor when the propeller backs"),
        num("C_PR", "1", -2.0, 2.0, "ship-speed term when backing")),
    _pack_inflow_4q,
    "seed 001 eq. 28: u_R = epsilon sqrt(u_P^2 + 8 kappa K_T n^2 D^2 / pi), the propeller "
    "slipstream form (no MMG eta split); backing as the four-quadrant inflow",
    references=("Kobayashi-seed001", "Kitagawa-EssoOsaka"), outputs=OUT_INFLOW,
    physics=("propeller_reversing.rudder_inflow_slipstream",)))
register(Variant(
    "rudder_lift", "linear", LIFT_LINEAR,
    (num("f_alpha", "1", 0.5, 6.5, "rudder lift gradient coefficient f_alpha"),),
    _pack_linear, "MMG normal force F_N = 0.5 rho A_R U_R^2 f_alpha sin(alpha_R)",
    references=("YY15",), outputs=OUT_FORCE, physics=("rudder.rudder_normal_force_linear",)))
register(Variant(
    "rudder_lift", "stall", LIFT_STALL, (
        num("aspect", "1", 0.1, 10.0, "rudder aspect ratio"),
        num("C_L_alpha", "1/rad", 0.1, 10.0, "lift slope"),
        num("alpha_stall", "rad", 0.05, 1.0, "stall angle"),
        num("alpha_blend", "rad", 0.0, 1.0, "blend width at stall"),
        num("C_D0", "1", 0.0, 0.2, "drag at zero angle"),
        num("C_D_90", "1", 0.5, 2.5, "flat-plate drag at 90 deg")),
    _pack_stall, "seed 002: lift and drag on the effective angle, beyond stall to 90 deg",
    references=("Abkowitz-seed002",), outputs=OUT_FORCE, physics=("race.rudder_forces_stall",)))
register(Variant(
    "steering_gear", "rate-limited", GEAR_RAMP, (), _pack_ramp,
    "the rudder moves at max_rate towards the order (exact ramps in the integrator)"))
register(Variant(
    "steering_gear", "lag", GEAR_LAG, (
        num("gear_gain", "1/s", 0.01, 10.0, "rate gain of the lag gear"),
        num("gear_error_limit", "rad", 1e-3, 1.6, "error limit of the lag gear (its largest "
            "rate is gear_gain * gear_error_limit)")),
    _pack_lag,
    "d delta/dt = gear_gain clamp(order - delta, +-gear_error_limit) (Brown & Alvestad 1974 "
    "Fig. 1-B)", references=("BrownAlvestad1974",)))


# ---- compiled dispatch (called by engine.rhs) ----------------------------------------
@jit_inline
def rudder_rate(delta: float, d_ord: float, ddelta: float, P: np.ndarray, plain: bool
                ) -> float:
    """d(delta)/dt [rad/s]: the ramp rate of a rate-limited gear, or the report's gear
    K clamp(order - delta, +-E) (Brown & Alvestad 1974, Fig. 1-B), held at the angle limit.
    ``plain`` (a compile-time constant, engine.rhs.is_plain): a rate-limited gear."""
    if plain or P[Lo.P_GEAR] != GEAR_LAG:
        return ddelta
    E = P[Lo.P_GEAR_E]
    rate = P[Lo.P_GEAR_K] * min(max(d_ord - delta, -E), E)
    dmax = P[Lo.P_DMAX]
    if (delta >= dmax and rate > 0.0) or (delta <= -dmax and rate < 0.0):
        return 0.0
    return rate


@jit_inline
def rudder_one(u: float, v: float, r: float, U: float, beta: float, rp: float, n: float,
                K_T: float, T: float, w_P: float, delta: float, y_R: float, P: np.ndarray,
                plain: bool) -> tuple[float, float, float, float, float, float, float]:
    """One MMG rudder behind a propeller turning at n with thrust T: (X_R, Y_R, N_R, u_R,
    v_R, alpha_R, F_N); y_R [m] its lateral offset (the moment of its drag is added). The
    inflow model (MMG, four-quadrant, seed 002 race) and the force model (linear, stall) are
    the vessel's; ``plain`` (a compile-time constant of the caller, engine.rhs.is_plain):
    known to be the MMG inflow and the linear normal force, the code tests left out."""
    L = P[Lo.P_L]
    u_P = (1.0 - w_P) * u
    if not plain and P[Lo.P_RUD_INFLOW] == INFLOW_RACE:
        u_R, _ = race_inflow(u_P, T, P[Lo.P_RHO], P[Lo.P_DP], P[Lo.P_KRACE], P[Lo.P_APFRAC])
        v_R = rudder_lateral_inflow_four_quadrant(u, v, r, L, P[Lo.P_LR], P[Lo.P_GRP],
                                                  P[Lo.P_GRN])
    elif not plain and P[Lo.P_RUD_INFLOW] == INFLOW_4Q:
        u_R = rudder_inflow_four_quadrant(u, u_P, n, K_T, P[Lo.P_DP], P[Lo.P_DP] / P[Lo.P_HR],
                                          P[Lo.P_EPS], P[Lo.P_KAPPA], P[Lo.P_KREV],
                                          P[Lo.P_CPR])
        v_R = rudder_lateral_inflow_four_quadrant(u, v, r, L, P[Lo.P_LR], P[Lo.P_GRP],
                                                  P[Lo.P_GRN])
    elif not plain and P[Lo.P_RUD_INFLOW] == INFLOW_SLIPSTREAM:
        u_R = rudder_inflow_slipstream(u, u_P, n, K_T, P[Lo.P_DP], P[Lo.P_DP] / P[Lo.P_HR],
                                       P[Lo.P_EPS], P[Lo.P_KAPPA], P[Lo.P_KREV], P[Lo.P_CPR])
        v_R = rudder_lateral_inflow_four_quadrant(u, v, r, L, P[Lo.P_LR], P[Lo.P_GRP],
                                                  P[Lo.P_GRN])
    elif not plain and P[Lo.P_RUD_INFLOW] == INFLOW_SN82:
        u_R = rudder_inflow_sn82(u_P, n, K_T, P[Lo.P_DP], P[Lo.P_EPS], P[Lo.P_KAPPA])
        b = Lo.P_SNR
        v_R = rudder_lateral_inflow_sn82(U, v / U if U > 0.0 else 0.0, rp, P[b], P[b + 1],
                                         P[b + 2], P[b + 3])
    else:
        u_R = rudder_inflow_mmg(u_P, n, K_T, P[Lo.P_DP], P[Lo.P_HR], P[Lo.P_EPS], P[Lo.P_KAPPA])
        v_R = rudder_lateral_inflow_mmg(U, beta, rp, P[Lo.P_LR], P[Lo.P_GRP], P[Lo.P_GRN])
    if not plain and P[Lo.P_RUD_LIFT] == LIFT_STALL:
        b = Lo.P_STALL
        _, _, F_N, alpha_R = rudder_forces_stall(u_R, v_R, delta, P[Lo.P_RHO], P[Lo.P_AR],
                                                 P[b], P[b + 1], P[b + 2], P[b + 3], P[b + 4],
                                                 P[b + 5])
    else:
        F_N, alpha_R = rudder_normal_force_linear(u_R, v_R, delta, P[Lo.P_RHO], P[Lo.P_AR],
                                                  P[Lo.P_FA])
    X_R, Y_R, N_R = rudder_forces_mmg(F_N, delta, P[Lo.P_TR], P[Lo.P_AH], P[Lo.P_XR],
                                      P[Lo.P_XH])
    if y_R != 0.0:  # (a constant 0.0 for a centre-line rudder: the term is left out)
        N_R -= y_R * X_R
    return X_R, Y_R, N_R, u_R, v_R, alpha_R, F_N
