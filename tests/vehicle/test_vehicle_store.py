"""The store: signed plan records, valid JSON, silent not-found errors, locks, two writers."""

from __future__ import annotations

import json
import multiprocessing
import os
import sqlite3
import stat
import subprocess
import sys
from pathlib import Path

import pytest
from vehicle_helpers import plan_record

from stl_preflight.config import Settings
from stl_preflight.contracts import PlanRecord
from stl_preflight.errors import NotFoundError
from stl_preflight.store import RecordIntegrityError, Store, owner_alive, owner_info
from stl_preflight.tools.execute import execute_on_drone
from stl_preflight.vehicle.base import FlightPlan


def _sql(store: Store, statement: str, *args: object) -> None:
    db = sqlite3.connect(store.path)
    with db:
        db.execute(statement, args)
    db.close()


def test_signing_key_is_private_and_created_once(store: Store, plan_id: str) -> None:
    key = store.key_path
    assert stat.S_IMODE(key.stat().st_mode) == 0o600
    assert len(key.read_bytes()) == 32
    again = Store(store.path)
    assert again.get("plan", plan_id)["verified"] is True  # same key, read back
    assert key.read_bytes() == again._signing_key()


def test_edited_plan_row_is_refused_for_flying(
    store: Store, plan_id: str, settings: Settings
) -> None:
    # the attack of issue 18: move a waypoint to x = 301 m on a 4 m map, in SQL
    _sql(
        store,
        "UPDATE records SET body = replace(body, '\"x\":0.5', '\"x\":301') WHERE id=?",
        plan_id,
    )
    assert '"x":301' in _body(store, plan_id)
    with pytest.raises(RecordIntegrityError) as err:
        execute_on_drone(plan_id, "sim", None, True, settings=settings, store=store)
    assert err.value.code == "record_tampered" and "plan_mission" in (err.value.fix or "")
    assert store.list_ids("flight") == []


def test_verified_false_string_and_unsigned_rows_are_refused(
    store: Store, settings: Settings
) -> None:
    unverified = store.put("plan", plan_record(verified=False))
    _sql(
        store,
        'UPDATE records SET body = replace(body, \'"verified":false\', \'"verified":"false"\') '
        "WHERE id=?",
        unverified,
    )
    with pytest.raises(RecordIntegrityError, match="signature"):
        execute_on_drone(unverified, "sim", None, True, settings=settings, store=store)
    legacy = store.put("plan", plan_record())
    _sql(store, "UPDATE records SET sig = NULL WHERE id=?", legacy)
    with pytest.raises(RecordIntegrityError) as err:
        execute_on_drone(legacy, "sim", None, True, settings=settings, store=store)
    assert err.value.code == "record_unsigned"
    assert store.list_ids("flight") == []


def test_a_replaced_key_is_reported_as_such(store: Store, plan_id: str) -> None:
    store.key_path.unlink()
    fresh = Store(store.path)  # creates a new key
    with pytest.raises(RecordIntegrityError) as err:
        fresh.get("plan", plan_id)
    assert err.value.code == "record_other_key"
    assert fresh.get("plan", fresh.put("plan", plan_record()))["verified"] is True


def test_a_signed_body_moved_to_another_id_is_refused(store: Store, plan_id: str) -> None:
    other = store.put("plan", plan_record(wps=None))
    db = sqlite3.connect(store.path)
    with db:
        body, sig = db.execute("SELECT body, sig FROM records WHERE id=?", (plan_id,)).fetchone()
        db.execute("UPDATE records SET body=?, sig=? WHERE id=?", (body, sig, other))
    db.close()
    with pytest.raises(RecordIntegrityError):
        store.get("plan", other)
    assert store.get("plan", plan_id)["verified"] is True


def _body(store: Store, record_id: str) -> str:
    db = sqlite3.connect(store.path)
    (text,) = db.execute("SELECT body FROM records WHERE id=?", (record_id,)).fetchone()
    db.close()
    return str(text)


def test_non_finite_numbers_are_valid_json_in_the_store(store: Store) -> None:
    record = plan_record()
    record["robustness"] = float("inf")
    record["solver"] = {"bound": float("-inf"), "gap": float("nan")}
    plan_id = store.put("plan", record)
    text = _body(store, plan_id)

    def strict(token: str) -> None:  # json's default accepts bare Infinity/NaN: forbid it
        raise ValueError(f"bare {token} in the store")

    parsed = json.loads(text, parse_constant=strict)
    assert parsed["robustness"] == "Infinity"
    assert parsed["solver"] == {"bound": "-Infinity", "gap": "NaN"}
    assert float(store.get("plan", plan_id)["robustness"]) == float("inf")
    store.add_telemetry("f-x", [{"x": float("nan"), "y": 1.0}], 0)
    db = sqlite3.connect(store.path)
    (sample,) = db.execute("SELECT sample FROM telemetry WHERE flight_id='f-x'").fetchone()
    db.close()
    assert json.loads(sample, parse_constant=strict) == {"x": "NaN", "y": 1.0}


