"""Result cache for value functions: in memory and in the Store (survives a restart).

Key: a SHA-256 over everything a solve depends on and nothing else: the grid, the
dynamics, the accuracy, the early-stop flag, the stretch times and the *bytes* of the
terminal/target/constraint arrays. The arrays are computed from the piece's canonical
text and the mission geometry, so the key is a content hash of "piece text + mission
geometry + start-independent settings": the start state is never part of it (the start
is looked up in the cached value function afterwards), and an edited spec re-solves
only the pieces whose arrays changed. Values are stored as compressed ``.npz``.

**Writes happen off the call's critical path.** A value function is usable the moment it
is in memory; persisting it (compression plus an SQLite commit with its fsync, 20-50 ms
per value on this machine, most of a warm check) is only for the next process. So
``put`` hands the Store write to one background thread (in order; the store is a new
connection per call, so a thread of its own is safe). ``get`` sees queued writes,
``flush_writes`` waits for them, ``clear_memory`` and interpreter exit flush first. A
write that fails (disk full, locked database) only loses a cache entry.
"""

from __future__ import annotations

import atexit
import hashlib
import io
import queue
import sqlite3
import threading
from collections import OrderedDict
from typing import Any

import numpy as np

from stl_preflight.store import Store

NAMESPACE = "reach-v1"
_MEMORY: OrderedDict[str, dict[str, np.ndarray]] = OrderedDict()
_MEMORY_MAX = 64


def array_digest(a: np.ndarray) -> str:
    a = np.ascontiguousarray(a, dtype=np.float32)
    return hashlib.sha256(a.tobytes() + str(a.shape).encode()).hexdigest()[:24]


def make_key(parts: list[Any]) -> str:
    return hashlib.sha256(repr(parts).encode()).hexdigest()


class ResultCache:
    """Two-level cache of named arrays; ``store=None`` keeps the memory level only."""

    def __init__(self, store: Store | None, enabled: bool = True) -> None:
        self.store = store
        self.enabled = enabled
        self.hits = 0
        self.misses = 0

    def get(self, key: str) -> dict[str, np.ndarray] | None:
        if not self.enabled:
            return None
        if key in _MEMORY:
            _MEMORY.move_to_end(key)
            self.hits += 1
            return _MEMORY[key]
        if self.store is not None:
            queued = _PENDING.get((str(self.store.path), key))
            if queued is not None:
                _remember(key, queued)
                self.hits += 1
                return queued
            blob = self.store.cache_get(NAMESPACE, key)
            if blob is not None:
                with np.load(io.BytesIO(blob)) as data:
                    out = {k: data[k] for k in data.files}
                _remember(key, out)
                self.hits += 1
                return out
        self.misses += 1
        return None

    def put(self, key: str, arrays: dict[str, np.ndarray]) -> None:
        if not self.enabled:
            return
        _remember(key, arrays)
        if self.store is not None:
            _enqueue(self.store, key, arrays)


# --------------------------------------------------------------------------- the writer

_QUEUE: queue.Queue[tuple[Store, str, dict[str, np.ndarray]]] = queue.Queue()
_PENDING: dict[tuple[str, str], dict[str, np.ndarray]] = {}
_LOCK = threading.Lock()
_WRITER: list[threading.Thread] = []


def _enqueue(store: Store, key: str, arrays: dict[str, np.ndarray]) -> None:
    with _LOCK:
        _PENDING[(str(store.path), key)] = arrays
        if not _WRITER or not _WRITER[0].is_alive():
            _WRITER[:] = [
                threading.Thread(target=_write_loop, name="reach-cache-writer", daemon=True)
            ]
            _WRITER[0].start()
    _QUEUE.put((store, key, arrays))


def _write_loop() -> None:
    while True:
        store, key, arrays = _QUEUE.get()
        try:
            buf = io.BytesIO()
            np.savez_compressed(buf, **arrays)  # type: ignore[arg-type]
            store.cache_put(NAMESPACE, key, buf.getvalue())
        except (sqlite3.Error, OSError):
            pass  # a lost cache entry; the value is recomputed next time
        finally:
            with _LOCK:
                _PENDING.pop((str(store.path), key), None)
            _QUEUE.task_done()


def flush_writes() -> None:
    """Wait until every queued value function is in its Store."""
    if _WRITER:
        _QUEUE.join()


atexit.register(flush_writes)


def _remember(key: str, arrays: dict[str, np.ndarray]) -> None:
    _MEMORY[key] = arrays
    _MEMORY.move_to_end(key)
    while len(_MEMORY) > _MEMORY_MAX:
        _MEMORY.popitem(last=False)


def clear_memory() -> None:
    """Forget the in-process results (the benchmark's "warm, result cache cleared");
    queued Store writes land first, so what was put is then in the Store."""
    flush_writes()
    _MEMORY.clear()


def clear(store: Store | None) -> None:
    clear_memory()
    if store is not None:
        store.cache_clear(NAMESPACE)
