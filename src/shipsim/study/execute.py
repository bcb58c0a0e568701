"""Running a study: chunks of cases through the compiled batch engine, then the compiled metrics
reduction, on the cores of this machine or on a Dask cluster.

A chunk is prepared in Python (vessel scaling, binding, self-propulsion root finding and
protocol packing, cached per distinct vessel and speed), integrated by
``shipsim.engine.kernel.run_batch`` (numba ``prange``; no Python per time step) into record buffers
reused between chunks of a thread, and reduced to metrics per case by
:func:`shipsim.study._reduce.reduce_batch` (also compiled and parallel). Only the metrics (and,
if asked, time series resampled on a regular grid) leave the worker.

Locally, ``workers`` cores are used (numba threads; default all): with more than one, the
next chunk is prepared in a helper thread while the engine (which releases the GIL)
integrates the current one. On Dask, each
chunk is one task run with ``threads_per_task`` numba threads (default 1: the cluster's
workers and threads give the parallelism).
"""

from __future__ import annotations

import math
import threading
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import Any

import numpy as np

from shipsim.engine import kernel as _kernel
from shipsim.engine import layout as Lo
from shipsim.engine.bind import stack_parameters
from shipsim.engine.core import BoundModel, bind, integrate, self_propulsion_rates
from shipsim.engine.state import N_STATE, STATE_FIELDS
from shipsim.simulation import check_depth, shallow_approach_speed
from shipsim.study import _reduce
from shipsim.study._blocks import run_blocks
from shipsim.study.scenario import apply_parameters, scaled_vessel
from shipsim.study.spec import Study
from shipsim.study.steps import default_steps

__all__ = ["ChunkResult", "STATUS_DIVERGED", "STATUS_FAILED", "STATUS_OK", "run_chunk"]

STATUS_OK = 0
STATUS_DIVERGED = 1  # the integration blew up (SimulationDiverged)
STATUS_FAILED = 2  # the case could not be set up (range, self-propulsion, ...)

KIND_CODES = {"turning_circle": _reduce.KIND_TURNING, "zigzag": _reduce.KIND_ZIGZAG}
#: Time-series variables kept per case when asked (the engine's states, SI).
TIMESERIES_FIELDS: tuple[tuple[str, str, str], ...] = STATE_FIELDS


@dataclass(frozen=True)
class ChunkResult:
    """What one chunk returns: ``metrics`` (n, M) SI in the order of
    :func:`study_metrics`, ``status`` (n,), ``errors`` (n,) ('' when fine), the
    approach propeller rate ``rate`` [1/s] and the RK4 step ``dt`` [s] per case, and
    optionally ``timeseries`` (n, nt, N_STATE) sampled every ``ts_dt`` [s] (NaN after a
    case's end)."""

    index: int
    start: int
    metrics: np.ndarray
    status: np.ndarray
    errors: np.ndarray
    rate: np.ndarray
    dt: np.ndarray
    timeseries: np.ndarray | None = None
    ts_dt: float = math.nan


@dataclass
class _Batch:
    """A prepared chunk: engine inputs for the cases that could be set up."""

    index: int
    start: int
    n: int
    ok: np.ndarray  # indices (within the chunk) of the cases sent to the engine
    models: list[BoundModel]
    P: np.ndarray
    S0: np.ndarray
    SI: np.ndarray
    SF: np.ndarray
    dt: np.ndarray
    U0: np.ndarray
    heading: np.ndarray
    rate: np.ndarray
    errors: list[str]


