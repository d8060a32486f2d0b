"""No module of ``stl_preflight`` past ~500 lines without a reason in its docstring (issue 17).

A long module is usually two ideas; where it is one, its docstring says why in a sentence
containing "past 500 lines" (``store.py``, ``stl/grammar.py``, …). Read with :mod:`ast`,
nothing is imported.
"""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "stl_preflight"
#: "about 500": a few lines of slack so a one-line fix does not need a new sentence
LIMIT = 510


def test_long_modules_say_why_in_their_docstring() -> None:
    unexplained = []
    for path in sorted(PACKAGE.rglob("*.py")):
        text = path.read_text(encoding="utf-8")
        lines = text.count("\n") + 1
        doc = ast.get_docstring(ast.parse(text)) or ""
        if lines > LIMIT and "past 500 lines" not in " ".join(doc.split()):
            unexplained.append(f"{path.relative_to(PACKAGE.parent)} ({lines} lines)")
    assert not unexplained, (
        "modules past ~500 lines without a reason: split each where it holds two ideas, or "
        "say in its docstring why it is one ('One module past 500 lines on purpose: …'):\n"
        + "\n".join(unexplained)
    )
