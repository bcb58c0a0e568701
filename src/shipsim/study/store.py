"""The output folder of a study: written incrementally and atomically, resumable.

Layout::

    OUT/manifest.json            study definition, its SHA-256, chunk size, provenance
    OUT/chunks/chunk-000012.npz  one finished chunk (metrics, status, errors, ...), atomic
    OUT/study.nc                 the labelled dataset (NetCDF-4, h5netcdf), atomic
    OUT/metrics.parquet          one row per case: parameters, metrics, status, error

A chunk file appears only complete (temporary file, fsync, rename), so after a kill the
folder holds finished chunks only; a rerun with the same folder removes the temporary files
of interrupted writes, skips the finished chunks and recomputes the chunks that were in
flight. The resume key is everything that determines the results: the study definition, the
study file, the contents of the vessel file and the shipsim version; a folder made with any of
them different is refused, saying what changed (:class:`ResumeMismatch`). A run holds the
folder's lock (``OUT/.study.lock``, :mod:`filelock`) while it writes; a second run into the
same folder is refused (:class:`StudyLocked`).
"""

from __future__ import annotations

import datetime as _dt
import hashlib
import json
import os
import zipfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from shipsim import __version__
from shipsim._io import atomic_path
from shipsim.errors import ShipsimError
from shipsim.study.execute import STATUS_OK, TIMESERIES_FIELDS, ChunkResult, study_metrics
from shipsim.study.spec import PARAMETERS, CaseTable, Study, dim_name

__all__ = ["ResumeMismatch", "Store", "StudyLocked", "resume_key"]

FORMAT = 2  # version of the folder layout (2: the resume key of resume_key())


class ResumeMismatch(ShipsimError, ValueError):
    """An output folder made by another study, study file, vessel file or shipsim version."""


class StudyLocked(ShipsimError, RuntimeError):
    """An output folder another run is writing."""


def _file_sha256(path: str | None, fallback: str) -> str:
    """SHA-256 of a file's bytes as they are now (``fallback`` if it cannot be read)."""
    try:
        return hashlib.sha256(Path(path).read_bytes()).hexdigest() if path else fallback
    except OSError:
        return fallback


def resume_key(study: Study) -> dict[str, str]:
    """What determines a study's results, each hashed: the definition (SI, canonical JSON),
    the study file, the vessel file's contents (read now) and the shipsim version."""
    v = study.scenario.base_vessel()
    return {"study_sha256": study.sha256(), "study_file_sha256": study.source_sha256 or "",
            "vessel_file_sha256": _file_sha256(v.path, v.sha256),
            "shipsim_version": __version__}


#: How each part of the resume key is named in a refusal.
_KEY_NAMES = {"study_sha256": "the study definition", "study_file_sha256": "the study file",
              "vessel_file_sha256": "the vessel file", "shipsim_version": "the shipsim version"}