def prepare(study: Study, index: int, start: int, names: tuple[str, ...],
            values: np.ndarray) -> _Batch:
    """Set up every case of a chunk; a case that cannot be set up gets its error message.

    Two passes: each case's vessel (bound once per distinct scaling and environment), speed
    and manoeuvre; then the self-propulsion rates of every distinct (vessel, speed) of the
    chunk in one compiled call (engine.core.self_propulsion_rates), and the packing."""
    scen = study.scenario
    base = scen.base_vessel()
    models: dict[Any, BoundModel] = {}
    n = values.shape[0]
    errors = [""] * n
    cases: list[tuple[int, Any, BoundModel, float, Any]] = []
    built: dict[Any, Any] = {}  # the chunk's manoeuvres and environments, shared by cases
    for c in range(n):
        try:
            scales, speed, man, env = apply_parameters(
                scen, dict(zip(names, values[c], strict=True)), built)
            key = (scales, env)
            if key not in models:
                models[key] = bind(scaled_vessel(base, scales), env)
            m = models[key]
            U = m.vessel.U_0 if speed is None else speed
            if env.depth is not None:  # as a single run in this depth (shipsim.simulation)
                if speed is None and m.vessel.machinery is None:
                    U = shallow_approach_speed(m)
                check_depth(m.vessel, env, U)
        except Exception as exc:  # noqa: BLE001 -- any set-up error fails this case only
            errors[c] = _message(exc)
            continue
        cases.append((c, key, m, U, man))
    roots: dict[tuple[Any, float], int] = {}
    for _, key, _m, U, _ in cases:
        roots.setdefault((key, U), len(roots))
    pairs = list(roots)
    rates, root_errors = self_propulsion_rates([models[k] for k, _ in pairs],
                                               np.array([u for _, u in pairs]))
    steps = _steps(models, pairs, rates)  # also the control period under a given dt
    ok: list[int] = []
    rows: list[tuple[BoundModel, np.ndarray, np.ndarray, np.ndarray, float, float, float,
                     float]] = []
    for c, key, m, U, man in cases:
        j = roots[(key, U)]
        if root_errors[j]:
            errors[c] = root_errors[j]
            continue
        try:
            n0 = float(rates[j])
            default = steps.get((key, U)) or m.default_step(U)
            dt = scen.dt if scen.dt is not None else default
            si, sf = man.pack(L=m.vessel.L_pp, U0=U, n0=n0)
            sf[:, Lo.S_CTRL_PERIOD] = default  # the feedback laws' period, as a single run
        except Exception as exc:  # noqa: BLE001 -- any set-up error fails this case only
            errors[c] = _message(exc)
            continue
        ok.append(c)
        rows.append((m, m.straight_state(U, n0), si, sf, dt, U,
                     float(man.info.get("heading", math.nan)), n0))
    return _stack(index, start, n, ok, rows, errors)


def _steps(models: dict[Any, BoundModel], pairs: list[tuple[Any, float]],
           rates: np.ndarray) -> dict[tuple[Any, float], float]:
    """Default steps of the chunk's distinct (vessel, speed) pairs, each vessel's speeds in one
    call of study.steps.default_steps (a vessel whose call raises is left out: its cases
    then take BoundModel.default_step one by one, and fail alone if it raises)."""
    out: dict[tuple[Any, float], float] = {}
    for key, m in models.items():
        idx = [j for j, (k, _) in enumerate(pairs) if k == key]
        if not idx:
            continue
        U = np.array([pairs[j][1] for j in idx])
        try:
            h = default_steps(m, U, rates[idx])
        except Exception:  # noqa: BLE001, S112 -- each case then reports its own error
            continue
        out.update({pairs[j]: float(h[i]) for i, j in enumerate(idx)})
    return out


def _message(exc: BaseException) -> str:
    return f"{type(exc).__name__}: {exc}".replace("\n", " ")


