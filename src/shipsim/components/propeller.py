"""Propeller family: the thrust (and torque) characteristic, wake and thrust deduction, the
shaft-rate limits of rate-ordered shafts, twin screws and the reversing side force.

One propeller serves every formulation of a vessel: the formulation changes the hull and
rudder models, never the propeller itself; it may change the propeller's sub-models, its
inflow (``inflow``) and its zero-drift side force (``side_force``).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any, Final

import numpy as np

from shipsim.components.common import pack_table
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
from shipsim.models._jit import jit, jit_inline
from shipsim.models.propeller import propeller_4quadrant, propeller_thrust_mmg, wake_fraction_yy15
from shipsim.models.propeller_reversing import (
    REVERSING_NAMES,
    propeller_inflow_eq21,
    propeller_side_force_zero_drift,
    reversing_side_force,
)
from shipsim.models.race import thrust_quadratic
from shipsim.models.roll import wake_fraction_sn82
from shipsim.models.tables import table_eval

if TYPE_CHECKING:
    from shipsim.vessel.loader import Vessel

#: Codes of the propeller family (P[P_PROP_MODEL]).
MMG: Final = 1
FOUR_QUADRANT: Final = 2
NONE: Final = 3
QUADRATIC: Final = 4
#: Codes of the propeller-inflow family (P[P_PROP_INFLOW]).
INFLOW_WAKE: Final = 1
INFLOW_KOBAYASHI: Final = 2
#: Codes of the zero-drift propeller side-force family (P[P_PROP_SIDE]).
SIDE_NONE: Final = 1
SIDE_ABKOWITZ: Final = 2

#: Longest Fourier series and table a file may give (the packed block sizes of layout.py).
MAX_HARMONICS: Final = Lo.N_HARM
MAX_TABLE: Final = Lo.N_TAB

add_family(Family("propeller", "propeller", "model", Lo.P_PROP_MODEL,
                  "thrust and torque of the main propeller(s)"))
_WITH_PROPELLER: Final = ("mmg", "four-quadrant", "quadratic")
add_family(Family("propeller_inflow", "propeller", "inflow", Lo.P_PROP_INFLOW,
                  "the propeller's inflow speed in manoeuvring (wake)", default="wake",
                  within=_WITH_PROPELLER))
add_family(Family("propeller_side", "propeller", "side_force", Lo.P_PROP_SIDE,
                  "side force of a propeller turning ahead at zero drift", default="none",
                  within=_WITH_PROPELLER))

OUT_THRUST: Final = (
    Output("X_P", "N", "propeller surge force (1 - t_P) T"),
    Output("T", "N", "propeller thrust"),
    Output("w_P", "1", "effective wake fraction at the propeller"),
    Output("t_P", "1", "thrust deduction factor in effect"),
    Output("K_T", "1", "propeller thrust coefficient"),
    Output("J_P", "1", "propeller advance ratio u_P / (n D_P)"))
OUT_TORQUE: Final = (
    Output("Q", "N m", "propeller torque"),
    Output("a_P", "1", "second modified advance coefficient n D_P / sqrt(u_P^2 + n^2 D_P^2)"))
OUT_SIDE: Final = (
    Output("Y_P", "N", "lateral force of a propeller run against the ship's motion (reversing)"),
    Output("N_P", "N m", "propeller yaw moment: reversing force and twin-screw thrust "
           "difference"))
OUT_TWIN: Final = (
    Output("T_2", "N", "thrust of the second (port) propeller of a twin-screw vessel"),)

_TWIN: Final = (
    num("shafts", "1", 1.0, 2.0, "number of shafts: 1, or 2 (twin screws at y = +-y_P, shaft 1 "
        "starboard; each the propeller described here); absent = 1", required=False),
    num("y_P", "m", 0.0, 50.0, "lateral offset of twin shafts from the centreline",
        required=False),
)
_RATES: Final = (
    num("n_max", "1/s", 0.01, 100.0, "largest ahead rate a rate-ordered shaft may be ordered "
        "(absent when a [machinery] plant drives the shaft)", required=False),
    num("n_rate", "1/s^2", 1e-4, 100.0, "largest rate of change of the shaft rate "
        "(rate-ordered shafts); the reversal time is (n_max + n_astern) / n_rate",
        required=False),
    num("n_astern", "1/s", 0.0, 100.0, "largest astern rate (magnitude) a rate-ordered shaft "
        "may be ordered; absent or 0 = the engine does not reverse", required=False),
)
_YY15_WAKE: Final = (
    num("C_1", "1", 0.0, 10.0, "wake-change coefficient (wake_model 'yasukawa2015')",
        required=False),
    num("C_2_pos", "1", 0.5, 3.0, "C_2 for beta_P > 0 (wake_model 'yasukawa2015')",
        required=False),
    num("C_2_neg", "1", 0.5, 3.0, "C_2 for beta_P < 0 (wake_model 'yasukawa2015')",
        required=False),
)
_REVERSING: Final = (
    numlist("reversing", "1", -1.0, 1.0, "lateral force and moment of a propeller run against "
            "the ship's motion (seed 001 eq. 19, Hachii's model): the 19 coefficients "
            f"{', '.join(REVERSING_NAMES)} (models/propeller_reversing.py); absent = no such "
            "force (allowed for twin screws only: a single screw always has it)",
            len(REVERSING_NAMES)),
    num("pitch", "m", 0.01, 30.0, "propeller pitch (reversing force with n > 0, u < 0)",
        required=False),
    num("handedness", "1", -1.0, 1.0, "+1 right-handed (clockwise seen from aft, ahead), "
        "-1 left-handed; a twin screw's port shaft turns the other way", required=False),
)

_MMG_FIELDS: Final = (
    num("D_P", "m", 0.01, 15.0, "propeller diameter"),
    num("x_P_prime", "1", -0.7, -0.2, "longitudinal propeller position x_P / L_pp"),
    num("t_P", "1", 0.0, 0.6, "thrust deduction factor"),
    num("w_P0", "1", 0.0, 0.8, "effective wake fraction in straight motion"),
    num("k_0", "1", 0.0, 1.0, "K_T = k_0 + k_1 J + k_2 J^2"),
    num("k_1", "1", -2.0, 0.5, "K_T = k_0 + k_1 J + k_2 J^2"),
    num("k_2", "1", -2.0, 1.0, "K_T = k_0 + k_1 J + k_2 J^2"),
    text("wake_model", "'yasukawa2015': 1 - w_P = (1 - w_P0)[1 + (1 - exp(-C_1|beta_P|))"
         "(C_2 - 1)]; 'constant': w_P = w_P0; 'son-nomoto': 1 - w_P = (1 - w_P0) + tau ((v' + "
         "x'_P r')^2 + c_pv v' + c_pr r') (Son & Nomoto 1982 as MSS container.m)",
         ("yasukawa2015", "constant", "son-nomoto")),
    *_YY15_WAKE,
    num("tau", "1", -5.0, 5.0, "wake change with the inflow angle (wake_model 'son-nomoto')",
        required=False),
    num("c_pv", "1", -5.0, 5.0, "wake term in v' (wake_model 'son-nomoto')", required=False),
    num("c_pr", "1", -5.0, 5.0, "wake term in r' (wake_model 'son-nomoto')", required=False),
    *_RATES, *_TWIN,
)

_FOUR_QUADRANT_FIELDS: Final = (
    num("D_P", "m", 0.01, 15.0, "propeller diameter"),
    numlist("A_T", "1", -5.0, 5.0, "cosine coefficients of C_T*, k = 0..", MAX_HARMONICS,
            True),
    numlist("B_T", "1", -5.0, 5.0, "sine coefficients of C_T* (B_T[0] = 0)", MAX_HARMONICS,
            True),
    numlist("A_Q", "1", -1.0, 1.0, "cosine coefficients of C_Q*", MAX_HARMONICS, True),
    numlist("B_Q", "1", -1.0, 1.0, "sine coefficients of C_Q* (B_Q[0] = 0)", MAX_HARMONICS,
            True),
    text("wake_model", "'constant': w_P = w_P0; 'table': w_P(|u|) from w_P_speed/w_P_table; "
         "'yasukawa2015': the MMG wake change with C_1, C_2_pos, C_2_neg, x_P_prime",
         ("constant", "table", "yasukawa2015")),
    *_YY15_WAKE,
    num("w_P0", "1", -0.5, 0.8, "wake fraction (wake_model 'constant' or 'yasukawa2015')",
        required=False),
    numlist("w_P_speed", "m/s", 0.0, 40.0, "speeds of the wake table (increasing)", MAX_TABLE),
    numlist("w_P_table", "1", -0.5, 0.8, "wake fraction at w_P_speed", MAX_TABLE),
    text("thrust_deduction_model", "'constant': t_P; 'table': t_P(|u|) from t_P_speed/"
         "t_P_table", ("constant", "table")),
    num("t_P", "1", -0.5, 0.6, "thrust deduction (constant model)", required=False),
    numlist("t_P_speed", "m/s", 0.0, 40.0, "speeds of the thrust-deduction table", MAX_TABLE),
    numlist("t_P_table", "1", -0.5, 0.6, "thrust deduction at t_P_speed", MAX_TABLE),
    *_RATES,
    num("x_P_prime", "1", -0.7, -0.2, "longitudinal propeller position x_P / L_pp (used by "
        "the yasukawa2015 wake model)", required=False),
    *_REVERSING, *_TWIN,
)

_QUADRATIC_FIELDS: Final = (
    num("D_P", "m", 0.01, 15.0, "propeller diameter"),
    numlist("eta", "SI", -1e9, 1e9, "4 x 3 coefficients, rows n>=0,u>=0 / n>=0,u<0 / n<0,u>=0 "
            "/ n<0,u<0, columns eta1 [N s^2/m^2], eta2 [N s^2/m], eta3 [N s^2]", 12, True),
    num("t_P", "1", -0.5, 0.6, "thrust deduction (T = T(1-t)/(1-t_P) feeds the race)"),
    num("w_P", "1", -0.5, 0.8, "wake fraction going ahead"),
    num("w_P_astern", "1", -0.5, 0.8, "wake fraction going astern"),
    *_RATES, *_REVERSING,
)


def _pack_rates(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray) -> None:
    if vessel.machinery is None:
        P[Lo.P_NMAX], P[Lo.P_NRATE] = c["n_max"], c["n_rate"]
        P[Lo.P_NAST] = c.get("n_astern") or 0.0


def _pack_shafts(c: Mapping[str, Any], P: np.ndarray) -> None:
    P[Lo.P_NSHAFT] = c.get("shafts") or 1.0
    P[Lo.P_YP] = c.get("y_P") or 0.0


def _pack_reversing(c: Mapping[str, Any], P: np.ndarray) -> None:
    if "reversing" in c:
        P[Lo.P_REV_ON], P[Lo.P_PITCH] = 1.0, c["pitch"]
        P[Lo.P_HAND] = c["handedness"]
        P[Lo.P_REV:Lo.P_REV + Lo.N_REV] = c["reversing"]


def _pack_wake_yy15(c: Mapping[str, Any], P: np.ndarray) -> None:
    if c.get("wake_model") == "son-nomoto":
        P[Lo.P_WAKE_MODE] = Lo.WAKE_SN82
        P[Lo.P_SNW:Lo.P_SNW + 3] = (c["tau"], c["c_pv"], c["c_pr"])
    if c.get("wake_model") == "yasukawa2015":
        P[Lo.P_C1], P[Lo.P_C2P], P[Lo.P_C2N] = c["C_1"], c["C_2_pos"], c["C_2_neg"]
    else:  # constant wake: C_1 = 0 makes the YY15 factor exactly 1
        P[Lo.P_C1], P[Lo.P_C2P], P[Lo.P_C2N] = 0.0, 1.0, 1.0


def _pack_mmg(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    P[Lo.P_DP] = c["D_P"]
    P[Lo.P_XP], P[Lo.P_TP], P[Lo.P_WP0] = c["x_P_prime"], c["t_P"], c["w_P0"]
    P[Lo.P_K0], P[Lo.P_K1], P[Lo.P_K2] = c["k_0"], c["k_1"], c["k_2"]
    _pack_wake_yy15(c, P)
    _pack_rates(vessel, c, P)
    _pack_shafts(c, P)


def _pack_four_quadrant(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray,
                        index: int) -> None:
    P[Lo.P_DP] = c["D_P"]
    K = len(c["A_T"])
    P[Lo.P_PROP_4Q_N] = K
    for at, key in ((Lo.P_AT, "A_T"), (Lo.P_BT, "B_T"), (Lo.P_AQ, "A_Q"), (Lo.P_BQ, "B_Q")):
        P[at:at + K] = c[key]
    if c["wake_model"] == "table":
        P[Lo.P_WAKE_MODE] = Lo.WAKE_TABLE
        pack_table(P, Lo.P_TAB_WAKE, c["w_P_speed"], c["w_P_table"])
    else:
        P[Lo.P_WP0] = c["w_P0"]
        P[Lo.P_XP] = c.get("x_P_prime") or 0.0
    if c["thrust_deduction_model"] == "table":
        P[Lo.P_TDED_MODE] = Lo.TDED_TABLE
        pack_table(P, Lo.P_TAB_TDED, c["t_P_speed"], c["t_P_table"])
    else:
        P[Lo.P_TP] = c["t_P"]
    _pack_wake_yy15(c, P)
    _pack_reversing(c, P)
    _pack_rates(vessel, c, P)
    _pack_shafts(c, P)


def _pack_quadratic(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    P[Lo.P_DP] = c["D_P"]
    P[Lo.P_ETA:Lo.P_ETA + 12] = c["eta"]
    P[Lo.P_TP], P[Lo.P_WP0], P[Lo.P_WP_AST] = c["t_P"], c["w_P"], c["w_P_astern"]
    _pack_wake_yy15(c, P)
    _pack_reversing(c, P)
    _pack_rates(vessel, c, P)
    _pack_shafts(c, P)


def _pack_none(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    P[Lo.P_NMAX], P[Lo.P_NRATE] = 0.0, 1.0
    P[Lo.P_NSHAFT] = 1.0


def _capabilities(vessel: Vessel, c: Mapping[str, Any]) -> tuple[str, ...]:
    return ("propeller",) + (("twin_screw",) if (c.get("shafts") or 1.0) == 2.0 else ())


def _outputs(*extra: tuple[Output, ...]) -> tuple[Output, ...]:
    return OUT_THRUST + sum(extra, ()) + OUT_SIDE + OUT_TWIN


def _active(*extra: tuple[Output, ...]) -> Callable[[Vessel, Mapping[str, Any]], tuple[str, ...]]:
    """Thrust (and torque) always; the reversing side force with its coefficients; the
    second shaft's thrust and the thrust-difference moment for twin screws."""
    def active(vessel: Vessel, c: Mapping[str, Any]) -> tuple[str, ...]:
        twin = (c.get("shafts") or 1.0) == 2.0
        names = [o.name for o in OUT_THRUST + sum(extra, ())]
        if "reversing" in c:
            names.append("Y_P")
        if "reversing" in c or twin:
            names.append("N_P")
        if twin:
            names.append("T_2")
        return tuple(names)
    return active


