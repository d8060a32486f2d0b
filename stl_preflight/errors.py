"""One exception hierarchy for the core library.

Every message names the offending value and a fix that a retrying LLM can apply. The MCP
layer turns these into ``ToolError`` (whose text reaches the model); any other exception
is a bug.
"""

from __future__ import annotations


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
    the formula or one ``atomic_predicates`` entry, named by ``where``).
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
    ) -> None:
        self.source = source
        self.position = position
        self.expected = expected
        self.where = where
        super().__init__(message, fix=fix, code=code)

    def __str__(self) -> str:
        lines = []
        if self.position is not None and self.source is not None:
            lines.append(f"{self.where}, character {self.position}: {self.message}")
            lines.append(f"  {self.source}")
            lines.append("  " + " " * self.position + "^")
        else:
            lines.append(f"{self.where}: {self.message}" if self.where else self.message)
        if self.expected:
            lines.append(f"Expected: {self.expected}")
        if self.fix:
            lines.append(f"Fix: {self.fix}")
        return "\n".join(lines)


class MissionError(PreflightError):
    """A mission that cannot be found or is malformed."""


class BudgetError(PreflightError):
    """A computation larger than the configured budget (grid size, horizon)."""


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
