"""Running studies: results against single simulations, failed cases, output files, resume,
the Dask path on a local cluster, sensitivity, and the CLI handler.

Expected values come from independent single runs through shipsim.Simulation and
Result.standard_metrics (the reference metrics); physical expectations are stated inline.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr

import shipsim
from shipsim.study import Axis, ManoeuvreSpec, Output, Scenario, Study, run_study
from shipsim.study.cli import add_study_command
from shipsim.study.loader import load_study
from shipsim.study.sensitivity import central_differences, sensitivity_axes, tornado_plot

REL = 1e-9  # same engine, same metric definitions: agreement to rounding
RUDDERS = (math.radians(15), math.radians(35))
SPEEDS = (6.0, 7.9739, 20.0)  # [m/s]; 20 m/s (39 kn) is beyond the KVLCC2 propeller: fails
#: Two full turns (the factory's default stop, 720 deg): every case covers the 540 deg the
#: steady-turn values need, whatever its rudder and speed.
TURN = Scenario(vessel="kvlcc2", manoeuvre=ManoeuvreSpec(kind="turning_circle"))


def _grid_study(**out: object) -> Study:
    return Study(name="grid", scenario=TURN, grid=(Axis(name="rudder", values=RUDDERS),
                                                   Axis(name="speed", values=SPEEDS)),
                 output=Output(chunk_size=2, **out))  # type: ignore[arg-type]


@pytest.fixture(scope="module")
def grid_run(tmp_path_factory: pytest.TempPathFactory) -> tuple[Study, object]:
    st = _grid_study(timeseries=True)
    return st, run_study(st, tmp_path_factory.mktemp("grid"), progress=False)


def test_metrics_equal_single_runs(grid_run: tuple[Study, object]) -> None:
    _, run = grid_run
    ds = run.dataset  # type: ignore[attr-defined]
    assert ds["tactical_diameter"].dims == ("rudder", "speed")
    for rudder in RUDDERS:
        for speed in SPEEDS[:2]:
            man = shipsim.turning_circle(rudder=rudder)
            ref = shipsim.simulate("kvlcc2", man, speed=speed).standard_metrics()
            got = ds.sel(rudder=rudder, speed=speed)
            for name in ("advance", "transfer", "tactical_diameter", "steady_diameter"):
                assert float(got[name]) == pytest.approx(getattr(ref, name), rel=REL)
    # physics: a smaller rudder angle turns wider (KVLCC2 TD/L 3.0 at 35 deg, docs; 3.0036
    # for the plain MMG model, 3.0000 with the four-quadrant propeller of the complete ship)
    td = ds["tactical_diameter"].sel(speed=7.9739) / 320.0
    assert float(td.sel(rudder=RUDDERS[1])) == pytest.approx(3.0036, rel=2e-3)
    assert float(td.sel(rudder=RUDDERS[0])) > float(td.sel(rudder=RUDDERS[1]))


def test_failed_cases_are_recorded(grid_run: tuple[Study, object]) -> None:
    _, run = grid_run
    ds = run.dataset  # type: ignore[attr-defined]
    bad = ds.sel(speed=20.0)
    assert np.all(bad["status"] == 2) and np.all(np.isnan(bad["advance"]))
    assert all("propeller cannot hold" in str(e) for e in bad["error"].values)
    assert ds.attrs["n_failed"] == 2 and int((ds["status"] == 0).sum()) == 4


def test_output_files(grid_run: tuple[Study, object]) -> None:
    st, run = grid_run
    folder = run.folder  # type: ignore[attr-defined]
    nc = xr.open_dataset(folder / "study.nc", engine="h5netcdf")
    assert nc.attrs["study_sha256"] == st.sha256() and nc.attrs["vessel"] == "kvlcc2"
    assert nc.attrs["shipsim_version"] == shipsim.__version__
    assert float(nc["tactical_diameter"].isel(rudder=1, speed=1)) == pytest.approx(
        float(run.dataset["tactical_diameter"].isel(rudder=1, speed=1)), rel=0)  # type: ignore
    # time series: resampled on a common time axis, NaN after a case's end (its end_time)
    assert nc["ts_x"].dims == ("rudder", "speed", "time")
    one = nc.isel(rudder=1, speed=1)
    assert float(nc["time"][-1]) >= float(one["end_time"])
    assert float(one["ts_x"][0]) == 0.0 and np.isnan(float(one["ts_x"][-1]))
    table = pd.read_parquet(folder / "metrics.parquet")
    assert len(table) == 6 and set(table["status"]) == {0, 2}
    assert sorted(p.name for p in (folder / "chunks").iterdir()) == [
        f"chunk-{i:06d}.npz" for i in range(3)]


def test_rerun_skips_finished_chunks(tmp_path: Path) -> None:
    st = _grid_study()
    first = run_study(st, tmp_path, progress=False)
    stamps = {p: p.stat().st_mtime_ns for p in (tmp_path / "chunks").iterdir()}
    again = run_study(st, tmp_path, progress=False)
    assert (again.chunks_skipped, again.chunks_run) == (3, 0)
    assert {p: p.stat().st_mtime_ns for p in (tmp_path / "chunks").iterdir()} == stamps
    xr.testing.assert_identical(first.dataset.drop_attrs(), again.dataset.drop_attrs())
    other = Study(name="grid", scenario=TURN, grid=(Axis(name="rudder", values=(0.3,)),))
    with pytest.raises(ValueError, match="another study"):
        run_study(other, tmp_path, progress=False)


def test_dask_local_cluster_matches_local(grid_run: tuple[Study, object],
                                         tmp_path: Path) -> None:
    distributed = pytest.importorskip("distributed")
    st, local = grid_run
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        run = run_study(st, tmp_path, scheduler=client, progress=False)
    assert run.chunks_run == 3
    for name in ("advance", "tactical_diameter", "status", "max_drift"):
        np.testing.assert_array_equal(run.dataset[name].values,
                                      local.dataset[name].values)  # type: ignore


def test_sensitivity_against_direct_runs(tmp_path: Path) -> None:
    """dTD/df for the rudder lift gradient: the study's central difference equals the one of
    two direct simulations of the modified vessel; physics: more rudder lift, tighter turn."""
    st = Study(name="sens", scenario=Scenario(vessel="kvlcc2", manoeuvre=ManoeuvreSpec(
        kind="turning_circle", options={"rudder": math.radians(35), "duration": 1500.0})),
        grid=sensitivity_axes(["rudder.f_alpha", "hull.N_r"], step=0.05))
    sens = central_differences(run_study(st, tmp_path, progress=False).dataset)
    v = shipsim.load_vessel("kvlcc2")
    man = shipsim.turning_circle(rudder=math.radians(35), duration=1500.0)
    td = [shipsim.simulate(v.with_changes("rudder", f_alpha=f * v.rudder["f_alpha"]), man)
          .standard_metrics().tactical_diameter for f in (0.95, 1.05)]
    d = float(sens["d_tactical_diameter"].sel(coefficient="scale.rudder.f_alpha"))
    assert d == pytest.approx((td[1] - td[0]) / 0.1, rel=REL)
    assert d < 0.0
    assert float(sens["d_tactical_diameter"].sel(coefficient="scale.hull.N_r")) > 0.0
    fig = tornado_plot(sens, "tactical_diameter", save=tmp_path / "tornado.png")
    assert (tmp_path / "tornado.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(fig.axes[0].patches) == 4  # two bars per coefficient


def _cli(argv: list[str]) -> int:
    ap = argparse.ArgumentParser()
    add_study_command(ap.add_subparsers(dest="command"))
    args = ap.parse_args(argv)
    return int(args.handler(args))


def test_cli_handler(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "s.toml"
    f.write_text('[study]\nvessel = "kvlcc2"\n[study.manoeuvre]\nkind = "zigzag"\n'
                 "rudder_deg = 10\n[grid]\nspeed_kn = [12, 15.5]\n")
    assert _cli(["study", str(f), "--workers", "1", "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "2 cases (0 failed)" in out
    ds = xr.open_dataset(tmp_path / "s-results" / "study.nc", engine="h5netcdf")
    # 10/10 zig-zag of the KVLCC2: first overshoot about 5 deg (shipsim demo report, test_cli)
    assert 2.0 < math.degrees(float(ds["overshoot_1"].max())) < 10.0
    plain = Path(__file__).parent / "data" / "kvlcc2-mmg.toml"  # no windage data
    f.write_text(f.read_text().replace('"kvlcc2"', json.dumps(str(plain)))
                 + "wind_speed_kn = [10]\n")
    assert _cli(["study", str(f), "--workers", "1", "--quiet", "--out",
                 str(tmp_path / "w")]) == 0
    assert "2 cases (2 failed)" in capsys.readouterr().out  # recorded, the study goes on


def test_wind_axis_changes_the_turn(tmp_path: Path) -> None:
    """A study over wind speed on the KVLCC2 harbour variant (it has windage): the cases run
    (no failure), the calm case equals a direct simulation, and a 30-kn beam wind moves the
    tactical diameter (wind loads act through the engine)."""
    from shipsim.study.loader import load_study

    f = tmp_path / "w.toml"
    f.write_text('[study]\nvessel = "kvlcc2"\n[study.manoeuvre]\nkind = "turning_circle"\n'
                 'duration_s = 1500\n[grid]\nwind_speed_kn = [0, 30]\nwind_direction_deg = [90]\n')
    ds = run_study(load_study(f), out=tmp_path / "o", workers=1, progress=False).dataset
    td = ds["tactical_diameter"].values.ravel()
    assert np.all(np.isfinite(td))
    direct = shipsim.simulate("kvlcc2", shipsim.turning_circle(
        rudder=math.radians(35.0), duration=1500.0)).metrics()["tactical_diameter_L"]
    L = shipsim.load_vessel("kvlcc2").L_pp
    assert td[0] / L == pytest.approx(direct, rel=1e-6)
    assert abs(td[1] - td[0]) > 0.01 * td[0]


@pytest.mark.parametrize("name", sorted(shipsim.builtin_vessels()))
def test_batch_self_propulsion_roots_equal_brentq(name: str) -> None:
    """The compiled batch of self-propulsion roots a study chunk uses (engine.core
    .self_propulsion_rates, a port of scipy's brentq) gives BoundModel.self_propulsion_rate's
    roots bit for bit, and its error message where the propeller cannot hold the speed."""
    from shipsim.engine.core import self_propulsion_rates

    model = shipsim.bind(shipsim.load_vessel(name))
    speeds = model.vessel.U_0 * np.array([0.0, 0.3, 0.9, 1.0, 1.1, 3.0])
    rates, errors = self_propulsion_rates([model] * speeds.size, speeds)
    for U, n, err in zip(speeds, rates, errors, strict=True):
        try:
            expected = model.self_propulsion_rate(float(U))
        except ValueError as exc:
            assert err == f"ValueError: {exc}" and math.isnan(n)
            continue
        assert err == "" and n == expected, (U, n, expected)


def test_depth_sweep_tactical_diameter_grows_as_depth_falls(tmp_path: Path) -> None:
    """A study file sweeping the water depth: depth is a labelled dimension [m], each case
    equals the single run in that depth (shipsim.Simulation, the deep-water rate held), the
    tactical diameter grows as the water gets shallower (docs/estimation.md, the kvlcc2's
    measured [hull.shallow_water] table with the formulas for the rest: 3.00 L deep, 3.21 L
    at h/d 3, 3.42 L at h/d 1.5, 7.43 L at h/d 1.2), and a depth below the draught
    plus the squat fails that case only, with its reason."""
    f = tmp_path / "d.toml"
    f.write_text('[study]\nvessel = "kvlcc2"\n[study.manoeuvre]\nkind = "turning_circle"\n'
                 'heading_change_deg = 200\n[grid]\ndepth = [62.4, 31.2, 25.0]\n',
                 encoding="utf-8")
    ds = run_study(load_study(f), out=tmp_path / "o", workers=1, progress=False).dataset
    assert ds["tactical_diameter"].dims == ("depth",)
    assert ds["depth"].attrs["units"] == "m"
    td = ds["tactical_diameter"].values / 320.0
    assert np.all(np.diff(td) > 0.0) and td[0] > 3.0
    assert td == pytest.approx([3.215, 3.424, 7.434], abs=0.01)
    # the single run turns 720 deg (its samples up to 200 deg are the study case's)
    single = shipsim.simulate("kvlcc2", shipsim.turning_circle(rudder=math.radians(35.0)),
                              environment=shipsim.Environment(depth=31.2)).standard_metrics()
    assert td[1] == pytest.approx(single.tactical_diameter / 320.0, rel=1e-9)
    # at 15.5 kn in 23 m the squat (2.44 m, huuska) exceeds the 2.2 m of water under the keel
    f.write_text('[study]\nvessel = "kvlcc2"\nspeed_kn = 15.5\n[study.manoeuvre]\n'
                 'kind = "turning_circle"\nheading_change_deg = 200\n[grid]\n'
                 'depth = [62.4, 23.0]\n', encoding="utf-8")
    ds = run_study(load_study(f), out=tmp_path / "p", workers=1, progress=False).dataset
    assert ds["status"].values.tolist() == [0, 2]
    assert "plus its squat" in str(ds["error"].sel(depth=23.0).values)


def test_cases_of_a_chunk_share_equal_manoeuvres_only() -> None:
    """study.scenario.apply_parameters with a chunk's memo: cases with the same manoeuvre
    options share one (immutable) Manoeuvre and Environment, a case with another rudder gets
    its own, with that rudder angle."""
    from shipsim.study import ManoeuvreSpec, Scenario
    from shipsim.study.scenario import apply_parameters

    scen = Scenario(vessel="kvlcc2", manoeuvre=ManoeuvreSpec(kind="turning_circle"))
    memo: dict[object, object] = {}
    a = apply_parameters(scen, {"speed": 7.0, "rudder": 0.5}, memo)
    b = apply_parameters(scen, {"speed": 7.5, "rudder": 0.5}, memo)
    c = apply_parameters(scen, {"speed": 7.0, "rudder": 0.3}, memo)
    assert a[2] is b[2] and a[3] is b[3] and a[1] == 7.0 and b[1] == 7.5
    assert c[2] is not a[2]
    assert math.isclose(c[2].info["rudder"], 0.3) and math.isclose(a[2].info["rudder"], 0.5)
    assert apply_parameters(scen, {"rudder": 0.3})[2].info == c[2].info  # no memo: the same
