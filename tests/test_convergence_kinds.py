"""Every manoeuvre kind the standard factories build, on every built-in vessel that has the
capabilities it needs, is converged at the default step: halving it changes every float
metric by less than 0.1 % (issue 14 item 4). The turning circle and the zig-zags are checked
in tests/test_convergence.py; these are the others. A kind a vessel cannot run (no reversing
gear, no thrusters, a plant without rate orders) is skipped with the engine's own reason.

Floors: a metric that is zero by symmetry (the lateral deviation of a straight stop) is
compared absolutely at 1e-6 of its unit; a heading deviation at 5e-3 deg. The backing
manoeuvre from rest needs that floor: its heading deviation after one ship length is a
fraction of a degree (0.23 deg for the esso-osaka) and moves by 0.002 deg on halving the
step, converging at third order (0.0021, 0.0004, 0.00005 deg on further halvings)."""

from __future__ import annotations

import math
from collections.abc import Callable

import pytest

import shipsim
from shipsim.errors import CapabilityError
from shipsim.simulation import SolverOptions

VESSELS = sorted(shipsim.builtin_vessels())


def _kinds(v: shipsim.Vessel) -> dict[str, Callable[[], shipsim.Manoeuvre]]:
    lim = float(v.rudder["max_angle"])
    plant = v.machinery is not None

    def rud(deg: float) -> float:
        return min(math.radians(deg), lim)

    return {
        "crash_stop": lambda: shipsim.stopping(),
        "deceleration": lambda: (
            shipsim.acceleration(engine=shipsim.FuelOrder(flow=0.0), duration=600.0) if plant
            else shipsim.acceleration(to_fraction=0.5)),
        "acceleration": lambda: (
            shipsim.acceleration(engine=shipsim.FuelOrder(fraction=1.0), duration=600.0)
            if plant else shipsim.acceleration(to_fraction=1.3)),
        "pull_out": lambda: shipsim.pull_out(rudder=rud(20.0)),
        "direct_spiral": lambda: shipsim.direct_spiral(
            angles=tuple(rud(a) * (1 if a >= 0 else -1) for a in (10.0, 5.0, 0.0))
            + tuple(-rud(a) for a in (5.0, 10.0))),
        "reverse_spiral": lambda: shipsim.reverse_spiral(),
        "lateral_shift": lambda: shipsim.lateral_shift(),
        "backing": lambda: shipsim.backing(),
        "short_turn": lambda: shipsim.short_turn(),
        "azimuth": lambda: shipsim.azimuth_manoeuvre(),
    }


KINDS = list(_kinds(shipsim.load_vessel("kvlcc2")))


def _floats(m: dict) -> dict[str, float]:
    out: dict[str, float] = {}
    for k, v in m.items():
        if isinstance(v, float) and math.isfinite(v):
            out[k] = v
        elif isinstance(v, dict):  # nested tables (time_to_kn, plant figures)
            out |= {f"{k}.{kk}": vv for kk, vv in _floats(v).items()}
    return out


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("name", VESSELS)
def test_every_kind_converged_on_halving_the_default_step(name: str, kind: str) -> None:
    make = _kinds(shipsim.load_vessel(name))[kind]
    try:
        man = make()
        sim = shipsim.Simulation(name, man)
        full = _floats(sim.run().metrics())
    except CapabilityError as exc:
        pytest.skip(str(exc))
    half = _floats(shipsim.Simulation(name, man, options=SolverOptions(dt=sim.dt / 2))
                   .run().metrics())
    assert full.keys() == half.keys()
    for key, value in full.items():
        floor = 5e-3 if key.endswith("_deg") else 1e-6
        assert abs(value - half[key]) <= max(1e-3 * abs(half[key]), floor), (key, value,
                                                                             half[key])
