"""Assembles the estimated vessel file (TOML text, every estimated value with its comment)."""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from shipsim.estimate import hull as H
from shipsim.estimate import propeller as P
from shipsim.estimate import resistance as R
from shipsim.estimate import rudder as RD
from shipsim.estimate.common import Est, Particulars

# Reversing side force: no estimate exists; as kvlcc2.toml, the Esso Osaka set is transferred.
EO_REVERSING = [-7.9e-5, 7.99e-3, -4.93e-3, -5.87e-3, -5.58e-4, 3.5e-5, -3.17e-3, 1.96e-3,
                2.33e-3, 2.25e-4, -0.35, -0.06, 5.08e-3, 1.70e-3, 9.16e-4, -2.16e-3, 6.27e-5,
                6.25e-5, 0.05]


def _fmt(v: float) -> str:
    return f"{v:.6g}" if abs(v) >= 1e-3 or v == 0 else f"{v:.4e}"


def _line(key: str, v: Est | float | str, comment: str = "") -> str:
    if isinstance(v, Est):
        text, comment = _fmt(v.value), v.comment() if not v.note == "given" else f"{v.unit}, given"
    elif isinstance(v, str):
        text = f'"{v}"'
    else:
        text = _fmt(v)
    left = f"{key} = {text}"
    return f"{left:<28} # {comment}" if comment else left


def _list(key: str, xs: Iterable[float]) -> str:
    return f"{key} = [" + ", ".join(f"{x:.8e}" for x in xs) + "]"


@dataclass(frozen=True)
class _Estimate:
    """Every estimated quantity of one vessel file (``build`` writes them, section by
    section): ``p`` the particulars given, ``kn`` the speed U [kn], ``x_G`` [m], the
    dictionaries of :mod:`shipsim.estimate` (mass, hull derivatives, resistance with the
    final propeller's wake and thrust deduction, interaction, rudder, windage), the
    propeller fit and the rates n_P, n_max [1/s]."""

    p: Particulars
    method: str
    name: str
    kn: float
    x_G: Est
    mass: dict[str, Est]
    der: dict[str, Est]
    res: dict[str, Est]
    prop: P.PropellerEstimate
    inter: dict[str, Est]
    rud: dict[str, Est]
    wind: dict[str, Est | str]
    n_P: float
    n_max: float


def build(p: Particulars, method: str = H.DEFAULT_METHOD, name: str = "estimated") -> str:
    """The vessel file for particulars ``p`` (warnings for inputs outside fitting ranges)."""
    e = _estimate(p, method, name)
    Lines = [*_vessel_lines(e), *_particulars_lines(e), *_hull_lines(e), *_propeller_lines(e),
             *_rudder_windage_lines(e), *_operating_lines(e)]
    AT, BT, AQ, BQ = e.prop.coef
    if not np.all(np.isfinite(np.concatenate([AT, BT, AQ, BQ]))) or not math.isfinite(e.n_P):
        raise ValueError("estimate failed: non-finite propeller fit")
    return "\n".join(Lines)


def _estimate(p: Particulars, method: str, name: str) -> _Estimate:
    """Check the inputs (unknown method or ship type: ValueError; outside the fitting ranges:
    warnings) and estimate every quantity: x_G from the lcb where not given, mass and
    derivatives, resistance, the propeller (its diameter sets t_P), interaction, rudder,
    windage, the self-propulsion rate n_P and n_max = 1.2 n_P."""
    if method not in H.METHODS:
        raise ValueError(f"unknown hull-derivative method {method!r}; known: "
                         f"{', '.join(H.METHODS)} (default {H.DEFAULT_METHOD})")
    if p.ship_type not in RD.TYPES:
        raise ValueError(f"unknown ship type {p.ship_type!r}; known: {', '.join(RD.TYPES)}")
    H.check_hull_range(p, method)
    R.check_resistance_range(p)
    form = R.hull_form(p)
    x_G = Est(p.x_G, "m", "given") if p.x_G is not None else Est(
        form["lcb"] * p.L / 100, "m", f"= lcb {form['lcb']:.2f} % L, 8.80 - 38.9 Fn "
                                      "[Schneekluth1998] (even keel)")
    p2 = Particulars(**{**p.__dict__, "x_G": x_G.value})
    mass = H.mass(p2)
    m_x, m_y = mass["m_x_prime"].value, mass["m_y_prime"].value
    der = H.derivatives(p2, method, m_x, m_y)
    R_U0 = R.holtrop_mennen(p2, p2.U)
    D_guess = p2.D_P if p2.D_P is not None else P.default_diameter(p2)[0]
    res = R.resistance(p2, D_guess)
    w = res["w_P0"].value

    def t_of_D(D: float) -> float:
        return R.resistance(p2, D)["t_P"].value

    prop = P.propeller(p2, R_U0, w, t_of_D)
    res = R.resistance(p2, float(prop.D_P))
    inter = H.interaction(p2, method, w)
    rud = RD.rudder(p2)
    wind = RD.windage(p2)
    n_P = float(prop.n_P)
    n_max = 1.2 * n_P
    kn = p.U * 3600 / 1852
    return _Estimate(p=p, method=method, name=name, kn=kn, x_G=x_G, mass=mass, der=der,
                     res=res, prop=prop, inter=inter, rud=rud, wind=wind, n_P=n_P, n_max=n_max)


