"""Property-based fuzzing (hypothesis) of everything a user feeds shipsim (issue "Trust",
item 6): vessel files (a built-in file with its values and keys mutated), CLI arguments
(nan, inf, huge, tiny, negative and non-numeric values of --speed --rpm --rudder --dt
--duration --wind --current and friends), scenario and study files, console order frames.

The property, everywhere: a clear error (exit 2 and one ``shipsim: error:`` line, or a
ShipsimError for the Python API; argparse's own usage error for a value that is not a number)
or a valid run; never a traceback; never an IMO verdict on an invalid state (a verdict only
with the ship moving ahead at the execute, every recorded state finite, every value judged
finite). Runs are capped at 0.25 GiB of recorded output (SHIPSIM_MAX_RECORD_GIB) so a tiny
step is a refused run or a quick one.

Each suite runs a quick deterministic slice in the default suite (derandomize=True, about 110
cases in all) and a larger one, 2,000+ cases in all, under ``pytest -m slow``.
"""

from __future__ import annotations

import contextlib
import io
import itertools
import json
import math
import os
import tempfile
import tomllib
from collections.abc import Callable, Iterator
from importlib import resources
from pathlib import Path
from typing import Any
from unittest import mock

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from shipsim import cli
from shipsim.console.runner import ConsoleRunner
from shipsim.errors import ShipsimError
from shipsim.result import Result
from shipsim.study.loader import load_study

ROOT = Path(__file__).resolve().parents[1]
VESSEL_DATA = Path(str(resources.files("shipsim.vessel") / "data"))
NASTY = [math.nan, math.inf, -math.inf, 0.0, -0.0, -1.0, 1e-300, 5e-324, 1e300, 1e308,
         -1e308, 1e6, -1e6, 1e-6, 1e12, 0.5, 90.0, 400.0]
_NUMBER = st.one_of(st.sampled_from(NASTY), st.floats(-1e3, 1e3),
                    st.floats(allow_nan=True, allow_infinity=True),
                    st.integers(-10**9, 10**9).map(float))
_TEXT_NUMBER = st.one_of(_NUMBER.map(repr), _NUMBER.map(lambda x: f"{x:g}"),
                         st.sampled_from(["", "abc", "1,5", "0x10", "1e", "--", "nan:nan"]))
_COUNTER = itertools.count()


def _settings(n: int) -> settings:
    return settings(max_examples=n, derandomize=True, deadline=None, database=None,
                    suppress_health_check=list(HealthCheck))


@pytest.fixture(autouse=True, scope="module")
def _record_cap() -> Iterator[None]:
    with mock.patch.dict(os.environ, {"SHIPSIM_MAX_RECORD_GIB": "0.25"}):
        yield


# ---- the property ---------------------------------------------------------------------------
def run_cli(argv: list[str]) -> tuple[int, str, str, list[Result]]:
    """``shipsim ARGV`` in-process: exit status, stdout, stderr and the Results whose
    metrics were computed. Any exception escaping (a traceback for a user) fails the test."""
    out, err = io.StringIO(), io.StringIO()
    results: list[Result] = []
    real = Result.metrics

    def spy(self: Result) -> dict[str, Any]:
        results.append(self)
        return real(self)

    with mock.patch.object(Result, "metrics", spy), contextlib.redirect_stdout(out), \
            contextlib.redirect_stderr(err):
        try:
            rc = cli.main(argv)
        except SystemExit as exc:  # argparse: not a number, unknown choice
            rc = int(exc.code or 0)
    return rc, out.getvalue(), err.getvalue(), results


def assert_clear(argv: list[str]) -> tuple[int, str]:
    """A clear error or a valid run (see the module docstring); returns (status, stdout)."""
    rc, out, err, results = run_cli(argv)
    assert "Traceback" not in out + err, (argv, err)
    assert rc in (0, 2), (argv, rc, err)
    if rc == 2:
        errors = [ln for ln in err.splitlines() if "error:" in ln]
        assert len(errors) == 1, (argv, err)
        if errors[0].startswith("shipsim: error: "):  # ours: one line, notes and warnings
            lines = [ln for ln in err.splitlines()  # (about the input, before it) aside
                     if not ln.startswith(("note:", "shipsim: warning:"))]
            assert lines == errors, (argv, err)
        else:  # argparse's usage error (a value that is not a number, a bad choice)
            assert "usage:" in err, (argv, err)
        return rc, out
    for res in results:
        assert_no_verdict_on_nonsense(res, argv)
    return rc, out


