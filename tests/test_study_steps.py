"""study.steps.default_steps: a vessel's default RK4 steps for many speeds at once must be the
single runs' steps (BoundModel.default_step) bit for bit, so a study's cases stay identical to
their single runs; when the single-run step differs, the study follows it."""

from __future__ import annotations

import numpy as np
import pytest

from shipsim.engine.core import BoundModel, bind, self_propulsion_rates
from shipsim.study.steps import _batch, default_steps
from shipsim.vessel import load_vessel


@pytest.mark.parametrize("name", ["research-vessel", "son-nomoto-container", "destroyer",
                                  "kvlcc2"])
def test_default_steps_equal_single_runs(name: str) -> None:
    """Thrusters (research vessel), a lag steering gear (container ship), a plant (destroyer,
    single-run path) and no fast state (KVLCC2); speeds from rest (the U_0 point) to beyond
    what the propeller holds (no steady point)."""
    m = bind(load_vessel(name))
    U0 = float(m.vessel.U_0)
    U = np.concatenate([np.linspace(0.4 * U0, 1.2 * U0, 25), [0.0, 1e-3 * U0, 3.0 * U0]])
    rates, _ = self_propulsion_rates([m] * U.size, U)
    ref = np.array([m.default_step(float(u)) for u in U])
    got = default_steps(m, U, rates)
    assert np.array_equal(got, ref)
    assert np.all((got > 0.0) & (got <= m.vessel.L_pp / U0 / 10.0))  # never above L/U_0/10


def test_study_follows_a_changed_single_run_step(monkeypatch: pytest.MonkeyPatch) -> None:
    """If BoundModel.default_step no longer matches the batch computation (the first speed is
    checked), every speed takes the single-run step."""
    m = bind(load_vessel("research-vessel"))
    U = np.linspace(4.0, 6.0, 5)
    rates, _ = self_propulsion_rates([m] * U.size, U)
    monkeypatch.setattr(BoundModel, "default_step", lambda self, u: 0.01 * u)
    assert np.array_equal(default_steps(m, U, rates), 0.01 * U)


@pytest.mark.parametrize("name", ["research-vessel", "son-nomoto-container"])
def test_batch_path_itself_matches(name: str) -> None:
    """The batch computation itself (not its fallback) gives the single-run steps: if this
    fails, BoundModel.fastest_mode or default_step changed and study/steps.py must follow it
    (until then studies of these vessels quietly take the slower single-run method)."""
    m = bind(load_vessel(name))
    U = np.linspace(0.5, 1.1, 7) * float(m.vessel.U_0)
    rates, _ = self_propulsion_rates([m] * U.size, U)
    assert np.array_equal(_batch(m, U, rates), [m.default_step(float(u)) for u in U])