register(Variant(
    "propeller", "mmg", MMG, _MMG_FIELDS, _pack_mmg,
    "K_T(J) quadratic in the first quadrant with the MMG wake change in turns",
    references=("YY15",), outputs=_outputs(), capabilities=_capabilities, active=_active(),
    physics=("propeller.propeller_thrust_mmg", "propeller.wake_fraction_yy15",
             "roll.wake_fraction_sn82")))
register(Variant(
    "propeller", "four-quadrant", FOUR_QUADRANT, _FOUR_QUADRANT_FIELDS, _pack_four_quadrant,
    "C_T*(beta*), C_Q*(beta*) Fourier series over the four quadrants (MARIN form), with the "
    "reversing side force of seed 001 eq. 19",
    references=("4Q", "Kobayashi-seed001", "Hachii-EssoOsaka"), outputs=_outputs(OUT_TORQUE),
    capabilities=_capabilities, active=_active(OUT_TORQUE),
    physics=("propeller.propeller_4quadrant", "propeller_reversing.reversing_side_force")))
register(Variant(
    "propeller", "quadratic", QUADRATIC, _QUADRATIC_FIELDS, _pack_quadratic,
    "seed 002: T(1 - t) = eta1 u^2 + eta2 u n + eta3 n^2, one coefficient set per operating "
    "quadrant (no torque: not for a plant)",
    references=("Abkowitz-seed002",), outputs=_outputs(), capabilities=_capabilities,
    active=_active(), physics=("race.thrust_quadratic",)))


