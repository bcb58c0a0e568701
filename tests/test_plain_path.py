"""The plain-vessel fast path of the engine (engine.rhs.is_plain, derivatives_plain, and the
kernel's run_protocol_plain with its _rk4_plain; issue 14 item 5) gives bit-identical results
to the general path, and is chosen only for vessels whose every model-code test it leaves out
has the plain answer.

Expected values: the general path itself (the fast path is the same code with the code tests
decided at compile time, so equality is exact, not within a tolerance)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import shipsim
from shipsim.engine import kernel as K
from shipsim.engine import layout as Lo
from shipsim.engine.rhs import derivatives, derivatives_plain, is_plain
from shipsim.engine.state import I_DELTA, I_N, N_STATE
from shipsim.environment import Environment

PLAIN = Path(__file__).parent / "data" / "kvlcc2-mmg.toml"


@pytest.fixture(scope="module")
def plain_run() -> tuple[shipsim.Simulation, np.ndarray]:
    """The plain MMG KVLCC2's 35 deg turn and 20/20 zig-zag: states along both."""
    vessel = shipsim.load_vessel(PLAIN)
    turn = shipsim.Simulation(vessel, shipsim.turning_circle(rudder=math.radians(35.0),
                                                             duration=600.0))
    zz = shipsim.Simulation(vessel, shipsim.zigzag(rudder=math.radians(20.0),
                                                   heading=math.radians(20.0)))
    states = np.concatenate([turn.run_raw().states, zz.run_raw().states])
    return turn, states


def _controls(P: np.ndarray, s: np.ndarray) -> list[np.ndarray]:
    """Step controls the protocol loop sets: rudder at rest, ramping either way (order 35
    deg to either side), the propeller rate ramping up and down."""
    out = []
    for dd, order, dn in ((0.0, s[I_DELTA], 0.0), (P[Lo.P_DRATE], 0.6, 0.0),
                          (-P[Lo.P_DRATE], -0.6, 0.01), (0.0, s[I_DELTA], -0.02)):
        c = np.zeros(Lo.N_CTRL)
        c[Lo.C_DDELTA], c[Lo.C_DORD], c[Lo.C_DENG] = dd, order, dn
        out.append(c)
    return out


def test_the_plain_fixture_takes_the_fast_path(plain_run: tuple) -> None:
    sim, _ = plain_run
    assert is_plain(sim.model.P)


@pytest.mark.parametrize("man", [
    shipsim.turning_circle(rudder=math.radians(35.0), side="port", duration=900.0),
    shipsim.zigzag(rudder=math.radians(10.0), heading=math.radians(10.0)),
    shipsim.turning_circle(rudder=math.radians(20.0)),  # ends on a located heading event
], ids=["turn", "zigzag", "event"])
def test_fast_loop_equals_the_general_loop(man: shipsim.Manoeuvre) -> None:
    """run_protocol_plain (what integrate runs for the fixture) and the general run_protocol
    record the same times, states, steps, orders and step ends, bit for bit."""
    sim = shipsim.Simulation(shipsim.load_vessel(PLAIN), man)
    si, sf = sim._protocol
    runs = []
    for fn in (K.run_protocol, K.run_protocol_plain):
        cap = sim._capacity
        bufs = (np.empty(cap), np.empty((cap, N_STATE)), np.empty(cap, dtype=np.int64),
                np.empty((cap, Lo.N_ORD)), np.full(si.shape[0], np.nan),
                np.zeros(si.shape[0], dtype=np.int64))
        status, k = fn(sim.approach_state, 0.0, sim.model.P, sim.dt, si, sf, *bufs)
        runs.append((status, k, [b[:k] for b in bufs[:4]], bufs[4], bufs[5]))
    (st_g, k_g, rec_g, end_g, flag_g), (st_p, k_p, rec_p, end_p, flag_p) = runs
    assert st_g == st_p == Lo.ST_OK and k_g == k_p > 100
    assert all(np.array_equal(a, b) for a, b in zip(rec_g, rec_p, strict=True))
    assert np.array_equal(end_g, end_p) and np.array_equal(flag_g, flag_p)


def test_fast_rhs_equals_the_general_one(plain_run: tuple) -> None:
    """derivatives_plain == derivatives, bit for bit, at every state of both runs."""
    sim, states = plain_run
    P = sim.model.P
    ds_g = np.empty(N_STATE)
    ds_p = np.empty(N_STATE)
    for s in states:
        for c in _controls(P, s):
            derivatives(s, P, c, ds_g, np.empty(0))
            derivatives_plain(s, P, c, ds_p)
            assert np.array_equal(ds_g, ds_p)


def _one_step(rudder: float, rate: float, duration: float) -> tuple[np.ndarray, np.ndarray]:
    """A one-step protocol: rudder and propeller-rate orders held for ``duration`` [s]."""
    si = np.zeros((1, Lo.N_SI), dtype=np.int64)
    si[0, Lo.S_RUDDER_LAW] = si[0, Lo.S_ENGINE_LAW] = Lo.LAW_FIXED
    si[0, Lo.S_ENGINE2_LAW] = Lo.ENG2_SAME
    si[0, Lo.S_STOP] = Lo.STOP_TIME
    sf = np.zeros((1, Lo.N_SF))
    sf[0, Lo.S_RUD_P0], sf[0, Lo.S_ENG_P0], sf[0, Lo.S_MAX_DURATION] = rudder, rate, duration
    return si, sf


def test_fast_step_equals_the_general_step(plain_run: tuple) -> None:
    """The plain loop's step (_rk4_plain, which writes only the moved states) equals the
    general loop's rk4, bit for bit, from every third state of both runs: one step of 0.3 s,
    the default step and 20 s, with the rudder at rest or ramping to 0.6 rad either side and
    the propeller rate held or ramping up and down (a ramp that ends inside the step splits
    it, in both loops alike)."""
    sim, states = plain_run
    P = sim.model.P
    for s in states[::3]:
        for rudder, dn in ((s[I_DELTA], 0.0), (0.6, 0.0), (-0.6, 0.01), (s[I_DELTA], -0.02)):
            for h in (0.3, sim.dt, 20.0):
                si, sf = _one_step(rudder, s[I_N] + dn * h, h)
                recs = []
                for fn in (K.run_protocol, K.run_protocol_plain):
                    bufs = (np.empty(8), np.empty((8, N_STATE)), np.empty(8, dtype=np.int64),
                            np.empty((8, Lo.N_ORD)), np.full(1, np.nan),
                            np.zeros(1, dtype=np.int64))
                    status, k = fn(s.copy(), 10.0, P, h, si, sf, *bufs)
                    assert status == Lo.ST_OK and k >= 2
                    recs.append(bufs[1][:k])
                assert np.array_equal(recs[0], recs[1])
    assert np.all(states[:, I_N] > 0.0)  # the runs had a turning propeller throughout


@pytest.mark.parametrize("name", ["kvlcc2", "kvlcc2-model", "kcs", "esso-osaka", "destroyer",
                                  "mariner", "research-vessel", "son-nomoto-container"])
def test_vessels_with_more_take_the_general_path(name: str) -> None:
    """Every built-in vessel has something the plain path leaves out (harbour or Taylor hull,
    four-quadrant propeller or reversing force, twin screws, thrusters, roll, a plant)."""
    assert not is_plain(shipsim.bind(shipsim.load_vessel(name)).P)


def test_a_current_takes_the_general_path() -> None:
    vessel = shipsim.load_vessel(PLAIN)
    assert is_plain(shipsim.bind(vessel).P)
    assert not is_plain(shipsim.bind(vessel, Environment(current_speed=0.5)).P)
