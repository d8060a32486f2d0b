"""Every client configuration snippet in the README, started exactly as the client would.

Each snippet sits in the README under a ``<!-- snippet: NAME -->`` marker: a JSON file
(Claude Desktop, Cursor: ``mcpServers``; VS Code: ``servers``) or a ``claude mcp add``
line (Claude Code: the command after ``--``). The test reads the command, the arguments
and the ``env`` from the README text itself, starts them through the MCP SDK's stdio
client from an empty environment (``PATH`` holding only the folder of the installed
``stl-preflight``, as after ``pipx install``; ``HOME`` a fresh folder; nothing else of this
shell), lists the tools and calls ``list_missions``.
"""

from __future__ import annotations

import json
import re
import shlex
from pathlib import Path
from typing import Any

import pytest
from mcp import ClientSession
from mcp.client.stdio import StdioServerParameters, stdio_client
from packaging_helpers import ROOT

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(300)]

EXPECTED = {"claude-desktop", "claude-code", "vscode", "cursor"}
MARKER = re.compile(r"<!-- snippet: ([a-z-]+) -->\s*```(\w+)\n(.*?)```", re.S)


def snippets() -> dict[str, tuple[str, str]]:
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    return {name: (lang, body) for name, lang, body in MARKER.findall(readme)}


def command_of(lang: str, body: str) -> dict[str, Any]:
    """``{"command", "args", "env"}`` of one snippet, as the client reads it."""
    if lang == "json":
        data = json.loads(body)
        (entry,) = (data.get("mcpServers") or data["servers"]).values()
        assert entry.get("type", "stdio") == "stdio"
        return {"command": entry["command"], "args": entry["args"], "env": entry.get("env", {})}
    (line,) = [ln for ln in body.splitlines() if ln.startswith("claude mcp add")]
    words = shlex.split(line)
    env = dict(words[i + 1].split("=", 1) for i, w in enumerate(words) if w in ("-e", "--env"))
    command, *args = words[words.index("--") + 1 :]
    return {"command": command, "args": args, "env": env}


def test_the_readme_has_a_snippet_for_every_client() -> None:
    assert set(snippets()) == EXPECTED


@pytest.mark.anyio
@pytest.mark.parametrize("name", sorted(EXPECTED))
async def test_each_snippet_starts_the_server_from_an_empty_environment(
    name: str, script: str, tmp_path: Path
) -> None:
    lang, body = snippets()[name]
    given = command_of(lang, body)
    assert given["command"] == "stl-preflight"  # found on PATH, as pipx/uv tool installs it
    env = {"PATH": str(Path(script).parent), "HOME": str(tmp_path)} | given["env"]
    params = StdioServerParameters(
        command=given["command"], args=given["args"], env=env, cwd=str(tmp_path)
    )
    with open(tmp_path / "stderr.log", "w", encoding="utf-8") as errlog:
        async with (
            stdio_client(params, errlog=errlog) as (read, write),
            ClientSession(read, write) as session,
        ):
            await session.initialize()
            names = {t.name for t in (await session.list_tools()).tools}
            listed = await session.call_tool("list_missions", {})
    assert {"decompose_stl", "check_feasibility", "plan_mission"} <= names
    assert not listed.is_error
    assert "school-bus" in json.dumps(listed.structured_content)
    # nothing of this shell leaked in: the data went under the fresh HOME (or the snippet's env)
    data = Path(given["env"].get("STL_PREFLIGHT_DATA_DIR", tmp_path / ".local/share"))
    assert data.expanduser().exists()
