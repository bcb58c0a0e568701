"""Cases of a chunk handed to the cores as they free up (guided self-scheduling).

numba's ``prange`` on its OpenMP layer splits a loop statically: each thread gets an equal
share of the cases up front, so when another process takes part of one core (this project's
2-core machine is shared), the chunk waits for the slowed thread while the other core idles.
Here each of ``threads`` helper threads runs the compiled batch on one numba thread (it
releases the GIL) for a block of consecutive cases, then takes the next block: large blocks
first, smaller ones as the chunk runs out (ceil(remaining / (2 threads)), at least
:data:`MIN_BLOCK`), so the threads finish together within a few cases. Every case is computed
exactly as in one call over the whole chunk (same kernel, same inputs, own rows).
"""

from __future__ import annotations

import math
import threading
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor

__all__ = ["MIN_BLOCK", "run_blocks"]

#: Smallest block [cases]: a block costs one Python call of the kernel and of the reduction
#: (tens of microseconds) against about a millisecond of integration per case.
MIN_BLOCK = 4

_pool: ThreadPoolExecutor | None = None
_pool_size = 0
_pool_lock = threading.Lock()


def _executor(threads: int) -> ThreadPoolExecutor:
    """A process-wide pool of at least ``threads`` helper threads (made once, grown if asked)."""
    global _pool, _pool_size
    with _pool_lock:
        if _pool is None or _pool_size < threads:
            if _pool is not None:
                _pool.shutdown(wait=False)
            _pool = ThreadPoolExecutor(max_workers=threads,
                                       thread_name_prefix="shipsim-study-block")
            _pool_size = threads
        return _pool


def run_blocks(n: int, threads: int, work: Callable[[int, int], None]) -> None:
    """Call ``work(a, b)`` for consecutive blocks [a, b) covering range(n) on ``threads``
    helper threads with one numba thread each, every thread taking the next block when it has
    finished its last; inline in the caller (as its numba threads are set) when
    ``threads`` <= 1 or the chunk is too small to share. Re-raises a block's exception."""
    if threads <= 1 or n < 2 * MIN_BLOCK:
        work(0, n)
        return
    lock = threading.Lock()
    nxt = [0]

    def take() -> tuple[int, int]:
        with lock:
            a = nxt[0]
            size = max(MIN_BLOCK, math.ceil((n - a) / (2 * threads)))
            nxt[0] = b = min(n, a + size)
            return a, b

    def loop() -> None:
        import numba

        numba.set_num_threads(1)  # per thread: this helper's kernel calls run serially
        while True:
            a, b = take()
            if a >= n:
                return
            work(a, b)

    futures = [_executor(threads).submit(loop) for _ in range(threads)]
    for f in futures:
        f.result()