def _pack_nothing(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    return None


_EQ21: Final = ("c_v", "c_r", "c_vv", "c_vr", "c_rr", "tau_abs")


def _pack_inflow_eq21(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    P[Lo.P_KOB:Lo.P_KOB + 6] = [c.get(k) or 0.0 for k in _EQ21]
    P[Lo.P_WP0], P[Lo.P_XP] = c["w_P0"], c["x_P_prime"]


def _pack_side_abkowitz(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray,
                        index: int) -> None:
    P[Lo.P_SIDE0], P[Lo.P_SIDE0 + 1] = c["Y_0"], c["N_0"]
    P[Lo.P_HAND] = c.get("handedness") or 1.0


register(Variant(
    "propeller_inflow", "wake", INFLOW_WAKE, (), _pack_nothing,
    "u_P = (1 - w_P) u with the wake fraction of the propeller's wake_model"))
register(Variant(
    "propeller_inflow", "kobayashi", INFLOW_KOBAYASHI, (
        num("c_v", "1", -2.0, 2.0, "seed 001 eq. 21 term c1 v' (starboard shaft; the port "
            "shaft of twin screws mirrors it); 0 for a single screw"),
        num("c_r", "1", -2.0, 2.0, "eq. 21 term c2 r' (as c_v)"),
        num("c_vv", "1", -5.0, 5.0, "eq. 21 term c3 v'^2"),
        num("c_vr", "1", -5.0, 5.0, "eq. 21 term c4 v' r'"),
        num("c_rr", "1", -5.0, 5.0, "eq. 21 term c5 r'^2"),
        num("tau_abs", "1", -2.0, 2.0, "single-screw term tau |v' + x'_P r'| (not in eq. 21, "
            "see models/propeller_reversing.propeller_inflow_eq21); absent = 0",
            required=False)),
    _pack_inflow_eq21,
    "seed 001 eq. 21: u_P = u[(1 - w_P0) + c1 v' + c2 r' + c3 v'^2 + c4 v'r' + c5 r'^2 "
    "(+ tau |beta_P|)] going ahead, u_P = u astern (uses the propeller's w_P0 and x_P_prime; "
    "replaces its wake_model)",
    references=("Kobayashi-seed001",), outputs=(OUT_THRUST[2],),
    physics=("propeller_reversing.propeller_inflow_eq21",)))
register(Variant(
    "propeller_side", "none", SIDE_NONE, (), _pack_nothing,
    "no side force going ahead at zero drift (its effect is inside the hull derivatives)"))
register(Variant(
    "propeller_side", "abkowitz", SIDE_ABKOWITZ, (
        num("Y_0", "1", -0.01, 0.01, "seed 002 Y'_0: Y = Y'_0 0.5 rho L^2 (u_A/2)^2, u_A the "
            "far-wake induced speed (right-handed screw; handedness mirrors it)"),
        num("N_0", "1", -0.01, 0.01, "seed 002 N'_0: N = N'_0 0.5 rho L^3 (u_A/2)^2")),
    _pack_side_abkowitz,
    "seed 002 propeller-induced side force and moment at zero drift (Y'_0, N'_0), shaft "
    "turning ahead; per shaft, with its handedness",
    references=("Abkowitz-seed002", "E1"), outputs=OUT_SIDE,
    physics=("propeller_reversing.propeller_side_force_zero_drift",)))
register(Variant(
    "propeller", "none", NONE, (), _pack_none,
    "no propeller: the hull expansion holds the whole surge force (perturbation models such "
    "as the Mariner's)"))


# ---- compiled dispatch (called by engine.rhs) ----------------------------------------
@jit_inline
def propulsion(u: float, v: float, r: float, n: float, U: float, beta: float, rp: float,
                P: np.ndarray, side: float, plain: bool
                ) -> tuple[float, float, float, float, float, float, float]:
    """Propeller of the vessel's characteristic: (T, Q, K_T, J_P, a_P, w_P, t_P). The
    dispatcher of this family: a new propeller variant adds its branch here. ``side``: +1
    the starboard (or single) shaft, -1 the port shaft of twin screws (mirrors an inflow
    model that is not symmetric). ``plain`` (a compile-time constant of the caller,
    engine.rhs.is_plain): the vessel is known to have the MMG K_T(J) propeller with the
    YY15 wake and a constant thrust deduction, and the model-code tests are left out."""
    if not plain and P[Lo.P_PROP_INFLOW] == INFLOW_KOBAYASHI:
        vp = v / U if U > 0.0 else 0.0
        u_P = propeller_inflow_eq21(u, side * vp, side * rp, P[Lo.P_WP0], P[Lo.P_XP],
                                    P[Lo.P_KOB:Lo.P_KOB + 6])
        w_P = 1.0 - u_P / u if u > 0.0 else 0.0
    elif not plain and P[Lo.P_WAKE_MODE] == Lo.WAKE_TABLE:
        w_P = table_eval(P[Lo.P_TAB_WAKE:Lo.P_TAB_WAKE + Lo.TAB_SIZE], Lo.N_TAB, abs(u))
    elif not plain and P[Lo.P_WAKE_MODE] == Lo.WAKE_SN82:
        vp = v / U if U > 0.0 else 0.0
        w_P = wake_fraction_sn82(vp, rp, P[Lo.P_WP0], P[Lo.P_XP], P[Lo.P_SNW],
                                 P[Lo.P_SNW + 1], P[Lo.P_SNW + 2])
    else:
        w_P = wake_fraction_yy15(beta - P[Lo.P_XP] * rp, P[Lo.P_WP0], P[Lo.P_C1],
                                 P[Lo.P_C2P], P[Lo.P_C2N])
    if not plain and P[Lo.P_TDED_MODE] == Lo.TDED_TABLE:
        t_P = table_eval(P[Lo.P_TAB_TDED:Lo.P_TAB_TDED + Lo.TAB_SIZE], Lo.N_TAB, abs(u))
    else:
        t_P = P[Lo.P_TP]
    model = P[Lo.P_PROP_MODEL]
    D = P[Lo.P_DP]
    rho = P[Lo.P_RHO]
    if plain or model == MMG:
        T, K_T, J = propeller_thrust_mmg(u, n, w_P, rho, D, P[Lo.P_K0], P[Lo.P_K1],
                                         P[Lo.P_K2])
        return T, 0.0, K_T, J, 0.0, w_P, t_P
    if model == QUADRATIC:
        if u < 0.0:
            w_P = P[Lo.P_WP_AST]
        Tt = thrust_quadratic(u, n, P[Lo.P_ETA:Lo.P_ETA + 12].reshape((4, 3)))
        T = Tt / (1.0 - t_P)
        K_T = T / (rho * n * n * D ** 4) if n != 0.0 else 0.0
        J = (1.0 - w_P) * u / (n * D) if n != 0.0 else 0.0
        return T, 0.0, K_T, J, 0.0, w_P, t_P
    if model == FOUR_QUADRANT:
        u_P = (1.0 - w_P) * u
        K = int(P[Lo.P_PROP_4Q_N])
        T, Q, a = propeller_4quadrant(u_P, n, rho, D, P[Lo.P_AT:Lo.P_AT + Lo.N_HARM],
                                      P[Lo.P_BT:Lo.P_BT + Lo.N_HARM],
                                      P[Lo.P_AQ:Lo.P_AQ + Lo.N_HARM],
                                      P[Lo.P_BQ:Lo.P_BQ + Lo.N_HARM], K)
        K_T = T / (rho * n * n * D ** 4) if n != 0.0 else 0.0
        J = u_P / (n * D) if n != 0.0 else 0.0
        return T, Q, K_T, J, a, w_P, t_P
    return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0


@jit
def reversing(u: float, n: float, hand: float, P: np.ndarray) -> tuple[float, float]:
    """Side force and moment of one propeller run against the ship's motion."""
    return reversing_side_force(u, n, P[Lo.P_DP], P[Lo.P_PITCH], P[Lo.P_L], P[Lo.P_D],
                                P[Lo.P_RHO], P[Lo.P_REV:Lo.P_REV + Lo.N_REV], hand)


@jit
def side_force(u_P: float, n: float, T: float, hand: float, P: np.ndarray
               ) -> tuple[float, float]:
    """Zero-drift side force and moment of one shaft turning ahead (family propeller_side;
    zero unless its variant is 'abkowitz')."""
    if P[Lo.P_PROP_SIDE] != SIDE_ABKOWITZ:
        return 0.0, 0.0
    return propeller_side_force_zero_drift(u_P, n, T, P[Lo.P_RHO], P[Lo.P_DP], P[Lo.P_L],
                                           P[Lo.P_SIDE0], P[Lo.P_SIDE0 + 1], hand)