class Store:
    """An opened output folder for one study (see the module docstring)."""

    def __init__(self, folder: Path, study: Study, chunk_size: int) -> None:
        self.folder = folder
        self.study = study
        self.chunk_size = chunk_size
        self.chunks_dir = folder / "chunks"
        #: Chunks written by this run, kept as written: the final write joins them without
        #: reading their files back (chunks of an earlier run are read from disk).
        self._written: dict[int, Mapping[str, np.ndarray]] = {}

    @classmethod
    def open(cls, folder: str | Path, study: Study) -> Store:
        """Open or create ``folder`` for ``study``; refuses a folder of another study."""
        folder = Path(folder)
        manifest = folder / "manifest.json"
        key = resume_key(study)
        if manifest.exists():
            try:
                old = json.loads(manifest.read_text(encoding="utf-8"))
            except (OSError, ValueError) as exc:
                raise ResumeMismatch(f"{manifest}: unreadable ({exc}); use another --out "
                                     "folder or delete it") from None
            diff = [k for k, v in key.items() if old.get(k) != v]
            changed = [f"{_KEY_NAMES[k]} changed ({_short(old.get(k))} -> {_short(key[k])})"
                       for k in diff]
            if changed:
                where = (f" ({study.scenario.base_vessel().path})"
                         if "vessel_file_sha256" in diff else "")
                raise ResumeMismatch(f"{folder}: cannot resume, it holds the results of "
                                     f"another study: {'; '.join(changed)}{where}; use "
                                     "another --out folder or delete it")
            store = cls(folder, study, int(old["chunk_size"]))
            store.remove_temporary()
            return store
        (folder / "chunks").mkdir(parents=True, exist_ok=True)
        store = cls(folder, study, study.output.chunk_size)
        store.remove_temporary()
        text = json.dumps({"format": FORMAT, **key,
                           "chunk_size": store.chunk_size, "n_cases": study.n_cases,
                           "name": study.name, "definition": study.definition(),
                           "provenance": provenance(study)}, indent=1)
        with atomic_path(manifest) as tmp:
            tmp.write_text(text, encoding="utf-8")
        return store

    def remove_temporary(self) -> None:
        """Remove the temporary files of writes a killed run left (under the folder's lock)."""
        for d in (self.folder, self.chunks_dir):
            for p in d.glob(".*.tmp"):
                p.unlink(missing_ok=True)

    def chunks(self) -> list[tuple[int, int, int]]:
        """Every chunk of the study: (index, first case, end case)."""
        n, size = self.study.n_cases, self.chunk_size
        return [(i, a, min(a + size, n)) for i, a in enumerate(range(0, n, size))]

    def chunk_path(self, index: int) -> Path:
        """File of chunk ``index``."""
        return self.chunks_dir / f"chunk-{index:06d}.npz"

    def done(self) -> set[int]:
        """Indices of the finished chunks on disk."""
        out = set()
        for p in self.chunks_dir.glob("chunk-*.npz"):
            out.add(int(p.stem.split("-")[1]))
        return out

    def write_chunk(self, res: ChunkResult) -> None:
        """Write one finished chunk atomically (and durably: fsync before the rename)."""
        arrays: dict[str, Any] = {"start": np.array(res.start), "metrics": res.metrics,
                                  "status": res.status, "errors": res.errors,
                                  "rate": res.rate, "dt": res.dt,
                                  "ts_dt": np.array(res.ts_dt)}
        if res.timeseries is not None:
            arrays["timeseries"] = res.timeseries
        with atomic_path(self.chunk_path(res.index)) as tmp:
            with open(tmp, "wb") as fh:
                np.savez(fh, **arrays)
                fh.flush()
                os.fsync(fh.fileno())
        self._written[res.index] = arrays

    def failures_on_disk(self) -> int:
        """Failed cases among the finished chunks."""
        return sum(int(np.count_nonzero(self._load(i)["status"] != STATUS_OK))
                   for i in self.done())

    def _load(self, index: int) -> Mapping[str, np.ndarray]:
        path = self.chunk_path(index)
        try:
            with np.load(path, allow_pickle=False) as z:
                return {k: z[k] for k in z.files}
        except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile) as exc:
            raise ResumeMismatch(f"{path}: corrupt chunk file ({type(exc).__name__}: {exc}); "
                                 "delete it and rerun to compute it again") from None

    # ---- final outputs --------------------------------------------------------------------
    def finalize(self, cases: CaseTable) -> xr.Dataset:
        """Join the chunks into the labelled dataset; write study.nc and metrics.parquet.
        The chunks this run wrote are joined from memory, the others read from their files."""
        parts = [self._written.get(i) or self._load(i) for i, _, _ in self.chunks()]
        cat = {k: np.concatenate([p[k] for p in parts]) for k in ("metrics", "status",
                                                                   "errors", "rate", "dt")}
        series = _join_series(parts) if self.study.output.timeseries else None
        ds = build_dataset(self.study, cases, cat, series,
                           float(parts[0]["ts_dt"]) if parts else float("nan"))
        with atomic_path(self.folder / "study.nc") as tmp:
            _for_netcdf(ds).to_netcdf(tmp, engine="h5netcdf")
        table = metrics_table(self.study, cases, cat)
        with atomic_path(self.folder / "metrics.parquet") as tmp:
            table.to_parquet(tmp, engine="pyarrow", index=False)
        return ds


def _short(value: object) -> str:
    text = str(value) if value else "none recorded"
    return text[:12] + "..." if len(text) == 64 else text


def _join_series(parts: list[Mapping[str, np.ndarray]]) -> np.ndarray:
    nt = max(p["timeseries"].shape[1] for p in parts)
    out = []
    for p in parts:
        ts = p["timeseries"]
        pad = np.full((ts.shape[0], nt - ts.shape[1], ts.shape[2]), np.nan)
        out.append(np.concatenate([ts, pad], axis=1))
    return np.concatenate(out)


