"""Guided blocks of a study chunk (shipsim.study._blocks) and the record buffers reused across
chunks: every case is computed exactly once, and the metrics do not depend on the number of
cores or on the buffer a case was integrated into (the same kernel on the same inputs)."""

from __future__ import annotations

import math
import threading

import numpy as np
import pytest

from shipsim.study import ManoeuvreSpec, Output, Sample, Scenario, Study, Uniform
from shipsim.study._blocks import MIN_BLOCK, run_blocks
from shipsim.study._reduce import N_GENERIC
from shipsim.study.execute import execute, prepare
from shipsim.units import knots_to_ms


@pytest.mark.parametrize(("n", "threads"), [(0, 2), (5, 2), (100, 2), (101, 3), (7, 1)])
def test_blocks_cover_every_case_once(n: int, threads: int) -> None:
    seen = np.zeros(n, dtype=int)
    sizes: list[int] = []
    lock = threading.Lock()

    def work(a: int, b: int) -> None:
        with lock:
            seen[a:b] += 1
            sizes.append(b - a)

    run_blocks(n, threads, work)
    assert np.all(seen == 1)
    if threads > 1 and n >= 2 * MIN_BLOCK:  # shared: guided blocks, none below MIN_BLOCK
        assert len(sizes) > threads
        assert sum(size < MIN_BLOCK for size in sizes) <= 1  # only the last one taken
        assert max(sizes) <= math.ceil(n / (2 * threads))


def test_block_error_reaches_the_caller() -> None:
    def work(a: int, b: int) -> None:
        if a <= 50 < b:
            raise ValueError("case 50")

    with pytest.raises(ValueError, match="case 50"):
        run_blocks(100, 2, work)


def _study(n: int) -> Study:
    man = ManoeuvreSpec(kind="turning_circle", options={"rudder": math.radians(35.0),
                                                        "duration": 400.0})
    return Study(name="blocks", scenario=Scenario(vessel="kvlcc2", manoeuvre=man),
                 sample=Sample(n=n, seed=3, distributions={"speed": Uniform(
                     low=knots_to_ms(14.0), high=knots_to_ms(16.0))}),
                 output=Output(chunk_size=n))


def test_metrics_independent_of_cores_and_buffers() -> None:
    """One chunk on 1 and on 2 cores, and a smaller chunk after a larger one (the smaller is
    integrated into the larger, reused buffer): bit-identical metrics, steps and status."""
    study = _study(24)
    ct = study.cases()
    batch = prepare(study, 0, 0, ct.names, ct.values)
    one = execute(study, batch, threads=1)
    two = execute(study, batch, threads=2)
    assert np.array_equal(one.metrics, two.metrics, equal_nan=True)
    assert np.array_equal(one.status, two.status) and np.all(one.status == 0)
    assert np.all(np.isfinite(one.metrics[:, :N_GENERIC]))  # every case ran
    part = execute(study, prepare(study, 0, 0, ct.names, ct.values[:9]), threads=2)
    assert np.array_equal(part.metrics, one.metrics[:9], equal_nan=True)
    assert np.array_equal(part.dt, one.dt[:9])
