"""The package's import graph runs one way: ``stl ← mission ← reach, plan, vehicle ← tools ←
prompts ← server ← clients``.

Every ``import``/``from … import`` in ``stl_preflight/`` is read with :mod:`ast` (no module is
imported, so this costs milliseconds and works without JAX). A module may import from its own
top-level part (``stl_preflight.reach.tubes`` from ``stl_preflight.reach.cache``) and from
parts of a *lower* rank; an import of an equal or higher rank fails the test with the file
and line. Equal ranks are siblings that must stay independent (``reach`` and ``plan`` share
nothing but ``mission`` and ``stl``; what both need goes down a layer).

Two third-party rules ride along, because they are the layer rule's reason: ``mcp`` is
imported only by the MCP layers (the core library runs without a server), and JAX /
hj_reachability only by ``reach/`` (``stl`` and ``mission`` import in 0.04 s; JAX costs
1.5 s).

A new top-level module or package must be given a rank in ``RANK`` (the test names it).
An exception that is needed goes into ``ALLOWED`` with its reason; one that is no longer used
fails the test, so the list stays true.
"""

from __future__ import annotations

import ast
from functools import cache
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "stl_preflight"

#: Rank of each top-level part of ``stl_preflight``: a part imports only lower ranks.
RANK: dict[str, int] = {
    # Leaves: no stl_preflight import, or only each other in this order.
    "errors": 0,
    "jsonsafe": 0,
    "config": 0,
    "progress": 0,  # shared callback types (issue 17 item 7)
    "contracts": 0,  # result models sibling layers share: the joint check, plan records
    "store": 1,  # SQLite records; imports errors
    "stl": 2,  # the language
    "mission": 3,  # the world
    "reach": 4,  # Hamilton-Jacobi feasibility
    "plan": 4,  # MILP planning
    "vehicle": 4,  # flight backends and gates
    "tools": 5,  # the tools as plain functions
    "prompts": 6,  # prompt templates and their renderers (read tools' models)
    "apps": 6,  # the map view (HTML page, its data, the local server)
    "server": 7,  # MCP wiring only
    "clients": 8,  # MCP clients: the demo, the scripted agent loop, their tables
    "cli": 9,  # the console script: serves, runs the clients
    "__main__": 10,
    "__init__": 10,
}

#: ``(importing part, imported part): reason`` for an upward or sideways edge that is allowed.
ALLOWED: dict[tuple[str, str], str] = {}

#: Third-party packages only some parts may import.
RESTRICTED: dict[str, set[str]] = {
    "mcp": {"server", "clients", "cli", "apps"},
    "jax": {"reach"},
    "jaxlib": {"reach"},
    "hj_reachability": {"reach"},
}


def _part(path: Path, root: Path = PACKAGE) -> str:
    """The top-level part a file belongs to: ``reach`` for ``reach/tubes.py``, ``store`` for
    ``store.py``."""
    rel = path.relative_to(root)
    return rel.parts[0] if len(rel.parts) > 1 else rel.stem


@cache
def _imports(path: Path, root: Path = PACKAGE) -> list[tuple[int, str]]:
    """``(line, absolute module name)`` of every import in a file, relative ones resolved."""
    module = ["stl_preflight", *path.relative_to(root).with_suffix("").parts]
    if module[-1] == "__init__":
        module.pop()
        package = module
    else:
        package = module[:-1]
    found: list[tuple[int, str]] = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            found.extend((node.lineno, alias.name) for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                name = ".".join([*base, node.module] if node.module else base)
            else:
                name = node.module or ""
            found.append((node.lineno, name))
            # ``from stl_preflight import tools`` imports the part ``tools``.
            if name == "stl_preflight":
                found.extend((node.lineno, f"stl_preflight.{a.name}") for a in node.names)
    return found


@cache
def _files() -> list[Path]:
    return sorted(PACKAGE.rglob("*.py"))


def test_every_part_has_a_rank() -> None:
    unranked = sorted({_part(f) for f in _files()} - RANK.keys())
    assert not unranked, (
        f"stl_preflight has parts without a layer rank: {unranked}. "
        "Add each to RANK in tests/test_layers.py (and to docs/architecture.md's layer list)."
    )


def test_imports_run_down_the_layers() -> None:
    upward: list[str] = []
    for path in _files():
        source = _part(path)
        for line, name in _imports(path):
            parts = name.split(".")
            if parts[0] != "stl_preflight" or len(parts) < 2:
                continue
            target = parts[1]
            if target == source or (source, target) in ALLOWED:
                continue
            if RANK.get(target, -1) >= RANK.get(source, -1):
                upward.append(
                    f"{path.relative_to(PACKAGE.parent)}:{line} ({source}, rank "
                    f"{RANK.get(source)}) imports {name} ({target}, rank {RANK.get(target)})"
                )
    assert not upward, (
        "imports that run up or across the layers (stl <- mission <- reach, plan, vehicle <- "
        "tools <- prompts <- server <- clients); move the shared code down a layer:\n"
        + "\n".join(upward)
    )


def test_every_exception_is_still_needed() -> None:
    used = {
        (_part(path), name.split(".")[1])
        for path in _files()
        for _, name in _imports(path)
        if name.startswith("stl_preflight.")
    }
    stale = sorted(set(ALLOWED) - used)
    assert not stale, f"ALLOWED lists edges no module has any more: {stale}; delete them."


@pytest.mark.parametrize("library", sorted(RESTRICTED))
def test_restricted_libraries_stay_in_their_layers(library: str) -> None:
    allowed = RESTRICTED[library]
    offending = [
        f"{path.relative_to(PACKAGE.parent)}:{line} imports {name}"
        for path in _files()
        if _part(path) not in allowed
        for line, name in _imports(path)
        if name.split(".")[0] == library
    ]
    assert not offending, (
        f"{library} may be imported only in {sorted(allowed)}; found:\n" + "\n".join(offending)
    )


def test_the_walker_resolves_relative_imports(tmp_path: Path) -> None:
    """The walker itself, on a made-up tree (so the main test cannot pass by reading nothing):
    relative imports resolve against the file's package, ``__init__`` files included."""
    root = tmp_path / "stl_preflight"
    (root / "stl").mkdir(parents=True)
    probe = root / "stl" / "probe.py"
    probe.write_text("from ..reach import tubes\nfrom . import ast\nimport stl_preflight.plan\n")
    init = root / "stl" / "__init__.py"
    init.write_text("from .parser import parse\nfrom .. import tools\n")
    assert _part(probe, root) == "stl"
    assert [n for _, n in _imports(probe, root)] == [
        "stl_preflight.reach",
        "stl_preflight.stl",
        "stl_preflight.plan",
    ]
    assert [n for _, n in _imports(init, root)] == [
        "stl_preflight.stl.parser",
        "stl_preflight",
        "stl_preflight.tools",
    ]