def _vessel_lines(e: _Estimate) -> list[str]:
    """The file's header comment and its ``[vessel]`` section."""
    p, name, method, kn = e.p, e.name, e.method, e.kn
    return [
    f"# {name}: a vessel ESTIMATED from main particulars by `shipsim vessel estimate`",
    f"# (L_pp {p.L:g} m, B {p.B:g} m, d {p.d:g} m, C_b {p.C_b:g}, {kn:.2f} kn, type "
    f"{p.ship_type}; hull derivatives: {method}).",
    "# Every value tagged ESTIMATE comes from the formula and reference (docs/references.md",
    "# keys) in its comment; see docs/estimation.md for the measured quality of the estimate.",
    "",
    "[vessel]",
    _line("name", name, "identifier"),
    _line("title", f"estimated {p.ship_type}, L_pp {p.L:g} m (hull method {method})",
          "text"),
    _line("sources", "ESTIMATE from main particulars: YM12, Kijima1990, Clarke1983, "
                     "Zhou1983, HoltropMennen1982, BS, 4Q, FIT, Keller1966, DNV-Rudder, "
                     "SOLAS-II-1-29, Blendermann1994, WinGD-X72DF, Yoshimura2009", "keys"),
    "self_propelled = true         # single screw",
    _line("formulation", "mmg", "the estimated MMG set, extended to low speed and astern"),
    _line("notes", "Every coefficient is an empirical ESTIMATE from main particulars "
                   "(shipsim vessel estimate); see docs/estimation.md for its errors on "
                   "measured ships.", "text"),
    "",
    ]


def _particulars_lines(e: _Estimate) -> list[str]:
    """``[particulars]`` and ``[mass]``."""
    p, x_G, mass = e.p, e.x_G, e.mass
    return [
    "[particulars]",
    _line("L_pp", p.L, "m, given"),
    _line("B", p.B, "m, given"),
    _line("d", p.d, "m, given"),
    _line("displacement", Est(p.volume, "m^3", "given") if p.displacement is not None else
          Est(p.volume, "m^3", "C_b L_pp B d")),
    _line("C_b", p.C_b, "1, given"),
    _line("x_G", x_G),
    _line("rho", p.rho, "kg/m^3, sea water"),
    "",
    "[mass]",
    *(_line(k, v) for k, v in mass.items()),
    "",
    ]


def _hull_lines(e: _Estimate) -> list[str]:
    """``[hull]``: the MMG set with the low-speed model derived on loading."""
    res, der = e.res, e.der
    return [
    "[hull]",
    _line("model", "harbour", "seed 001 Models I-IV [Kobayashi-seed001]: Model I is the "
                              "estimated MMG set"),
    _line("variables", "v", "v'-form ([YY15])"),
    _line("R_0", res["R_0"]),
    *(_line(k, v) for k, v in der.items()),
    _line("low_speed", "crossflow-estimate", "ESTIMATE, loader derives the low-speed model "
                                             "([Yoshimura2009] regressions)"),
    _line("Fn_min1", 0.01, "1, [Kobayashi-seed001] s.2.2.3"),
    _line("Fn_min2", 0.005, "1, [Kobayashi-seed001] s.2.2.3"),
    _line("beta_a", 0.5236, "rad, 30 deg drift guard start (as the built-in vessels)"),
    _line("beta_b", 0.6981, "rad, 40 deg drift guard end"),
    "",
    ]