def _stack(index: int, start: int, n: int, ok: list[int], rows: list[Any],
           errors: list[str]) -> _Batch:
    rate = np.full(n, math.nan)
    dts = np.full(n, math.nan)
    for c, row in zip(ok, rows, strict=True):
        rate[c], dts[c] = row[7], row[4]
    if not rows:
        e = np.zeros((0, 1, 1))
        return _Batch(index, start, n, np.zeros(0, dtype=np.int64), [], np.zeros((0, Lo.N_P)),
                      np.zeros((0, N_STATE)), e.astype(np.int64), e, np.zeros(0), np.zeros(0),
                      np.zeros(0), rate, errors)
    return _Batch(index=index, start=start, n=n, ok=np.asarray(ok, dtype=np.int64),
                  models=[r[0] for r in rows], P=stack_parameters([r[0].P for r in rows]),
                  S0=np.stack([r[1] for r in rows]), SI=np.stack([r[2] for r in rows]),
                  SF=np.stack([r[3] for r in rows]), dt=np.array([r[4] for r in rows]),
                  U0=np.array([r[5] for r in rows]), heading=np.array([r[6] for r in rows]),
                  rate=rate, errors=errors)


_local = threading.local()


#: Headroom of a fresh record buffer over the capacity asked for [1]: chunks may differ in
#: their smallest step (the capacity follows it; a grid over speed) and the last one in size,
#: so a buffer made with this margin is reused by the next chunks instead of being allocated
#: (and its pages first touched, a page fault each, under the engine's threads) again.
BUFFER_HEADROOM = 1.25


def _buffers(n: int, cap: int, n_steps: int) -> tuple[np.ndarray, ...]:
    """Record buffers for the engine (first n rows, at least cap records each), reused by the
    calling thread while they are large enough; a larger capacity changes no result (the
    kernel only reports a full buffer)."""
    cached = getattr(_local, "buffers", None)
    if cached is None or cached[0][0] < n or cached[0][1] < cap or cached[0][2] != n_steps:
        rows = max(n, cached[0][0] if cached is not None else 0)
        width = 64 * math.ceil(BUFFER_HEADROOM * cap / 64)
        bufs = (np.empty((rows, width)), np.empty((rows, width, N_STATE)),
                np.empty((rows, width), dtype=np.int64), np.empty((rows, width, Lo.N_ORD)),
                np.empty((rows, n_steps)), np.empty((rows, n_steps), dtype=np.int64),
                np.empty(rows, dtype=np.int64), np.empty(rows, dtype=np.int64))
        _local.buffers = cached = ((rows, width, n_steps), bufs)
    return tuple(b[:n] for b in cached[1])


def execute(study: Study, batch: _Batch, *, threads: int | None = None) -> ChunkResult:
    """Integrate and reduce a prepared chunk (``threads``: numba threads, None = as set)."""
    if threads is not None:
        import numba

        limit = int(numba.config.NUMBA_NUM_THREADS)  # type: ignore[attr-defined]
        numba.set_num_threads(max(1, min(threads, limit)))
    kind = KIND_CODES[study.scenario.manoeuvre.kind]
    n_m = len(study_metrics(study))
    metrics = np.full((batch.n, n_m), math.nan)
    status = np.full(batch.n, STATUS_FAILED, dtype=np.int8)
    errors = list(batch.errors)
    ts_dt = _ts_dt(study) if study.output.timeseries else math.nan
    series: list[np.ndarray | None] = [None] * batch.n
    m = batch.ok.size
    if m:
        out = np.empty((m, n_m))
        t_out, s_out, counts, st = _integrate(batch, kind, out)
        good = st == Lo.ST_OK
        status[batch.ok] = np.where(good, STATUS_OK, STATUS_DIVERGED)
        metrics[batch.ok] = out
        for j in np.flatnonzero(~good):
            k = max(int(counts[j]) - 1, 0)
            errors[int(batch.ok[j])] = (
                f"SimulationDiverged: at t = {t_out[j, k]:.6g} s (non-finite or unphysical "
                "state); try a smaller step or check the coefficients")
        if study.output.timeseries:
            for j in np.flatnonzero(good):
                series[int(batch.ok[j])] = _resample(t_out[j, :counts[j]],
                                                     s_out[j, :counts[j]], ts_dt)
        _rerun_full(study, batch, kind, status, metrics, errors, st)
    ts = _pad(series) if study.output.timeseries else None
    return ChunkResult(index=batch.index, start=batch.start, metrics=metrics, status=status,
                       errors=np.asarray(errors, dtype=str), rate=batch.rate,
                       dt=_dt_all(batch), timeseries=ts, ts_dt=ts_dt)


