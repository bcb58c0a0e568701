"""The destroyer study ship of seed 000 (Brown & Alvestad 1974, NSRDC 27-745) and the Taylor
hull / gas-turbine plant components it brought, plus the Mariner (second Taylor vessel).

Expected values: the report's calibration point (15 kn: 1642 rpm, 12 960 lb-ft, 0.633e5 lb;
docs/derivations/destroyer.md s.2), hand evaluations of the report's equations (B-1..B-9)
and of the four-quadrant propeller form, and the reconstruction's independent model
(docs/derivations/destroyer.md s.2), whose figures are recorded with their source in
src/shipsim/validation/data/destroyer.toml.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import shipsim
from shipsim import cli, units
from shipsim.engine import layout as Lo
from shipsim.manoeuvres.standard import FuelOrder, PropellerOrder, acceleration, turning_circle
from shipsim.models.hull_taylor import hull_forces_taylor
from shipsim.models.machinery import gas_turbine_torque, shaft_acceleration
from shipsim.models.propeller import propeller_4quadrant
from shipsim.validation.destroyer import reproduce

LBFT = units.POUND_FORCE * units.FOOT  # N m per lbf ft


@pytest.fixture(scope="module")
def model() -> shipsim.BoundModel:
    return shipsim.bind(shipsim.load_vessel("destroyer"))


# ---- components against hand evaluation ------------------------------------------------------
def test_gas_turbine_map_by_hand() -> None:
    """(B-1)..(B-3) at 1642 rpm, 2942.5 lb/h: q = A(w) x + QE1(w) with A = -0.0213 - 0.7264 w
    + 0.227 w^2, QE1 = 1.24 w - 0.07 -> 0.18004 -> 12 963 lb-ft (report: 12 960)."""
    x, w = 1642.0 / 3080.0, 0.29425
    q = (-0.0213 - 0.7264 * w + 0.227 * w * w) * x + 1.24 * w - 0.07
    Qn = 72000.0 * LBFT
    Q = gas_turbine_torque(1642.0 / 60.0, w * units.lbh_to_kgs(10000.0), 3080.0 / 60.0,
                           units.lbh_to_kgs(10000.0), Qn, -0.0213, -0.7264, 0.227, -0.07, 1.24,
                           Qn, False, 0.83, 1.59)
    assert Q == pytest.approx(q * Qn, rel=1e-12)
    assert Q / LBFT == pytest.approx(12960.0, rel=5e-4)


def test_gas_turbine_limit_rules() -> None:
    """At rest with full fuel the map gives q = 1.17 > 1: min-rule clips to the 72 000 lb-ft
    limit; with no fuel at n_E <= 0 the map's negative torque is 0 (README 2.4)."""
    args = (3080.0 / 60.0, 1.26, 97618.9, -0.0213, -0.7264, 0.227, -0.07, 1.24, 97618.9)
    assert gas_turbine_torque(0.0, 1.26, *args, False, 0.83, 1.59) == 97618.9
    assert gas_turbine_torque(0.0, 0.0, *args, False, 0.83, 1.59) == 0.0
    # analog rule (B-5): w = 1 > 0.83 and x = 0.2 < 1.59 (1 - 0.83) = 0.27 -> the limit
    assert gas_turbine_torque(0.2 * 3080.0 / 60.0, 1.26, *args, True, 0.83, 1.59) == 97618.9


def test_gas_turbine_drag_fades_to_zero_at_rest() -> None:
    """With no fuel the map's drag q = -0.0213 x - 0.07 (B-1..B-3 at w = 0) fades as s (2 - s),
    s = x / ZERO_SPEED_WIDTH, to zero at rest: continuous at x = 0 and at the width, and the
    map itself beyond (hand values)."""
    from shipsim.models.machinery import ZERO_SPEED_WIDTH as W

    nn, Qn = 3080.0 / 60.0, 97618.9
    args = (nn, 1.26, Qn, -0.0213, -0.7264, 0.227, -0.07, 1.24, Qn, False, 0.83, 1.59)

    def q(x: float) -> float:
        return gas_turbine_torque(x * nn, 0.0, *args) / Qn

    assert q(-0.01) == 0.0 and q(0.0) == 0.0
    assert q(1e-9) == pytest.approx(-0.07 * 2e-9 / W, rel=1e-6)  # slope 2 q(0) / W at rest
    assert q(0.5 * W) == pytest.approx((-0.0213 * 0.5 * W - 0.07) * 0.75, rel=1e-12)
    assert q(W) == pytest.approx(-0.0213 * W - 0.07, rel=1e-12)
    assert q(0.5) == pytest.approx(-0.0213 * 0.5 - 0.07, rel=1e-12)


