"""The Claude Desktop extension: ``mcpb/manifest.json`` against the server it starts.

The official bundler (``@anthropic-ai/mcpb``, pinned in ``mcpb/build.sh``) validates the
manifest's schema and packs the bundle in CI. These tests check what the schema cannot:
the tools and prompts it lists are the server's own (read from the running server, not
from the manifest), the command line Claude Desktop builds from it (``${__dirname}`` and the
``user_config`` values substituted, as the host does) is one the CLI accepts, with the
real-vehicle switch mapped to ``--allow-real-vehicle`` both ways, and the built bundle
(``$STL_PREFLIGHT_MCPB``, made by .ci/run) carries no copyleft vehicle library.
"""

from __future__ import annotations

import json
import os
import re
import zipfile
from pathlib import Path
from typing import Any

import pytest
from packaging_helpers import ROOT, substitute

from stl_preflight import __version__
from stl_preflight.cli.parser import build_parser as _parser
from stl_preflight.config import Settings


def manifest() -> dict[str, Any]:
    return json.loads((ROOT / "mcpb" / "manifest.json").read_text(encoding="utf-8"))


def command_line(data_dir: str, allow: bool) -> list[str]:
    config = manifest()["server"]["mcp_config"]
    values = {
        "__dirname": str(ROOT),
        "user_config.data_dir": data_dir,
        "user_config.allow_real_vehicle": "true" if allow else "false",
    }
    return [substitute(config["command"], values)] + [substitute(a, values) for a in config["args"]]


def test_the_manifest_runs_the_package_with_uv_and_its_version() -> None:
    data = manifest()
    assert data["server"]["type"] == "uv" and data["server"]["mcp_config"]["command"] == "uv"
    assert data["version"] == __version__
    assert (ROOT / data["server"]["entry_point"]).is_file()
    assert set(data["user_config"]) == {"data_dir", "allow_real_vehicle"}
    assert data["user_config"]["allow_real_vehicle"]["default"] is False


@pytest.mark.parametrize("allow", [False, True])
def test_the_real_vehicle_switch_maps_to_the_servers_flag(allow: bool, tmp_path: Path) -> None:
    argv = command_line(str(tmp_path), allow)
    assert argv[:4] == ["uv", "run", "--directory", str(ROOT)]
    assert argv[4] == "stl-preflight"  # the console script of pyproject.toml
    args = _parser().parse_args(argv[5:])
    assert args.command == "serve" and args.transport == "stdio"
    assert args.allow_real_vehicle is allow
    assert args.data_dir == tmp_path


@pytest.mark.anyio
async def test_the_listed_tools_and_prompts_are_the_servers(settings: Settings) -> None:
    from mcp import Client

    from stl_preflight.server.app import build_server

    async with Client(build_server(settings)) as client:
        tools = {t.name for t in (await client.list_tools()).tools}
        prompts = {
            p.name: [a.name for a in p.arguments or []]
            for p in (await client.list_prompts()).prompts
        }
    data = manifest()
    assert {t["name"] for t in data["tools"]} == tools
    assert {p["name"]: p["arguments"] for p in data["prompts"]} == prompts


def test_the_built_bundle_has_the_manifest_and_no_copyleft_library() -> None:
    built = os.environ.get("STL_PREFLIGHT_MCPB")
    if not built:
        if os.environ.get("CI"):
            pytest.fail("STL_PREFLIGHT_MCPB is not set: .ci/run builds the bundle first")
        pytest.skip("no built bundle: run mcpb/build.sh and set STL_PREFLIGHT_MCPB")
    with zipfile.ZipFile(built) as z:
        names = z.namelist()
        packed = json.loads(z.read("manifest.json"))
    assert packed == manifest()
    assert {"icon.png", "pyproject.toml", "stl_preflight/cli/main.py"} <= set(names)
    assert not [n for n in names if re.search(r"cflib|pymavlink|site-packages|\.venv", n)]


def test_the_flag_refuses_a_value_that_is_not_true_or_false() -> None:
    """A host that substituted something else (``yes``, an empty string) does not start a
    server that might fly real vehicles by mistake: argparse exits with status 2."""
    for bad in ("yes", "", "1"):
        with pytest.raises(SystemExit) as raised:
            _parser().parse_args(["serve", f"--allow-real-vehicle={bad}"])
        assert raised.value.code == 2