def study_metrics(study: Study) -> tuple[tuple[str, str, str], ...]:
    """(name, unit, long name) of the metrics the study reports per case, in column order:
    those of its manoeuvre kind, then the heel metrics if its vessel has roll."""
    roll = "roll" in study.scenario.base_vessel().capabilities
    return _reduce.metric_fields(KIND_CODES[study.scenario.manoeuvre.kind], roll)


def _reduce_all(kind: int, t_out: np.ndarray, s_out: np.ndarray, counts: np.ndarray,
                good: np.ndarray, batch: _Batch, rows: slice, out: np.ndarray) -> None:
    """The compiled reductions into out: the manoeuvre's metrics, then (columns beyond
    them) the heel metrics."""
    n_base = len(_reduce.METRICS_BY_KIND[kind])
    base = out if out.shape[1] == n_base else np.empty((out.shape[0], n_base))
    _reduce.reduce_batch(kind, t_out, s_out, counts, good, _lengths(batch)[rows],
                         batch.U0[rows], batch.heading[rows], base)
    if out.shape[1] > n_base:
        heel = np.empty((out.shape[0], out.shape[1] - n_base))
        _reduce.reduce_heel_batch(kind, t_out, s_out, counts, good, heel)
        out[:, :n_base], out[:, n_base:] = base, heel


def _dt_all(batch: _Batch) -> np.ndarray:
    out = np.full(batch.n, math.nan)
    out[batch.ok] = batch.dt
    return out


def _lengths(batch: _Batch) -> np.ndarray:
    return batch.P[:, Lo.P_L].copy()


