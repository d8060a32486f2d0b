"""Plain-text tables for the terminal (the CLI and the demo); no colours, no wrapping."""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from typing import Any

from pydantic import BaseModel


def table(headers: Sequence[str], rows: Sequence[Sequence[Any]], *, max_width: int = 70) -> str:
    """A left-aligned text table; cells longer than ``max_width`` are cut with an ellipsis."""

    def cell(value: Any) -> str:
        text = "" if value is None else (f"{value:g}" if isinstance(value, float) else str(value))
        text = " ".join(text.split())
        return text if len(text) <= max_width else text[: max_width - 1] + "…"

    body = [[cell(v) for v in row] for row in rows]
    widths = [len(h) for h in headers]
    for row in body:
        for i, text in enumerate(row):
            widths[i] = max(widths[i], len(text))
    line = "  ".join("-" * w for w in widths)
    out = ["  ".join(h.ljust(w) for h, w in zip(headers, widths, strict=True)).rstrip(), line]
    out += [
        "  ".join(t.ljust(w) for t, w in zip(row, widths, strict=True)).rstrip() for row in body
    ]
    return "\n".join(out)


def decomposition_table(result: Mapping[str, Any]) -> str:
    """The pieces of a ``DecomposeResult`` (as a dict): ID, rule, exact, text."""
    rows = [
        (s["id"], s["rule"], "exact" if s["exact"] else "conservative", s["text"])
        for s in result.get("subformulas", ())
    ]
    return table(("ID", "rule", "exact?", "subformula"), rows, max_width=90)


def diagnostics_table(diagnostics: Sequence[Mapping[str, Any]]) -> str:
    rows = [(d.get("severity"), d.get("code"), d.get("message")) for d in diagnostics]
    return table(("severity", "code", "message"), rows, max_width=100)


def render_result(result: BaseModel) -> str:
    """A readable rendering of a tool result: tables for known shapes, else indented JSON."""
    data = result.model_dump(mode="json")
    if "subformulas" in data and "original" in data:
        parts = [
            f"original (level {data['level']}): {data['original']}",
            "",
            decomposition_table(data),
        ]
        if data.get("diagnostics"):
            parts += ["", "lint:", diagnostics_table(data["diagnostics"])]
        if data.get("notes"):
            parts += ["", *(f"note: {n}" for n in data["notes"])]
        return "\n".join(parts)
    return json.dumps(data, indent=2, ensure_ascii=False)
