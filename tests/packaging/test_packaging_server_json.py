"""``server.json`` (the MCP Registry listing) against the Registry's own JSON schema.

The schema is vendored (``schemas/registry-server-2025-09-29.schema.json``, unmodified,
from github.com/modelcontextprotocol/registry, docs/reference/server-json/server.schema.json,
``$id`` https://static.modelcontextprotocol.io/schemas/2025-09-29/server.schema.json):
CI cannot download it at run time. Beyond the schema, the listing must say what the code
does: the same name as the README's ``mcp-name:`` marker, the package's version, a
command line the CLI accepts and environment variables the server reads.
"""

from __future__ import annotations

import json
import re
import tomllib
from pathlib import Path
from typing import Any

import jsonschema
import pytest
from packaging_helpers import ROOT

from stl_preflight import __version__
from stl_preflight.cli.parser import build_parser as _parser

SCHEMA = Path(__file__).parent / "schemas" / "registry-server-2025-09-29.schema.json"


def listing() -> dict[str, Any]:
    return json.loads((ROOT / "server.json").read_text(encoding="utf-8"))


def schema() -> dict[str, Any]:
    return json.loads(SCHEMA.read_text(encoding="utf-8"))


def test_server_json_validates_against_the_registry_schema() -> None:
    found = schema()
    assert found["$id"] == listing()["$schema"]
    jsonschema.Draft7Validator.check_schema(found)
    jsonschema.Draft7Validator(found, format_checker=jsonschema.FormatChecker()).validate(listing())


def test_the_schema_check_can_fail() -> None:
    """A listing the Registry refuses (no version, a 101-character description) is refused."""
    bad = listing()
    del bad["version"]
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(bad, schema())
    bad = listing() | {"description": "x" * 101}
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(bad, schema())


def test_server_json_matches_the_package_and_the_readme_marker() -> None:
    data = listing()
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    (package,) = data["packages"]
    assert package["registryType"] == "pypi" and package["identifier"] == project["name"]
    assert data["version"] == package["version"] == project["version"] == __version__
    assert package["transport"] == {"type": "stdio"}
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert re.findall(r"mcp-name: (\S+)", readme) == [data["name"]]


def test_server_json_gives_a_command_line_the_cli_accepts_and_variables_it_reads() -> None:
    (package,) = listing()["packages"]
    argv = [a["value"] for a in package["packageArguments"]]
    args = _parser().parse_args(argv)  # argparse exits (SystemExit) on anything it refuses
    assert args.command == "serve" and args.transport == "stdio"
    config = (ROOT / "stl_preflight" / "config.py").read_text(encoding="utf-8")
    for variable in package["environmentVariables"]:
        assert f'"{variable["name"]}"' in config, variable["name"]
