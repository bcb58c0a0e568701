"""``run_study``: validate, open the output folder, run the missing chunks, write the results."""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import xarray as xr
from filelock import FileLock, Timeout

from shipsim.errors import OutputPathError
from shipsim.study.execute import STATUS_OK, ChunkResult, run_dask, run_local
from shipsim.study.progress import Progress
from shipsim.study.spec import Study
from shipsim.study.store import Store, StudyLocked

__all__ = ["StudyRun", "run_study"]


@dataclass(frozen=True)
class StudyRun:
    """Outcome of :func:`run_study`: the dataset, the folder, and what this call did."""

    dataset: xr.Dataset
    folder: Path
    n_cases: int
    n_failed: int
    chunks_total: int
    chunks_skipped: int  # found finished on disk (resume)
    chunks_run: int
    chunks_lost: int  # Dask tasks that raised; rerun to retry them
    seconds: float


def run_study(study: Study, out: str | Path, *, scheduler: Any = None,
              workers: int | None = None, progress: bool = True) -> StudyRun:
    """Run ``study`` into the folder ``out`` and return the labelled results.

    Everything is validated before any case runs. Finished chunks already in ``out`` (same
    study) are kept and skipped. ``scheduler``: None runs on this machine with ``workers``
    numba threads (default: all cores); a Dask scheduler address (``tcp://host:8786``) or a
    ``distributed.Client`` runs each chunk as a task there (``workers`` then sets the numba
    threads per task, default 1). The final dataset is written only when every chunk is done.
    """
    t0 = time.perf_counter()
    study.check()
    cases = study.cases()
    folder = Path(out)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputPathError(f"study output folder {folder}: cannot create it "
                              f"({exc.strerror or exc})") from None
    lock = FileLock(folder / LOCK_NAME)
    try:
        lock.acquire(timeout=0)
    except Timeout:
        raise StudyLocked(f"{folder}: another run is writing this study folder (lock "
                          f"{folder / LOCK_NAME}); wait for it to finish or use another "
                          "--out folder") from None
    try:
        return _run_locked(study, cases, folder, scheduler, workers, progress, t0)
    finally:
        lock.release()


def _run_locked(study: Study, cases: Any, out: Path, scheduler: Any, workers: int | None,
                progress: bool, t0: float) -> StudyRun:
    store = Store.open(out, study)
    chunks = store.chunks()
    done = store.done()
    pending = [c for c in chunks if c[0] not in done]
    finished = sum(b - a for i, a, b in chunks if i in done)
    bar = Progress(study.n_cases, done=finished, failed=store.failures_on_disk(),
                   enabled=progress)
    lost: list[int] = []

    def on_lost(index: int, exc: BaseException) -> None:
        lost.append(index)
        print(f"study: chunk {index} lost ({type(exc).__name__}: {exc}); rerun to retry it",
              file=sys.stderr)

    if scheduler is None:
        results = run_local(study, cases.names, cases.values, pending, workers=workers)
    else:
        results = run_dask(study, cases.names, cases.values, pending, scheduler=scheduler,
                           threads_per_task=workers or 1, on_lost=on_lost)
    ran = _write_all(store, results, bar)
    if lost:
        raise RuntimeError(f"{len(lost)} chunk(s) lost on the cluster; rerun with the same "
                           f"output folder {store.folder} to compute them")
    ds = store.finalize(cases)
    return StudyRun(dataset=ds, folder=store.folder, n_cases=study.n_cases,
                    n_failed=int(ds.attrs["n_failed"]), chunks_total=len(chunks),
                    chunks_skipped=len(chunks) - len(pending), chunks_run=ran,
                    chunks_lost=len(lost), seconds=time.perf_counter() - t0)


def _write_all(store: Store, results: Iterator[ChunkResult], bar: Progress) -> int:
    """Write each finished chunk in a helper thread while the next one is computed (its
    fsync then waits beside the engine, not before it); at most one write is in flight, and
    every write has finished (or raised) when this returns. Returns the chunks written."""
    ran = 0
    pause_after = _pause_after()
    with ThreadPoolExecutor(max_workers=1) as writer:
        pending: Future[None] | None = None
        for res in results:
            if pending is not None:
                pending.result()
            pending = writer.submit(store.write_chunk, res)
            ran += 1
            bar.update(res.status.size, _failed(res))
            if ran == pause_after:
                pending.result()
                _pause(store.folder)
        if pending is not None:
            pending.result()
    return ran


#: Testing hook: with this environment variable set to k, a run pauses after writing its
#: k-th chunk (it writes OUT/.paused and sleeps up to PAUSE_SECONDS), so a test can interrupt
#: it at a known point without racing the computation (tests/test_study_resume.py).
PAUSE_ENV = "SHIPSIM_STUDY_PAUSE_AFTER_CHUNKS"
PAUSE_SECONDS = 120.0
LOCK_NAME = ".study.lock"


def _pause_after() -> int:
    text = os.environ.get(PAUSE_ENV, "")
    return int(text) if text.isdigit() else -1


def _pause(folder: Path) -> None:
    (folder / ".paused").write_text("paused\n")
    deadline = time.monotonic() + PAUSE_SECONDS
    while time.monotonic() < deadline:
        time.sleep(0.05)


def _failed(res: ChunkResult) -> int:
    return int((res.status != STATUS_OK).sum())