def assert_no_verdict_on_nonsense(res: Result, what: Any) -> None:
    metrics = res.metrics()
    imo = metrics.get("imo") or {}
    if not imo:
        return
    u = res["u"]
    for name in ("x", "y", "u", "v", "r", "psi"):
        assert np.all(np.isfinite(res[name])), (what, name)
    assert u[0] > 0.0, (what, "verdict with the ship not moving ahead at the execute")
    for key, entry in imo.items():
        if entry["pass"] is None:  # the run did not reach the quantity: no verdict, no value
            assert entry["value"] is None and entry["margin"] is None, (what, key)
            continue
        assert isinstance(entry["pass"], bool), (what, key)
        assert math.isfinite(entry["value"]) and math.isfinite(entry["limit"]), (what, key)


# ---- TOML files -------------------------------------------------------------------------------
def _key(k: str) -> str:
    return k if k and all(c.isalnum() or c in "_-" for c in k) else json.dumps(k)


def _value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf") if math.isinf(v) \
            else repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + "}"
    if isinstance(v, list):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    raise TypeError(type(v))


def dumps_toml(d: dict[str, Any], prefix: tuple[str, ...] = ()) -> str:
    """A small TOML writer for the fuzz (tables, arrays of tables, inline values)."""
    lines: list[str] = []
    tables: list[tuple[str, Any]] = []
    for k, v in d.items():
        if isinstance(v, dict) or (isinstance(v, list) and v and
                                   all(isinstance(x, dict) for x in v)):
            tables.append((k, v))
        else:
            lines.append(f"{_key(k)} = {_value(v)}")
    for k, v in tables:
        path = ".".join(_key(p) for p in (*prefix, k))
        for item in (v if isinstance(v, list) else [v]):
            lines.append(f"[[{path}]]" if isinstance(v, list) else f"[{path}]")
            lines.append(dumps_toml(item, (*prefix, k)))
    return "\n".join(lines)