def test_shaft_equation_by_hand() -> None:
    """2 pi I dn/dt = 0.98 k_g Q_E - Q (eqs. 6, 13): zero at the 15-kn balance Q = 0.98 14 QE."""
    QE = 12963.0 * LBFT
    assert shaft_acceleration(QE, 0.98 * 14.0 * QE, 14.0, 0.98, 132870.0) == pytest.approx(0.0)
    assert shaft_acceleration(QE, 0.0, 14.0, 0.98, 132870.0) == pytest.approx(
        0.98 * 14.0 * QE / (2.0 * math.pi * 132870.0), rel=1e-12)


def test_four_quadrant_bollard_by_hand(model: shipsim.BoundModel) -> None:
    """At u_P = 0, beta* = 0: C_T* = sum A_T, T = C_T* 0.5 rho (0.7 pi n D)^2 (pi/4) D^2; the
    report form gives C_T = C_T* (pi/8)(0.7 pi)^2 = 0.501 (KT0 of the B-series, README 6.1)."""
    p = model.vessel.propeller
    AT, BT, AQ, BQ = (np.array(p.table(k)) for k in ("A_T", "B_T", "A_Q", "B_Q"))
    rho, D, n = model.vessel.particulars["rho"], p["D_P"], 2.0
    T, Q, a = propeller_4quadrant(0.0, n, rho, D, AT, BT, AQ, BQ, len(AT))
    V2 = (0.7 * math.pi * n * D) ** 2
    assert T == pytest.approx(AT.sum() * 0.5 * rho * V2 * math.pi / 4 * D * D, rel=1e-12)
    assert Q == pytest.approx(AQ.sum() * 0.5 * rho * V2 * math.pi / 4 * D ** 3, rel=1e-12)
    assert a == 1.0
    assert AT.sum() * math.pi / 8 * (0.7 * math.pi) ** 2 == pytest.approx(0.501, abs=2e-3)


def test_taylor_sway_force_by_hand(model: shipsim.BoundModel) -> None:
    """Y of (B-8) at u = 25 ft/s, v = -2 ft/s, r = 0.5 deg/s, delta = 10 deg (report sign: the
    loader negated the odd-delta terms, so shipsim's +10 deg is the report's -10 deg)."""
    FT = units.FOOT
    u, v, r, d = 25.0, -2.0, math.radians(0.5), math.radians(10.0)  # ft/s, rad
    U = math.hypot(u, v)
    NF1, NF2, NF3 = 192680.4, 84779376.0, 3.730292544e10
    dr = -d  # the report's rudder angle
    Y_lb = 1e-5 * (NF1 * -1049 * U * v + NF2 * 300 * u * r + NF1 * 209 * U * U * dr
                   + NF2 * 6126 * v * v * r / U + NF3 * -746 * v * r * r / U
                   + NF1 * 6712 * v ** 3 / U + NF1 * -247 * U * U * dr ** 3)
    P = model.P
    terms = P[Lo.P_TAY:Lo.P_TAY + Lo.N_TERMS * Lo.TERM_SIZE].reshape(Lo.N_TERMS, Lo.TERM_SIZE)
    out = hull_forces_taylor(u * FT, v * FT, r, d, P[Lo.P_L], P[Lo.P_RHO], 0.0, terms,
                             int(P[Lo.P_TAY_N]))
    # 1e-5: the vessel file gives rho to 0.01 kg/m^3 (1025.86 for 1.9905 slug/ft^3)
    assert (out[1] + out[4]) / units.POUND_FORCE == pytest.approx(Y_lb, rel=1e-5)