def _propeller_lines(e: _Estimate) -> list[str]:
    """``[propeller]``: the four-quadrant B-series fit, wake, thrust deduction,
    rates and the transferred reversing set."""
    prop, res, n_max, n_P = e.prop, e.res, e.n_max, e.n_P
    AT, BT, AQ, BQ = prop.coef
    return [
    "[propeller]",
    _line("model", "four-quadrant", "Wageningen B-series, [4Q] form ([FIT])"),
    _line("D_P", Est(prop.D_P, "m", prop.D_note.removeprefix("ESTIMATE "))),
    f"# FIT: B{prop.Z:.0f}-{100 * float(prop.EAR):.0f} P/D {float(prop.PD):.3f}"
    f" ([BS]); Z {prop.Z_note}; A_E/A_0 {float(prop.EAR):.3f} {prop.EAR_note};"
    f" P/D {prop.PD_note}. First quadrant = [BS] K_T, K_Q; other quadrants = B4-70 "
    f"shape ([4Q], k 0-4) x bollard ratios; ridge {float(prop.lam):g}. Self-propulsion "
    f"J {float(prop.J):.3f}, eta0 {float(prop.eta0):.3f}, K_T0 "
    f"{float(prop.K_T0):.4f}. ESTIMATE.",
    _list("A_T", AT), _list("B_T", BT), _list("A_Q", AQ), _list("B_Q", BQ),
    _line("wake_model", "constant", "no wake-change coefficients are estimated"),
    _line("w_P0", res["w_P0"]),
    _line("thrust_deduction_model", "constant"),
    _line("t_P", res["t_P"]),
    _line("x_P_prime", Est(-0.48, "1", "usual single-screw position")),
    _line("n_max", Est(n_max, "1/s", f"1.2 n_P, n_P = {n_P:.4f} 1/s the self-propulsion "
                                     "rate at U_0 from R_T/(1 - t_P) and the B-series K_T")),
    _line("n_astern", Est(0.75 * n_max, "1/s", "0.75 n_max (slow-speed diesel, as the "
                                               "built-in vessels)")),
    _line("n_rate", Est(0.05, "1/s^2", "as the built-in vessels (reversal in tens of s)")),
    "# reversing: ESTIMATE, no formula exists: the Esso Osaka set [Hachii-EssoOsaka]",
    "# transferred unchanged (as kvlcc2.toml).",
    "reversing = [" + ", ".join(f"{x:g}" for x in EO_REVERSING) + "]",
    _line("pitch", Est(float(prop.PD) * float(prop.D_P), "m",
                       "P/D x D_P of the B-series propeller above")),
    _line("handedness", 1.0, "right-handed (usual)"),
    "",
    ]


def _rudder_windage_lines(e: _Estimate) -> list[str]:
    """``[rudder]`` (with the interaction coefficients) and ``[windage]``."""
    p, rud, inter, wind = e.p, e.rud, e.inter, e.wind
    eps, kap = inter["epsilon"].value, inter["kappa"].value
    return [
    "[rudder]",
    _line("model", "mmg", "[YY15] rudder model"),
    *(_line(k, v) for k, v in rud.items() if k != "f_alpha"),
    *(_line(k, v) for k, v in inter.items() if k not in ("epsilon", "kappa")),
    _line("inflow", "four-quadrant", "[Kitagawa-EssoOsaka] form"),
    _line("epsilon", inter["epsilon"]),
    _line("kappa", inter["kappa"]),
    _line("kappa_rev", Est(0.5 * eps * kap, "1", "Esso Osaka ratio kappa_rev/(epsilon "
                                                 "kappa) = 0.5 [Kitagawa-EssoOsaka]")),
    _line("C_PR", Est(-0.176, "1", "Esso Osaka value transferred [Kitagawa-EssoOsaka]")),
    _line("f_alpha", rud["f_alpha"]),
    "",
    "[windage]",
    _line("model", "blendermann", "[Blendermann1994]"),
    _line("ship_type", str(wind["ship_type"]), f"Blendermann type for {p.ship_type}"),
    *(_line(k, v) for k, v in wind.items() if k != "ship_type"),
    "",
    ]


def _operating_lines(e: _Estimate) -> list[str]:
    """``[operating]`` and ``[telegraph]``; the file ends with an empty line."""
    p, kn, n_P, n_max = e.p, e.kn, e.n_P, e.n_max
    return [
    "[operating]",
    _line("U_0", p.U, f"m/s, given ({kn:.2f} kn)"),
    _line("n_P", Est(n_P, "1/s", "self-propulsion rate (see n_max)")),
    "",
    "[telegraph]",
    *(_line(k, v) for k, v in RD.telegraph(n_max).items()),
    "",
    ]
