"""SQLite persistence of plans, feasibility reports, flights and their telemetry.

One file (``Settings.db_path``) so that what a client was told survives a server restart.
Records are JSON documents keyed by ``kind`` and ``id``; telemetry samples are rows of
their own because a flight has thousands.

**Crash safety.** Connections are short-lived and every write is one transaction, so a
crash (kill -9 included) never leaves a half-written record: SQLite's WAL journal either
has the whole commit or none of it.

**Several processes on one data folder** (two servers, a server and a script): writes
start with ``BEGIN IMMEDIATE`` (the write lock is taken up front, so a transaction never
fails half-way when upgrading a read lock), every connection waits ``BUSY_TIMEOUT_S`` for
a lock, and an operation that still meets "database is locked"/"busy" is retried with
back-off for ``RETRY_S`` in all; only then does the error reach the caller, as a
``StoreBusyError`` with a fix.

**Valid JSON.** Documents are written with ``jsonsafe.dumps``: a non-finite number is the
string ``"Infinity"``, ``"-Infinity"`` or ``"NaN"`` (``float()`` reads it back), never a
bare ``Infinity`` token; what ``get`` returns is what a JSON reader of the record sees.

**Signed records.** Every record is stored with ``sig = key_id ":" HMAC-SHA256(key, kind
NUL id NUL body)`` (``key_id``: a hash naming the key, so a replaced key is reported as
such) over its canonical JSON text (sorted keys, no spaces, ASCII with escapes). The 32-byte key lives
in the data folder (``KEY_FILE``, created with mode 0600 on first use, by exactly one
process: ``O_EXCL``). Reads of the kinds in ``SIGNED_KINDS`` — plans, which decide what a
vehicle flies — check the signature; an edited row, a row moved to another id and an
unsigned (legacy) row are refused with ``RecordIntegrityError``. Other kinds are
informational and stay readable when written by an older version.

**Locks** (``acquire_locks``/``release_locks``): named rows owned by a flight id and the
process that holds them, taken all-or-nothing in one transaction, so they exclude across
threads and processes. A lock whose holder process has died (same host, pid gone) is
taken over, so a kill -9 never leaves a plan or link locked for ever (``owner_alive``: pid
and start time, so a pid reused by a restarted server does not count as the old holder).

**Not found** errors name the id asked for and nothing else: on a shared server a client
must not learn other clients' ids from them.

Record kinds and the fields other packages rely on:

* ``plan`` (id ``p-…``): the fields of :class:`stl_preflight.contracts.PlanRecord` (the
  raw ``spec``, the ``mission`` as a dict, ``level``, ``verified``, ``robustness``,
  ``time_step_s``, ``waypoints``, ``solver`` stats, ``key`` for later plans of the spec).
* ``report`` (id ``r-…``): a feasibility report as a dict.
* ``flight`` (id ``f-…``): ``plan_id``, ``backend``, ``status``, ``owner`` (``pid``,
  ``host`` of the process flying it), the post-flight check.

One module past 500 lines on purpose: the store is one SQLite file with one locking and
ownership discipline (writers across processes, owner checks by pid and start time), and
splitting it would spread that discipline over files that must change together.
"""

from __future__ import annotations

import hashlib
import hmac
import os
import secrets
import socket
import sqlite3
import time
import uuid
from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any, TypeVar

from stl_preflight import jsonsafe
from stl_preflight.errors import NotFoundError, PreflightError

BUSY_TIMEOUT_S = 10.0
RETRY_S = 60.0
KEY_FILE = "record-signing.key"
KEY_BYTES = 32
SIGNED_KINDS = frozenset({"plan"})

_SCHEMA = """
CREATE TABLE IF NOT EXISTS records (
    kind TEXT NOT NULL,
    id TEXT NOT NULL,
    created REAL NOT NULL,
    updated REAL NOT NULL,
    body TEXT NOT NULL,
    sig TEXT,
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
CREATE TABLE IF NOT EXISTS locks (
    name TEXT PRIMARY KEY,
    owner TEXT NOT NULL,
    process TEXT NOT NULL,
    acquired REAL NOT NULL
);
"""

_PREFIX = {"plan": "p", "report": "r", "flight": "f"}
_HOST = socket.gethostname()
T = TypeVar("T")


def new_id(kind: str) -> str:
    return f"{_PREFIX.get(kind, kind[:1])}-{uuid.uuid4().hex[:10]}"


class RecordIntegrityError(PreflightError):
    """A stored record whose signature does not match (edited, moved) or is missing."""


class StoreBusyError(PreflightError):
    """The database stayed locked by another process for longer than ``RETRY_S``."""


