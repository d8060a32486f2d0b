"""``stl-preflight demo``: the infeasible → feedback → edited → planned → flown story per mission."""

from __future__ import annotations

import io
from pathlib import Path

import pytest

from stl_preflight.clients.demo import STORIES, run_session

pytestmark = [pytest.mark.anyio, pytest.mark.e2e, pytest.mark.slow, pytest.mark.timeout(900)]


async def test_demo_tells_the_whole_story_on_every_bundled_mission(tmp_path: Path) -> None:
    out = tmp_path / "demo-output"
    stream = io.StringIO()
    demo = await run_session(out, stream)
    text = stream.getvalue()

    assert demo.ok, text[-4000:]
    assert [o.mission for o in demo.outcomes] == ["school-bus", "corridor", "half-plane"]
    firsts = {o.mission: o.first for o in demo.outcomes}
    assert firsts == {
        "school-bus": "infeasible (s7)",
        "corridor": "infeasible (s7)",
        "half-plane": "infeasible (s3)",
    }
    for o in demo.outcomes:
        assert o.repaired in ("feasible", "pieces_feasible"), o
        assert o.plan.startswith("p-") and o.flight.endswith("satisfied"), o

    # the feedback prompt was rendered by the server from the stored report, with the map's reason
    assert "prompts/get explain_infeasibility(report=r-" in text
    assert "Blocked by: o2 (obstacle, box [4, 7, 6, 10], always); school" in text
    assert (
        "Earliest feasible deadline: at least step 10" in text
    )  # half-plane, too soon: g1 is 9.5 m away at 1 m/s
    assert "Empty target" in text  # corridor, g2 is not in r1
    for story in STORIES:
        explain = (out / f"{story.mission}-3-explain_infeasibility.md").read_text()
        assert "## What cannot be done" in explain and "Infeasible IDs: s" in explain
        assert (out / f"{story.mission}-3-repair_spec.md").is_file()
        for step in ("0-map", "2-check", "5-plan", "6-flight"):
            picture = out / f"{story.mission}-{step}.png"
            assert picture.read_bytes().startswith(b"\x89PNG"), picture
    assert f"pictures and prompts: {out.resolve()}" in text
    assert "0 failed" in text