# ---- vessel file: conventions and variants ------------------------------------------------
def test_loader_converts_rudder_sign_and_surge_divisor() -> None:
    v = shipsim.load_vessel("destroyer")
    t = v.hull.terms()
    assert t["Y_d"] == pytest.approx(-209e-5) and t["N_d"] == pytest.approx(89.3e-5)
    assert t["X_uudd"] == pytest.approx(-94.8e-5 / 1.08)  # even in delta: sign kept; / D1 ratio
    assert t["X_vr"] == pytest.approx(550e-5 / 1.08)
    r = shipsim.simulate(v, turning_circle(rudder=math.radians(35)))
    assert r["r"][-1] > 0.0  # positive rudder turns to starboard in shipsim


def test_variants() -> None:
    v = shipsim.load_vessel("destroyer:as_intended")
    assert v.hull.terms()["X_vr"] == pytest.approx(876e-5)  # divisor = MAS: no scaling
    assert v.hull.terms()["N_ur"] == pytest.approx(-240e-5)
    assert "Nr240" in v.variants and v.name == "destroyer:as_intended"
    with pytest.raises(shipsim.VesselFileError, match="defined: as_intended"):
        shipsim.load_vessel("destroyer:as_intend")


def test_engine_orders_must_fit_the_vessel(model: shipsim.BoundModel) -> None:
    with pytest.raises(shipsim.CapabilityError, match="fuel flow, not a shaft rate"):
        shipsim.simulate("destroyer", acceleration(engine=PropellerOrder(rate=2.0)))
    with pytest.raises(shipsim.CapabilityError, match="no propulsion plant"):
        shipsim.simulate("kvlcc2", acceleration(engine=FuelOrder(flow=1.0)))
    with pytest.raises(ValueError, match="fuel_order"):
        shipsim.advance(model, model.steady_state(7.7), duration=1.0, rudder_order=0.0,
                        rate_order=1.0, dt=0.1)


# ---- steady states ------------------------------------------------------------------------
def test_calibration_point_15_kn() -> None:
    """The report's 15-kn run (1642 rpm, 12 960 lb-ft, 63 300 lb, Q = 0.98 14 QE) within 0.1 %;
    the proposed curves were calibrated there (README 6), so this checks the implementation."""
    op = shipsim.operating_point("destroyer", speed=25.32 * units.FOOT)
    assert 60.0 * op.engine_rps == pytest.approx(1642.0, rel=1e-3)
    assert op.engine_torque_Nm / LBFT == pytest.approx(12960.0, rel=1e-3)
    assert units.newton_to_lbf(op.thrust_N) == pytest.approx(63300.0, rel=1e-3)
    assert op.propeller_torque_Nm == pytest.approx(0.98 * 14.0 * op.engine_torque_Nm, rel=1e-9)


def test_full_power_26_kn_3080_rpm() -> None:
    """10 000 lb/h: about 26 kn at 3080 rpm (report's acceleration text; README 6.5)."""
    op = shipsim.operating_point("destroyer", fuel=units.lbh_to_kgs(10000.0))
    assert units.ms_to_knots(op.speed_mps) == pytest.approx(26.0, abs=0.05)
    assert 60.0 * op.engine_rps == pytest.approx(3080.0, abs=3.0)


# ---- the report's manoeuvres against the reconstruction's model ----------------------------
@pytest.fixture(scope="module")
def report() -> shipsim.validation.destroyer.DestroyerReport:  # type: ignore[name-defined]
    return reproduce()


def test_every_figure_within_1_percent_of_check_pots(report) -> None:  # type: ignore[no-untyped-def]
    """Issue 3: shipsim and check_pots.py --model agree within 1 % on the steady states and on
    every manoeuvre's figures. Exceptions, by the model's print precision: drift (printed to
    0.1 deg) within 0.05 deg; the spiral's zero-width loop exactly."""
    for row in report.rows:
        if row.model is None:
            continue
        if row.quantity == "steady_drift_deg":
            assert row.shipsim == pytest.approx(row.model, abs=0.05), row
        elif row.model == 0.0:
            assert abs(row.shipsim) < 1e-6, row
        else:
            assert abs(row.diff_model) < 0.01, row