def _start_ticks(pid: int) -> str | None:
    """Start time of process ``pid`` (clock ticks since boot, Linux ``/proc``), or None.

    With the pid it names one process for good: a pid reused after a kill -9 (common in
    containers, where a restarted server gets the same pid) has another start time.
    """
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    fields = text.rsplit(")", 1)[-1].split()  # fields 3.. of proc(5); starttime is field 22
    if len(fields) < 20 or fields[0] == "Z":  # a zombie: killed, not yet reaped
        return "zombie"
    return fields[19]


PROCESS: dict[str, Any] = {
    "pid": os.getpid(),
    "host": _HOST,
    "start": _start_ticks(os.getpid()) or uuid.uuid4().hex,
}


def owner_info() -> dict[str, Any]:
    """This process, as it is recorded as the owner of a lock or a flight."""
    if PROCESS["pid"] != os.getpid():  # a forked child is another process
        PROCESS.update(pid=os.getpid(), start=_start_ticks(os.getpid()) or uuid.uuid4().hex)
    return dict(PROCESS)


def owner_alive(owner: Mapping[str, Any]) -> bool:
    """Whether the process ``owner`` (``owner_info()`` of some process) still runs.

    Another host: assumed alive (it cannot be checked from here). This host: the pid
    exists, is not a zombie, and has the recorded start time.
    """
    me = owner_info()
    if owner.get("host") != me["host"]:
        return True
    pid = int(owner.get("pid", -1))
    if pid == me["pid"]:
        return bool(owner.get("start") == me["start"])
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass
    except (OverflowError, ValueError):
        return False
    ticks = _start_ticks(pid)
    if ticks is None:  # no /proc: the pid exists, that is all we can tell
        return True
    return bool(ticks != "zombie" and owner.get("start") == ticks)


def _canonical(body: dict[str, Any]) -> str:
    # ASCII: a lone surrogate in hostile input is escaped instead of failing to encode
    return jsonsafe.dumps(body, sort_keys=True, separators=(",", ":"))


def _busy(exc: sqlite3.OperationalError) -> bool:
    text = str(exc).lower()
    return "locked" in text or "busy" in text


