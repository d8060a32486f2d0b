"""What 2026 clients use, in both protocol eras: completions, icons, pictures for the person,
and a clear error for a prompt that does not exist.

Oracles: the mission names come from the bundled folder on disk (not from the loader the
completion uses), the icon is decoded and measured as a PNG, the picture cap is checked on
files of known sizes.
"""

from __future__ import annotations

import base64
import io
from pathlib import Path

import pytest
from mcp import Client
from mcp.shared.exceptions import MCPError
from mcp_types import PromptReference, ResourceTemplateReference
from PIL import Image

from stl_preflight.config import Settings
from stl_preflight.server import results
from stl_preflight.server.app import build_server

pytestmark = pytest.mark.anyio

ERAS = ["legacy", "2026-07-28"]
BUNDLED = Path(__file__).resolve().parents[2] / "stl_preflight" / "mission" / "bundled"


def on_disk() -> list[str]:
    return sorted(p.stem for p in BUNDLED.glob("*.yaml"))


@pytest.mark.parametrize("era", ERAS)
async def test_mission_arguments_complete_to_the_bundled_missions(
    era: str, settings: Settings
) -> None:
    assert len(on_disk()) >= 3
    async with Client(build_server(settings), mode=era) as client:
        if era == "legacy":  # a 2026-07-28 session has no handshake to declare it in
            assert client.server_capabilities.completions is not None
        everything = await client.complete(
            PromptReference(type="ref/prompt", name="translate_command"),
            {"name": "mission", "value": ""},
        )
        school = await client.complete(
            PromptReference(type="ref/prompt", name="explain_infeasibility"),
            {"name": "mission", "value": "Sch"},
        )
        template = await client.complete(
            ResourceTemplateReference(type="ref/resource", uri="mission://{name}"),
            {"name": "name", "value": "half_"},
        )
        other = await client.complete(
            PromptReference(type="ref/prompt", name="translate_command"),
            {"name": "command", "value": "fly"},
        )
    assert everything.completion.values == on_disk()
    assert school.completion.values == [n for n in on_disk() if n.startswith("sch")]
    assert template.completion.values == [n for n in on_disk() if n.startswith("half-")]
    assert template.completion.values == ["half-plane", "half-plane-windy"]
    assert other.completion.values == []


@pytest.mark.parametrize("mode", ["legacy", "auto"])
async def test_the_server_and_every_tool_have_a_small_png_icon(
    mode: str, settings: Settings
) -> None:
    """``auto``: the client asks ``server/discover`` (2026-07-28), where the server info is."""
    async with Client(build_server(settings), mode=mode) as client:
        tools = (await client.list_tools()).tools
        info = client.server_info
        version = client.protocol_version
    assert (version == "2026-07-28") is (mode == "auto")
    assert info is not None and info.icons
    for icons in [info.icons, *(t.icons for t in tools)]:
        assert icons, "an entry has no icon"
        (icon,) = icons
        head, data = icon.src.split(",", 1)
        assert head == "data:image/png;base64" and icon.mime_type == "image/png"
        png = base64.b64decode(data)
        assert len(png) < 2_000  # sent with every tool in every tools/list
        assert Image.open(io.BytesIO(png)).size == (64, 64) and icon.sizes == ["64x64"]


@pytest.mark.parametrize("era", ERAS)
async def test_pictures_are_for_the_person(era: str, settings: Settings) -> None:
    async with Client(build_server(settings), mode=era) as client:
        described = await client.call_tool("describe_mission", {"mission": "corridor"})
    images = [c for c in described.content if c.type == "image"]
    assert images, "describe_mission returned no picture"
    for image in images:
        assert image.annotations is not None and image.annotations.audience == ["user"]
        assert Image.open(io.BytesIO(base64.b64decode(image.data))).format == "PNG"


def test_a_picture_over_the_cap_is_named_not_inlined(tmp_path: Path) -> None:
    small, big = tmp_path / "small.png", tmp_path / "big.png"
    Image.new("RGB", (8, 8)).save(small)
    big.write_bytes(b"\x89PNG" + b"\0" * results.PICTURE_CAP_BYTES)
    images, skipped = results.pictures([small, big, tmp_path / "missing.png"])
    assert len(images) == 1 and images[0].annotations == results.FOR_THE_PERSON
    assert skipped == [f"{big} ({results.PICTURE_CAP_BYTES + 4} bytes)"]


@pytest.mark.parametrize("era", ERAS)
async def test_an_unknown_prompt_is_an_invalid_params_error_with_the_names(
    era: str, settings: Settings
) -> None:
    async with Client(build_server(settings), mode=era) as client:
        with pytest.raises(MCPError) as raised:
            await client.get_prompt("translate", {"command": "x"})
    assert raised.value.error.code == -32602
    message = raised.value.error.message
    assert "no prompt 'translate'" in message and "translate_command" in message
