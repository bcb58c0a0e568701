"""The one decorator all physics functions are compiled with, and the compile cache.

numba's disk cache keys a compiled function on its own source file only: a function that
calls into another module keeps its cached machine code when that module changes, so an
edited model would silently not be used. shipsim therefore keeps its cache in a folder named
after a hash of every source file the compiled code is built from (the package's ``models/``
and the kernel modules); any change starts a fresh cache. A user-set ``NUMBA_CACHE_DIR`` is
respected (then the user is responsible for clearing it).
"""

from __future__ import annotations

import hashlib
import os
import sys
import time
from pathlib import Path
from typing import Any

import numba
from numba import njit
from numba.core import event

#: Packages (relative to shipsim) whose source the compiled code is built from: every module
#: in them is hashed, so a compiled function wherever it lives is covered.
_COMPILED_PACKAGES = ("models", "engine", "components")


def _source_hash() -> str:
    pkg = Path(__file__).resolve().parent.parent
    files = sorted(f for d in _COMPILED_PACKAGES for f in (pkg / d).glob("*.py"))
    h = hashlib.sha256()
    for f in files:
        if f.exists():
            h.update(f"{f.parent.name}/{f.name}".encode())
            h.update(f.read_bytes())
    return h.hexdigest()[:16]


#: Wall time [s] of a cold compile of the engine on the project's 2-core machine, quoted in
#: the one-line notice: the first `shipsim turning-circle --vessel kvlcc2` with an empty
#: NUMBA_CACHE_DIR took 150 s of CPU (156 s wall, quiet machine) in session 6 of issue 14,
#: after the right-hand side was left with one inlined copy outside the hot step (290 s in
#: session 5 with a copy at every call site; 40-70 s before session 4 inlined it).
COLD_COMPILE_S: int = 160


def _cold(folder: Path) -> bool:
    """A cache folder with no compiled entries (numba writes ``*.nbi`` index files)."""
    try:
        return not any(folder.rglob("*.nbi"))
    except OSError:
        return False


def _notice_if_cold(folder: Path) -> None:
    """One line on stderr when the compiled engine is not cached yet (the first run), then,
    on a terminal, the progress of the compile in place (:class:`CompileProgress`)."""
    if _cold(folder):
        print(f"shipsim: compiling the engine (once, about {COLD_COMPILE_S} s)",
              file=sys.stderr, flush=True)
        if sys.stderr.isatty():
            event.register("numba:compile", CompileProgress(sys.stderr))


class CompileProgress(event.Listener):  # type: ignore[misc]
    """numba compile-event listener: while shipsim's compiled functions compile, one status
    line on ``stream`` rewritten in place (the function being compiled, how many are done,
    the seconds since the first), erased when the outermost compile ends, so that nothing is
    left between the notice and the run's own output. Registered on a terminal only: a log
    gets the one notice line."""

    def __init__(self, stream: Any) -> None:
        self.stream = stream
        self.depth = 0
        self.done = 0
        self.t0: float | None = None

    def on_start(self, ev: Any) -> None:
        """A compile of a dispatcher starts."""
        self._event(ev, True)

    def on_end(self, ev: Any) -> None:
        """A compile of a dispatcher ends."""
        self._event(ev, False)

    def _event(self, ev: Any, start: bool) -> None:
        func = getattr(ev.data.get("dispatcher"), "py_func", None)
        if func is None or not getattr(func, "__module__", "").startswith("shipsim."):
            return
        if self.t0 is None:
            self.t0 = time.monotonic()
        if start:
            self.depth += 1
            self._line(f"{func.__module__.removeprefix('shipsim.')}.{func.__qualname__}",
                       time.monotonic() - self.t0)
        else:
            self.depth -= 1
            self.done += 1
            if self.depth <= 0:
                self.depth = 0
                self.stream.write("\r\x1b[K")  # erase the status line
                self.stream.flush()

    def _line(self, name: str, elapsed: float) -> None:
        self.stream.write(f"\r\x1b[K  {elapsed:4.0f} s, {self.done} compiled: {name}"[:79])
        self.stream.flush()


def _set_cache_dir() -> None:
    user = os.environ.get("NUMBA_CACHE_DIR")
    if user:
        _notice_if_cold(Path(user))
        return
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    folder = base / "shipsim" / f"numba-{numba.__version__}-{_source_hash()}"
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:  # read-only home: fall back to numba's default (next to the sources)
        return
    _notice_if_cold(folder)
    setattr(numba.config, "CACHE_DIR", str(folder))  # noqa: B010 (not in the stubs)


_set_cache_dir()

#: numba njit with the disk cache on (a warm start loads the machine code instead of compiling)
#: and fastmath off (results must be reproducible and IEEE-exact for the reference tests).
#: ``error_model="numpy"``: a float division by zero gives inf or nan (IEEE) instead of raising,
#: so no division carries a zero test; a run that divides by zero ends as a diverged run
#: (non-finite state) with its one-line message. Results are otherwise bit-identical.
jit = njit(cache=True, fastmath=False, nogil=True, error_model="numpy")

#: The same, inlined into its compiled callers at numba IR level: the family dispatchers and
#: the physics functions of the common path (MMG hull, K_T(J) propeller, MMG rudder, plant
#: shaft), so that the right-hand side is one function without calls there (issue 14: about -20 %
#: a step, bit-identical). Still callable from Python like any jit function.
jit_inline = njit(cache=True, fastmath=False, nogil=True, error_model="numpy", inline="always")
