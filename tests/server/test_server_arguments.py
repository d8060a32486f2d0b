"""Argument errors reach the model in the project's what/where/fix form, not pydantic's text.

Through the SDK's in-process client: the text a model reads for a missing argument and an
out-of-range one, and the call that applies the fix succeeds.
"""

from __future__ import annotations

import mcp_types as types
import pytest
from mcp import Client

from stl_preflight.config import Settings
from stl_preflight.server.app import build_server

pytestmark = pytest.mark.anyio

SPEC = {"stl_formula": "F[0,10] g1", "atomic_predicates": {}}


def text_of(result: types.CallToolResult) -> str:
    return "\n".join(c.text for c in result.content if isinstance(c, types.TextContent))


def assert_project_form(text: str) -> None:
    assert text.startswith("invalid arguments for ") and "\nFix: call " in text, text
    for raw in ("pydantic", "https://", "Input should", "Field required", "validation error"):
        assert raw not in text, text


async def test_a_missing_mission_and_a_level_out_of_range(settings: Settings) -> None:
    async with Client(build_server(settings), mode="legacy") as client:
        missing = await client.call_tool("check_feasibility", {"spec": SPEC})
        level = await client.call_tool("decompose_stl", {"spec": SPEC, "level": 5})
        fixed = await client.call_tool(
            "decompose_stl", {"spec": SPEC, "level": 2, "mission": "corridor"}
        )
    assert missing.is_error and level.is_error
    text = text_of(missing)
    assert_project_form(text)
    assert "the required argument mission is missing" in text
    assert "a bundled mission's name" in text  # the fix says what a mission argument is
    text = text_of(level)
    assert_project_form(text)
    assert "level = 5 is refused: it must be an integer >= 0 and <= 2" in text
    assert not fixed.is_error, text_of(fixed)
