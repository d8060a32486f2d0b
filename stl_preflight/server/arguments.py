"""Tool-argument errors in the project's what/fix form, and short excerpts of hostile input.

The SDK validates a call's arguments against the tool's input model and reports pydantic's
own text (several lines per field, a documentation URL, the whole rejected input). An LLM
retries better on one sentence per argument — which argument, the value it sent (a short
excerpt), what is expected — and a fix built from the tool's published input schema.
Booleans are strict (``confirm: "yes"`` or ``1`` is refused, see ``app.py``), so the
expected form of a boolean is "true or false".
"""

from __future__ import annotations

from typing import Any

from pydantic import ValidationError

from stl_preflight.errors import PreflightError, did_you_mean, excerpt


def expected(prop: dict[str, Any]) -> str:
    """What an input-schema property accepts, in words (type, bounds, choices)."""
    if "enum" in prop:
        return "one of " + ", ".join(excerpt(v, 30) for v in prop["enum"])
    if "const" in prop:
        return excerpt(prop["const"], 30)
    options = prop.get("anyOf") or prop.get("oneOf")
    if options:
        return " or ".join(dict.fromkeys(expected(o) for o in options))
    kind = prop.get("type")
    words = {
        "boolean": "true or false (a JSON boolean, not a string or a number)",
        "integer": "an integer",
        "number": "a number",
        "string": "a string",
        "object": "an object",
        "array": "a list",
        "null": "null",
    }
    if kind is None:
        return "a value"
    text = words.get(str(kind), str(kind))
    bounds = []
    for key, word in (
        ("minimum", ">="),
        ("exclusiveMinimum", ">"),
        ("maximum", "<="),
        ("exclusiveMaximum", "<"),
    ):
        if key in prop:
            bounds.append(f"{word} {prop[key]:g}")
    if bounds:
        text += " " + " and ".join(bounds)
    if kind == "array" and isinstance(prop.get("items"), dict):
        items = prop["items"]
        text += " of " + expected(items)
    return text


def _first_sentence(text: str) -> str:
    """The first sentence of a schema description (what the argument is, in brief)."""
    head = text.strip().split(". ", 1)[0].rstrip(".")
    return head if len(head) <= 300 else head[:299] + "…"


def argument_error(
    tool: str, exc: ValidationError, schema: dict[str, Any] | None
) -> PreflightError:
    """The what/where/fix error for a call of ``tool`` whose arguments failed validation.

    One sentence per argument: which argument, what was sent (a short excerpt) and what
    it must be, in words from the tool's published input schema (never pydantic's own
    text or its documentation URL); the fix names each argument with its expected form and
    what it is. An argument the tool does not have gets "did you mean" its closest name.
    """
    properties: dict[str, Any] = (schema or {}).get("properties", {})
    problems: dict[str, str] = {}
    for error in exc.errors(include_url=False):
        loc = error.get("loc") or ()
        name = str(loc[0]) if loc else "arguments"
        if name in problems:
            continue  # one sentence per argument (a union reports every arm)
        prop = properties.get(name)
        if error.get("type") == "missing":
            problems[name] = f"the required argument {name} is missing"
        elif error.get("type") == "extra_forbidden" or prop is None:
            problems[name] = f"{name} is not an argument of {tool}"
        else:
            problems[name] = (
                f"{name} = {excerpt(error.get('input'))} is refused: it must be {expected(prop)}"
            )
    fixes = []
    for name in problems:
        prop = properties.get(name)
        if prop is None:
            known = ", ".join(properties) or "none"
            meant = did_you_mean(name, properties)
            fixes.append(
                (f"rename {name} to {meant}" if meant else f"drop {name}")
                + f" (the arguments of {tool} are: {known})"
            )
        else:
            what = _first_sentence(str(prop.get("description") or ""))
            fixes.append(f"{name}: {expected(prop)}" + (f" — {what}" if what else ""))
    return PreflightError(
        f"invalid arguments for {tool}: " + "; ".join(problems.values()),
        fix="call " + tool + " again with " + "; ".join(fixes),
        code="invalid_arguments",
    )


def input_error(exc: ValidationError) -> PreflightError:
    """A validation error raised inside the core (a mission or spec object), in what/fix form."""
    problems = []
    for error in exc.errors(include_url=False)[:5]:
        where = ".".join(str(p) for p in error.get("loc") or ()) or "input"
        problems.append(f"{where}: {error.get('msg')} (got {excerpt(error.get('input'), 40)})")
    more = exc.error_count() - len(problems)
    return PreflightError(
        f"invalid input: {'; '.join(problems)}" + (f"; and {more} more" if more > 0 else ""),
        fix="correct the fields named above (describe_mission shows a valid mission, "
        "translate_command a valid spec) and call again",
        code="invalid_input",
    )


MAX_ERROR_CHARS = 2_000


def bounded(exc: PreflightError) -> str:
    """The error's text, with its message and fix cut to an excerpt when they echo huge input.

    A core message may quote the offending value whole (a 10 MB unknown name, once per
    mention); the client gets at most ``MAX_ERROR_CHARS`` of message and of fix.
    """
    text = str(exc)
    if len(text) <= MAX_ERROR_CHARS:
        return text
    half = MAX_ERROR_CHARS // 2
    message = exc.message
    if len(message) > half:
        message = f"{message[:half]}… (cut: {len(message)} characters)"
    fix = exc.fix or ""
    if len(fix) > half:
        fix = f"{fix[:half]}… (cut)"
    return message + (f"\nFix: {fix}" if fix else "")