def test_an_old_format_plan_record_still_loads(store: Store) -> None:
    """A record written before ``PlanRecord`` (no ``key``, ``objective``, ``substeps``…, an
    extra field of its own, robustness stored as the string ``"Infinity"``) is read through
    the signed store into the model and into a flyable plan."""
    old = {**plan_record(), "robustness": float("inf"), "written_by": "0.1"}
    assert "key" not in old and "objective" not in old
    plan_id = store.put("plan", old)
    stored = store.get("plan", plan_id)
    assert stored["robustness"] == "Infinity"  # jsonsafe's spelling on disk
    record = PlanRecord.model_validate(stored)
    assert record.robustness == float("inf") and record.key is None and record.substeps is None
    assert (
        record.level == 1
        and record.verified is True
        and record.model_extra == {"written_by": "0.1"}
    )
    plan = FlightPlan.from_record(plan_id, record)
    assert plan.verified and plan.robustness == float("inf")
    assert [w.x for w in plan.waypoints] == [w["x"] for w in old["waypoints"]]
    assert FlightPlan.from_record(plan_id, stored).waypoints == plan.waypoints


def test_hostile_strings_round_trip(store: Store) -> None:
    record = plan_record()
    record["mission"] = {**record["mission"], "name": '\ud800 \u00e9 \x00 "}'}
    plan_id = store.put("plan", record)
    assert store.get("plan", plan_id)["mission"]["name"] == '\ud800 \u00e9 \x00 "}'


def test_not_found_errors_list_no_other_ids(store: Store, settings: Settings) -> None:
    known = [store.put("plan", plan_record()) for _ in range(3)]
    for kind, call in (
        ("plan", lambda: execute_on_drone("p-0000000000", settings=settings, store=store)),
        ("flight", lambda: store.get("flight", "f-0000000000")),
        ("report", lambda: store.get("report", "r-0000000000")),
    ):
        with pytest.raises(NotFoundError) as err:
            call()
        text = str(err.value)
        assert err.value.code == f"unknown_{kind}" and err.value.fix
        assert not any(k in text for k in known), text
        assert "p-" not in text.replace("p-0000000000", "")


def test_locks_are_all_or_nothing_and_dead_holders_lose_them(store: Store) -> None:
    assert store.acquire_locks(["plan:a", "link:x"], "f-1") == {}
    assert store.acquire_locks(["plan:b", "link:x"], "f-2") == {"link:x": "f-1"}
    assert store.lock_holder("plan:b") is None  # nothing taken when one is held
    store.release_locks("f-1")
    assert store.acquire_locks(["plan:b", "link:x"], "f-2") == {}
    # a holder process that has died (pid reused: another start time) loses its lock
    dead = {**owner_info(), "start": "not-this-process"}
    assert not owner_alive(dead)
    _sql(store, "UPDATE locks SET process=? WHERE owner='f-2'", json.dumps(dead))
    assert store.acquire_locks(["link:x"], "f-3") == {}


def test_owner_alive_sees_a_killed_process() -> None:
    child = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        from stl_preflight.store import _start_ticks

        owner = {"pid": child.pid, "host": owner_info()["host"], "start": _start_ticks(child.pid)}
        assert owner_alive(owner)
        child.kill()
        child.wait()
        assert not owner_alive(owner)
    finally:
        child.kill()


def _writer(path: str, n: int, tag: int, out: multiprocessing.Queue) -> None:  # type: ignore[type-arg]
    errors = []
    store = Store(path)
    store.put("plan", plan_record())  # the four processes race to create the signing key
    for i in range(n):
        try:
            rid = store.put("report", {"writer": tag, "i": i, "pad": "x" * 2000})
            store.add_telemetry(f"f-{tag}", [{"i": i, "v": float(i)}] * 5, i * 5)
            assert store.get("report", rid)["i"] == i
            store.acquire_locks([f"plan:{i % 3}"], f"f-{tag}-{i}")
            store.release_locks(f"f-{tag}-{i}")
        except Exception as exc:  # the test reports every failure, whatever its type
            errors.append(f"{type(exc).__name__}: {exc}")
    out.put(errors)


@pytest.mark.slow
def test_concurrent_writer_processes_never_see_database_locked(tmp_path: Path) -> None:
    path = str(tmp_path / "data" / "db.sqlite3")
    assert not Store(path).key_path.exists()  # created lazily, by the first writer
    ctx = multiprocessing.get_context("spawn")
    out: multiprocessing.Queue = ctx.Queue()  # type: ignore[type-arg]
    procs = [ctx.Process(target=_writer, args=(path, 150, k, out)) for k in range(4)]
    for p in procs:
        p.start()
    errors = [e for _ in procs for e in out.get(timeout=300)]
    for p in procs:
        p.join(timeout=60)
    assert errors == []
    store = Store(path)
    assert len(store.list_ids("report", limit=10_000)) == 600
    plans = store.list_ids("plan")
    assert len(plans) == 4 and all(store.get("plan", p)["verified"] for p in plans)  # one key
    assert all(len(store.telemetry(f"f-{k}")) == 750 for k in range(4))
    db = sqlite3.connect(path)
    assert db.execute("PRAGMA integrity_check").fetchone() == ("ok",)
    db.close()
    assert os.path.exists(path)
