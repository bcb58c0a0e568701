"""A bounded memo shared by shipsim's per-process caches (the bound models of
``shipsim.simulation``, the fastest-mode estimates of ``shipsim.engine.core``): at most
``size`` entries, the oldest dropped first, safe to use from several threads (a console's
server, a study on threads)."""

from __future__ import annotations

import threading
from typing import Generic, TypeVar

K = TypeVar("K")
V = TypeVar("V")


class BoundedMemo(Generic[K, V]):
    """A dict of at most ``size`` entries [count], insertion order, oldest dropped first;
    every operation holds one lock."""

    def __init__(self, size: int) -> None:
        if size < 1:
            raise ValueError(f"BoundedMemo size = {size!r}: expected at least 1 entry")
        self.size = size
        self._data: dict[K, V] = {}
        self._lock = threading.Lock()

    def get(self, key: K) -> V | None:
        """The value kept for ``key``, or None."""
        with self._lock:
            return self._data.get(key)

    def put(self, key: K, value: V) -> None:
        """Keep ``value`` for ``key``, dropping the oldest entry when full."""
        with self._lock:
            if key not in self._data and len(self._data) >= self.size:
                del self._data[next(iter(self._data))]
            self._data[key] = value

    def clear(self) -> None:
        with self._lock:
            self._data.clear()

    def __len__(self) -> int:
        with self._lock:
            return len(self._data)
