"""Result cache for value functions: in memory and in the Store (survives a restart).

Key: a SHA-256 over everything a solve depends on and nothing else: the grid, the
dynamics, the accuracy, the early-stop flag, the stretch times and the *bytes* of the
terminal/target/constraint arrays. The arrays are computed from the piece's canonical
text and the mission geometry, so the key is a content hash of "piece text + mission
geometry + start-independent settings": the start state is never part of it (the start
is looked up in the cached value function afterwards), and an edited spec re-solves
only the pieces whose arrays changed. Values are stored as compressed ``.npz``.
"""

from __future__ import annotations

import hashlib
import io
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
            buf = io.BytesIO()
            np.savez_compressed(buf, **arrays)  # type: ignore[arg-type]
            self.store.cache_put(NAMESPACE, key, buf.getvalue())


def _remember(key: str, arrays: dict[str, np.ndarray]) -> None:
    _MEMORY[key] = arrays
    _MEMORY.move_to_end(key)
    while len(_MEMORY) > _MEMORY_MAX:
        _MEMORY.popitem(last=False)


def clear_memory() -> None:
    """Forget the in-process results (the benchmark's "warm, result cache cleared")."""
    _MEMORY.clear()


def clear(store: Store | None) -> None:
    clear_memory()
    if store is not None:
        store.cache_clear(NAMESPACE)