def provenance(study: Study) -> dict[str, Any]:
    """Provenance attributes: shipsim version, vessel source and hash, study hashes, date."""
    v = study.scenario.base_vessel()
    return {"shipsim_version": __version__, "study_name": study.name,
            "study_sha256": study.sha256(),
            "study_file_sha256": study.source_sha256 or "",
            "created_utc": _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds"),
            "vessel": v.name, "vessel_title": v.title, "vessel_file": v.path,
            "vessel_sha256": v.sha256, "vessel_sources": v.sources,
            "manoeuvre_kind": study.scenario.manoeuvre.kind,
            "manoeuvre_options": json.dumps(dict(study.scenario.manoeuvre.options)),
            "L_pp": v.L_pp, "design_U_0": v.U_0,
            "integrator": "rk4 fixed step, actuator ramps exact, events located in-step",
            "metrics": "shipsim.study._reduce (IMO MSC.137(76) definitions, compiled)"}


def _param_attrs(name: str) -> dict[str, str]:
    if name.startswith("scale."):
        return {"units": "1", "long_name": f"factor on [{name.split('.')[1]}]."
                f"{name.split('.')[2]}", "parameter": name}
    unit, _, _, doc = PARAMETERS[name]
    return {"units": unit, "long_name": doc, "parameter": name}


def build_dataset(study: Study, cases: CaseTable, cat: Mapping[str, np.ndarray],
                  series: np.ndarray | None, ts_dt: float) -> xr.Dataset:
    """The labelled dataset: dims = the study's coordinates, one variable per metric."""
    dims, shape = cases.dims, cases.shape
    coords: dict[str, Any] = {}
    for name in cases.names:
        d = dim_name(name)
        if d in cases.coords:
            coords[d] = (d, cases.coords[d], _param_attrs(name))
        else:  # sampled: a coordinate along 'case'
            col = cases.values[:, cases.names.index(name)].reshape(shape)
            coords[d] = ("case", col[(0,) * (len(shape) - 1)], _param_attrs(name))
    if "case" in dims:
        coords["case"] = ("case", cases.coords["case"], {"long_name": "sampled case"})
    data: dict[str, Any] = {}
    for j, (name, unit, doc) in enumerate(study_metrics(study)):
        data[name] = (dims, cat["metrics"][:, j].reshape(shape), {"units": unit,
                                                                 "long_name": doc})
    data["status"] = (dims, cat["status"].reshape(shape),
                      {"long_name": "0 ok, 1 diverged, 2 set-up failed"})
    data["error"] = (dims, cat["errors"].astype(object).reshape(shape),
                     {"long_name": "error message of a failed case ('' if ok)"})
    data["approach_rate"] = (dims, cat["rate"].reshape(shape),
                             {"units": "1/s", "long_name": "propeller rate of the approach"})
    data["dt"] = (dims, cat["dt"].reshape(shape), {"units": "s", "long_name": "RK4 step"})
    if series is not None:
        coords["time"] = ("time", ts_dt * np.arange(series.shape[1]),
                          {"units": "s", "long_name": "time from the start of the manoeuvre"})
        for i, (name, unit, doc) in enumerate(TIMESERIES_FIELDS):
            data[f"ts_{name}"] = ((*dims, "time"), series[:, :, i].reshape(
                (*shape, series.shape[1])), {"units": unit, "long_name": doc})
    attrs = provenance(study)
    attrs["n_cases"] = int(cat["status"].size)
    attrs["n_failed"] = int(np.count_nonzero(cat["status"] != STATUS_OK))
    return xr.Dataset(data, coords=coords, attrs=attrs)


def _for_netcdf(ds: xr.Dataset) -> xr.Dataset:
    out = ds.copy()
    out["error"] = out["error"].astype(str)
    return out


def metrics_table(study: Study, cases: CaseTable, cat: Mapping[str, np.ndarray]) -> Any:
    """One row per case (flat case index, SI parameters, metrics, status, error)."""
    import pandas as pd

    cols: dict[str, Any] = {"case_index": np.arange(cat["status"].size)}
    for j, name in enumerate(cases.names):
        cols[dim_name(name)] = cases.values[:, j]
    for j, (name, _, _) in enumerate(study_metrics(study)):
        cols[name] = cat["metrics"][:, j]
    cols["status"] = cat["status"]
    cols["error"] = cat["errors"].astype(str)
    cols["approach_rate"] = cat["rate"]
    return pd.DataFrame(cols)
