"""The command line: ``shipsim.cli.main([...])`` in-process (captured with capsys), plus one
subprocess call of the installed ``shipsim`` console script.

Expected values come from the ``--json`` contract of the issue (README "Use"): for a turning
circle exactly the keys of TURNING_KEYS plus ``imo``, for a zig-zag ZIGZAG_KEYS plus ``imo``;
lengths over L_pp and angles in degrees, all magnitudes, with ``side`` giving the direction.
Physical expectations are stated where they are used.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import os
import shutil
import subprocess
import sys
from collections.abc import Iterator
from importlib import resources
from pathlib import Path
from typing import Any

import pytest

import shipsim
from shipsim import cli, units

TURNING_KEYS = {"side", "advance_L", "transfer_L", "tactical_diameter_L", "time_90_s",
                "time_180_s", "steady_diameter_L", "steady_u_over_U0", "steady_v_over_U0",
                "steady_drift_deg", "steady_r_prime"}
ZIGZAG_KEYS = {"side", "overshoot_1_deg", "overshoot_2_deg", "overshoot_3_deg",
               "initial_turning_time_s", "time_to_check_yaw_s", "period_s",
               "initial_turning_ability_L"}
#: Largest relative port/starboard difference of the turning metrics accepted: the MMG sets are
#: asymmetric only through the sign-dependent C_2 and gamma_R (single screw), 5 % (the issue).
ASYMMETRY = 0.05
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"  # PNG specification (ISO/IEC 15948), section 5.2
KVLCC2_DESIGN_KN = 15.5  # [kn] kvlcc2.toml [operating].U_0 = 7.9739 m/s (R3)


def _main(argv: list[str]) -> tuple[int, str, str]:
    """Run the CLI in-process with redirected streams (for module-scoped fixtures)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main(argv)
    return rc, out.getvalue(), err.getvalue()


def _json(capsys: pytest.CaptureFixture[str], argv: list[str]) -> dict[str, Any]:
    rc = cli.main(argv)
    out = capsys.readouterr().out
    assert rc == 0
    return json.loads(out)


def _numbers(metrics: dict[str, Any]) -> dict[str, float]:
    return {k: v for k, v in metrics.items() if k not in ("side", "imo")}


def _check_imo(imo: dict[str, Any], names: set[str]) -> None:
    """Every entry of ``imo`` is a criterion {value, limit, unit, pass, margin, V_ms,
    L_over_V_s} (README), judged as value <= limit (MSC.137(76) 5.3)."""
    assert set(imo) == names
    for name, e in imo.items():
        assert {"value", "limit", "unit", "pass", "margin", "V_ms", "L_over_V_s"} <= set(e), name
        assert e["pass"] == (e["value"] <= e["limit"]), name
        assert e["margin"] == pytest.approx(e["limit"] - e["value"], abs=1e-12), name


@pytest.fixture(scope="module")
def starboard() -> dict[str, Any]:
    rc, out, _ = _main(["turning-circle", "--vessel", "kvlcc2", "--json"])
    assert rc == 0
    return json.loads(out)


# ---- turning circle ---------------------------------------------------------------------
def test_turning_json_contract(starboard: dict[str, Any]) -> None:
    assert set(starboard) == TURNING_KEYS | {"imo"}
    assert starboard["side"] == "starboard"
    for key, value in _numbers(starboard).items():
        assert isinstance(value, float) and math.isfinite(value) and value >= 0.0, key
    # IMO MSC.137(76) 5.3: advance <= 4.5 L, tactical diameter <= 5 L for the 35 deg turn
    _check_imo(starboard["imo"], {"advance", "tactical_diameter"})
    assert starboard["imo"]["advance"]["limit"] == 4.5
    assert starboard["imo"]["tactical_diameter"]["limit"] == 5.0
    assert starboard["imo"]["advance"]["value"] == starboard["advance_L"]


def test_port_turn_mirrors_starboard(capsys: pytest.CaptureFixture[str],
                                     starboard: dict[str, Any]) -> None:
    port = _json(capsys, ["turning-circle", "--vessel", "kvlcc2", "--side", "port", "--json"])
    assert set(port) == TURNING_KEYS | {"imo"}
    assert port["side"] == "port"
    for key, value in _numbers(port).items():
        assert value >= 0.0, key  # magnitudes: a port turn does not give negative lengths
        assert value == pytest.approx(starboard[key], rel=ASYMMETRY), key


