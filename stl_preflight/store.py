"""SQLite persistence of plans, feasibility reports, flights and their telemetry.

One file (``Settings.db_path``) so that what a client was told survives a server restart.
Records are JSON documents keyed by ``kind`` and ``id``; telemetry samples are rows of
their own because a flight has thousands. Connections are short-lived and every write is
one transaction, so a crash never leaves a half-written record.

Record kinds and the fields other rooms rely on:

* ``plan`` (id ``p-…``): ``spec`` (the raw spec dict), ``mission`` (the mission as a
  dict), ``level``, ``verified`` (bool: the robustness monitor accepted it on the
  original spec), ``robustness``, ``time_step_s``, ``waypoints`` (list of
  ``{"t_s", "x", "y", ["z"], "vx", "vy", ["vz"]}``), ``solver`` (stats dict).
* ``report`` (id ``r-…``): a feasibility report as a dict.
* ``flight`` (id ``f-…``): ``plan_id``, ``backend``, ``status``, the post-flight check.
"""

from __future__ import annotations

import json
import sqlite3
import time
import uuid
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from stl_preflight.errors import NotFoundError

_SCHEMA = """
CREATE TABLE IF NOT EXISTS records (
    kind TEXT NOT NULL,
    id TEXT NOT NULL,
    created REAL NOT NULL,
    updated REAL NOT NULL,
    body TEXT NOT NULL,
    PRIMARY KEY (kind, id)
);
CREATE TABLE IF NOT EXISTS telemetry (
    flight_id TEXT NOT NULL,
    seq INTEGER NOT NULL,
    sample TEXT NOT NULL,
    PRIMARY KEY (flight_id, seq)
);
CREATE TABLE IF NOT EXISTS cache (
    namespace TEXT NOT NULL,
    key TEXT NOT NULL,
    created REAL NOT NULL,
    body BLOB NOT NULL,
    PRIMARY KEY (namespace, key)
);
"""

_PREFIX = {"plan": "p", "report": "r", "flight": "f"}


def new_id(kind: str) -> str:
    return f"{_PREFIX.get(kind, kind[:1])}-{uuid.uuid4().hex[:10]}"


class Store:
    """A small document store over one SQLite file."""

    def __init__(self, path: Path | str) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        with self._connect() as db:
            db.executescript(_SCHEMA)

    @contextmanager
    def _connect(self) -> Iterator[sqlite3.Connection]:
        db = sqlite3.connect(self.path, timeout=30.0)
        try:
            db.execute("PRAGMA journal_mode=WAL")
            with db:  # one transaction: commit on success, roll back on error
                yield db
        finally:
            db.close()

    # ------------------------------------------------------------------ records
    def put(self, kind: str, body: dict[str, Any], record_id: str | None = None) -> str:
        """Insert or replace a record; returns its id (a fresh one if none is given)."""
        record_id = record_id or new_id(kind)
        now = time.time()
        text = json.dumps(body, sort_keys=True, default=_json_default)
        with self._connect() as db:
            db.execute(
                "INSERT INTO records(kind, id, created, updated, body) VALUES (?, ?, ?, ?, ?) "
                "ON CONFLICT(kind, id) DO UPDATE SET updated=excluded.updated, body=excluded.body",
                (kind, record_id, now, now, text),
            )
        return record_id

    def get(self, kind: str, record_id: str) -> dict[str, Any]:
        """The record, or ``NotFoundError`` naming the ids that exist."""
        with self._connect() as db:
            row = db.execute(
                "SELECT body FROM records WHERE kind=? AND id=?", (kind, record_id)
            ).fetchone()
        if row is None:
            recent = self.list_ids(kind, limit=5)
            hint = (
                f"recent {kind} ids: {', '.join(recent)}"
                if recent
                else f"no {kind} has been stored yet"
            )
            raise NotFoundError(
                f"no {kind} with id {record_id!r}",
                fix=f"use an id returned by an earlier call ({hint})",
                code=f"unknown_{kind}",
            )
        body: dict[str, Any] = json.loads(row[0])
        return body

    def exists(self, kind: str, record_id: str) -> bool:
        with self._connect() as db:
            row = db.execute(
                "SELECT 1 FROM records WHERE kind=? AND id=?", (kind, record_id)
            ).fetchone()
        return row is not None

    def list_ids(self, kind: str, limit: int = 100) -> list[str]:
        with self._connect() as db:
            rows = db.execute(
                "SELECT id FROM records WHERE kind=? ORDER BY created DESC LIMIT ?", (kind, limit)
            ).fetchall()
        return [r[0] for r in rows]

    # ------------------------------------------------------------------ telemetry
    def add_telemetry(
        self, flight_id: str, samples: Sequence[dict[str, Any]], start_seq: int
    ) -> None:
        with self._connect() as db:
            db.executemany(
                "INSERT OR REPLACE INTO telemetry(flight_id, seq, sample) VALUES (?, ?, ?)",
                [
                    (flight_id, start_seq + i, json.dumps(s, default=_json_default))
                    for i, s in enumerate(samples)
                ],
            )

    def telemetry(self, flight_id: str) -> list[dict[str, Any]]:
        with self._connect() as db:
            rows = db.execute(
                "SELECT sample FROM telemetry WHERE flight_id=? ORDER BY seq", (flight_id,)
            ).fetchall()
        return [json.loads(r[0]) for r in rows]

    # ------------------------------------------------------------------ cache
    def cache_get(self, namespace: str, key: str) -> bytes | None:
        with self._connect() as db:
            row = db.execute(
                "SELECT body FROM cache WHERE namespace=? AND key=?", (namespace, key)
            ).fetchone()
        return None if row is None else bytes(row[0])

    def cache_put(self, namespace: str, key: str, body: bytes) -> None:
        with self._connect() as db:
            db.execute(
                "INSERT OR REPLACE INTO cache(namespace, key, created, body) VALUES (?, ?, ?, ?)",
                (namespace, key, time.time(), body),
            )

    def cache_clear(self, namespace: str | None = None) -> None:
        with self._connect() as db:
            if namespace is None:
                db.execute("DELETE FROM cache")
            else:
                db.execute("DELETE FROM cache WHERE namespace=?", (namespace,))


def _json_default(value: Any) -> Any:
    try:
        import numpy as np
    except ImportError:  # pragma: no cover - numpy is a core dependency
        raise TypeError(f"not JSON serialisable: {type(value).__name__}") from None
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, Path):
        return str(value)
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")
