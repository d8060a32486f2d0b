"""The two ways that run the package through ``uv``, started as a client starts them.

* The Claude Desktop extension: the built ``.mcpb`` (``$STL_PREFLIGHT_MCPB``) unpacked as
  the host unpacks it, its ``mcp_config`` with ``${__dirname}`` and the ``user_config``
  values substituted (the host's job), started through the SDK's stdio client: ``uv run``
  installs the bundled project's default dependencies and starts the server.
* ``uvx --from <wheel> stl-preflight serve`` (the README's line until the package is on
  PyPI), the wheel from ``$STL_PREFLIGHT_DIST`` or built here.

Both need ``uv`` (a dev dependency; CI has it) and the package index: slow, hence
``slow``; skipped with the reason without ``uv`` locally, a failure in CI.
"""

from __future__ import annotations

import json
import os
import shutil
import sys
import zipfile
from pathlib import Path

import pytest
from mcp import ClientSession
from mcp.client.stdio import StdioServerParameters, stdio_client
from packaging_helpers import only, substitute

pytestmark = [pytest.mark.slow, pytest.mark.e2e, pytest.mark.anyio, pytest.mark.timeout(900)]

CERTS = "/etc/ssl/certs/ca-certificates.crt"


def uv() -> Path:
    here = Path(sys.executable).parent / "uv"
    found = here if here.is_file() else shutil.which("uv")
    if found is None:
        if os.environ.get("CI"):
            pytest.fail("uv is required in CI (it is a dev dependency: make dev)")
        pytest.skip("uv not found: pip install uv to run the uv/uvx start tests")
    return Path(found)


def uv_env(tmp_path: Path) -> dict[str, str]:
    """A client's bare environment: ``uv`` on PATH, a fresh HOME, uv's cache shared."""
    env = {
        "PATH": f"{uv().parent}{os.pathsep}/usr/bin{os.pathsep}/bin",
        "HOME": str(tmp_path / "home"),
        "UV_CACHE_DIR": os.environ.get("UV_CACHE_DIR", str(Path.home() / ".cache" / "uv")),
    }
    for name in ("SSL_CERT_FILE", "UV_INDEX_URL", "UV_DEFAULT_INDEX"):
        if os.environ.get(name):
            env[name] = os.environ[name]
    if "SSL_CERT_FILE" not in env and Path(CERTS).is_file():
        env["SSL_CERT_FILE"] = CERTS
    return env


async def tools_of(params: StdioServerParameters, log: Path) -> set[str]:
    with open(log, "w", encoding="utf-8") as errlog:
        async with (
            stdio_client(params, errlog=errlog) as (read, write),
            ClientSession(read, write, read_timeout_seconds=600) as session,
        ):
            await session.initialize()
            return {t.name for t in (await session.list_tools()).tools}


async def test_the_mcpb_bundle_starts_with_uv_as_claude_desktop_runs_it(tmp_path: Path) -> None:
    built = os.environ.get("STL_PREFLIGHT_MCPB")
    if not built:
        if os.environ.get("CI"):
            pytest.fail("STL_PREFLIGHT_MCPB is not set: .ci/run builds the bundle first")
        pytest.skip("no built bundle: run mcpb/build.sh and set STL_PREFLIGHT_MCPB")
    env = uv_env(tmp_path)
    bundle = tmp_path / "bundle"
    with zipfile.ZipFile(built) as z:
        z.extractall(bundle)
    config = json.loads((bundle / "manifest.json").read_text(encoding="utf-8"))["server"]
    values = {
        "__dirname": str(bundle),
        "user_config.data_dir": str(tmp_path / "data"),
        "user_config.allow_real_vehicle": "false",
    }
    mcp = config["mcp_config"]
    params = StdioServerParameters(
        command=substitute(mcp["command"], values),
        args=[substitute(a, values) for a in mcp["args"]],
        env=env | mcp.get("env", {}),
        cwd=str(tmp_path),
    )
    names = await tools_of(params, tmp_path / "stderr.log")
    assert {"decompose_stl", "check_feasibility", "plan_mission", "execute_on_drone"} <= names
    assert (tmp_path / "data").is_dir()
    installed = {p.name.lower() for p in (bundle / ".venv").rglob("*.dist-info")}
    assert installed and not [n for n in installed if n.startswith(("cflib", "pymavlink"))]


async def test_uvx_from_the_wheel_starts_the_server(dist_dir: Path, tmp_path: Path) -> None:
    wheel = only(dist_dir, "stl_preflight-*.whl")
    params = StdioServerParameters(
        command="uvx",
        args=["--from", str(wheel), "stl-preflight", "serve"],
        env=uv_env(tmp_path) | {"STL_PREFLIGHT_DATA_DIR": str(tmp_path / "data")},
        cwd=str(tmp_path),
    )
    names = await tools_of(params, tmp_path / "stderr.log")
    assert {"decompose_stl", "check_feasibility", "plan_mission"} <= names
