"""End to end through the real MCP client over stdio against the ``stl-preflight`` script."""

from __future__ import annotations

import base64
import json
from typing import Any

import pytest
from mcp_types import CallToolResult, ImageContent, TextContent

SCHOOL_BUS_CORRECT = {
    "STL_formula": "G[0,60](!o1 & !o2 & !o3 & !school) & F[0,60](g1) & F[0,60](g2) & F[0,60](g3) & F[60,60](start)",
    "atomic_predicates": {},
}
pytestmark = [pytest.mark.anyio, pytest.mark.e2e, pytest.mark.timeout(180)]

ALL_TOOLS = {
    "decompose_stl",
    "describe_mission",
    "list_missions",
    "check_feasibility",
    "plan_mission",
    "execute_on_drone",
    "flight_status",
    "abort_flight",
}


def text_of(result: CallToolResult) -> str:
    return "\n".join(c.text for c in result.content if isinstance(c, TextContent))


def pieces(result: CallToolResult) -> list[tuple[str, str, str, bool]]:
    assert not result.is_error, text_of(result)
    data: dict[str, Any] = result.structured_content or {}
    return [(s["id"], s["text"], s["rule"], s["exact"]) for s in data["subformulas"]]


async def test_server_lists_every_tool_with_annotations_and_output_schemas(connect: Any) -> None:
    async with connect() as session:
        assert "decompose_stl" in (session.instructions or "")
        tools = {t.name: t for t in (await session.list_tools()).tools}
    assert set(tools) == ALL_TOOLS
    for name in (
        "decompose_stl",
        "describe_mission",
        "list_missions",
        "check_feasibility",
        "flight_status",
    ):
        assert (
            tools[name].annotations is not None and tools[name].annotations.read_only_hint is True
        ), name
    execute = tools["execute_on_drone"].annotations
    assert (
        execute is not None and execute.destructive_hint is True and execute.read_only_hint is False
    )
    plan = tools["plan_mission"].annotations
    assert plan is not None and plan.read_only_hint is False and plan.destructive_hint is False
    for name in ("decompose_stl", "describe_mission", "list_missions"):
        schema = tools[name].output_schema
        assert schema is not None and schema.get("type") == "object", name
    assert {"id", "rule", "exact", "parent_text"} <= set(
        tools["decompose_stl"].output_schema["$defs"]["SubformulaInfo"]["properties"]  # type: ignore[index]
    )
    assert tools["decompose_stl"].input_schema["properties"]["level"]["maximum"] == 2


async def test_server_decomposes_paper_specs_with_stable_ids_rules_and_exactness(
    connect: Any,
) -> None:
    until_spec = {
        "stl_formula": "G[0,30](!o1) & (r1 U[5,20] g1) & F[0,30](g2 & r2)",
        "atomic_predicates": {
            "o1": "x >= 1 & x <= 4 & y >= 3 & y <= 5",
            "r1": "x <= 5",
            "g1": "x >= 9 & y >= 9",
            "g2": "x >= 8 & x <= 9 & y >= 7 & y <= 8",
            "r2": "y >= 0",
        },
    }
    async with connect() as session:
        bus = await session.call_tool(
            "decompose_stl", {"spec": SCHOOL_BUS_CORRECT, "mission": "school-bus", "level": 1}
        )
        bus_again = await session.call_tool(
            "decompose_stl",
            {"spec": json.dumps(SCHOOL_BUS_CORRECT), "mission": "school-bus", "level": 1},
        )
        levels = [
            await session.call_tool("decompose_stl", {"spec": until_spec, "level": k})
            for k in (0, 1, 2)
        ]

    # G over a conjunction splits exactly; the reaches are top-level conjuncts.
    assert pieces(bus) == [
        ("s1", "G[0,60] !o1", "split_always", True),
        ("s2", "G[0,60] !o2", "split_always", True),
        ("s3", "G[0,60] !o3", "split_always", True),
        ("s4", "G[0,60] !school", "split_always", True),
        ("s5", "F[0,60] g1", "conjunct", True),
        ("s6", "F[0,60] g2", "conjunct", True),
        ("s7", "F[0,60] g3", "conjunct", True),
        ("s8", "F[60,60] start", "conjunct", True),
    ]
    assert pieces(bus_again) == pieces(bus)  # same spec (as JSON text this time) → same IDs

    level0, level1, level2 = (pieces(r) for r in levels)
    assert level0 == [
        ("s1", "G[0,30] !o1", "conjunct", True),
        ("s2", "r1 U[5,20] g1", "conjunct", True),
        ("s3", "F[0,30](g2 & r2)", "conjunct", True),
    ]
    # level 1: φ1 U[a,b] φ2 → G[0,b] φ1 ∧ F[a,b] φ2, conservative, parent = the until
    assert level1[1:3] == [
        ("s2", "G[0,20] r1", "split_until", False),
        ("s3", "F[5,20] g1", "split_until", False),
    ]
    parents = {
        s["id"]: s["parent_text"] for s in (levels[1].structured_content or {})["subformulas"]
    }
    assert parents == {"s1": None, "s2": "r1 U[5,20] g1", "s3": "r1 U[5,20] g1", "s4": None}
    # level 2: F[a,b](φ1 ∧ φ2) → G[a,b] φ1 ∧ F[a,b] φ2 keeps the smaller set (the goal) under F
    assert level2[3:] == [
        ("s4", "G[0,30] r2", "split_eventually", False),
        ("s5", "F[0,30] g2", "split_eventually", False),
    ]
    counts = (levels[2].structured_content or {})["counts"]
    assert counts["subformulas"] == 5 and counts["exact"] == 1 and counts["conservative"] == 4


