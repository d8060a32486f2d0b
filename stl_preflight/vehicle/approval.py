"""One-time approvals for flights on links that may be real vehicles.

Why: an LLM drives the tools and can be prompt-injected, and ``confirm=true`` is a word it
can type. A link that may be a real vehicle therefore needs an approval the model cannot
produce by itself:

* on a client that can show a dialog, the person's "yes" in it: the server mints an
  approval itself right after the answer and hands it to the gate (the model never sees it);
* elsewhere, a one-time code that only the person sees: printed on the server's stderr and
  written to ``<data>/approvals/<plan_id>.txt``; the person types it into the chat and the
  model passes it back as ``approval``.

When it is needed (:func:`needed`): on a server started with ``--allow-real-vehicle``, for
every backend other than the built-in ``sim``. Whether a MAVLink or Crazyflie link is a
simulator is known only after the link is opened, so the approval is asked before, for all
of them; on a server without ``--allow-real-vehicle`` a real link is refused at connect
anyway and a simulator link needs no code.

An approval is bound to ``(plan_id, backend, uri)``, valid for ``Settings.approval_ttl_s``
seconds, and used once. The code is stored hashed: ``sha256(binding | code)`` in
``<data>/approvals/pending.json``; checking compares digests with ``hmac.compare_digest``
(constant time), and after ``MAX_ATTEMPTS`` wrong codes the approval is void. A code has
``CODE_LENGTH`` characters from a 32-letter alphabet (40 bits), drawn with ``secrets``.
"""

from __future__ import annotations

import hashlib
import hmac
import json
import logging
import os
import secrets
import sys
import threading
import time
from pathlib import Path
from typing import Any

from stl_preflight.config import Settings
from stl_preflight.errors import VehicleError

log = logging.getLogger("stl_preflight.vehicle")

ALPHABET = "ABCDEFGHJKLMNPQRSTUVWXYZ23456789"  # no 0/O, 1/I: read off a terminal and typed
CODE_LENGTH = 8
MAX_ATTEMPTS = 5

_lock = threading.Lock()


def needed(backend: str, settings: Settings) -> bool:
    """Whether a flight on ``backend`` needs a one-time approval (see the module docstring)."""
    return settings.allow_real_vehicle and backend != "sim"


def _folder(settings: Settings) -> Path:
    return settings.data_dir / "approvals"


def _binding(plan_id: str, backend: str, uri: str | None) -> str:
    return hashlib.sha256(f"{plan_id}\0{backend}\0{uri or ''}".encode()).hexdigest()


def _digest(binding: str, code: str) -> str:
    return hashlib.sha256(f"{binding}\0{code}".encode()).hexdigest()


def _load(settings: Settings) -> dict[str, dict[str, Any]]:
    path = _folder(settings) / "pending.json"
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        return {}
    except (OSError, ValueError):
        log.warning("unreadable approvals file %s; treating it as empty", path)
        return {}
    now = time.time()
    return {k: v for k, v in data.items() if isinstance(v, dict) and v.get("expires", 0) > now}


def _save(settings: Settings, pending: dict[str, dict[str, Any]]) -> None:
    folder = _folder(settings)
    folder.mkdir(parents=True, exist_ok=True)
    tmp = folder / f"pending.json.{os.getpid()}.tmp"
    tmp.write_text(json.dumps(pending), encoding="utf-8")
    os.chmod(tmp, 0o600)
    tmp.replace(folder / "pending.json")


def issue(
    settings: Settings, plan_id: str, backend: str, uri: str | None, *, announce: bool
) -> str:
    """A new code for this flight (replacing an earlier one); shown to the person if ``announce``.

    ``announce=False`` is for the server's own use after a dialog answer: the code is
    returned to the caller and written nowhere else.
    """
    code = "".join(secrets.choice(ALPHABET) for _ in range(CODE_LENGTH))
    binding = _binding(plan_id, backend, uri)
    with _lock:
        pending = _load(settings)
        pending[binding] = {
            "hash": _digest(binding, code),
            "expires": time.time() + settings.approval_ttl_s,
            "attempts": 0,
        }
        _save(settings, pending)
    if announce:
        where = _folder(settings) / f"{plan_id}.txt"
        where.write_text(
            f"approval code for plan {plan_id} on {backend} {uri or ''}: {code}\n"
            f"valid for {settings.approval_ttl_s:g} s, once\n",
            encoding="utf-8",
        )
        os.chmod(where, 0o600)
        print(
            f"stl-preflight: APPROVAL CODE for flying plan {plan_id} on {backend} "
            f"{uri or ''}: {code} (valid {settings.approval_ttl_s:g} s, once; type it into the chat "
            "only if you want this flight)",
            file=sys.stderr,
            flush=True,
        )
    return code


def check(settings: Settings, plan_id: str, backend: str, uri: str | None, code: str) -> None:
    """Accept ``code`` for this flight once (it is void afterwards); raise ``VehicleError`` otherwise."""
    binding = _binding(plan_id, backend, uri)
    with _lock:
        pending = _load(settings)
        entry = pending.get(binding)
        if entry is None:
            raise VehicleError(
                f"no valid approval is pending for plan {plan_id} on {backend} (none issued, "
                "used already, or expired); nothing moved",
                fix="call execute_on_drone without approval to have a new code shown to the person",
                code="approval_unknown",
            )
        given = _digest(binding, code.strip().upper())
        if hmac.compare_digest(given, str(entry.get("hash", ""))):
            del pending[binding]
            _save(settings, pending)
            return
        entry["attempts"] = int(entry.get("attempts", 0)) + 1
        if entry["attempts"] >= MAX_ATTEMPTS:
            del pending[binding]
        _save(settings, pending)
    raise VehicleError(
        f"the approval code for plan {plan_id} on {backend} is not the one the server issued; "
        "nothing moved",
        fix="ask the person to type the code exactly as the server showed it (stderr or the "
        "file in the data folder's approvals/); never make one up",
        code="approval_wrong",
    )


def require(
    settings: Settings, plan_id: str, backend: str, uri: str | None, approval: str | None
) -> None:
    """The gate: pass when no approval is needed or ``approval`` is valid; else refuse.

    Without an ``approval`` a new code is issued and shown to the person, and the refusal
    tells the model to ask for it.
    """
    if not needed(backend, settings):
        return
    if approval is None or not approval.strip():
        issue(settings, plan_id, backend, uri, announce=True)
        where = _folder(settings) / f"{plan_id}.txt"
        raise VehicleError(
            f"a flight on {backend} may move a real vehicle and needs the person's one-time "
            f"approval; a code was printed on the server's stderr and written to {where}; "
            "nothing moved",
            fix="ask the person to read the approval code there and type it into the chat, then "
            "call execute_on_drone again with the same plan_id, backend and uri and approval=CODE",
            code="approval_required",
        )
    check(settings, plan_id, backend, uri, approval)
