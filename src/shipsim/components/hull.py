"""Hull family: the force models of the bare hull (MMG polynomials, Taylor expansion,
the seed 001 harbour blend, the seed 002 large-angle model) and the equations of motion
each implies (the inertia coefficients of :mod:`shipsim.engine.layout`).

Nondimensional MMG quantities are made nondimensional as in Yasukawa & Yoshimura (2015)
[YY15]: forces by 0.5 rho L_pp d U^2, moments by 0.5 rho L_pp^2 d U^2, added masses by
0.5 rho L_pp^2 d, added yaw inertia by 0.5 rho L_pp^4 d, r' = r L_pp / U, v' = v_m / U.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Final

import numpy as np

from shipsim.components import shallow_table
from shipsim.components.common import pack_table
from shipsim.components.registry import (
    Family,
    Field,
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
from shipsim.models.hull_lowspeed import (
    hull_forces_harbour,
    hull_forces_harbour_tabulated,
    model_one_weight,
)
from shipsim.models.hull_mmg import hull_forces_mmg, hull_forces_mmg_design
from shipsim.models.hull_taylor import hull_forces_taylor
from shipsim.models.race import hull_large_angle
from shipsim.models.tables import table_eval

if TYPE_CHECKING:
    from shipsim.vessel.loader import Vessel

#: Standard gravity [m/s^2] for the Froude number of the harbour hull's blend (CGPM 1901;
#: the same value as units.G).
G: Final = 9.80665

#: Codes of the hull family (P[P_HULL_MODEL]).
MMG: Final = 1
TAYLOR: Final = 2
HARBOUR: Final = 3
LARGE_ANGLE: Final = 4
HARBOUR_CURRENT_FORM: Final = 5

#: Longest Taylor term table (the packed block of layout.N_TERMS) and the bound on any term
#: coefficient (nondimensional; the largest published values are of order 0.2, e.g. the
#: Mariner's Y'_vvr = 0.154 [CST65]).
MAX_TERMS: Final = Lo.N_TERMS
MAX_TABLE: Final = Lo.N_TAB
TERM_BOUND: Final = 2.0

add_family(Family(
    "hull", "hull", "model", Lo.P_HULL_MODEL,
    "bare-hull forces and the form of the equations of motion"))

OUT_HULL: Final = (Output("X_H", "N", "hull surge force"),
                   Output("Y_H", "N", "hull sway force"),
                   Output("N_H", "N m", "hull yaw moment about midship"))
#: Rudder forces; the Taylor hull writes them from its delta terms (rudder 'in-hull').
OUT_RUDDER: Final = (
    Output("X_R", "N", "rudder surge force -(1 - t_R) F_N sin(delta)"),
    Output("Y_R", "N", "rudder sway force -(1 + a_H) F_N cos(delta)"),
    Output("N_R", "N m", "rudder yaw moment -(x_R + a_H x_H) F_N cos(delta)"))
OUT_RESISTANCE: Final = (
    Output("R_T", "N", "calm-water resistance R(u) (hull models with a resistance curve)"),)

MMG_HULL_TERMS: Final = (
    ("R_0", 0.0, 0.2, "resistance coefficient in straight motion, X'_H = -R'_0 + ..."),
    ("X_vv", -1.0, 1.0, "X'_vv"), ("X_vr", -2.0, 2.0, "X'_vr"), ("X_rr", -1.0, 1.0, "X'_rr"),
    ("X_vvvv", -5.0, 5.0, "X'_vvvv"),
    ("Y_v", -2.0, 0.0, "Y'_v"), ("Y_r", -1.0, 1.0, "Y'_r"), ("Y_vvv", -10.0, 10.0, "Y'_vvv"),
    ("Y_vvr", -5.0, 5.0, "Y'_vvr"), ("Y_vrr", -5.0, 5.0, "Y'_vrr"), ("Y_rrr", -2.0, 2.0, "Y'_rrr"),
    ("N_v", -1.0, 0.5, "N'_v"), ("N_r", -0.5, 0.0, "N'_r"), ("N_vvv", -5.0, 5.0, "N'_vvv"),
    ("N_vvr", -5.0, 5.0, "N'_vvr"), ("N_vrr", -5.0, 5.0, "N'_vrr"), ("N_rrr", -2.0, 2.0, "N'_rrr"),
)

#: Order of the MMG hull derivatives in the packed coefficient array.
MMG_HULL_NAMES: Final = tuple(t[0] for t in MMG_HULL_TERMS)
#: Yoshimura's unified low-speed model (Esso Osaka set; models/hull_lowspeed.py), prefixed ls_.
LOW_SPEED_NAMES: Final = ("ls_X_0F", "ls_X_0A", "ls_X_vr", "ls_Y_v", "ls_Y_r", "ls_N_v",
                          "ls_N_r", "ls_C_D", "ls_C_rY", "ls_C_rN")

#: How the set was made nondimensional (docs/validation.md, "K1 normalisation").
_SPEED_REFERENCE: Final = text(
    "speed_reference", "'instantaneous' (absent: the MMG standard, [YY15] eqs. 4 and 8: forces "
    "by 0.5 rho L d U^2 and r' = r L/U with U the ship's speed at that instant) or 'design': "
    "the polynomial in the drift angle beta = atan2(-v, u) and r' = r L/U_0, forces by 0.5 rho "
    "L d U_0^2 and the resistance -R'_0 (u/U_0)^2, with U_0 the [operating] approach speed, as "
    "the K1 code writes its KCS set (models/hull_mmg.hull_forces_mmg_design)",
    ("instantaneous", "design"), required=False)
#: Measured shallow-water coefficient sets at given h/d ([hull.shallow_water];
#: components.shallow_table), interpolated by components.depth; absent = formulas only.
SHALLOW_WATER_FIELD: Final = Field(
    "shallow_water", dict, "1", "measured shallow-water coefficient sets: source (reference "
    "keys), values ('ratio' to deep water or 'absolute'), h_over_d (list, deepest first, each "
    "> 1; inf = the tests' own deep water) and, per coefficient (MMG hull names, m_x_prime, "
    "m_y_prime, J_z_prime, w_P0, t_P, gamma_R), one value per h_over_d; interpolated in "
    "(d/h)^2 at a run's depth, the shallow-water formulas for the rest; absent = formulas only",
    required=False, check=shallow_table.check)

_MMG_FIELDS: Final = (
        text("variables", "'v' if the derivatives are in v' (MMG standard); 'beta' if the source "
           "writes them in the drift angle beta = -v' (first order): the loader converts, "
           "flipping the sign of every term odd in v", ("v", "beta")),
        *(num(n, "1", lo, hi, d) for n, lo, hi, d in MMG_HULL_TERMS),
        _SPEED_REFERENCE,
        SHALLOW_WATER_FIELD,
    )

_TAYLOR_HULL: Final = (
    text("convention", "'term': each coefficient multiplies its term as written (the 1/2 and "
       "1/6 of the Taylor series inside, as Brown & Alvestad 1974 and MSS tabulate them); "
       "'derivative': pure derivatives, the loader divides by a! b! c! d!", ("term", "derivative")),
    text("positive_rudder", "which way a positive rudder angle of the SOURCE turns the ship: "
       "'port' makes the loader flip the sign of every term odd in delta (shipsim: positive "
       "to starboard)", ("starboard", "port")),
    num("u_ref", "m/s", 0.0, 30.0, "reference surge speed of the expansion: u' = (u - u_ref)/U; "
       "0 for an expansion in u/U, the nominal speed for a perturbation model"),
    num("m_minus_X_udot", "1", 1e-5, 1.0, "m' - X'_udot (by 0.5 rho L_pp^3)"),
    num("m_minus_Y_vdot", "1", 1e-5, 1.0, "m' - Y'_vdot (by 0.5 rho L_pp^3)"),
    num("mxG_minus_Y_rdot", "1", -0.1, 0.1, "m' x'_G - Y'_rdot (by 0.5 rho L_pp^4)"),
    num("mxG_minus_N_vdot", "1", -0.1, 0.1, "m' x'_G - N'_vdot (by 0.5 rho L_pp^4)"),
    num("Iz_minus_N_rdot", "1", 1e-6, 0.1, "I'_z - N'_rdot (by 0.5 rho L_pp^5)"),
    num("centripetal_mass_prime", "1", 0.0, 1.0, "mass m' (by 0.5 rho L_pp^3) of an explicit "
       "-m u r term in the sway equation, for sources whose Y_ur excludes it (Brown & Alvestad "
       "1974 program: MAS); absent = the rigid-body terms are lumped into the coefficients",
       required=False),
    num("surge_cross_divisor_prime", "1", 1e-5, 1.0, "divisor (by 0.5 rho L_pp^3) the source "
       "applies to the X terms of the expansion instead of m' - X'_udot; the loader scales "
       "those terms by (m' - X'_udot)/divisor (Brown & Alvestad's program: D1 = 1.08 MAS); "
       "absent = no scaling", required=False),
    text("resistance", "'table': the surge polynomial in u is replaced by -R(u) from "
       "resistance_speed/resistance_force (and the propeller's thrust); 'none': the X terms "
       "of the expansion are the whole surge force", ("table", "none")),
    numlist("resistance_speed", "m/s", 0.0, 40.0, "speeds of the resistance table (increasing, "
       "from 0)", MAX_TABLE),
    numlist("resistance_force", "N", 0.0, 1e9, "calm-water resistance at resistance_speed; "
       "R(-u) = -R(u)", MAX_TABLE),
    Field("terms", dict, "1", "table of term coefficients named X_/Y_/N_ + the letters of "
          "their variables (u, v, r, d for delta; '0' for a constant), e.g. Y_vrr, N_ur, "
          "X_uudd, Y_0u; nondimensional as in the module docstring of "
          "shipsim.models.hull_taylor", -TERM_BOUND, TERM_BOUND),
)
_HARBOUR_HULL: Final = (
    text("variables", "as for the MMG hull: 'v' or 'beta' (converted on loading)", ("v", "beta")),
    *(num(n, "1", lo, hi, d) for n, lo, hi, d in MMG_HULL_TERMS),
    _SPEED_REFERENCE,
    text("low_speed", "low-speed model (seed 001 models III/IV): 'yoshimura' with the ls_ "
       "coefficients (Yoshimura's unified model), or 'crossflow-estimate': the loader derives "
       "them (linear terms from the MMG set, C_D, C_rY, C_rN from Yoshimura's regressions in "
       "L, B, d, X_0F = X_0A = -R_0) - an ESTIMATE", ("yoshimura", "crossflow-estimate")),
    num("ls_X_0F", "1", -0.2, 0.0, "low-speed surge resistance coefficient ahead", required=False),
    num("ls_X_0A", "1", -0.2, 0.0, "low-speed surge resistance coefficient astern",
       required=False),
    num("ls_X_vr", "1", -2.0, 2.0, "low-speed X'_vr", required=False),
    num("ls_Y_v", "1", -2.0, 0.0, "low-speed Y'_v", required=False),
    num("ls_Y_r", "1", -1.0, 1.0, "low-speed Y'_r", required=False),
    num("ls_N_v", "1", -1.0, 0.5, "low-speed N'_v", required=False),
    num("ls_N_r", "1", -0.5, 0.0, "low-speed N'_r", required=False),
    num("ls_C_D", "1", 0.1, 3.0, "cross-flow drag coefficient", required=False),
    num("ls_C_rY", "1", 0.0, 5.0, "cross-flow yaw-rate factor in Y", required=False),
    num("ls_C_rN", "1", 0.0, 5.0, "cross-flow yaw-rate factor in N", required=False),
    num("Fn_min1", "1", 0.0, 0.1, "Froude number above which model I (MMG) acts alone"),
    num("Fn_min2", "1", 0.0, 0.1, "Froude number below which the low-speed model acts alone "
       "(linear blend between, seed 001 model II)"),
    num("beta_a", "rad", 0.0, 3.2, "drift angle where model I starts to fade out"),
    num("beta_b", "rad", 0.0, 3.2, "drift angle where model I is gone (both pi: no fade)"),
    SHALLOW_WATER_FIELD,
)
_BLEND_FIELDS: Final = tuple(f for f in _HARBOUR_HULL if f.name in (
    "Fn_min1", "Fn_min2", "beta_a", "beta_b"))
#: Seed 001 Models III/IV in the seed's own form (models/hull_lowspeed.hull_forces_current_form).
_CURRENT_FORM_HULL: Final = (
    *(num(n, "1", lo, hi, d) for n, lo, hi, d in MMG_HULL_TERMS),
    numlist("cf_beta", "rad", 0.0, 3.1416, "drift angles of the drift-angle functions, "
            "increasing from 0 to pi (f is even (X) or odd (Y, N) in beta)", Lo.N_CF, True),
    numlist("cf_f_X", "1", -1.0, 1.0, "f_XH(beta) on 0.5 rho L d U^2, the straight-course "
            "resistance excluded (seed 001 eq. 9)", Lo.N_CF, True),
    numlist("cf_f_Y", "1", -3.0, 3.0, "f_YH(beta) on 0.5 rho L d U^2", Lo.N_CF, True),
    numlist("cf_f_N", "1", -1.0, 1.0, "f_NH(beta) on 0.5 rho L^2 d U^2", Lo.N_CF, True),
    numlist("cf_ahead", "1", -2.0, 2.0, "ahead derivatives (seed 001 eqs. 6-11, single primes) "
            "R_0, X_rr, X_vr, Y_r, Y_rr, Y_vr, N_r, N_rr, N_vr (hull_lowspeed."
            "CURRENT_FORM_NAMES)", 9, True),
    numlist("cf_astern", "1", -2.0, 2.0, "astern derivatives (eqs. 13-18, double primes), "
            "same order as cf_ahead", 9, True),
    num("cf_u_b", "m/s", 0.0, 10.0, "half-width of the linear blend of the ahead and astern "
        "sets about u = 0 (0: the seed's switch at u = 0)"),
    *_BLEND_FIELDS,
)
_LARGE_ANGLE_HULL: Final = (
    numlist("c_poly", "1", -2.0, 2.0, "circulation (Taylor) terms of seed 002, hydrodynamic only "
       "(models/race.LARGE_ANGLE_NAMES order), an ahead row then an astern row (20 values)",
       20, True),
    num("C_D", "1", 0.1, 3.0, "sectional cross-flow drag coefficient"),
    num("beta_1", "rad", 0.0, 1.6, "drift angle up to which the circulation terms act alone"),
    num("beta_2", "rad", 0.0, 1.6, "drift angle from which cross-flow drag acts alone"),
    text("astern_circulation", "'yes': the astern row acts going astern; 'no': pure cross-flow "
       "astern (seed 002 rule)", ("yes", "no")),
    num("C_R", "1", 0.0, 0.1, "resistance coefficient: R = C_R 0.5 rho S u|u|"),
    num("S", "m^2", 0.01, 1e6, "wetted surface"),
)



def _pack_inertia(vessel: Vessel, P: np.ndarray, *, munk: bool) -> None:
    """Rigid-body and added masses of [mass] into the equations of motion about midship.
    ``munk``: the added-mass coupling terms (m_y v r in surge, m_x u r in sway) are explicit,
    as in MMG ([YY15] eq. 4); otherwise only the rigid-body coupling (the hydrodynamic part
    is inside the hull coefficients, as in Abkowitz's form)."""
    L, d, rho = vessel.L_pp, vessel.particulars["d"], vessel.particulars["rho"]
    mass = vessel.mass
    m, xG = P[Lo.P_M], P[Lo.P_XG]
    P[Lo.P_IZG] = m * mass["k_zz"] ** 2
    mx = P[Lo.P_MX] = mass["m_x_prime"] * 0.5 * rho * L**2 * d
    my = P[Lo.P_MY] = mass["m_y_prime"] * 0.5 * rho * L**2 * d
    P[Lo.P_JZ] = mass["J_z_prime"] * 0.5 * rho * L**4 * d
    P[Lo.P_MU], P[Lo.P_CRR] = m + mx, xG * m
    P[Lo.P_CVR] = m + my if munk else m
    P[Lo.P_A11], P[Lo.P_A12], P[Lo.P_A21] = m + my, xG * m, xG * m
    P[Lo.P_A22] = P[Lo.P_IZG] + xG * xG * m + P[Lo.P_JZ]
    P[Lo.P_CUR], P[Lo.P_CNUR] = (m + mx if munk else m), xG * m


def _pack_mmg(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    """MMG hull polynomials and the MMG equations of motion ([YY15] eq. 4) about midship."""
    _pack_inertia(vessel, P, munk=True)
    P[Lo.P_HULL:Lo.P_HULL + Lo.N_HULL] = [c[k] for k in MMG_HULL_NAMES]
    P[Lo.P_HULL_UREF] = vessel.U_0 if c.get("speed_reference") == "design" else 0.0


def _pack_harbour(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    """The MMG set (model I), Yoshimura's low-speed set and the blend of seed 001."""
    _pack_mmg(vessel, c, P, index)
    P[Lo.P_LS:Lo.P_LS + Lo.N_LS] = [c[k] for k in LOW_SPEED_NAMES]
    P[Lo.P_BLEND:Lo.P_BLEND + 4] = [c[k] for k in ("Fn_min1", "Fn_min2", "beta_a", "beta_b")]


def _pack_current_form(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray,
                       index: int) -> None:
    """The MMG set (model I), the seed's Models III/IV current form and the blend."""
    _pack_mmg(vessel, c, P, index)
    k = len(c["cf_beta"])
    P[Lo.P_CF_N] = k
    for i, key in enumerate(("cf_beta", "cf_f_X", "cf_f_Y", "cf_f_N")):
        P[Lo.P_CF + i * Lo.N_CF:Lo.P_CF + i * Lo.N_CF + k] = c[key]
    P[Lo.P_CF_ROWS:Lo.P_CF_ROWS + 18] = [*c["cf_ahead"], *c["cf_astern"]]
    P[Lo.P_CF_UB] = c["cf_u_b"]
    P[Lo.P_BLEND:Lo.P_BLEND + 4] = [c[k] for k in ("Fn_min1", "Fn_min2", "beta_a", "beta_b")]


def _pack_large_angle(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    """Seed 002 hull: circulation terms, cross-flow, resistance; the equations of motion keep
    the added masses of [mass] on the diagonal and only the rigid-body coupling (m v r, m u r,
    x_G m terms): the hydrodynamic coupling is inside the circulation coefficients."""
    _pack_inertia(vessel, P, munk=False)
    P[Lo.P_CPOLY:Lo.P_CPOLY + 20] = c["c_poly"]
    P[Lo.P_LA:Lo.P_LA + 6] = (c["C_D"], c["beta_1"], c["beta_2"],
                              1.0 if c["astern_circulation"] == "yes" else 0.0,
                              c["C_R"], c["S"])


def _pack_taylor(vessel: Vessel, c: Mapping[str, Any], P: np.ndarray, index: int) -> None:
    """Taylor-expansion terms, resistance table and the lumped equations of motion."""
    from shipsim.vessel.conventions import parse_term

    L, rho = vessel.L_pp, vessel.particulars["rho"]
    q3, q4, q5 = 0.5 * rho * L**3, 0.5 * rho * L**4, 0.5 * rho * L**5
    P[Lo.P_MU] = c["m_minus_X_udot"] * q3
    P[Lo.P_A11] = c["m_minus_Y_vdot"] * q3
    P[Lo.P_A12] = c["mxG_minus_Y_rdot"] * q4
    P[Lo.P_A21] = c["mxG_minus_N_vdot"] * q4
    P[Lo.P_A22] = c["Iz_minus_N_rdot"] * q5
    P[Lo.P_CUR] = (c.get("centripetal_mass_prime") or 0.0) * q3
    P[Lo.P_TAY_UREF] = c["u_ref"]
    terms = c["terms"]
    rows = np.zeros((Lo.N_TERMS, Lo.TERM_SIZE))
    for i, (name, coef) in enumerate(terms.items()):
        eq, a, b, cc, d = parse_term(name)  # type: ignore[misc]
        rows[i] = (eq, a, b, cc, d, coef)
    P[Lo.P_TAY_N] = len(terms)
    P[Lo.P_TAY:Lo.P_TAY + Lo.N_TERMS * Lo.TERM_SIZE] = rows.ravel()
    if c["resistance"] == "table":
        P[Lo.P_RES_MODE] = Lo.RES_TABLE
        pack_table(P, Lo.P_TAB_RES, c["resistance_speed"], c["resistance_force"])


def _low_speed(vessel: Vessel, c: Mapping[str, Any]) -> tuple[str, ...]:
    return ("low_speed",)


def _taylor_active(vessel: Vessel, c: Mapping[str, Any]) -> tuple[str, ...]:
    """The resistance output only with a resistance table."""
    out = OUT_HULL + OUT_RUDDER + (OUT_RESISTANCE if c["resistance"] == "table" else ())
    return tuple(o.name for o in out)


register(Variant(
    "hull", "mmg", MMG, _MMG_FIELDS, _pack_mmg,
    "MMG hull polynomials in v' and r' (the MMG standard method)",
    references=("YY15",), outputs=OUT_HULL,
    physics=("hull_mmg.hull_forces_mmg", "hull_mmg.hull_forces_mmg_design")))
register(Variant(
    "hull", "taylor", TAYLOR, _TAYLOR_HULL, _pack_taylor,
    "Taylor (Abkowitz) expansion of any named terms, rigid-body terms lumped into the "
    "coefficients; its delta terms are the rudder forces (rudder model 'in-hull')",
    references=("BrownAlvestad1974", "A80"), outputs=OUT_HULL + OUT_RUDDER + OUT_RESISTANCE,
    active=_taylor_active, physics=("hull_taylor.hull_forces_taylor",)))
register(Variant(
    "hull", "harbour", HARBOUR, _HARBOUR_HULL, _pack_harbour,
    "seed 001 models I-IV: the MMG set blended with Yoshimura's unified low-speed model by "
    "Froude number and drift angle, valid through zero speed and astern",
    references=("Kobayashi-seed001", "Y08", "YY15"), outputs=OUT_HULL, capabilities=_low_speed,
    physics=("hull_lowspeed.hull_forces_harbour", "hull_mmg.hull_forces_mmg_design")))
register(Variant(
    "hull", "harbour-current-form", HARBOUR_CURRENT_FORM, _CURRENT_FORM_HULL, _pack_current_form,
    "seed 001 models I-IV with the seed's own low-speed form (models III/IV): drift-angle "
    "functions f(beta) plus the r and v-r terms of eqs. 10-11, ahead and astern sets; the "
    "alternative to Yoshimura's unified model of 'harbour'",
    references=("Kobayashi-seed001", "YY15"), outputs=OUT_HULL, capabilities=_low_speed,
    physics=("hull_lowspeed.hull_forces_harbour_tabulated",)))
register(Variant(
    "hull", "large-angle", LARGE_ANGLE, _LARGE_ANGLE_HULL, _pack_large_angle,
    "seed 002: circulation (Taylor) terms blended into strip cross-flow drag at large drift "
    "angles, valid astern",
    references=("Abkowitz-seed002",), outputs=OUT_HULL, capabilities=_low_speed,
    physics=("race.hull_large_angle",)))


# ---- compiled dispatch (called by engine.rhs) ----------------------------------------
@jit_inline
def hull_forces(u: float, v: float, r: float, delta: float, P: np.ndarray, plain: bool
                ) -> tuple[float, float, float, float, float, float, float]:
    """Hull forces (X_H, Y_H, N_H) of the vessel's hull model, the rudder terms of a Taylor
    expansion (X_R, Y_R, N_R; zero for the other models) and the resistance R_T of a
    resistance table (inside X_H; zero without one). The dispatcher of this family: a new
    hull variant adds its branch here. ``plain`` (a compile-time constant of the caller,
    engine.rhs.is_plain): the vessel is known to have the MMG hull without a design-speed
    reading, and the model-code tests are left out."""
    L = P[Lo.P_L]
    rho = P[Lo.P_RHO]
    if not plain and P[Lo.P_HULL_MODEL] == TAYLOR:
        X, Y, N, X_R, Y_R, N_R = hull_forces_taylor(
            u, v, r, delta, L, rho, P[Lo.P_TAY_UREF],
            P[Lo.P_TAY:Lo.P_TAY + Lo.N_TERMS * Lo.TERM_SIZE].reshape((Lo.N_TERMS, Lo.TERM_SIZE)),
            int(P[Lo.P_TAY_N]))
        R_T = 0.0
        if P[Lo.P_RES_MODE] == Lo.RES_TABLE:
            R_T = table_eval(P[Lo.P_TAB_RES:Lo.P_TAB_RES + Lo.TAB_SIZE], Lo.N_TAB, abs(u))
            if u < 0.0:
                R_T = -R_T
        return X - R_T, Y, N, X_R, Y_R, N_R, R_T
    if not plain and P[Lo.P_HULL_MODEL] == LARGE_ANGLE:
        b = Lo.P_LA
        X, Y, N = hull_large_angle(u, v, r, L, P[Lo.P_D], rho,
                                   P[Lo.P_CPOLY:Lo.P_CPOLY + 20].reshape((2, 10)), P[b],
                                   P[b + 1], P[b + 2], P[b + 3] != 0.0)
        X -= P[b + 4] * 0.5 * rho * P[b + 5] * u * abs(u)  # resistance, not blended
        return X, Y, N, 0.0, 0.0, 0.0, 0.0
    if not plain and P[Lo.P_HULL_MODEL] == HARBOUR:
        X, Y, N = hull_forces_harbour(u, v, r, L, P[Lo.P_D], rho, G,
                                      P[Lo.P_HULL:Lo.P_HULL + Lo.N_HULL],
                                      P[Lo.P_LS:Lo.P_LS + Lo.N_LS], P[Lo.P_BLEND:Lo.P_BLEND + 4])
        if P[Lo.P_HULL_UREF] > 0.0:
            b = Lo.P_BLEND
            g1 = model_one_weight(u, v, L, G, P[b], P[b + 1], P[b + 2], P[b + 3])
            X, Y, N = _design_reading(u, v, r, P, g1, X, Y, N)
        return X, Y, N, 0.0, 0.0, 0.0, 0.0
    if not plain and P[Lo.P_HULL_MODEL] == HARBOUR_CURRENT_FORM:
        k = int(P[Lo.P_CF_N])
        b = Lo.P_CF
        X, Y, N = hull_forces_harbour_tabulated(
            u, v, r, L, P[Lo.P_D], rho, G, P[Lo.P_HULL:Lo.P_HULL + Lo.N_HULL], P[b:b + k],
            P[b + Lo.N_CF:b + Lo.N_CF + k], P[b + 2 * Lo.N_CF:b + 2 * Lo.N_CF + k],
            P[b + 3 * Lo.N_CF:b + 3 * Lo.N_CF + k], P[Lo.P_CF_ROWS:Lo.P_CF_ROWS + 18],
            P[Lo.P_CF_UB], P[Lo.P_BLEND:Lo.P_BLEND + 4])
        return X, Y, N, 0.0, 0.0, 0.0, 0.0
    X, Y, N = hull_forces_mmg(u, v, r, L, P[Lo.P_D], rho, P[Lo.P_HULL:Lo.P_HULL + Lo.N_HULL])
    if not plain and P[Lo.P_HULL_UREF] > 0.0:
        X, Y, N = _design_reading(u, v, r, P, 1.0, X, Y, N)
    return X, Y, N, 0.0, 0.0, 0.0, 0.0


@jit
def _design_reading(u: float, v: float, r: float, P: np.ndarray, g1: float, X: float,
                    Y: float, N: float) -> tuple[float, float, float]:
    """Forces with the MMG part (weight g1, 1 outside the harbour blend) replaced by the
    design-speed reading of the same set (models/hull_mmg.hull_forces_mmg_design)."""
    if g1 <= 0.0:
        return X, Y, N
    c = P[Lo.P_HULL:Lo.P_HULL + Lo.N_HULL]
    L, d, rho = P[Lo.P_L], P[Lo.P_D], P[Lo.P_RHO]
    Xi, Yi, Ni = hull_forces_mmg(u, v, r, L, d, rho, c)
    Xd, Yd, Nd = hull_forces_mmg_design(u, v, r, L, d, rho, P[Lo.P_HULL_UREF], P[Lo.P_MX],
                                        P[Lo.P_MY], c)
    return X + g1 * (Xd - Xi), Y + g1 * (Yd - Yi), N + g1 * (Nd - Ni)
