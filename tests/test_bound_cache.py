"""Repeated runs of one vessel bind it once (simulation._bound, issue 14: the Python part of
``shipsim.simulate("kvlcc2", ...)``): the same vessel object in the same environment shares
one BoundModel; another environment, another formulation or another vessel object gets its
own, and a shared model gives the same run as a fresh bind. The store of that cache and of
the engine's fastest-mode memo (shipsim._memo.BoundedMemo) is bounded and thread-safe."""

from __future__ import annotations

import math
import threading

import numpy as np
import pytest

import shipsim
from shipsim import simulation
from shipsim._memo import BoundedMemo
from shipsim.engine.core import bind
from shipsim.environment import Environment


def test_the_same_vessel_and_environment_share_one_bound_model() -> None:
    man = shipsim.turning_circle(rudder=math.radians(35.0), duration=200.0)
    v = shipsim.load_vessel("kvlcc2")
    a, b = shipsim.Simulation(v, man), shipsim.Simulation("kvlcc2", man)
    assert a.model is b.model  # load_vessel by name gives the same (memoised) vessel
    windy = shipsim.Simulation(v, man, environment=Environment(current_speed=0.5))
    assert windy.model is not a.model
    assert not np.array_equal(windy.model.P, a.model.P)  # the current is packed
    other = shipsim.load_vessel("kvlcc2", formulation="large_drift") if (
        "large_drift" in v.formulations) else shipsim.load_vessel("kcs")
    assert shipsim.Simulation(other, man).model is not a.model
    fresh = bind(v, a.environment)
    np.testing.assert_array_equal(fresh.P, a.model.P)
    assert len(simulation._BOUND) <= simulation.BOUND_CACHE_SIZE


def test_the_memo_keeps_the_newest_entries_up_to_its_size() -> None:
    """BoundedMemo (the store of both per-process caches): at most ``size`` entries, the
    oldest dropped first; putting a key again keeps one entry for it."""
    memo: BoundedMemo[int, int] = BoundedMemo(3)
    for k in range(5):
        memo.put(k, 10 * k)
    assert len(memo) == 3
    assert memo.get(0) is None and memo.get(1) is None and memo.get(4) == 40
    memo.put(4, 41)
    assert len(memo) == 3 and memo.get(4) == 41 and memo.get(2) == 20
    with pytest.raises(ValueError, match="at least 1"):
        BoundedMemo(0)


def test_the_memo_is_safe_across_threads() -> None:
    """Eight threads putting 2,000 distinct keys each into a memo of 50 (what a study on
    threads or the console's server can do to the caches): no error, never more than 50."""
    memo: BoundedMemo[tuple[int, int], int] = BoundedMemo(50)
    errors: list[BaseException] = []

    def work(t: int) -> None:
        try:
            for k in range(2000):
                memo.put((t, k), k)
                memo.get((t, k - 1))
        except BaseException as exc:  # noqa: BLE001 (collected for the assertion)
            errors.append(exc)

    threads = [threading.Thread(target=work, args=(t,)) for t in range(8)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert errors == [] and len(memo) == 50