class Store:
    """A small document store over one SQLite file (see the module docstring)."""

    def __init__(self, path: Path | str) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._key: bytes | None = None
        self._retry(self._init_schema)

    def _init_schema(self) -> None:
        db = self._open()
        try:
            if db.execute("PRAGMA journal_mode").fetchone()[0].lower() != "wal":
                db.execute("PRAGMA journal_mode=WAL")
            db.executescript(_SCHEMA)
            columns = {row[1] for row in db.execute("PRAGMA table_info(records)")}
            if "sig" not in columns:  # a data folder of an older version
                try:
                    db.execute("ALTER TABLE records ADD COLUMN sig TEXT")
                except sqlite3.OperationalError as exc:
                    if "duplicate column" not in str(exc).lower():
                        raise
        finally:
            db.close()

    def _open(self) -> sqlite3.Connection:
        return sqlite3.connect(self.path, timeout=BUSY_TIMEOUT_S, isolation_level=None)

    def _retry(self, fn: Callable[[], T]) -> T:
        deadline = time.monotonic() + RETRY_S
        delay = 0.01
        while True:
            try:
                return fn()
            except sqlite3.OperationalError as exc:
                if not _busy(exc):
                    raise
                if time.monotonic() > deadline:
                    raise StoreBusyError(
                        f"the database {self.path.name} stayed locked by another process for "
                        f"{RETRY_S:g} s ({exc})",
                        fix="retry the call; if it keeps failing, stop the other process that "
                        "holds the data folder open",
                        code="store_busy",
                    ) from exc
                time.sleep(delay)
                delay = min(delay * 2, 0.5)

    @contextmanager
    def _tx(self, write: bool) -> Iterator[sqlite3.Connection]:
        db = self._open()
        try:
            if write:
                db.execute("BEGIN IMMEDIATE")
                try:
                    yield db
                except BaseException:
                    db.execute("ROLLBACK")
                    raise
                db.execute("COMMIT")
            else:
                yield db
        finally:
            db.close()

    def _run(self, fn: Callable[[sqlite3.Connection], T], *, write: bool) -> T:
        """``fn(db)`` in one transaction (``write``: immediate), retried while busy."""

        def once() -> T:
            with self._tx(write) as db:
                return fn(db)

        return self._retry(once)

    # ------------------------------------------------------------------ signatures
    @property
    def key_path(self) -> Path:
        return self.path.parent / KEY_FILE

    def _signing_key(self) -> bytes:
        if self._key is None:
            self._key = _load_or_create_key(self.key_path)
        return self._key

    def _key_id(self) -> str:
        """Names the key (not secret: a hash of it), so a replaced key is told apart."""
        return hashlib.sha256(b"key-id\0" + self._signing_key()).hexdigest()[:12]

    def _sign(self, kind: str, record_id: str, text: str) -> str:
        msg = f"{kind}\0{record_id}\0{text}".encode()
        mac = hmac.new(self._signing_key(), msg, hashlib.sha256).hexdigest()
        return f"{self._key_id()}:{mac}"

    def _check(self, kind: str, record_id: str, text: str, sig: str | None) -> None:
        if sig is None:
            raise RecordIntegrityError(
                f"{kind} {record_id!r} is stored without a signature (written by an older "
                "version or outside the server); it is not trusted",
                fix="plan the mission again with plan_mission and use the new plan_id",
                code="record_unsigned",
            )
        if sig.partition(":")[0] != self._key_id():
            raise RecordIntegrityError(
                f"{kind} {record_id!r} was signed with another key than this data folder's "
                f"{KEY_FILE} (the key was replaced or the record copied from elsewhere); it is "
                "not trusted",
                fix="plan the mission again with plan_mission and use the new plan_id",
                code="record_other_key",
            )
        if not hmac.compare_digest(sig, self._sign(kind, record_id, text)):
            raise RecordIntegrityError(
                f"{kind} {record_id!r} does not match its signature: the stored record was "
                "changed after the server wrote it; it is not trusted",
                fix="plan the mission again with plan_mission and use the new plan_id "
                "(and find out who edits the data folder's database)",
                code="record_tampered",
            )

    # ------------------------------------------------------------------ records
    def put(self, kind: str, body: dict[str, Any], record_id: str | None = None) -> str:
        """Insert or replace a record (signed); returns its id (a fresh one if none is given)."""
        record_id = record_id or new_id(kind)
        now = time.time()
        text = _canonical(body)
        sig = self._sign(kind, record_id, text)
        self._run(
            lambda db: db.execute(
                "INSERT INTO records(kind, id, created, updated, body, sig) VALUES (?, ?, ?, ?, ?, ?) "
                "ON CONFLICT(kind, id) DO UPDATE SET updated=excluded.updated, body=excluded.body, "
                "sig=excluded.sig",
                (kind, record_id, now, now, text, sig),
            ),
            write=True,
        )
        return record_id

    def get(self, kind: str, record_id: str) -> dict[str, Any]:
        """The record; ``NotFoundError`` if absent, ``RecordIntegrityError`` if not trusted."""
        row = self._run(
            lambda db: db.execute(
                "SELECT body, sig FROM records WHERE kind=? AND id=?", (kind, record_id)
            ).fetchone(),
            write=False,
        )
        if row is None:
            raise self.not_found(kind, record_id)
        if kind in SIGNED_KINDS:
            self._check(kind, record_id, row[0], row[1])
        body: dict[str, Any] = jsonsafe.loads(row[0])
        return body

    @staticmethod
    def not_found(kind: str, record_id: object) -> NotFoundError:
        """The not-found error of ``kind``: the id asked for, and no other record's id."""
        shown = str(record_id)
        shown = shown if len(shown) <= 80 else shown[:77] + "..."
        made_by = {
            "plan": "plan_mission (plan_id)",
            "report": "check_feasibility (report_id)",
            "flight": "execute_on_drone (flight_id)",
        }.get(kind, "an earlier call")
        return NotFoundError(
            f"no {kind} with id {shown!r} on this server",
            fix=f"use an id returned by {made_by} in this conversation, copied exactly",
            code=f"unknown_{kind}",
        )

    def exists(self, kind: str, record_id: str) -> bool:
        row = self._run(
            lambda db: db.execute(
                "SELECT 1 FROM records WHERE kind=? AND id=?", (kind, record_id)
            ).fetchone(),
            write=False,
        )
        return row is not None

    def list_ids(self, kind: str, limit: int = 100) -> list[str]:
        rows = self._run(
            lambda db: db.execute(
                "SELECT id FROM records WHERE kind=? ORDER BY created DESC LIMIT ?", (kind, limit)
            ).fetchall(),
            write=False,
        )
        return [r[0] for r in rows]

    def ids_where(self, kind: str, field: str, value: str) -> list[str]:
        """Ids of ``kind`` whose top-level ``field`` equals ``value`` (oldest first)."""
        rows = self._run(
            lambda db: db.execute(
                "SELECT id FROM records WHERE kind=? AND json_extract(body, ?)=? ORDER BY created",
                (kind, f"$.{field}", value),
            ).fetchall(),
            write=False,
        )
        return [r[0] for r in rows]

    # ------------------------------------------------------------------ telemetry
    def add_telemetry(
        self, flight_id: str, samples: Sequence[dict[str, Any]], start_seq: int
    ) -> None:
        rows = [
            (flight_id, start_seq + i, jsonsafe.dumps(s, separators=(",", ":")))
            for i, s in enumerate(samples)
        ]
        self._run(
            lambda db: db.executemany(
                "INSERT OR REPLACE INTO telemetry(flight_id, seq, sample) VALUES (?, ?, ?)", rows
            ),
            write=True,
        )

    def telemetry(self, flight_id: str) -> list[dict[str, Any]]:
        rows = self._run(
            lambda db: db.execute(
                "SELECT sample FROM telemetry WHERE flight_id=? ORDER BY seq", (flight_id,)
            ).fetchall(),
            write=False,
        )
        return [jsonsafe.loads(r[0]) for r in rows]

    def last_telemetry(self, flight_id: str) -> dict[str, Any] | None:
        """The flight's latest stored sample, or None."""
        row = self._run(
            lambda db: db.execute(
                "SELECT sample FROM telemetry WHERE flight_id=? ORDER BY seq DESC LIMIT 1",
                (flight_id,),
            ).fetchone(),
            write=False,
        )
        return None if row is None else jsonsafe.loads(row[0])

    # ------------------------------------------------------------------ locks
    def acquire_locks(self, names: Sequence[str], owner: str) -> dict[str, str]:
        """Take every lock in ``names`` for ``owner``, or none of them.

        Returns ``{}`` when taken, else ``{name: holder}`` for the locks held by someone
        else (a live process). Locks of dead processes on this host are taken over.
        """
        me = jsonsafe.dumps(owner_info(), sort_keys=True)

        def tx(db: sqlite3.Connection) -> dict[str, str]:
            held: dict[str, str] = {}
            for name in names:
                row = db.execute(
                    "SELECT owner, process FROM locks WHERE name=?", (name,)
                ).fetchone()
                if row is not None and row[0] != owner and owner_alive(jsonsafe.loads(row[1])):
                    held[name] = row[0]
            if held:
                return held
            db.executemany(
                "INSERT OR REPLACE INTO locks(name, owner, process, acquired) VALUES (?, ?, ?, ?)",
                [(n, owner, me, time.time()) for n in names],
            )
            return {}

        return self._run(tx, write=True)

    def release_locks(self, owner: str) -> None:
        self._run(lambda db: db.execute("DELETE FROM locks WHERE owner=?", (owner,)), write=True)

    def lock_holder(self, name: str) -> str | None:
        row = self._run(
            lambda db: db.execute("SELECT owner FROM locks WHERE name=?", (name,)).fetchone(),
            write=False,
        )
        return None if row is None else str(row[0])

    # ------------------------------------------------------------------ cache
    def cache_get(self, namespace: str, key: str) -> bytes | None:
        row = self._run(
            lambda db: db.execute(
                "SELECT body FROM cache WHERE namespace=? AND key=?", (namespace, key)
            ).fetchone(),
            write=False,
        )
        return None if row is None else bytes(row[0])

    def cache_put(self, namespace: str, key: str, body: bytes) -> None:
        self._run(
            lambda db: db.execute(
                "INSERT OR REPLACE INTO cache(namespace, key, created, body) VALUES (?, ?, ?, ?)",
                (namespace, key, time.time(), body),
            ),
            write=True,
        )

    def cache_clear(self, namespace: str | None = None) -> None:
        if namespace is None:
            self._run(lambda db: db.execute("DELETE FROM cache"), write=True)
        else:
            self._run(
                lambda db: db.execute("DELETE FROM cache WHERE namespace=?", (namespace,)),
                write=True,
            )


def _load_or_create_key(path: Path) -> bytes:
    """The signing key at ``path``; created (0600, by one process only: ``O_EXCL``) if absent."""
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    except FileExistsError:
        pass
    else:
        try:
            os.write(fd, secrets.token_bytes(KEY_BYTES))
            os.fsync(fd)
        finally:
            os.close(fd)
    deadline = time.monotonic() + 2.0
    while True:  # another process may be between its O_EXCL create and its write
        key = path.read_bytes()
        if len(key) >= KEY_BYTES or time.monotonic() > deadline:
            break
        time.sleep(0.01)
    if len(key) < KEY_BYTES:
        raise RecordIntegrityError(
            f"the record-signing key {path} is {len(key)} bytes long, not {KEY_BYTES}",
            fix=f"stop the server, delete {path} and plan again (plans signed with the old key "
            "will be refused)",
            code="bad_signing_key",
        )
    return key
