"""The first run's compile notice (issue 14, item 7): one line on stderr when the engine's
compile cache is empty, nothing when it is filled, and on a terminal a status line of the
compile's progress that is erased when the compile ends."""

from __future__ import annotations

import io
import os
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

from shipsim.models._jit import COLD_COMPILE_S, CompileProgress


def _import_stderr(cache: Path) -> str:
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache)}
    done = subprocess.run([sys.executable, "-c", "import shipsim.models._jit"],
                          capture_output=True, text=True, env=env, timeout=120)
    assert done.returncode == 0, done.stderr
    return done.stderr


def test_notice_only_when_the_cache_is_empty(tmp_path: Path) -> None:
    cold = _import_stderr(tmp_path)
    assert cold.strip() == f"shipsim: compiling the engine (once, about {COLD_COMPILE_S} s)"
    (tmp_path / "x.nbi").write_bytes(b"")  # numba's index file of a compiled entry
    assert _import_stderr(tmp_path) == ""


def _event(module: str, name: str) -> SimpleNamespace:
    func = SimpleNamespace(__module__=module, __qualname__=name)
    return SimpleNamespace(data={"dispatcher": SimpleNamespace(py_func=func)})


def test_progress_names_the_function_and_erases_itself() -> None:
    out = io.StringIO()
    bar = CompileProgress(out)
    outer, inner = _event("shipsim.engine.kernel", "run_protocol"), _event(
        "shipsim.engine.step", "rk4")
    bar.on_start(outer)
    bar.on_start(inner)
    bar.on_end(inner)
    assert "engine.step.rk4" in out.getvalue()
    assert not out.getvalue().endswith("\r\x1b[K")  # still compiling the outer function
    bar.on_end(outer)
    assert bar.done == 2 and bar.depth == 0
    assert out.getvalue().endswith("\r\x1b[K")  # the status line erased
    bar.on_start(_event("numpy.core", "other"))  # another package's compile: not shown
    assert bar.depth == 0


def test_every_entry_point_hands_the_engine_read_only_parameters() -> None:
    """numba compiles once per argument type and a writable array is another type than a
    read-only one: a single run (BoundModel.P), a batch or study chunk and the batch of
    self-propulsion roots all pass P read-only, so that a study after a run reuses the run's
    compiled engine instead of compiling it again (issue 14, item 7; the cold compile of a
    run and then a 40-case study took 86 s of CPU more before)."""
    import math

    import shipsim
    from shipsim.engine.bind import stack_parameters
    from shipsim.engine.core import bind
    from shipsim.study import ManoeuvreSpec, Sample, Scenario, Study, Uniform
    from shipsim.study.execute import prepare

    model = bind(shipsim.load_vessel("kvlcc2"))
    assert not model.P.flags.writeable
    assert not stack_parameters([model.P, model.P]).flags.writeable
    study = Study(name="t", scenario=Scenario(vessel="kvlcc2", manoeuvre=ManoeuvreSpec(
        kind="turning_circle", options={"rudder": math.radians(35.0), "duration": 300.0})),
        sample=Sample(n=3, seed=1, distributions={"speed": Uniform(low=7.0, high=8.0)}))
    cases = study.cases()
    batch = prepare(study, 0, 0, cases.names, cases.values)
    assert batch.ok.size == 3 and not batch.P.flags.writeable