def test_report_headlines(report) -> None:  # type: ignore[no-untyped-def]
    """The report's own figures: zig-zag peak heading near 24 deg, stable single-valued
    spiral; the turn loses speed and engine rpm (report ~10 ft/s, ~300 rpm; the
    reconstruction's model 8.0 ft/s, 232 rpm: its README section 7 explains the gap)."""
    rows = {(r.case, r.quantity): r for r in report.rows}
    assert rows["zig-zag 20/20 15 kn", "peak_heading_1_deg"].shipsim == pytest.approx(24.0,
                                                                                       abs=0.5)
    assert rows["spiral 15 kn", "loop_width_deg"].shipsim == 0.0
    loss = rows["turn 35 deg 25 kn", "speed_loss_fts"].shipsim
    drop = rows["turn 35 deg 25 kn", "engine_rpm_drop"].shipsim
    assert 6.0 < loss < 10.5 and 150.0 < drop < 320.0


def test_turn_metrics_converge_with_step() -> None:
    """Halving the default step (the hull bound L/U/10: the shaft rate, integrated by an
    integrating factor, does not bound it) changes the destroyer's turning metrics by less
    than 0.1 %."""
    man = turning_circle(rudder=math.radians(35))
    a = shipsim.Simulation("destroyer", man).run()
    b = shipsim.simulate("destroyer", man, dt=0.5 * a.attrs["dt_s"])
    for key in ("advance_L", "transfer_L", "tactical_diameter_L", "time_180_s"):
        assert b.metrics()[key] == pytest.approx(a.metrics()[key], rel=1e-3), key


def test_default_step_is_the_hull_bound_at_25_kn(model: shipsim.BoundModel) -> None:
    """The shaft's mode (1.69 1/s at bollard, 0.66 1/s in the turn, issue 14) no longer bounds
    the default step: at 25 kn it is L_pp / U / 10 = 134.112 / 12.861 / 10 = 1.0428 s; the
    lag gear (gain 0.5 1/s) is solved in closed form (models.actuator) and bounds nothing."""
    U = 25.0 * 1852.0 / 3600.0
    assert model.default_step(U) == pytest.approx(134.112 / U / 10.0, rel=1e-12)


