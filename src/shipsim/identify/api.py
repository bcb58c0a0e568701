"""``shipsim.identify``: fit freed coefficients of a vessel to free-running records.

    import shipsim
    from shipsim.identify import read_run
    fit = shipsim.identify("start.toml", [read_run("zz10.csv"), read_run("zz20.csv")],
                           free=["Y_v", "Y_r", "N_v", "N_r"])
    fit.coefficients["N_r"]   # {"value": ..., "start": ..., "uncertainty": ...}
    fit.write_toml("fitted.toml")

See docs/identification.md for the methods and a worked example.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from shipsim.errors import ShipsimError
from shipsim.identify.replay import FreeCoefficient, resolve_free, vessel_with
from shipsim.identify.runs import Run, read_run
from shipsim.vessel.loader import Vessel, load_vessel

__all__ = ["METHODS", "Identification", "identify"]

METHODS = ("output-error", "regression")


@dataclass(frozen=True)
class Identification:
    """The outcome of :func:`identify`: the fitted vessel and the statistics of the fit."""

    method: str
    start: Vessel
    vessel: Vessel
    free: tuple[FreeCoefficient, ...]
    values: np.ndarray
    uncertainty_jacobian: np.ndarray
    uncertainty_bootstrap: np.ndarray | None
    covariance: np.ndarray
    condition_number: float
    runs: tuple[dict[str, Any], ...]
    residual_rms: dict[str, float]
    details: dict[str, Any] = field(default_factory=dict)
    validation: tuple[dict[str, Any], ...] = ()

    @property
    def uncertainty(self) -> np.ndarray:
        """Standard uncertainty of each coefficient: the larger of the Jacobian and the
        bootstrap estimates (the Jacobian's alone without a bootstrap)."""
        if self.uncertainty_bootstrap is None:
            return self.uncertainty_jacobian
        return np.maximum(self.uncertainty_jacobian, self.uncertainty_bootstrap)

    @property
    def coefficients(self) -> dict[str, dict[str, Any]]:
        out = {}
        for i, c in enumerate(self.free):
            out[c.name] = {
                "section": c.section, "value": float(self.values[i]), "start": c.start,
                "uncertainty": float(self.uncertainty[i]),
                "uncertainty_jacobian": float(self.uncertainty_jacobian[i]),
                "uncertainty_bootstrap": (None if self.uncertainty_bootstrap is None
                                          else float(self.uncertainty_bootstrap[i])),
                "unit": c.unit, "bounds": [c.lo, c.hi]}
        return out

    @property
    def correlations(self) -> dict[str, dict[str, float]]:
        sd = np.sqrt(np.maximum(np.diag(self.covariance), 1e-300))
        corr = self.covariance / np.outer(sd, sd)
        names = [c.name for c in self.free]
        return {a: {b: round(float(corr[i, j]), 4) for j, b in enumerate(names)}
                for i, a in enumerate(names)}

    def as_dict(self) -> dict[str, Any]:
        """The JSON report (``shipsim identify --json``)."""
        return {"method": self.method, "start": self.start.path,
                "coefficients": self.coefficients, "residual_rms": self.residual_rms,
                "runs": list(self.runs),
                "identifiability": {"condition_number": self.condition_number,
                                    "correlations": self.correlations},
                **self.details, "validation": list(self.validation)}

    def write_toml(self, path: str | Path) -> Path:
        """Write the fitted vessel file (see :func:`shipsim.identify.fitted.write_fitted`)."""
        from shipsim.identify.fitted import write_fitted

        return write_fitted(path, self)


def _load(vessel: str | Path | Vessel) -> Vessel:
    return vessel if isinstance(vessel, Vessel) else load_vessel(vessel)


def _runs(runs: Sequence[Run | str | Path]) -> list[Run]:
    out = [r if isinstance(r, Run) else read_run(r) for r in runs]
    if not out:
        raise ShipsimError("identify: no runs given")
    return out


def identify(vessel: str | Path | Vessel, runs: Sequence[Run | str | Path], *,
             free: Sequence[str], method: str = "output-error", bootstrap: int = 50,
             block_seconds: float = 30.0, seed: int = 0, refine_initial: bool = True,
             ridge: float | None = None,
             validate: Sequence[Run | str | Path] = ()) -> Identification:
    """Fit the coefficients ``free`` (names as in vessel files, e.g. ``Y_v``, or
    ``section.name``) of ``vessel`` (the start: a name, a file or a Vessel) to ``runs`` (run
    files or :class:`~shipsim.identify.runs.Run` s).

    ``method``: ``"output-error"`` (default; the trajectory misfit of the compiled engine) or
    ``"regression"`` (least squares on accelerations from smoothed records, ``ridge`` its
    Tikhonov weight, default chosen from the conditioning). ``bootstrap``: number of
    moving-block residual bootstrap replicates (0: the Jacobian's uncertainty only), blocks of
    ``block_seconds``; ``seed`` seeds them. ``refine_initial``: output error fits each run's
    initial x, y, psi, u, v, r with the coefficients. ``validate``: held-out runs replayed
    with the start and the fitted vessel (:func:`shipsim.identify.validate.validate`).
    """
    if method not in METHODS:
        raise ShipsimError(f"identify: method {method!r}; expected one of {', '.join(METHODS)}")
    if bootstrap < 0 or not (math.isfinite(block_seconds) and block_seconds > 0):
        raise ShipsimError("identify: bootstrap must be >= 0 and block_seconds > 0")
    start = _load(vessel)
    recs = _runs(runs)
    free_c = resolve_free(start, list(free))
    if not free_c:
        raise ShipsimError("identify: no coefficients freed (--free)")
    fit = (_fit_output_error(start, free_c, recs, bootstrap=bootstrap,
                             block_seconds=block_seconds, seed=seed,
                             refine_initial=refine_initial)
           if method == "output-error" else
           _fit_regression(start, free_c, recs, ridge=ridge, bootstrap=bootstrap,
                           block_seconds=block_seconds, seed=seed))
    values, sd_j, sd_b, cov, cond, residuals, details = fit
    fitted = vessel_with(start, free_c, values)
    if method == "regression":
        from shipsim.identify.output_error import fit_output_error

        replay = fit_output_error(fitted, [], recs, bootstrap=0)
        residuals = replay.residuals
    run_rows, rms = _residual_table(recs, residuals)
    ident = Identification(method=method, start=start, vessel=fitted, free=tuple(free_c),
                           values=np.asarray(values), uncertainty_jacobian=np.asarray(sd_j),
                           uncertainty_bootstrap=None if sd_b is None else np.asarray(sd_b),
                           covariance=np.asarray(cov), condition_number=cond,
                           runs=tuple(run_rows), residual_rms=rms, details=details)
    if validate:
        from dataclasses import replace

        from shipsim.identify.validate import validate as _validate

        rows = _validate(start, fitted, _runs(validate))
        ident = replace(ident, validation=tuple(rows))
    return ident


class _Fit(NamedTuple):
    """What either method gives :func:`identify`: the fitted values, their standard
    deviations (Jacobian or OLS; bootstrap, or None), covariance, condition number, the
    residuals per run (output error; empty for regression, replayed after) and details."""

    values: np.ndarray
    sd_jacobian: np.ndarray
    sd_bootstrap: np.ndarray | None
    covariance: np.ndarray
    condition_number: float
    residuals: list[np.ndarray]
    details: dict[str, Any]


def _fit_output_error(start: Vessel, free_c: list[FreeCoefficient], recs: list[Run], *,
                      bootstrap: int, block_seconds: float, seed: int,
                      refine_initial: bool) -> _Fit:
    """The output-error fit (shipsim.identify.output_error) with its optimizer, bootstrap
    and noise-estimate details."""
    from shipsim.identify.output_error import fit_output_error

    fit = fit_output_error(start, free_c, recs, bootstrap=bootstrap,
                           block_seconds=block_seconds, seed=seed,
                           refine_initial=refine_initial)
    details: dict[str, Any] = {
        "optimizer": {"nfev": fit.nfev, "message": fit.message},
        "bootstrap": {"replicates": bootstrap, "block_seconds": block_seconds,
                      "seed": seed},
        "noise_estimate": [{"position_m": sp, "heading_deg": math.degrees(sh)}
                           for sp, sh in fit.sigmas]}
    return _Fit(fit.values, fit.jacobian_std, fit.bootstrap_std, fit.covariance,
                fit.condition_number, fit.residuals, details)


def _fit_regression(start: Vessel, free_c: list[FreeCoefficient], recs: list[Run], *,
                    ridge: float | None, bootstrap: int, block_seconds: float,
                    seed: int) -> _Fit:
    """The regression on accelerations (shipsim.identify.regression) with its details; no
    residuals yet (the fitted vessel is replayed by :func:`identify`)."""
    from shipsim.identify.regression import fit_regression

    reg = fit_regression(start, free_c, recs, ridge=ridge, bootstrap=bootstrap,
                         block_seconds=block_seconds, seed=seed)
    details = {"regression": reg.details,
               "bootstrap": {"replicates": bootstrap, "block_seconds": block_seconds,
                             "seed": seed}}
    return _Fit(reg.values, reg.ols_std, reg.bootstrap_std, reg.covariance,
                reg.condition_number, [], details)


def _residual_table(recs: list[Run], residuals: list[np.ndarray]
                    ) -> tuple[list[dict[str, Any]], dict[str, float]]:
    """Per run (name, samples, duration, position and heading RMS, source) and over all
    runs (position [m] and heading [deg] RMS) from the residuals (samples, 3: x, y, psi)."""
    run_rows, all_pos, all_psi = [], [], []
    for rec, res in zip(recs, residuals, strict=True):
        pos = np.hypot(res[:, 0], res[:, 1])
        all_pos.append(pos)
        all_psi.append(res[:, 2])
        run_rows.append({"name": rec.name, "samples": len(rec),
                         "duration_s": float(rec.t[-1] - rec.t[0]),
                         "position_rms_m": float(np.sqrt(np.mean(pos ** 2))),
                         "heading_rms_deg": math.degrees(float(np.sqrt(np.mean(res[:, 2] ** 2)))),
                         **({"source": rec.meta["source"]} if "source" in rec.meta else {})})
    pos_all, psi_all = np.concatenate(all_pos), np.concatenate(all_psi)
    rms = {"position_m": float(np.sqrt(np.mean(pos_all ** 2))),
           "heading_deg": math.degrees(float(np.sqrt(np.mean(psi_all ** 2))))}
    return run_rows, rms