def test_speed_in_knots_changes_the_approach(capsys: pytest.CaptureFixture[str],
                                             starboard: dict[str, Any]) -> None:
    slow = _json(capsys, ["turning-circle", "--vessel", "kvlcc2", "--speed", "12", "--json"])
    assert slow["imo"]["advance"]["V_ms"] == pytest.approx(units.knots_to_ms(12.0), rel=1e-12)
    assert slow["imo"]["advance"]["L_over_V_s"] == pytest.approx(
        320.0 / units.knots_to_ms(12.0), rel=1e-12)
    # Times scale with L/U (the MMG set is Froude-independent): 15.5/12 = 1.29 slower
    ratio = slow["time_90_s"] / starboard["time_90_s"]
    assert ratio == pytest.approx(KVLCC2_DESIGN_KN / 12.0, rel=0.05)
    # The nondimensional turning indices scale weakly with speed (only via the rudder rate)
    assert slow["advance_L"] == pytest.approx(starboard["advance_L"], rel=0.10)
    assert slow["tactical_diameter_L"] == pytest.approx(starboard["tactical_diameter_L"], rel=0.10)


def test_rpm_is_accepted_and_reported(capsys: pytest.CaptureFixture[str],
                                      tmp_path: Path) -> None:
    nc = tmp_path / "rpm.nc"
    assert cli.main(["turning-circle", "--rpm", "100", "--save", str(nc)]) == 0
    out = capsys.readouterr().out
    assert "100.00 rpm (given)" in out
    assert "15.500 kn (vessel design speed)" in out
    attrs = shipsim.Result.from_netcdf(nc).attrs
    assert attrs["n_0"] == pytest.approx(units.rpm_to_rps(100.0), rel=1e-12)
    assert attrs["n_0_source"] == "given"


