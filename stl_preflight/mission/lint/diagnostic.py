"""What a lint finding is, and the context every check writes into.

``Diagnostic`` is the contract the tools and the feedback prompt read (``code`` is a
:data:`LintCode`, documented in :mod:`stl_preflight.mission.lint`); ``Context`` carries the
mission, the parsed spec, the mission grid and the findings so far through the checks of
:mod:`.sets`, :mod:`.regions` and :mod:`.temporal`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal, get_args

import numpy as np
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict

from stl_preflight.mission.geometry import Grid, mask
from stl_preflight.mission.model import Mission
from stl_preflight.stl.ast import Always, Eventually, Formula, Spec, Until

Severity = Literal["error", "warning", "info"]
LintCode = Literal[
    "region-mismatch",
    "shadowed-region",
    "empty-predicate",
    "zero-area",
    "outside-workspace",
    "empty-target",
    "goal-inside-obstacle",
    "unused-predicate",
    "undefined-name",
    "interval-beyond-horizon",
    "empty-interval",
    "temporal-precedence",
]
CODES: tuple[LintCode, ...] = get_args(LintCode)

__all__ = ["CODES", "Context", "Diagnostic", "LintCode", "Severity"]


class Diagnostic(BaseModel):
    """One finding: ``code`` (see :mod:`stl_preflight.mission.lint`), ``severity``, a
    sentence that names the values, the names involved, and a fix the LLM can apply."""

    model_config = ConfigDict(frozen=True)

    code: LintCode
    severity: Severity
    message: str
    names: tuple[str, ...] = ()
    fix: str | None = None


def num(v: float) -> str:
    """A number as a sentence shows it: ``3``, ``2.5``, ``inf``."""
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    if float(v).is_integer():
        return str(int(v))
    return f"{v:.4g}"


def text(f: Formula) -> str:
    """``f`` in the spec syntax (the printer)."""
    from stl_preflight.stl.printer import to_text

    return to_text(f)


@dataclass
class Context:
    """The inputs of one ``lint`` call and the findings so far (appended in check order;
    ``lint`` sorts them by severity)."""

    mission: Mission
    spec: Spec
    grid: Grid
    out: list[Diagnostic]

    def add(
        self,
        code: LintCode,
        severity: Severity,
        message: str,
        names: tuple[str, ...] = (),
        fix: str | None = None,
    ) -> None:
        self.out.append(
            Diagnostic(code=code, severity=severity, message=message, names=names, fix=fix)
        )

    def mask(self, f: Formula) -> NDArray[np.bool_]:
        return mask(f, self.grid)

    def steps(self, f: Always | Eventually | Until) -> tuple[int, int]:
        m = self.mission
        return f.interval.to_steps(self.spec.time_unit, m.time_step_s, m.horizon_steps)
