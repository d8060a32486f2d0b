"""The planning MILP's size, estimated before anything is allocated, and a build clock.

:func:`estimate` follows the encoder (:mod:`.encode`) node by node over the interned NNF
DAG, parents before children (a parent is interned after its children, so by falling
``uid``), counting how many ``(time, literal)`` encodings each node gets:

* a root is encoded once (at step 0), an always-active obstacle at every segment;
* ``and`` passes its count to every child; ``G`` times the window's offsets (those
  within the plan: ``min(hi, N)``); ``or``, ``F``, ``U``, ``R`` reach their children
  through literals — one per (child, step), so at most ``N + 1`` per child — with one
  row per encoding (``F``/``U``/``R``: a column and a few rows per window offset);
* a predicate is one row per encoding.

Columns: states and inputs ``(N+1)·n + N·m``, the effort and completion columns, every
literal and chain column. Rows: dynamics, effort, the path and speed rows, every
predicate and counting row. This is an estimate of the same order as the built model
(the hull encoding adds a few copies; rows the bounds decide are dropped), meant to
refuse a model that cannot be solved in a tool call *before* allocating it — the
horizon and the windows, not the formula's length, make models large.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

from stl_preflight.errors import BudgetError
from stl_preflight.plan.nnf import Node


@dataclass(frozen=True)
class Size:
    """An estimated model size."""

    variables: int
    constraints: int
    binaries: int

    def describe(self) -> str:
        return (
            f"about {self.variables:,} variables, {self.constraints:,} constraints and "
            f"{self.binaries:,} binaries"
        )


def _offsets(node: Node, steps: int) -> int:
    """Window offsets of ``node`` that fit in a plan of ``steps`` planning steps."""
    hi = min(node.hi, steps)
    return 0 if node.lo > hi else (hi - node.lo) // node.step + 1


def estimate(roots: Sequence[tuple[Node, int]], steps: int, n_states: int, n_inputs: int) -> Size:
    """The model size for ``roots`` (each ``(node, encodings)``) over ``steps`` steps."""
    cap = steps + 1
    enc: dict[int, int] = {}  # uid → (time, literal) encodings
    via_literal: dict[int, int] = {}  # uid → literal requests (at most cap distinct)
    nodes: dict[int, Node] = {}

    def collect(node: Node) -> None:
        stack = [node]
        while stack:
            x = stack.pop()
            if x.uid in nodes:
                continue
            nodes[x.uid] = x
            stack.extend(x.args)

    for node, count in roots:
        collect(node)
        enc[node.uid] = enc.get(node.uid, 0) + count
    # states, inputs, effort, completion, r; dynamics, effort, path and polygon rows
    cols = cap * n_states + 2 * steps * n_inputs + cap + 1
    rows = steps * n_states + 2 * steps * n_inputs + steps * n_states + 16 * steps
    binaries = 0
    for uid in sorted(nodes, reverse=True):  # parents before children
        node = nodes[uid]
        lits = min(via_literal.get(uid, 0), cap)
        cols += lits
        if node.kind not in ("or", "F", "U", "R", "true", "false"):
            binaries += lits  # a counted child's literal is binary
        count = enc.get(uid, 0) + lits
        k = node.kind
        if count == 0:
            continue
        if k == "lin":
            rows += count
        elif k == "and":
            for c in node.args:
                enc[c.uid] = enc.get(c.uid, 0) + count
        elif k == "G":
            w = _offsets(node, steps)
            enc[node.args[0].uid] = enc.get(node.args[0].uid, 0) + count * w
        elif k == "or":
            rows += count
            for c in node.args:
                via_literal[c.uid] = via_literal.get(c.uid, 0) + count
        elif k == "F":
            w = _offsets(node, steps)
            rows += count
            via_literal[node.args[0].uid] = via_literal.get(node.args[0].uid, 0) + count * w
        elif k in ("U", "R"):
            j = min(node.hi, steps) // node.step + 1
            cols += 2 * count * j
            binaries += count * j
            rows += 5 * count * j
            for c in node.args:
                via_literal[c.uid] = via_literal.get(c.uid, 0) + count * j
    return Size(variables=cols, constraints=rows, binaries=binaries)


def check(size: Size, limit: int, setting: str = "Settings.max_plan_variables") -> None:
    """Refuse a model whose estimated variable count is over ``limit``."""
    if size.variables > limit:
        raise BudgetError(
            f"the planning MILP would have {size.describe()}; the limit is {limit:,} "
            f"variables ({setting})",
            fix="shorten the mission's horizon_steps or the spec's time windows, use a coarser "
            f"time_step_s or substeps=1, or raise {setting} to at least {size.variables:,}",
            code="plan_too_large",
        )


@dataclass(frozen=True)
class BuildClock:
    """The wall-clock deadline of building a model (it counts against ``time_limit_s``)."""

    deadline: float | None = None
    limit_s: float | None = None

    @classmethod
    def within(cls, limit_s: float | None) -> BuildClock:
        if limit_s is None:
            return cls()
        return cls(time.perf_counter() + limit_s, limit_s)

    def check(self, doing: str) -> None:
        """Stop with :class:`BuildTimeout` once the deadline has passed."""
        if self.deadline is not None and time.perf_counter() > self.deadline:
            raise BuildTimeout(
                f"building the planning model did not finish within time_limit_s="
                f"{self.limit_s:g} s (stopped while {doing})",
                fix="raise time_limit_s, or shorten the horizon and the spec's time windows",
                code="plan_build_timeout",
            )


class BuildTimeout(BudgetError):
    """Building the MILP ran past the time limit (no model, no solve)."""