def test_save_and_plot(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    nc, png = tmp_path / "tc.nc", tmp_path / "tc.png"
    printed = _json(capsys, ["turning-circle", "--vessel", "kvlcc2", "--json",
                             "--save", str(nc), "--plot", str(png)])
    loaded = shipsim.Result.from_netcdf(nc)
    assert loaded.metrics() == printed  # JSON floats are exact (repr), so equality holds
    assert png.read_bytes()[:8] == PNG_SIGNATURE


# Regression (fixed in 896ed6f): the IMO turning verdict (advance <= 4.5 L, TD <= 5 L) is for
# the 35 deg / max rudder turn (MSC.137(76) 5.2.1); a 10 deg turn once reported "advance FAIL".
def test_no_imo_turning_verdict_for_a_10_deg_turn(capsys: pytest.CaptureFixture[str]) -> None:
    m = _json(capsys, ["turning-circle", "--vessel", "kvlcc2", "--rudder", "10", "--json"])
    assert m["imo"] == {}
    assert m["advance_L"] > 4.5  # it would have "failed": the verdict really is withheld


# ---- zig-zag ------------------------------------------------------------------------------
@pytest.mark.parametrize("side", ["starboard", "port"])
def test_zigzag_json_contract(capsys: pytest.CaptureFixture[str], side: str) -> None:
    m = _json(capsys, ["zigzag", "--vessel", "kvlcc2", "--rudder", "10", "--side", side,
                       "--json"])
    assert set(m) == ZIGZAG_KEYS | {"imo"}
    assert m["side"] == side
    for key, value in _numbers(m).items():
        assert isinstance(value, float) and value >= 0.0, key
    # 10/10 zig-zag: MSC.137(76) 5.3 initial turning ability and 10/10 overshoot criteria
    _check_imo(m["imo"], {"initial_turning_ability", "zigzag_10_first_overshoot",
                          "zigzag_10_second_overshoot"})
    assert m["imo"]["zigzag_10_first_overshoot"]["value"] == m["overshoot_1_deg"]
    # the second execute comes after the heading passed 10 deg: before the period is over
    assert 0.0 < m["initial_turning_time_s"] < m["period_s"]


# ---- spirals and acceleration --------------------------------------------------------------
def test_direct_spiral(capsys: pytest.CaptureFixture[str]) -> None:
    m = _json(capsys, ["spiral", "--vessel", "kvlcc2", "--json"])
    delta, rp = m["delta_deg"], m["r_prime"]
    assert len(delta) == len(rp) == 33  # 25 .. 0 .. -25 .. 0 .. 25 deg (SPIRAL_ANGLES_DEG)
    assert delta[0] == pytest.approx(25.0) and delta[16] == pytest.approx(-25.0)
    # outside any loop (|delta| >= 5 deg) a starboard rudder gives a starboard turn
    for d, r in zip(delta, rp, strict=True):
        if abs(d) >= 5.0 - 1e-9:
            assert r * d > 0.0, (d, r)
    assert 0.0 <= m["loop_width_deg"] < 5.0  # KVLCC2: slightly unstable, small loop
    assert m["loop_height_r_prime"] >= 0.0


def test_reverse_spiral_holds_the_orders(capsys: pytest.CaptureFixture[str]) -> None:
    m = _json(capsys, ["spiral", "--vessel", "kvlcc2", "--reverse", "--json"])
    orders = (0.6, 0.4, 0.3, 0.2, 0.1, 0.05, 0.0, -0.05, -0.1, -0.2, -0.3, -0.4, -0.6)
    assert m["r_prime"] == pytest.approx(list(orders), abs=0.01)
    assert m["delta_deg"][0] > 0.0 > m["delta_deg"][-1]


def test_deceleration(capsys: pytest.CaptureFixture[str]) -> None:
    m = _json(capsys, ["acceleration", "--vessel", "kvlcc2", "--to-fraction", "0.5", "--json"])
    assert m["U_start_kn"] == pytest.approx(KVLCC2_DESIGN_KN, abs=1e-3)
    # Straight-line MMG: resistance R'_0 (1/2) rho L d U^2 and thrust rho n^2 D^4 K_T(J) are
    # both quadratic at fixed J, so the steady speed is proportional to n: U -> U_0/2 from above
    ratio = m["U_end_kn"] / m["U_start_kn"]
    assert 0.5 < ratio < 0.52
    assert m["time_to_90pct_s"] > 0.0 and m["distance_to_90pct_L"] > 0.0


# ---- vessels --------------------------------------------------------------------------------
def test_vessels_lists_the_builtins(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["vessels", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert {r["name"] for r in rows} == {"kvlcc2", "kvlcc2-model", "kcs", "destroyer",
                                         "mariner", "esso-osaka", "research-vessel",
                                         "son-nomoto-container"}
    for r in rows:
        assert set(r) == {"name", "title", "formulations", "default_formulation", "variants",
                          "capabilities"}
        assert r["default_formulation"] in r["formulations"]
    by = {r["name"]: r for r in rows}
    assert by["esso-osaka"]["formulations"] == ["harbour", "race", "seed001-inflow",
                                                "seed001-rudder", "seed001-hull",
                                                "seed002-side-force", "seed-elements"]
    assert "reversing" in by["kvlcc2"]["capabilities"]  # the plain KVLCC2 can stop
    assert by["mariner"]["capabilities"] == []  # a perturbation model without propeller
    assert "fuel_orders" in by["destroyer"]["capabilities"]
    assert "reversing" not in by["destroyer"]["capabilities"]  # no reversing gear
    assert cli.main(["vessels"]) == 0
    assert "harbour*, race" in capsys.readouterr().out


def test_vessel_show(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["vessel", "show", "kcs"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["name"] == "kcs"
    assert data["particulars"]["L_pp"] == 230.0  # kcs.toml, K1/K3/S3 Table 1


@pytest.fixture()
def vessel_text() -> str:
    return resources.files("shipsim.vessel.data").joinpath("kvlcc2.toml").read_text("utf-8")


def test_vessel_check_good_file(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                                vessel_text: str) -> None:
    good = tmp_path / "good.toml"
    good.write_text(vessel_text, encoding="utf-8")
    assert cli.main(["vessel", "check", str(good)]) == 0
    assert "valid vessel file" in capsys.readouterr().out


def test_vessel_check_misspelt_key(capsys: pytest.CaptureFixture[str], tmp_path: Path,
                                   vessel_text: str) -> None:
    bad = tmp_path / "bad.toml"
    assert "\nx_G = " in vessel_text
    bad.write_text(vessel_text.replace("\nx_G = ", "\nx_GG = "), encoding="utf-8")
    assert cli.main(["vessel", "check", str(bad)]) == 2
    err = capsys.readouterr().err
    assert str(bad) in err
    assert "[particulars].x_GG" in err
    assert "did you mean 'x_G'" in err


@pytest.mark.parametrize("argv", [["turning-circle", "--vessel", "kvlc2", "--json"],
                                  ["vessel", "show", "kvlc2"]])
def test_unknown_vessel_name(capsys: pytest.CaptureFixture[str], argv: list[str]) -> None:
    assert cli.main(argv) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert "did you mean 'kvlcc2'" in captured.err


def test_bad_choice_is_an_argparse_error(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exc:
        cli.main(["turning-circle", "--side", "left"])
    assert exc.value.code == 2
    assert "invalid choice" in capsys.readouterr().err


@pytest.mark.parametrize("extra", [[], ["--to-rpm", "50", "--to-fraction", "0.5"]])
def test_acceleration_usage_error_exits_2(capsys: pytest.CaptureFixture[str],
                                          extra: list[str]) -> None:
    try:
        rc = cli.main(["acceleration", *extra])
    except SystemExit as exc:
        rc = exc.code  # type: ignore[assignment]
    assert rc == 2
    assert "exactly one of --to-rpm, --to-fraction or --fuel-ramp" in capsys.readouterr().err


# ---- validation and demo --------------------------------------------------------------------
def test_validate_kcs_turning_json(capsys: pytest.CaptureFixture[str]) -> None:
    data = _json(capsys, ["validate", "kcs-turning", "--json"])
    rows = data["rows"]
    # 7 quantities (validation.KCS_TURNING_QUANTITIES), 2 times (KCS_TURNING_TIMES) and K_T,
    # per side
    assert len(rows) == 20
    assert {r["side"] for r in rows} == {"starboard", "port"}
    for r in rows:
        assert {"side", "quantity", "simulated", "experiment", "cfd", "error"} <= set(r)
        assert (r["cfd"] is None) == (r["quantity"] == "KT")  # Table 11: no CFD K_T
        assert r["error"] == pytest.approx((r["simulated"] - r["experiment"]) / r["experiment"],
                                           rel=1e-12)


@pytest.fixture(scope="module")
def demo_dir(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    out = tmp_path_factory.mktemp("demo") / "d"
    old = os.umask(0o022)  # ordinary files then come out rw-r--r--
    try:
        rc, _, _ = _main(["demo", "--out", str(out)])
    finally:
        os.umask(old)
    assert rc == 0
    yield out


def test_demo_report_folder(demo_dir: Path) -> None:
    report = (demo_dir / "report.md").read_text(encoding="utf-8")
    assert "## IMO MSC.137(76)" in report
    assert "- caveats: Model-scale YY15 coefficients" in report  # the vessel's notes
    for criterion in ("advance", "tactical_diameter", "initial_turning_ability",
                      "zigzag_10_first_overshoot", "zigzag_10_second_overshoot",
                      "zigzag_20_first_overshoot"):
        assert f"| {criterion} |" in report, criterion
    metrics = json.loads((demo_dir / "metrics.json").read_text(encoding="utf-8"))
    runs = metrics["runs"]
    assert {f"turning_35_{s}" for s in ("starboard", "port")} | {
        f"zigzag_{a}_{a}_{s}" for a in (10, 20) for s in ("starboard", "port")} <= set(runs)
    assert "crash_stop" in runs  # the KVLCC2 reverses: the demo includes its stopping test
    for stem in runs:
        assert (demo_dir / f"{stem}.png").read_bytes()[:8] == PNG_SIGNATURE, stem
        assert (demo_dir / f"{stem}.nc").is_file(), stem
    loaded = shipsim.Result.from_netcdf(demo_dir / "turning_35_port.nc").metrics()
    assert {k: v for k, v in loaded.items() if k != "imo"} == runs["turning_35_port"]
    assert not [p.name for p in demo_dir.iterdir() if p.name.endswith(".tmp")]
    # the short booklet beside the report (shipsim.booklet, short=True)
    assert "## Manoeuvring booklet (short)" in report
    for stem in ("pilot_card", "wheelhouse_poster"):
        assert (demo_dir / f"{stem}.png").read_bytes()[:8] == PNG_SIGNATURE, stem
    booklet = json.loads((demo_dir / "booklet.json").read_text(encoding="utf-8"))
    assert set(booklet["sections"]) == {"turning", "stopping", "zigzag", "acceleration"}
    assert "not a clean full-scale reproduction" in booklet["vessel"]["notes"]


# Regression (fixed in 896ed6f): files written through tempfile.mkstemp were left rw-------.
def test_demo_files_are_ordinary_readable_files(demo_dir: Path) -> None:
    modes = {p.name: p.stat().st_mode & 0o777 for p in demo_dir.iterdir()}
    assert modes["turning_35_port.png"] == 0o644
    assert {name: mode for name, mode in modes.items() if mode != 0o644} == {}


# ---- the installed console script -------------------------------------------------------
def test_console_script_entry_point(starboard: dict[str, Any]) -> None:
    exe = shutil.which("shipsim") or str(Path(sys.executable).parent / "shipsim")
    assert Path(exe).exists(), "the shipsim console script is not installed"
    proc = subprocess.run([exe, "turning-circle", "--vessel", "kvlcc2", "--json"],
                          capture_output=True, text=True, timeout=300, check=False)
    assert proc.returncode == 0, proc.stderr
    data = json.loads(proc.stdout)
    assert set(data) == TURNING_KEYS | {"imo"}
    assert data == starboard  # the same deterministic run as in-process


@pytest.mark.parametrize(("name", "formulation"), [
    ("destroyer", None), ("mariner", None), ("esso-osaka", None), ("esso-osaka", "race"),
    ("research-vessel", None), ("kvlcc2", None), ("destroyer:as_intended", None)])
def test_vessel_show_every_model_variant(name: str, formulation: str | None,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    """`vessel show` prints valid JSON for every hull/propeller/rudder variant (term tables,
    lists, thrusters, windage), with the values as loaded (SI, shipsim's conventions)."""
    extra = [] if formulation is None else ["--formulation", formulation]
    assert cli.main(["vessel", "show", name, *extra]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["name"] == name
    assert data["formulation"] == (formulation or data["default_formulation"])
    if name == "destroyer":
        assert data["hull"]["terms"]["Y_d"] == pytest.approx(-209e-5)  # sign converted
    if name == "research-vessel":
        assert set(data["thrusters"]) == {"bow", "stern"}


#: Modules that building the parser must not import: the numerical stack and the engine.
HEAVY_MODULES = ("numpy", "numba", "xarray", "scipy", "matplotlib", "pandas",
                 "shipsim.engine.core", "shipsim.vessel.loader")


@pytest.mark.parametrize("argv", [["--help"], ["turning-circle", "--help"],
                                  ["study", "--help"], ["console", "--help"]])
def test_help_imports_nothing_heavy(argv: list[str]) -> None:
    """``shipsim --help`` (and a sub-command's) parses without the numerical stack: checked
    in a fresh interpreter through sys.modules, not by timing (issue 14)."""
    code = ("import sys, contextlib, io\n"
            "import shipsim.cli\n"
            "with contextlib.redirect_stdout(io.StringIO()) as out:\n"
            "    try:\n"
            f"        shipsim.cli.main({argv!r})\n"
            "    except SystemExit as exc:\n"
            "        assert exc.code == 0, exc.code\n"
            "assert 'usage: shipsim' in out.getvalue()\n"
            f"print(','.join(m for m in {HEAVY_MODULES!r} if m in sys.modules))\n")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [str(Path(shipsim.__file__).parents[1]), os.environ.get("PYTHONPATH", "")])}
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=env, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "", f"--help imported {done.stdout.strip()}"


def test_every_public_name_resolves_lazily() -> None:
    """Every name of shipsim.__all__ is an attribute and importable with ``from``; the lazy
    packages shipsim.study and shipsim.console likewise."""
    import importlib

    for pkg in ("shipsim", "shipsim.study", "shipsim.console"):
        mod = importlib.import_module(pkg)
        for name in mod.__all__:
            assert getattr(mod, name) is not None, (pkg, name)
            assert name in dir(mod)
        with pytest.raises(AttributeError):
            mod.no_such_name  # noqa: B018
    from shipsim import Result, simulate, units  # noqa: F401
    assert shipsim.simulate is simulate


def test_control_period_option_reaches_the_simulation(capsys: pytest.CaptureFixture[str]
                                                      ) -> None:
    """``--control-period`` sets SolverOptions.control_period (the feedback laws' sampling
    period [s]); a non-positive or non-finite value is one error line and exit 2."""
    args = cli._parser().parse_args(["turning-circle", "--vessel", "kvlcc2",
                                     "--control-period", "2.5"])
    man = shipsim.turning_circle(rudder=math.radians(35.0))
    sim = cli._simulation(args, man)
    assert sim.options.control_period == 2.5
    from shipsim.engine import layout

    assert sim.control_period == 2.5
    assert (sim._protocol[1][:, layout.S_CTRL_PERIOD] == 2.5).all()  # packed for the engine
    for bad in ("0", "-1", "nan", "inf"):
        assert cli.main(["turning-circle", "--vessel", "kvlcc2", "--control-period", bad]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "--control-period" in err[0] and "positive" in err[0]
