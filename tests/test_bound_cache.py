"""Repeated runs of one vessel bind it once (simulation._bound, issue 14: the Python part of
``shipsim.simulate("kvlcc2", ...)``): the same vessel object in the same environment shares
one BoundModel; another environment, another formulation or another vessel object gets its
own, and a shared model gives the same run as a fresh bind."""

from __future__ import annotations

import math

import numpy as np

import shipsim
from shipsim import simulation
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