# ---- CLI JSON contract ------------------------------------------------------------------------
def test_cli_steady_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["steady", "--vessel", "destroyer", "--speed", "15", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert {"speed_mps", "fuel_flow_kg_s", "engine_rpm", "engine_torque_Nm", "shaft_rps",
            "thrust_N", "propeller_torque_Nm"} <= set(d)
    assert d["engine_rpm"] == pytest.approx(1642.0, rel=2e-3)


def test_cli_acceleration_fuel_ramp_json(capsys: pytest.CaptureFixture[str]) -> None:
    """From rest, 0 -> 10 000 lb/h in 10 s: 20 kn after 53 s and 25 kn after 89 s in the
    reconstruction's model (dt 0.05 s), 26 kn at the end."""
    assert cli.main(["acceleration", "--vessel", "destroyer", "--fuel-ramp", "0:10000:10",
                     "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["time_to_kn"]["20"] == pytest.approx(53.0, abs=1.0)
    assert d["time_to_kn"]["25"] == pytest.approx(89.0, abs=1.0)
    keys = ("speed_mps", "shaft_rps", "engine_rpm", "engine_torque_Nm", "thrust_N",
            "propeller_torque_Nm", "fuel_flow_kg_s")
    assert set(d["plant"]) == set(keys)
    for k in keys:
        assert set(d["plant"][k]) == {"initial", "min", "max", "final"}
    assert d["plant"]["fuel_flow_kg_s"]["final"] == pytest.approx(units.lbh_to_kgs(1e4))


def test_cli_fuel_ramp_bad_input_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["acceleration", "--vessel", "destroyer", "--fuel-ramp", "0:x:10"]) == 2
    assert "START:END:SECONDS" in capsys.readouterr().err


# ---- Mariner ----------------------------------------------------------------------------------
def test_mariner_tactical_diameter() -> None:
    """[CST65] via [MSS] mariner.m: the MSS equations give a tactical diameter of
    about 6.4 L at 35 deg (starboard, positive MSS input)."""
    r = shipsim.simulate("mariner", turning_circle(rudder=math.radians(35)))
    assert r.metrics()["tactical_diameter_L"] == pytest.approx(6.4, abs=0.1)


def test_mariner_runs_only_at_its_nominal_speed() -> None:
    with pytest.raises(ValueError, match="perturbation model"):
        shipsim.simulate("mariner", turning_circle(rudder=0.5), speed=5.0)


@pytest.mark.slow
def test_every_validation_figure_converged_on_halving_the_step(
        report, monkeypatch: pytest.MonkeyPatch) -> None:  # type: ignore[no-untyped-def]
    """Every figure of ``shipsim validate destroyer`` (zig-zag, turn, spiral, acceleration
    from rest by a fuel ramp) changes by less than 0.1 % when every default step is halved
    (the default is the hull bound L/U/10; the shaft rate, integrated by an integrating
    factor in step._rk4_shaft, is left out of BoundModel.fastest_mode)."""
    full = {(r.case, r.quantity): r.shipsim for r in report.rows}
    default = shipsim.BoundModel.default_step
    monkeypatch.setattr(shipsim.BoundModel, "default_step",
                        lambda self, U: 0.5 * default(self, U))
    half = {(r.case, r.quantity): r.shipsim for r in reproduce().rows}
    assert full.keys() == half.keys()
    for key, value in full.items():
        if value is None or half[key] is None:
            continue
        assert value == pytest.approx(half[key], rel=1e-3, abs=1e-9), key


#: Times [s] after a fuel cut at which the deceleration's speed and track are compared.
FUEL_CUT_TIMES = (30.0, 60.0, 120.0, 300.0, 600.0)


@pytest.mark.slow
def test_fuel_cut_deceleration_converged_on_halving_the_step() -> None:
    """Fuel cut to zero at 25 kn, 600 s: speed and distance run at 30 to 600 s and the time to
    half speed change by less than 0.1 % when the default step is halved. With the report's
    clamp (a torque jump at n_E = 0) the shaft chattered about n = 0 and the speed at 600 s
    moved by 2e-3 on halving (issue 14); the drag now fades to zero at rest over
    models.machinery.ZERO_SPEED_WIDTH."""
    from shipsim.engine.state import STATE_INDEX
    from shipsim.simulation import SolverOptions

    U0 = units.knots_to_ms(25.0)
    man = acceleration(engine=FuelOrder(flow=0.0), duration=600.0)
    dt = shipsim.Simulation("destroyer", man, speed=U0).dt

    def figures(h: float) -> dict[str, float]:
        raw = shipsim.Simulation("destroyer", man, speed=U0,
                                 options=SolverOptions(dt=h)).run_raw()
        u, x = raw.states[:, STATE_INDEX["u"]], raw.states[:, STATE_INDEX["x"]]
        out = {f"u_{T:g}": float(np.interp(T, raw.t, u)) for T in FUEL_CUT_TIMES}
        out.update({f"x_{T:g}": float(np.interp(T, raw.t, x)) for T in FUEL_CUT_TIMES})
        j = int(np.argmax(u <= 0.5 * U0))
        out["t_half"] = float(raw.t[j - 1] + (0.5 * U0 - u[j - 1]) / (u[j] - u[j - 1])
                              * (raw.t[j] - raw.t[j - 1]))
        assert float(np.min(raw.states[:, STATE_INDEX["n"]])) >= 0.0  # no chatter astern
        return out

    full, half = figures(dt), figures(0.5 * dt)
    for key, value in full.items():
        assert value == pytest.approx(half[key], rel=1e-3), key
