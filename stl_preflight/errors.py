"""One exception hierarchy for the core library.

Every message names the offending value and a fix that a retrying LLM can apply. The MCP
layer turns these into ``ToolError`` (whose text reaches the model); any other exception
is a bug.
"""

from __future__ import annotations

import difflib
import json
import reprlib
from collections.abc import Iterable

#: the longest piece of an input that an error message repeats
EXCERPT_CHARS = 60


def excerpt(value: object, limit: int = EXCERPT_CHARS) -> str:
    """``repr(value)``, shortened to about ``limit`` characters with the full length noted.

    Errors repeat the offending value so a client can find it, but an input may be
    megabytes long (a 10 MB name repeated three times is 30 MB of error) or nested
    thousands of levels deep (where plain ``repr`` raises RecursionError): the start is
    enough to find it. Containers are shown by :mod:`reprlib` (a few levels, a few items).
    """
    if isinstance(value, str):
        text = repr(value)
        if len(text) <= limit:
            return text
        return f"{text[:limit]}… ({len(value):,} characters)"
    shown = reprlib.Repr()  # Python 3.11: the limits are attributes
    shown.maxlevel, shown.maxstring, shown.maxother = 3, limit, limit
    shown.maxlist = shown.maxtuple = shown.maxdict = shown.maxset = 6
    text = shown.repr(value)
    return text if len(text) <= 2 * limit else text[: 2 * limit] + "…"


def did_you_mean(word: str, known: Iterable[str], *, cutoff: float = 0.6) -> str | None:
    """The known name closest to ``word`` (difflib's ratio >= ``cutoff``), if any.

    Case is ignored for the match (``GAOL`` → ``goal``); the known spelling is returned.
    """
    names = {str(k).lower(): str(k) for k in known}
    close = difflib.get_close_matches(word.lower(), list(names), n=1, cutoff=cutoff)
    return names[close[0]] if close else None


def json_truncated(exc: json.JSONDecodeError) -> bool:
    """Whether the JSON text stops before its value is complete (cut off, not mistyped).

    ``json`` reports a cut-off text as an unterminated string (the end came inside one)
    or as an error at the very end of the text (a missing ``,``/``}``/``]``/value there).
    """
    return exc.msg.startswith("Unterminated string") or not exc.doc[exc.pos :].strip()


TRUNCATED_FIX = (
    'send the whole text: it ends before the JSON is complete (every {, [ and " that '
    "opens must close), e.g. re-read the file or re-send the full object"
)


class PreflightError(Exception):
    """Base class: an input or situation the caller can fix."""

    def __init__(self, message: str, *, fix: str | None = None, code: str | None = None) -> None:
        self.message = message
        self.fix = fix
        self.code = code
        super().__init__(self.__str__())

    def __str__(self) -> str:
        text = self.message
        if self.fix:
            text += f"\nFix: {self.fix}"
        return text


class SpecError(PreflightError):
    """A spec that does not parse or names something that does not exist.

    ``position`` is a 0-based character offset into ``source`` (the text that failed:
    the formula or one ``atomic_predicates`` entry, named by ``where``). ``edits``, where
    the fix is a change of that text, is the fix in machine-applicable form: ``(start, end,
    replacement)`` spans of ``source``, applied together by :func:`apply_edits`.
    """

    def __init__(
        self,
        message: str,
        *,
        source: str | None = None,
        position: int | None = None,
        expected: str | None = None,
        fix: str | None = None,
        where: str = "stl_formula",
        code: str | None = None,
        edits: tuple[tuple[int, int, str], ...] = (),
    ) -> None:
        self.source = source
        self.position = position
        self.expected = expected
        self.where = where
        self.edits = edits
        super().__init__(message, fix=fix, code=code)

    def __str__(self) -> str:
        lines = []
        if self.position is not None and self.source is not None:
            lines.append(f"{self.where}, character {self.position}: {self.message}")
            shown, caret = _window(self.source, self.position)
            lines.append(f"  {shown}")
            lines.append("  " + " " * caret + "^")
        else:
            lines.append(f"{self.where}: {self.message}" if self.where else self.message)
        if self.expected:
            lines.append(f"Expected: {self.expected}")
        if self.fix:
            lines.append(f"Fix: {self.fix}")
        return "\n".join(lines)


def apply_edits(source: str, edits: tuple[tuple[int, int, str], ...]) -> str:
    """``source`` with each ``(start, end, replacement)`` span replaced (spans must not
    overlap; they are applied from the end so earlier offsets stay valid)."""
    out = source
    for start, end, text in sorted(edits, reverse=True):
        out = out[:start] + text + out[end:]
    return out


def _window(source: str, position: int, width: int = 2 * EXCERPT_CHARS) -> tuple[str, int]:
    """At most ``width`` characters of one line of ``source`` around ``position``, and where
    the caret goes in them (``…`` marks a cut)."""
    line_start = source.rfind("\n", 0, position) + 1
    line_end = source.find("\n", position)
    line = source[line_start : len(source) if line_end < 0 else line_end]
    at = position - line_start
    if len(line) <= width:
        return line, at
    lo = max(0, min(at - width // 2, len(line) - width))
    shown = line[lo : lo + width]
    prefix = "…" if lo > 0 else ""
    suffix = "…" if lo + width < len(line) else ""
    return prefix + shown + suffix, at - lo + len(prefix)


class MissionError(PreflightError):
    """A mission that cannot be found or is malformed."""


class BudgetError(PreflightError):
    """A computation larger than the configured budget (grid size, horizon, input size).

    ``setting`` names the budget (a :class:`~stl_preflight.config.Settings` field),
    ``estimate`` the size the input would need and ``limit`` the budget, so a caller can
    shrink the input (or an operator raise the setting).
    """

    def __init__(
        self,
        message: str,
        *,
        fix: str | None = None,
        code: str | None = None,
        setting: str | None = None,
        estimate: float | None = None,
        limit: float | None = None,
    ) -> None:
        self.setting = setting
        self.estimate = estimate
        self.limit = limit
        super().__init__(message, fix=fix, code=code)


class SpecBudgetError(SpecError, BudgetError):
    """A spec beyond an input budget (nesting, size, exponents): a ``SpecError`` (it says
    where in the spec) and a ``BudgetError`` (it names the setting and the estimate)."""

    def __init__(
        self,
        message: str,
        *,
        where: str,
        fix: str,
        code: str,
        setting: str,
        estimate: float | None,
        limit: float,
    ) -> None:
        SpecError.__init__(self, message, fix=fix, where=where, code=code)
        self.setting = setting
        self.estimate = estimate
        self.limit = limit


class SolverError(PreflightError):
    """A solver that is missing, unlicensed, or failed."""


class VehicleError(PreflightError):
    """A vehicle link, preflight or flight problem."""


class NotFoundError(PreflightError):
    """A plan, report or flight ID that does not exist."""


class MissingExtraError(PreflightError):
    """An optional backend whose package is not installed."""

    def __init__(self, package: str, extra: str) -> None:
        super().__init__(
            f"this backend needs the optional package {package!r}, which is not installed",
            fix=f"pip install 'stl-preflight[{extra}]'",
            code="missing_extra",
        )
