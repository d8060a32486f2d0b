"""The CLI as a person and a script use it: tables, exit statuses, fly's confirmation, pipes.

Each test runs ``python -m stl_preflight`` as a subprocess (what the console script runs)
and reads what a user sees: stdout, stderr and the exit status. Verdicts are checked
against answers computed here from the mission's numbers, not against the tool's output.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest
import yaml
from cli_helpers import COMMAND, env_for, run

import stl_preflight.mission as mission_pkg
from stl_preflight.cli.codes import (
    EXIT_ERROR,
    EXIT_INFEASIBLE,
    EXIT_OK,
    EXIT_UNDECIDED,
    PLAN_EXIT,
    VERDICT_EXIT,
)
from stl_preflight.store import Store

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(300)]

HALF_PLANE = yaml.safe_load(
    (Path(mission_pkg.__file__).parent / "bundled" / "half-plane.yaml").read_text()
)


def spec_file(tmp_path: Path, formula: str, **predicates: str) -> Path:
    path = tmp_path / "spec.json"
    path.write_text(json.dumps({"stl_formula": formula, "atomic_predicates": predicates}))
    return path


def rows(table: str, first: str) -> list[list[str]]:
    """The rows of a printed table whose first cell is ``first`` (split on 2+ spaces)."""
    import re

    out = []
    for line in table.splitlines():
        cells = re.split(r"\s{2,}", line.strip())
        if cells and cells[0] == first:
            out.append(cells)
    return out


def test_check_prints_the_verdict_table_and_exits_infeasible(tmp_path: Path) -> None:
    # Oracle: from rest, |v| <= 1 m/s and |a| <= 1 m/s^2 cover at most T - 0.5 m in T s
    # (accelerate 1 s, then cruise); g1's nearest point is farther than that in 5 s.
    (x0, y0), (vmax, amax) = (
        (HALF_PLANE["start"]["x"], HALF_PLANE["start"]["y"]),
        (HALF_PLANE["vehicle"]["max_speed"], HALF_PLANE["vehicle"]["max_accel"]),
    )
    g1 = next(r["box"] for r in HALF_PLANE["regions"] if r["name"] == "g1")
    dx = max(g1[0] - x0, 0.0, x0 - g1[1])
    dy = max(g1[2] - y0, 0.0, y0 - g1[3])
    reach_5s = vmax * 5 - vmax**2 / (2 * amax)
    assert (dx**2 + dy**2) ** 0.5 > reach_5s  # the spec below cannot be met

    result = run(
        "check", str(spec_file(tmp_path, "F[0,5] g1")), "-m", "half-plane", data_dir=tmp_path
    )
    assert result.returncode == EXIT_INFEASIBLE, result.stderr
    assert result.stderr == ""  # quiet: no JAX backend probe, no solver banner
    header = rows(result.stdout, "ID")
    assert header and header[0] == ["ID", "verdict", "conclusive", "margin", "reason"]
    (row,) = rows(result.stdout, "s1")
    assert row[1:3] == ["infeasible", "yes"]
    assert float(row[3]) < 0 and "g1" in row[4]
    assert "verdict: infeasible; infeasible IDs: s1" in result.stdout


def test_check_of_a_feasible_spec_exits_0_with_its_witness(tmp_path: Path) -> None:
    assert HALF_PLANE["start"]["x"] >= 0  # the start satisfies x >= 0: hovering is a witness
    spec = spec_file(tmp_path, "G[0,10] east", east="x >= 0")
    result = run("check", str(spec), "-m", "half-plane", data_dir=tmp_path)
    assert result.returncode == EXIT_OK, result.stdout + result.stderr
    assert rows(result.stdout, "s1")[0][1] == "feasible"
    assert "verdict: feasible; witness plan p-" in result.stdout


def test_every_verdict_and_plan_status_has_its_documented_exit_status() -> None:
    from typing import get_args

    from stl_preflight.reach.report import OverallVerdict
    from stl_preflight.tools.planning import PlanStatus

    assert set(VERDICT_EXIT) == set(get_args(OverallVerdict))
    assert set(PLAN_EXIT) == set(get_args(PlanStatus))
    assert VERDICT_EXIT["feasible"] == EXIT_OK
    assert VERDICT_EXIT["infeasible"] == EXIT_INFEASIBLE
    # pieces_feasible is necessary, not sufficient: never reported as success
    assert VERDICT_EXIT["pieces_feasible"] == VERDICT_EXIT["marginal"] == EXIT_UNDECIDED
    assert len({EXIT_OK, EXIT_ERROR, EXIT_INFEASIBLE, EXIT_UNDECIDED}) == 4


def test_plan_summary_then_fly_refuses_without_a_yes_and_flies_with_one(tmp_path: Path) -> None:
    spec = spec_file(tmp_path, "G[0,5] east", east="x >= 0")
    planned = run("plan", str(spec), "-m", "half-plane", "--waypoints", data_dir=tmp_path)
    assert planned.returncode == EXIT_OK, planned.stdout + planned.stderr
    assert planned.stderr == ""
    (plan_row,) = rows(planned.stdout, "plan_id")
    plan_id = plan_row[1]
    assert plan_id.startswith("p-") and rows(planned.stdout, "status")[0][1] == "planned"
    count = int(rows(planned.stdout, "waypoints")[0][1].split()[0])
    horizon = HALF_PLANE["horizon_steps"]
    assert count == horizon + 1  # one waypoint per step of the mission, both ends included
    step = HALF_PLANE["time_step_s"]
    times = [float(r[0][0]) for k in range(count) if (r := rows(planned.stdout, f"{k * step:g}"))]
    assert times == [k * step for k in range(count)]  # the --waypoints table: every t_s
    assert f"stl-preflight fly {plan_id}" in planned.stdout

    store = Store(tmp_path / "stl-preflight.sqlite3")
    for answer in ("n\n", "", "maybe\n"):  # no, end of input, anything but yes
        refused = run("fly", plan_id, data_dir=tmp_path, stdin=answer)
        assert refused.returncode == EXIT_ERROR, refused.stderr
        assert "not flown" in refused.stderr and "nothing was sent" in refused.stderr
        assert "[y/N]" in refused.stderr and "passed: " in refused.stderr  # the gates ran
        assert store.list_ids("flight") == []

    flown = run("fly", plan_id, "--sim-time-scale", "0", data_dir=tmp_path, stdin="y\n")
    assert flown.returncode == EXIT_OK, flown.stdout + flown.stderr
    assert rows(flown.stdout, "status")[0][1] == "completed"
    assert rows(flown.stdout, "satisfied")[0][1] == "True"
    assert len(store.list_ids("flight")) == 1


def test_fly_refuses_an_unknown_plan_and_a_real_backend_without_its_uri(tmp_path: Path) -> None:
    unknown = run("fly", "p-0000000000", "--yes", data_dir=tmp_path)
    assert unknown.returncode == EXIT_ERROR and "p-0000000000" in unknown.stderr
    no_uri = run("fly", "p-0000000000", "--backend", "mavlink", "--yes", data_dir=tmp_path)
    assert no_uri.returncode == EXIT_ERROR and "needs a uri" in no_uri.stderr


def test_decompose_needs_no_mission(tmp_path: Path) -> None:
    spec = spec_file(tmp_path, "G[0,9](a & b)", a="x >= 1", b="y <= 2")
    result = run("decompose", str(spec), "--level", "0", data_dir=tmp_path)
    assert result.returncode == EXIT_OK, result.stderr
    # G(a & b) = G a & G b (exact, level 0)
    assert [r for r in rows(result.stdout, "s1") + rows(result.stdout, "s2")] == [
        ["s1", "split_always", "exact", "G[0,9] a"],
        ["s2", "split_always", "exact", "G[0,9] b"],
    ]


def test_lint_findings_are_printed_whole_with_their_fix(tmp_path: Path) -> None:
    spec = spec_file(tmp_path, "F[0,20] on_line", on_line="x == 3.25")
    as_json = run("decompose", str(spec), "-m", "half-plane", "--json", data_dir=tmp_path)
    findings = [d for d in json.loads(as_json.stdout)["diagnostics"] if d.get("fix")]
    assert findings, as_json.stdout  # an equality is a measure-zero set: lint has a fix
    table = run("decompose", str(spec), "-m", "half-plane", data_dir=tmp_path)
    for d in findings:
        assert d["message"] in table.stdout and f"fix: {d['fix']}" in table.stdout


def test_a_closed_stdout_ends_quietly(tmp_path: Path) -> None:
    with subprocess.Popen(
        [*COMMAND, "missions", "--schema"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        env=env_for(tmp_path),
    ) as process:
        assert process.stdout is not None and process.stderr is not None
        process.stdout.close()  # the reader is gone before the first write (`| head` quit)
        err = process.stderr.read().decode()
        status = process.wait(timeout=60)
    assert status == 141
    assert "Traceback" not in err and "BrokenPipeError" not in err, err


def test_help_documents_every_subcommand_option_and_the_exit_statuses(tmp_path: Path) -> None:
    top = run("--help", data_dir=tmp_path)
    assert top.returncode == 0 and "exit status:" in top.stdout
    for command in ("serve", "demo", "agent", "decompose", "check", "plan", "fly", "missions"):
        assert command in top.stdout
    serve = run("serve", "--help", data_dir=tmp_path).stdout
    assert "--transport" in serve and "streamable HTTP" in serve and "DEBUG also shows" in serve
    check = run("check", "--help", data_dir=tmp_path).stdout
    assert "decomposition level: 0 exact rules only" in check and "3  infeasible" in check
    demo = run("demo", "--help", data_dir=tmp_path).stdout
    assert "default: ./demo-output" in demo and "--keep" in demo


@pytest.mark.parametrize("level", ["INFO", "DEBUG"])
def test_other_libraries_speak_only_at_debug(level: str, tmp_path: Path) -> None:
    code = (
        "import logging\n"
        "from stl_preflight.cli.main import configure_logging\n"
        f"configure_logging({level!r})\n"
        "import jax.numpy as jnp\n"
        "jnp.zeros(1).block_until_ready()\n"  # JAX probes its backends here
        "logging.getLogger('stl_preflight.test').info('ours')\n"
    )
    result = subprocess.run(
        [COMMAND[0], "-c", code], capture_output=True, text=True, timeout=120,
        env=env_for(tmp_path), check=False,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    assert "stl_preflight.test: ours" in result.stderr  # our own INFO shows at INFO
    jax_lines = [ln for ln in result.stderr.splitlines() if " jax." in ln]
    if level == "INFO":
        assert jax_lines == [], jax_lines  # no "Unable to initialize backend 'tpu'"
    else:
        assert any("Initializing backend" in ln for ln in jax_lines), result.stderr[-2000:]