def _integrate(batch: _Batch, kind: int, out: np.ndarray
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Integrate the batch and reduce each case into its row of ``out``, block by block on
    the caller's numba threads (study._blocks: the cores take the next cases as they free
    up); returns the record buffers, record counts and kernel status per case."""
    import numba

    m, n_steps = batch.SI.shape[0], batch.SI.shape[1]
    cap = int(np.max(np.sum(batch.SF[..., Lo.S_MAX_DURATION], axis=1) / batch.dt
                     + 8.0 * n_steps)) + 16
    t_out, s_out, step_out, ord_out, step_end, step_flag, status, count = _buffers(
        m, cap, n_steps)
    step_end[:] = math.nan
    step_flag[:] = 0

    def work(a: int, b: int) -> None:
        r = slice(a, b)
        _kernel.run_batch(batch.S0[r], 0.0, batch.P[r], batch.dt[r], batch.SI[r], batch.SF[r],
                          t_out[r], s_out[r], step_out[r], ord_out[r], step_end[r],
                          step_flag[r], status[r], count[r])
        _reduce_all(kind, t_out[r], s_out[r], count[r], status[r] == Lo.ST_OK, batch, r,
                    out[r])

    run_blocks(m, int(numba.get_num_threads()), work)
    return t_out, s_out, count, status


def _rerun_full(study: Study, batch: _Batch, kind: int, status: np.ndarray,
                metrics: np.ndarray, errors: list[str], st: np.ndarray) -> None:
    """Cases whose record buffer ran full (rare: many events) run alone with a growing
    buffer, then go through the same reduction."""
    from shipsim.engine.core import SimulationDiverged

    for j in np.flatnonzero(st == Lo.ST_BUFFER_FULL):
        c = int(batch.ok[j])
        try:
            raw = integrate(batch.models[j], batch.S0[j], batch.SI[j], batch.SF[j],
                            dt=float(batch.dt[j]))
        except SimulationDiverged as exc:
            status[c], errors[c] = STATUS_DIVERGED, f"SimulationDiverged: {exc}"
            continue
        out = np.empty((1, metrics.shape[1]))
        _reduce_all(kind, raw.t[None], raw.states[None], np.array([raw.t.size]),
                    np.array([True]), batch, slice(j, j + 1), out)
        status[c], metrics[c], errors[c] = STATUS_OK, out[0], ""


def _ts_dt(study: Study) -> float:
    if study.output.timeseries_dt is not None:
        return study.output.timeseries_dt
    v = study.scenario.base_vessel()
    U = study.scenario.speed or v.U_0
    return study.scenario.dt or bind(v).default_step(U)


def _resample(t: np.ndarray, s: np.ndarray, dt: float) -> np.ndarray:
    grid = np.arange(0.0, t[-1] + 1e-9 * dt, dt)
    return np.column_stack([np.interp(grid, t, s[:, i]) for i in range(N_STATE)])


def _pad(series: list[np.ndarray | None]) -> np.ndarray:
    nt = max((s.shape[0] for s in series if s is not None), default=1)
    out = np.full((len(series), nt, N_STATE), math.nan)
    for c, s in enumerate(series):
        if s is not None:
            out[c, :s.shape[0]] = s
    return out


def run_chunk(study: Study, index: int, start: int, names: tuple[str, ...],
              values: np.ndarray, *, threads: int | None = None) -> ChunkResult:
    """Prepare, integrate and reduce one chunk: the unit of work sent to a Dask worker."""
    return execute(study, prepare(study, index, start, names, values), threads=threads)


Chunk = tuple[int, int, int]  # (index, first case, end case)


def run_local(study: Study, names: tuple[str, ...], values: np.ndarray, chunks: list[Chunk],
              *, workers: int | None = None) -> Iterator[ChunkResult]:
    """Chunks on this machine, in order, on ``workers`` cores (None: all). With more than one
    core, chunk i+1 is prepared in a helper thread while the engine (which releases the GIL)
    integrates chunk i on ``workers`` numba threads; with one core everything runs inline, so
    ``workers=1`` really uses one core."""
    if not chunks:
        return
    if workers == 1:
        for i, a, b in chunks:
            yield execute(study, prepare(study, i, a, names, values[a:b]), threads=1)
        return
    with ThreadPoolExecutor(max_workers=1) as pool:
        def submit(ch: Chunk) -> Any:
            return pool.submit(prepare, study, ch[0], ch[1], names, values[ch[1]:ch[2]])

        nxt = submit(chunks[0])
        for j in range(len(chunks)):
            batch = nxt.result()
            if j + 1 < len(chunks):
                nxt = submit(chunks[j + 1])
            yield execute(study, batch, threads=workers)


def run_dask(study: Study, names: tuple[str, ...], values: np.ndarray, chunks: list[Chunk],
             *, scheduler: Any, threads_per_task: int = 1,
             on_lost: Callable[[int, BaseException], None] | None = None
             ) -> Iterator[ChunkResult]:
    """Chunks as Dask tasks on the cluster at ``scheduler`` (an address such as
    ``tcp://host:8786``, or a ``distributed.Client``), yielded as they complete. A chunk
    whose task raises is reported to ``on_lost`` and not yielded (a rerun retries it)."""
    from distributed import Client, as_completed

    client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
    try:
        remote_study = client.scatter(study, broadcast=True)
        futures = [client.submit(run_chunk, remote_study, i, a, names, values[a:b],
                                 threads=threads_per_task, pure=False, key=f"chunk-{i}-{a}")
                   for i, a, b in chunks]
        for fut in as_completed(futures):
            try:
                res = fut.result()
            except Exception as exc:  # noqa: BLE001 -- a lost chunk is retried on rerun
                if on_lost is not None:
                    on_lost(int(str(fut.key).split("-")[1]), exc)
                continue
            yield res
    finally:
        if client is not scheduler:
            client.close()