async def test_server_reports_broken_specs_as_tool_errors_with_position_and_fix(
    connect: Any,
) -> None:
    async with connect() as session:
        unclosed = await session.call_tool(
            "decompose_stl",
            {
                "spec": {"stl_formula": "G[0,60](!o1 & F[0,60] g1", "atomic_predicates": {}},
                "mission": "school-bus",
            },
        )
        unknown = await session.call_tool(
            "decompose_stl",
            {
                "spec": {"stl_formula": "F[0,60] g7", "atomic_predicates": {}},
                "mission": "school-bus",
            },
        )
        bad_level = await session.call_tool(
            "decompose_stl", {"spec": SCHOOL_BUS_CORRECT, "level": 3}
        )
        bad_mission = await session.call_tool("describe_mission", {"mission": "moon-base"})
    assert unclosed.is_error
    text = text_of(unclosed)
    assert "character 7" in text and "never closed" in text and "Fix:" in text
    assert unknown.is_error
    text = text_of(unknown)
    assert "g7" in text and "g1" in text and "g3" in text  # the names that exist
    assert bad_level.is_error and "level" in text_of(bad_level)
    assert bad_mission.is_error and "school-bus" in text_of(bad_mission)


async def test_server_describes_a_mission_with_text_and_a_map_image(connect: Any) -> None:
    async with connect() as session:
        result = await session.call_tool("describe_mission", {"mission": "school-bus"})
        listing = await session.call_tool("list_missions", {})
    assert not result.is_error, text_of(result)
    data = result.structured_content or {}
    assert data["mission"]["name"] == "school-bus"
    assert {r["name"] for r in data["mission"]["regions"]} >= {
        "o1",
        "o2",
        "o3",
        "g1",
        "g2",
        "g3",
        "school",
    }
    summary = text_of(result)
    assert "o1: box [1, 4, 3, 5]" in summary and "08:30" in summary and "60 steps" in summary
    images = [c for c in result.content if isinstance(c, ImageContent)]
    assert len(images) == 1 and images[0].mime_type == "image/png"
    assert base64.b64decode(images[0].data).startswith(b"\x89PNG")
    names = [m["name"] for m in (listing.structured_content or {})["missions"]]
    assert names == ["corridor", "corridor-windy", "half-plane", "half-plane-windy", "school-bus"]


async def test_server_serves_mission_resources_and_the_schema(connect: Any) -> None:
    async with connect() as session:
        listed = {str(r.uri) for r in (await session.list_resources()).resources}
        templates = {
            t.uri_template for t in (await session.list_resource_templates()).resource_templates
        }
        mission = await session.read_resource("mission://school-bus")
        schema = await session.read_resource("schema://mission")
    assert {
        "mission://school-bus",
        "mission://corridor",
        "mission://half-plane",
        "schema://mission",
    } <= listed
    assert {
        "mission://{name}",
        "plan://{plan_id}",
        "report://{report_id}",
        "flight://{flight_id}",
    } <= templates
    text = mission.contents[0].text  # type: ignore[union-attr]
    assert "name: school-bus" in text and "school" in text and "08:30" in text
    body = json.loads(schema.contents[0].text)  # type: ignore[union-attr]
    assert {"workspace", "regions", "start", "horizon_steps"} <= set(body["properties"])


async def test_server_translate_prompt_gives_the_map_and_the_format(connect: Any) -> None:
    async with connect() as session:
        prompts = {p.name: p for p in (await session.list_prompts()).prompts}
        result = await session.get_prompt(
            "translate_command",
            {"command": "Pick up at g1 and come back.", "mission": "school-bus"},
        )
    assert {a.name for a in prompts["translate_command"].arguments or []} == {"command", "mission"}
    text = result.messages[0].content.text  # type: ignore[union-attr]
    assert "Pick up at g1 and come back." in text
    assert "o1: box [1, 4, 3, 5]" in text and "`x >= 1 & x <= 4 & y >= 3 & y <= 5`" in text
    assert "school: box [7, 10, 6, 7], active steps 0-60 (08:30-09:00)" in text
    assert '"stl_formula"' in text and "atomic_predicates" in text and "x, y, vx, vy" in text
