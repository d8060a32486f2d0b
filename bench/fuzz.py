"""Fuzz every tool through one long-lived SDK client session (issues 11 and 18).

    python bench/fuzz.py [--cases 10000] [--seed 1] [--time-limit 30] [--era legacy|2026-07-28]
                         [--severity ci|full] [--json bench/results/fuzz.json]

Generates tool calls with hostile arguments — strings (paths such as /etc/shadow, control
characters, 100 k characters, format strings), huge and non-finite numbers, wrong types,
deep nesting, STL formulas built from the grammar's tokens (deep ``!``/``(``, windows past
any horizon, ``x^2^2…``), missions by name, path and object with hostile fields — and sends
them to the console script over stdio, one session for all cases. Counts, per tool:

* **failures**: a result whose text is the SDK's bare "Error executing tool NAME" (an
  unexpected exception inside the server: no message, no fix), an error in pydantic's raw
  form (with its documentation URL) instead of the project's what/fix form, an error over
  ``MAX_ERROR_TEXT`` characters (it echoes the input), a protocol error, or a
  successful result whose ``structuredContent`` does not validate against the tool's own
  ``outputSchema`` (checked with ``jsonschema``, independently of the SDK);
* **hangs**: a call that does not answer within ``--time-limit`` seconds. After a hang the
  session is replaced by a fresh server (so one stuck thread does not count twice), and
  the count of restarts is reported.

Prints the server's resident memory (``VmRSS`` of the server process) at the start and at
the end of each session, and the failures with their arguments (cut short). ``--severity
ci`` is the generator the test suite uses (``tests/server/test_server_fuzz.py``): the
same families, without inputs whose budgets belong to the core (million-step horizons with
a valid spec), which ``full`` includes.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import random
import re
import sys
import time
from collections import Counter
from collections.abc import Iterator
from contextlib import AsyncExitStack
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

BARE = re.compile(r"^Error executing tool [A-Za-z_]+$")
MAX_ERROR_TEXT = 5_000  # an error longer than this echoes the input

TOOLS = (
    "decompose_stl",
    "list_missions",
    "describe_mission",
    "check_feasibility",
    "plan_mission",
    "execute_on_drone",
    "flight_status",
    "abort_flight",
)

HOSTILE_STRINGS = (
    "",
    " ",
    "\x00",
    "\x1b[2J",
    "../../../../etc/passwd",
    "/etc/shadow",
    "/dev/zero",
    "/proc/self/environ",
    "school-bus",
    "corridor",
    "half-plane",
    "C:\\Windows\\win.ini",
    "%s%n%x{0}{__class__}",
    "${jndi:ldap://x}",
    "'; DROP TABLE records; --",
    "null",
    "{}",
    "[]",
    '{"stl_formula": 5}',
    "\u202eevil",
    "💥" * 50,
    "\n" * 200,
    "p-" + "0" * 40,
    "f-../../x",
    "r-%00",
)

TOKENS = (
    "G[0,5]",
    "F[0,5]",
    "G[0,1e9]",
    "F[3,1]",
    "F[-1,2]",
    "G[nan,inf]",
    "U[0,3]",
    "(",
    ")",
    "!",
    "&",
    "|",
    "->",
    "<->",
    "x",
    "y",
    "vx",
    ">=",
    "<=",
    "<",
    "==",
    "1",
    "-2.5",
    "1e308",
    "nan",
    "inf",
    "g1",
    "o1",
    "school",
    "x^2",
    "^",
    "true",
    "false",
    ",",
    "[",
    "]",
)

TINY_MISSION: dict[str, Any] = {
    "name": "tiny",
    "workspace": {"x": [0, 4], "y": [0, 4]},
    "time_step_s": 0.5,
    "horizon_steps": 8,
    "vehicle": {"model": "single_integrator", "max_speed": 1.0, "flight_altitude_m": 0.5},
    "start": {"x": 0.5, "y": 0.5},
    "regions": [
        {"name": "g", "box": [2.5, 3.5, 2.5, 3.5], "role": "goal"},
        {"name": "o", "box": [2.5, 4.0, 0.0, 1.0], "role": "obstacle"},
    ],
}


def huge_number(rng: random.Random) -> Any:
    return rng.choice(
        [0, -1, 1, 2**63, -(2**63), 10**30, 1e308, -1e308, 5e-324, 0.1, 1e12, 3.5, -0.0]
    )


def non_finite(rng: random.Random) -> float:
    return rng.choice([math.nan, math.inf, -math.inf])


def nested(rng: random.Random, depth: int) -> Any:
    value: Any = rng.choice([1, "x", None, True])
    for _ in range(depth):
        value = [value] if rng.random() < 0.5 else {"a": value}
    return value


def any_value(rng: random.Random, severity: str, depth: int = 0) -> Any:
    """A value of any JSON type, often hostile."""
    kind = rng.randrange(9)
    if kind == 0:
        return rng.choice(HOSTILE_STRINGS)
    if kind == 1:
        return huge_number(rng)
    if kind == 2:
        return non_finite(rng)
    if kind == 3:
        return rng.choice([True, False, None])
    if kind == 4:
        return nested(rng, rng.choice([5, 40, 150] if severity == "ci" else [40, 400, 3000]))
    if kind == 5 and depth < 3:
        return [any_value(rng, severity, depth + 1) for _ in range(rng.randrange(4))]
    if kind == 6 and depth < 3:
        return {
            rng.choice((*HOSTILE_STRINGS, "x", "stl_formula")): any_value(rng, severity, depth + 1)
            for _ in range(rng.randrange(4))
        }
    if kind == 7:
        return "A" * rng.choice([1_000, 100_000])
    return formula(rng, severity)


def formula(rng: random.Random, severity: str) -> str:
    """STL-ish text: random tokens, or one of the shapes that broke recursive passes."""
    shape = rng.randrange(6)
    deep = rng.choice([50, 400, 1200] if severity == "ci" else [300, 1000, 5000])
    if shape == 0:
        return " ".join(rng.choice(TOKENS) for _ in range(rng.randrange(1, 20)))
    if shape == 1:
        return "!" * deep + "x >= 1"
    if shape == 2:
        return "(" * deep + "x >= 1" + ")" * deep
    if shape == 3:
        return "x" + "^2" * rng.choice([5, 40, 400]) + " >= 1"
    if shape == 4:
        return " & ".join(
            f"F[0,{rng.randrange(1, 9)}] (x >= {rng.random() * 4:.2f})" for _ in range(3)
        )
    return "G[0,5] (" + " -> ".join(["x >= 1"] * rng.choice([3, 50, deep])) + ")"


def spec(rng: random.Random, severity: str) -> Any:
    roll = rng.random()
    if roll < 0.15:
        return any_value(rng, severity)
    predicates: Any = {}
    if rng.random() < 0.5:
        levels = rng.choice([2, 8, 12] if severity == "ci" else [8, 16, 30])
        predicates = {f"p{i}": f"p{i + 1} & p{i + 1}" for i in range(levels)}
        predicates[f"p{levels}"] = "x >= 1"
    elif rng.random() < 0.3:
        predicates = {rng.choice(HOSTILE_STRINGS): any_value(rng, severity)}
    text = formula(rng, severity) if not predicates or rng.random() < 0.5 else "F[0,5] p0"
    body: dict[str, Any] = {"stl_formula": text, "atomic_predicates": predicates}
    if rng.random() < 0.2:
        body["time_unit"] = rng.choice(["s", "step", "fortnight", 3])
    if rng.random() < 0.1:
        try:
            return json.dumps(body)  # some clients send the spec object as JSON text
        except (ValueError, RecursionError):
            return body
    return body


def mission(rng: random.Random, severity: str) -> Any:
    roll = rng.random()
    if roll < 0.3:
        return rng.choice(HOSTILE_STRINGS)
    if roll < 0.4:
        return any_value(rng, severity)
    body = json.loads(json.dumps(TINY_MISSION))
    for _ in range(rng.randrange(1, 4)):
        # ci: not the mission values whose validation issue 18 gives to the mission model
        # (non-finite workspace, clock and speed; names too long for a picture file)
        where = rng.choice([2, 4, 6, 7] if severity == "ci" else range(8))
        if where == 0:
            body["workspace"]["x"] = [0, rng.choice([non_finite(rng), 1e308, -4])]
        elif where == 1:
            body["time_step_s"] = rng.choice([0, -1, 1e12, non_finite(rng)])
        elif where == 2:
            body["horizon_steps"] = rng.choice(
                [0, -3, 1.5, "8"] if severity == "ci" else [0, 10**6, 10**9, 1.5]
            )
        elif where == 3:
            body["vehicle"]["max_speed"] = rng.choice([0, -1, non_finite(rng), 1e308])
        elif where == 4:
            body["regions"] = [
                {"name": f"r{i}", "box": [0, 1, 0, 1], "role": "goal"}
                for i in range(rng.choice([0, 50, 1000] if severity == "ci" else [1000, 20000]))
            ]
        elif where == 5:
            body["name"] = "n" * rng.choice([300, 5000])
        elif where == 6:
            body[rng.choice(HOSTILE_STRINGS)] = any_value(rng, severity)
        elif body["regions"]:
            body["regions"][0]["box"] = [any_value(rng, severity) for _ in range(4)]
    return body


def arguments(tool: str, rng: random.Random, severity: str) -> dict[str, Any]:
    """Arguments for ``tool``: usually shaped like its schema, with hostile values."""
    if rng.random() < 0.08:
        value = any_value(rng, severity)
        return value if isinstance(value, dict) else {"arguments": value}
    args: dict[str, Any] = {}
    if tool in ("decompose_stl", "check_feasibility", "plan_mission"):
        if rng.random() < 0.9:
            args["spec"] = spec(rng, severity)
        if rng.random() < 0.9 or tool != "decompose_stl":
            args["mission"] = mission(rng, severity)
        if rng.random() < 0.4:
            args["level"] = rng.choice([0, 1, 2, 5, -1, "1", 1.5, None, True])
    if tool == "describe_mission":
        args["mission"] = mission(rng, severity)
    if tool == "check_feasibility":
        if rng.random() < 0.3:
            args["start"] = rng.choice(
                [
                    {"x": non_finite(rng)},
                    {"x": 1e308, "y": -1e308},
                    {"q": 1},
                    any_value(rng, severity),
                ]
            )
        if rng.random() < 0.3:
            args["pictures"] = rng.choice(["all", "none", ["s1", "s99"], "yes", 3])
        if rng.random() < 0.2:
            args["detail"] = rng.choice([True, "yes", 1, None])
    if tool == "plan_mission":
        if rng.random() < 0.3:
            args["time_limit_s"] = rng.choice([0.5, 0, -1, 1e308, "30", non_finite(rng)])
        if rng.random() < 0.3:
            args["objective"] = rng.choice(["earliest", "max_robustness", "fastest", 1])
        if rng.random() < 0.2:
            args["solver"] = rng.choice(["highs", "gurobi", "cplex", None])
    if tool == "execute_on_drone":
        args["plan_id"] = rng.choice((*HOSTILE_STRINGS, "p-0123456789"))
        if rng.random() < 0.5:
            args["backend"] = rng.choice(["sim", "mavlink", "crazyflie", "px4", ""])
        if rng.random() < 0.5:
            args["uri"] = rng.choice((*HOSTILE_STRINGS, "udp:127.0.0.1:9", "/bin/true"))
        if rng.random() < 0.7:
            args["confirm"] = rng.choice([True, False, "yes", 1, None, "true"])
        if rng.random() < 0.3:
            args["approval"] = rng.choice(HOSTILE_STRINGS)
        args["wait"] = rng.choice([False, False, "no"])
    if tool in ("flight_status", "abort_flight"):
        args["flight_id"] = rng.choice((*HOSTILE_STRINGS, "f-0123456789"))
    if rng.random() < 0.05:
        args[rng.choice(HOSTILE_STRINGS)] = any_value(rng, severity)
    return args


def cases(n: int, seed: int, severity: str = "ci") -> Iterator[tuple[str, dict[str, Any]]]:
    """``n`` seeded (tool, arguments) cases; every 50th names a tool that does not exist."""
    rng = random.Random(seed)
    for i in range(n):
        if i % 50 == 49:
            yield rng.choice(["", "no_such_tool", "A" * 10_000, "../x"]), {}
            continue
        tool = TOOLS[i % len(TOOLS)]
        yield tool, arguments(tool, rng, severity)


@dataclass
class Tally:
    calls: Counter[str] = field(default_factory=Counter)
    errors: Counter[str] = field(default_factory=Counter)
    failures: list[str] = field(default_factory=list)
    hangs: list[str] = field(default_factory=list)
    seconds: float = 0.0


def short(value: Any, limit: int = 160) -> str:
    try:
        text = json.dumps(value, allow_nan=True)
    except (TypeError, ValueError, RecursionError):
        text = repr(value)
    return text if len(text) <= limit else text[:limit] + f"… ({len(text)} chars)"


def judge(
    tool: str, args: dict[str, Any], result: Any, schemas: dict[str, Any], tally: Tally
) -> None:
    """Count one result: a bare error or a result off its outputSchema is a failure."""
    import jsonschema

    text = "\n".join(getattr(c, "text", "") for c in result.content)
    if result.is_error:
        tally.errors[tool] += 1
        if BARE.match(text.strip()) or not text.strip():
            tally.failures.append(f"{tool}: bare error {text!r} for {short(args)}")
        elif "errors.pydantic.dev" in text:
            tally.failures.append(f"{tool}: raw validation text {text[:120]!r} for {short(args)}")
        elif len(text) > MAX_ERROR_TEXT:
            tally.failures.append(f"{tool}: a {len(text)}-character error (echoed input?)")
        return
    schema = schemas.get(tool)
    if schema is not None:
        try:
            jsonschema.validate(result.structured_content, schema)
        except jsonschema.ValidationError as exc:
            tally.failures.append(f"{tool}: result off its outputSchema ({exc.message[:120]})")


def rss_kb(pid: int | None) -> int | None:
    if pid is None:
        return None
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    except OSError:
        return None
    return None


def server_pid() -> int | None:
    """The newest child process of this one (the server the stdio client started)."""
    me, newest = os.getpid(), None
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        if int(stat.rsplit(")", 1)[1].split()[1]) == me:
            newest = max(newest or 0, int(entry.name))
    return newest


async def run(
    n: int, seed: int, time_limit_s: float, era: str, severity: str, data_dir: Path
) -> dict[str, Any]:
    """Run the cases over stdio; a fresh server after each hang."""
    import anyio
    from mcp import Client
    from mcp.client.stdio import StdioServerParameters
    from mcp.shared.exceptions import MCPError

    script = str(Path(sys.executable).parent / "stl-preflight")
    params = StdioServerParameters(
        command=script,
        args=["serve", "--data-dir", str(data_dir), "--log-level", "ERROR"],
        env={**os.environ, "STL_PREFLIGHT_DATA_DIR": str(data_dir)},
    )
    tally = Tally()
    memory: list[dict[str, Any]] = []
    pending = list(cases(n, seed, severity))
    started = time.monotonic()
    while pending:
        pid: int | None = None
        first: int | None = None
        why = "done"
        async with AsyncExitStack() as stack:
            client = await stack.enter_async_context(Client(params, mode=era))  # type: ignore[arg-type]
            with anyio.fail_after(180):  # a fresh server: the tool list
                pid = server_pid()
                schemas = {t.name: t.output_schema for t in (await client.list_tools()).tools}
                first = rss_kb(pid)
            while pending:
                tool, args = pending.pop(0)
                tally.calls[tool] += 1
                done = n - len(pending)
                if done % 500 == 0:
                    print(
                        f"[{time.monotonic() - started:7.0f} s] {done} cases, "
                        f"{len(tally.failures)} failures, {len(tally.hangs)} hangs, "
                        f"server RSS {rss_kb(pid)} kB",
                        file=sys.stderr,
                        flush=True,
                    )
                try:
                    with anyio.fail_after(time_limit_s):
                        result = await client.call_tool(tool, args)
                except TimeoutError:
                    tally.hangs.append(f"{tool}: no answer in {time_limit_s:g} s for {short(args)}")
                    why = "hang"
                    break
                except MCPError as exc:
                    tally.failures.append(
                        f"{tool}: protocol error {str(exc)[:120]} for {short(args)}"
                    )
                    if rss_kb(pid) is None:  # the server is gone
                        why = "server exited"
                        break
                    continue
                except (ValueError, TypeError, RecursionError) as exc:  # the client refused
                    tally.errors["client refused: " + type(exc).__name__] += 1
                    continue
                judge(tool, args, result, schemas, tally)
            memory.append({"start_kb": first, "end_kb": rss_kb(pid), "pid": pid, "ended": why})
    tally.seconds = time.monotonic() - started
    return {
        "cases": n,
        "seed": seed,
        "era": era,
        "severity": severity,
        "time_limit_s": time_limit_s,
        "seconds": round(tally.seconds, 1),
        "calls": dict(tally.calls),
        "error_results": dict(tally.errors),
        "failures": tally.failures,
        "hangs": tally.hangs,
        "sessions": memory,
    }


def main() -> int:
    import tempfile

    import anyio

    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--cases", type=int, default=10_000)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--time-limit", type=float, default=30.0)
    p.add_argument("--era", default="legacy", choices=("legacy", "2026-07-28"))
    p.add_argument("--severity", default="full", choices=("ci", "full"))
    p.add_argument("--json", type=Path, default=None)
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = anyio.run(run, a.cases, a.seed, a.time_limit, a.era, a.severity, Path(tmp))
    print(
        f"{out['cases']} cases ({out['era']}, {out['severity']}) in {out['seconds']} s: "
        f"{len(out['failures'])} failures, {len(out['hangs'])} hangs, "
        f"{len(out['sessions'])} server session(s)"
    )
    for s in out["sessions"]:
        print(f"  server RSS start {s['start_kb']} kB, end {s['end_kb']} kB ({s['ended']})")
    for line in out["failures"][:50] + out["hangs"][:50]:
        print("  " + line)
    if a.json:
        a.json.write_text(json.dumps(out, indent=1))
    return 0 if not out["failures"] and not out["hangs"] else 1


if __name__ == "__main__":
    raise SystemExit(main())
