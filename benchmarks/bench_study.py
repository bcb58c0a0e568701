"""Study benchmark (issue 7 targets), every figure a ratio of runs in this process:

1. per-case cost in a batch against the same case alone (one thread each): ``alone`` sets up,
   integrates (engine.integrate) and reduces one case at a time; ``batch`` does the same
   cases as chunks through shipsim.study.execute (target: batch / alone <= 1.2);
2. a whole study (``run_study``: validation, set-up, engine, metrics, chunk files, NetCDF and
   Parquet) with 1 and 2 numba threads (target: speed-up >= 1.8);
3. the same study on a Dask LocalCluster against the local path (target: within 20 %);
4. the absolute time of N KVLCC2 35 deg turning circles of 1500 s (target ~10 s for 10,000).

Issue 14 figures (same run): ``study_10k_s`` the whole study on 2 workers (the best of the
interleaved 2-worker runs of 2.), ``engine_10k_s`` the same cases, prepared beforehand,
through the compiled batch and reduction alone on 2 threads (``execute`` chunk by chunk),
``study_over_engine`` their ratio (target <= 1.25); ``speedup_1_to_2`` the whole study 1 to
2 workers against ``machine_speedup_1_to_2``, a pure compute numba ``prange`` loop 1 to 2
threads measured interleaved in the same run (target: speed-up >= 0.9 of the machine's).
``machine_dense_speedup_1_to_2`` (a diagnostic, no target) is the same for a throughput-bound
loop: see machine_scaling.

The study: N turns at approach speeds drawn uniformly from 15-16 kn (seeded), so every case
needs its own self-propulsion root and packing, as in a real sweep.

    python benchmarks/bench_study.py [--cases N] [--repeat R] [--json] [--no-dask]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from shipsim.engine.core import integrate
from shipsim.study import (
    ManoeuvreSpec,
    Output,
    Sample,
    Scenario,
    Study,
    Uniform,
    _reduce,
    run_study,
)
from shipsim.study.execute import execute, prepare
from shipsim.units import knots_to_ms


def make_study(n: int, chunk: int) -> Study:
    man = ManoeuvreSpec(kind="turning_circle", options={"rudder": math.radians(35.0),
                                                        "duration": 1500.0})
    return Study(name="bench", scenario=Scenario(vessel="kvlcc2", manoeuvre=man),
                 sample=Sample(n=n, seed=7, distributions={"speed": Uniform(
                     low=knots_to_ms(15.0), high=knots_to_ms(16.0))}),
                 output=Output(chunk_size=chunk))


def per_case(study: Study, n: int) -> dict[str, float]:
    """Seconds per case alone and in chunks, one numba thread, same cases."""
    import numba

    numba.set_num_threads(1)
    ct = study.cases()
    vals = ct.values[:n]
    t = time.perf_counter()
    for c in range(n):
        b = prepare(study, 0, c, ct.names, vals[c:c + 1])
        raw = integrate(b.models[0], b.S0[0], b.SI[0], b.SF[0], dt=float(b.dt[0]))
        out = np.empty((1, len(_reduce.METRICS_BY_KIND[_reduce.KIND_TURNING])))
        _reduce.reduce_batch(_reduce.KIND_TURNING, raw.t[None], raw.states[None],
                             np.array([raw.t.size]), np.array([True]), b.P[:, 0], b.U0,
                             b.heading, out)
    alone = (time.perf_counter() - t) / n
    size = study.output.chunk_size
    t = time.perf_counter()
    for a in range(0, n, size):
        execute(study, prepare(study, 0, a, ct.names, vals[a:a + size]), threads=1)
    batch = (time.perf_counter() - t) / n
    numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)
    return {"alone_ms": 1e3 * alone, "batch_ms": 1e3 * batch, "batch_over_alone": batch / alone}


def timed_run(study: Study, repeat: int, **kw: Any) -> float:
    """Best wall time [s] of run_study into fresh folders."""
    best = math.inf
    for _ in range(repeat):
        folder = Path(tempfile.mkdtemp(prefix="bench-study-"))
        try:
            t = time.perf_counter()
            run = run_study(study, folder, progress=False, **kw)
            best = min(best, time.perf_counter() - t)
            assert run.n_failed == 0, run.dataset["error"].values
        finally:
            shutil.rmtree(folder, ignore_errors=True)
    return best


def dask_runs(study: Study, repeat: int) -> dict[str, float]:
    from distributed import Client, LocalCluster

    out = {}
    for label, kw in (("threads", {"n_workers": 1, "threads_per_worker": 2,
                                   "processes": False}),
                      ("processes", {"n_workers": 2, "threads_per_worker": 1,
                                     "processes": True})):
        t = time.perf_counter()
        with LocalCluster(dashboard_address=None, **kw) as cluster, Client(cluster) as client:
            timed_run(make_study(200, 100), 1, scheduler=client)  # imports, numba cache load
            out[f"dask_{label}_startup_s"] = time.perf_counter() - t
            out[f"dask_{label}_s"] = timed_run(study, repeat, scheduler=client)
    return out


def engine_scaling(study: Study, repeat: int) -> dict[str, float]:
    """Compiled part only (batch kernel + metrics reduction of one prepared chunk), 1 and 2
    numba threads interleaved, best of ``repeat``: the scaling without Python set-up."""
    ct = study.cases()
    batch = prepare(study, 0, 0, ct.names, ct.values[:study.output.chunk_size])
    best = {1: math.inf, 2: math.inf}
    for _ in range(repeat):
        for threads in (1, 2):
            t = time.perf_counter()
            execute(study, batch, threads=threads)
            best[threads] = min(best[threads], time.perf_counter() - t)
    return {"engine_ms_per_case_1": 1e3 * best[1] / batch.n,
            "engine_ms_per_case_2": 1e3 * best[2] / batch.n,
            "engine_speedup_1_to_2": best[1] / best[2]}


def engine_whole(study: Study, repeat: int) -> dict[str, float]:
    """The whole study's cases through the compiled part alone (batch kernel + reduction),
    2 threads, chunk by chunk, the set-up done beforehand (untimed); best of ``repeat``."""
    ct = study.cases()
    size = study.output.chunk_size
    batches = [prepare(study, i, a, ct.names, ct.values[a:a + size])
               for i, a in enumerate(range(0, study.n_cases, size))]
    best = math.inf
    for _ in range(repeat):
        t = time.perf_counter()
        for b in batches:
            execute(study, b, threads=2)
        best = min(best, time.perf_counter() - t)
    return {"engine_10k_s": best}


def machine_scaling(repeat: int) -> dict[str, float]:
    """A pure compute prange loop (no memory traffic, no Python), 1 and 2 threads
    interleaved, best of ``repeat``: what this machine's two cores give right now.

    ``machine_speedup_1_to_2`` is the latency-bound loop (one dependent chain of sin calls,
    the figure of the issue 14 target); ``machine_dense_speedup_1_to_2`` a throughput-bound
    one (eight independent multiply-add chains, the floating-point units kept busy as an RK4
    right-hand side keeps them). If two "cores" share one physical core's units (SMT
    siblings, which a VM can present as cores), the dense figure falls well below 2 while
    the latency-bound one stays near 2: the engine's scaling is then bounded by the dense
    figure, not by the other."""
    import numba

    @numba.njit(parallel=True, cache=False)
    def spin(n: int, out: np.ndarray) -> None:
        for i in numba.prange(out.shape[0]):
            x = 0.0
            for k in range(n):
                x = math.sin(x + 1e-7 * k + 1e-9 * i)
            out[i] = x

    @numba.njit(parallel=True, cache=False)
    def dense(n: int, out: np.ndarray) -> None:
        for i in numba.prange(out.shape[0]):
            a0 = a1 = a2 = a3 = 1.0 + 1e-9 * i
            a4 = a5 = a6 = a7 = 2.0 + 1e-9 * i
            for _ in range(n):
                a0, a1, a2, a3 = a0 * 0.9999999 + 1e-7, a1 * 0.9999998 + 2e-7, \
                    a2 * 0.9999997 + 3e-7, a3 * 0.9999996 + 4e-7
                a4, a5, a6, a7 = a4 * 0.9999995 + 5e-7, a5 * 0.9999994 + 6e-7, \
                    a6 * 0.9999993 + 7e-7, a7 * 0.9999992 + 8e-7
            out[i] = a0 + a1 + a2 + a3 + a4 + a5 + a6 + a7

    out = np.empty(64)
    spin(10, out)
    dense(10, out)
    best = {(k, th): math.inf for k in ("spin", "dense") for th in (1, 2)}
    for _ in range(repeat):
        for threads in (1, 2):
            numba.set_num_threads(threads)
            for key, run in (("spin", lambda: spin(200_000, out)),
                             ("dense", lambda: dense(400_000, out))):
                t = time.perf_counter()
                run()
                best[key, threads] = min(best[key, threads], time.perf_counter() - t)
    numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)
    return {"machine_1_thread_s": best["spin", 1], "machine_2_threads_s": best["spin", 2],
            "machine_speedup_1_to_2": best["spin", 1] / best["spin", 2],
            "machine_dense_speedup_1_to_2": best["dense", 1] / best["dense", 2]}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, default=10_000)
    ap.add_argument("--chunk", type=int, default=500)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--no-dask", action="store_true")
    args = ap.parse_args()
    study = make_study(args.cases, args.chunk)
    timed_run(make_study(200, 100), 1)  # warm-up: numba cache load
    res: dict[str, Any] = {"cores": os.cpu_count(), "cases": args.cases, "chunk": args.chunk,
                           "load_avg_1min_before": os.getloadavg()[0]}
    res.update(per_case(study, min(args.cases, 2000)))
    res.update(engine_scaling(study, 4 * args.repeat))
    best = {"local_1_worker_s": math.inf, "local_2_workers_s": math.inf}
    for _ in range(args.repeat):  # interleaved, so a burst of other load hits both alike
        best["local_1_worker_s"] = min(best["local_1_worker_s"], timed_run(study, 1, workers=1))
        best["local_2_workers_s"] = min(best["local_2_workers_s"],
                                        timed_run(study, 1, workers=2))
    res.update(best)
    res["speedup_1_to_2"] = res["local_1_worker_s"] / res["local_2_workers_s"]
    res["study_10k_s"] = res["local_2_workers_s"]
    res.update(engine_whole(study, args.repeat))
    res["study_over_engine"] = res["study_10k_s"] / res["engine_10k_s"]
    res.update(machine_scaling(4 * args.repeat))
    res["speedup_over_machine"] = res["speedup_1_to_2"] / res["machine_speedup_1_to_2"]
    res["ms_per_case_2_workers"] = 1e3 * res["local_2_workers_s"] / args.cases
    if not args.no_dask:
        res.update(dask_runs(study, args.repeat))
        for label in ("threads", "processes"):
            res[f"dask_{label}_over_local"] = res[f"dask_{label}_s"] / res["local_2_workers_s"]
    res["load_avg_1min_after"] = os.getloadavg()[0]  # other processes share the cores
    print(json.dumps(res) if args.json else "\n".join(f"{k:>28}: {v:.4g}" if isinstance(
        v, float) else f"{k:>28}: {v}" for k, v in res.items()))


if __name__ == "__main__":
    main()