def _leaves(d: Any, path: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    out: list[tuple[Any, ...]] = [path] if path else []
    if isinstance(d, dict):
        for k, v in d.items():
            out += _leaves(v, (*path, k))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            out += _leaves(v, (*path, i))
    return out


_ODD_VALUES = st.one_of(_NUMBER, st.integers(-10**20, 10**20), st.booleans(),
                        st.sampled_from(["", "x", "turning_circle", "kvlcc2", "speed", "nan"]),
                        st.lists(_NUMBER, max_size=3), st.just({}), st.just([]),
                        st.just({"law": "speed", "speed_kn": 0.0}))


@st.composite
def mutated(draw: Callable[..., Any], base: dict[str, Any]) -> dict[str, Any]:
    """``base`` with one to three mutations: a value replaced (numbers from NASTY and the
    float range, other types), a key removed, a key renamed, an unknown key added."""
    d = json.loads(json.dumps(base))
    for _ in range(draw(st.integers(1, 3))):
        paths = _leaves(d)
        if not paths:
            break
        path = draw(st.sampled_from(paths))
        parent: Any = d
        for p in path[:-1]:
            parent = parent[p]
        last = path[-1]
        op = draw(st.sampled_from(["number", "number", "number", "value", "delete", "rename",
                                   "scale"]))
        if op == "number":
            parent[last] = draw(_NUMBER)
        elif op == "scale" and isinstance(parent[last], int | float) and \
                not isinstance(parent[last], bool):
            parent[last] = parent[last] * draw(st.sampled_from([-1, 0, 1e-3, 10, 1e3, 1e9]))
        elif op == "value":
            parent[last] = draw(_ODD_VALUES)
        elif op == "delete" and isinstance(parent, dict):
            del parent[last]
        elif op == "rename" and isinstance(parent, dict):
            parent[f"{last}_x"] = parent.pop(last)
    return d


def _write(text: str, suffix: str = ".toml") -> Path:
    folder = Path(tempfile.mkdtemp(prefix="shipsim-fuzz-"))
    path = folder / f"case{next(_COUNTER)}{suffix}"
    path.write_text(text)
    return path


def _load_toml(path: Path) -> dict[str, Any]:
    with open(path, "rb") as f:
        return tomllib.load(f)


def _json_safe(d: Any) -> Any:
    return json.loads(json.dumps(d, default=str))


# ---- vessel files ----------------------------------------------------------------------------
VESSELS = {name: _json_safe(_load_toml(VESSEL_DATA / f"{name}.toml"))
           for name in ("kvlcc2", "mariner", "kcs")}


def _vessel_case(data: st.DataObject) -> None:
    name = data.draw(st.sampled_from(sorted(VESSELS)))
    path = _write(dumps_toml(data.draw(mutated(VESSELS[name]))))
    rc, _ = assert_clear(["vessel", "check", str(path)])
    if rc == 0:  # accepted: a turning circle is a clear error or a valid run
        assert_clear(["turning-circle", "--vessel", str(path), "--json"])


@given(st.data())
@_settings(20)
def test_fuzz_vessel_files(data: st.DataObject) -> None:
    _vessel_case(data)


@pytest.mark.slow
@given(st.data())
@_settings(400)
def test_fuzz_vessel_files_slow(data: st.DataObject) -> None:
    _vessel_case(data)


# ---- CLI arguments ---------------------------------------------------------------------------
_PAIR = st.tuples(_TEXT_NUMBER, _TEXT_NUMBER).map(lambda p: f"{p[0]}:{p[1]}")
_COMMON = {"--speed": _TEXT_NUMBER, "--rpm": _TEXT_NUMBER, "--dt": _TEXT_NUMBER,
           "--wind": _PAIR, "--current": _PAIR}
_COMMANDS: dict[str, dict[str, Any]] = {
    "turning-circle": {**_COMMON, "--rudder": _TEXT_NUMBER},
    "zigzag": {**_COMMON, "--rudder": _TEXT_NUMBER, "--heading": _TEXT_NUMBER},
    "acceleration": {**_COMMON, "--duration": _TEXT_NUMBER, "--to-fraction": _TEXT_NUMBER,
                     "--to-rpm": _TEXT_NUMBER},
    "crash-stop": {**_COMMON, "--astern-fraction": _TEXT_NUMBER},
    "backing": {"--dt": _TEXT_NUMBER, "--duration": _TEXT_NUMBER,
                "--astern-rpm": _TEXT_NUMBER},
    "steady": {"--speed": _TEXT_NUMBER, "--fuel": _TEXT_NUMBER},
}


@st.composite
def cli_argv(draw: Callable[..., Any]) -> list[str]:
    command = draw(st.sampled_from(sorted(_COMMANDS)))
    vessel = draw(st.sampled_from(["kvlcc2", "mariner", "kcs", "destroyer", "kvlcc2-model"]))
    options = draw(st.fixed_dictionaries({}, optional=_COMMANDS[command]))
    argv = [command, "--vessel", vessel]
    for flag, value in options.items():
        argv.append(f"{flag}={value}")  # '=' keeps '-1' a value, not an option
    if command != "backing" and draw(st.booleans()):
        argv.append("--json")
    return argv


@given(cli_argv())
@_settings(30)
def test_fuzz_cli_arguments(argv: list[str]) -> None:
    assert_clear(argv)


@pytest.mark.slow
@given(cli_argv())
@_settings(600)
def test_fuzz_cli_arguments_slow(argv: list[str]) -> None:
    assert_clear(argv)


# ---- scenario and study files ----------------------------------------------------------------
SCENARIOS = [_json_safe(_load_toml(p)) for p in sorted((ROOT / "examples/scenarios").glob(
    "*.toml"))]
STUDIES = [_json_safe(_load_toml(p)) for p in sorted((ROOT / "examples/studies").glob(
    "*.toml"))]


def _scenario_case(data: st.DataObject) -> None:
    base = data.draw(st.sampled_from(SCENARIOS))
    d = data.draw(mutated(base))
    for step in d.get("step", []) if isinstance(d.get("step"), list) else []:
        # keep a valid run short: at most 120 s a step (a mutated duration stays as drawn)
        if isinstance(step, dict) and step.get("duration_s") == 900.0:
            step["duration_s"] = 120.0
    assert_clear(["run", str(_write(dumps_toml(d))), "--json"])


@given(st.data())
@_settings(10)
def test_fuzz_scenario_files(data: st.DataObject) -> None:
    _scenario_case(data)


@pytest.mark.slow
@given(st.data())
@_settings(150)
def test_fuzz_scenario_files_slow(data: st.DataObject) -> None:
    _scenario_case(data)


def _study_case(data: st.DataObject) -> None:
    """A study file is loaded and checked (running one is a multi-process job; the checks
    are what stands between a bad file and that job)."""
    d = data.draw(mutated(data.draw(st.sampled_from(STUDIES))))
    path = _write(dumps_toml(d))
    try:
        study = load_study(path)
    except ShipsimError as exc:
        line = exc.one_line()
        assert line and "\n" not in line and "Traceback" not in line
        return
    assert study is not None


@given(st.data())
@_settings(20)
def test_fuzz_study_files(data: st.DataObject) -> None:
    _study_case(data)


@pytest.mark.slow
@given(st.data())
@_settings(400)
def test_fuzz_study_files_slow(data: st.DataObject) -> None:
    _study_case(data)


# ---- console frames --------------------------------------------------------------------------
@pytest.fixture(scope="module")
def console(tmp_path_factory: pytest.TempPathFactory) -> ConsoleRunner:
    return ConsoleRunner("kvlcc2-model", paused=True,
                         record_dir=tmp_path_factory.mktemp("recordings"))


_KINDS = ["rudder", "engine", "autopilot", "thruster", "wind", "current", "run", "speedup",
          "record", "bogus"]
_FIELDS = ["order", "rate", "fuel_flow", "engaged", "heading", "index", "thrust", "speed",
           "direction", "action", "factor", "id", "extra"]
_JSON = st.recursive(st.none() | st.booleans() | _NUMBER | st.text(max_size=8),
                     lambda c: st.lists(c, max_size=3) | st.dictionaries(st.text(max_size=6),
                                                                         c, max_size=3),
                     max_leaves=8)
_ORDER = st.fixed_dictionaries(
    {"type": st.sampled_from(_KINDS)},
    optional={f: st.one_of(_NUMBER, st.sampled_from(["start", "stop", "pause", ""]),
                           st.booleans(), st.integers(-3, 10), _JSON) for f in _FIELDS})


def _frame(order: Any) -> str:
    return json.dumps(order)  # NaN and Infinity literals included: the decoder refuses them


_FRAMES = st.one_of(_ORDER.map(_frame), _JSON.map(_frame), st.text(max_size=60),
                    st.binary(max_size=40))


def _console_case(r: ConsoleRunner, frame: str | bytes) -> None:
    reply = r.handle(frame)
    assert reply["type"] in ("ack", "error", "unavailable", "recorded"), reply
    json.dumps(reply, allow_nan=False)
    if reply["type"] == "error":
        assert reply["errors"] and all(isinstance(e, str) for e in reply["errors"])
    assert np.all(np.isfinite(r.state)) and r.fault is None
    assert abs(r.orders.rudder) <= r.max_rudder and 0.0 <= r.orders.rate <= r.max_rate
    json.dumps(r.snapshot(), allow_nan=False)
    if not r.paused:
        r.set_paused(True)


@given(_FRAMES)
@_settings(30)
def test_fuzz_console_frames(console: ConsoleRunner, frame: str | bytes) -> None:
    _console_case(console, frame)


@pytest.mark.slow
@given(_FRAMES)
@_settings(1000)
def test_fuzz_console_frames_slow(console: ConsoleRunner, frame: str | bytes) -> None:
    _console_case(console, frame)
