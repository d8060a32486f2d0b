"""The STL abstract syntax tree: small, frozen, hashable.

Two layers:

* **Expressions** over the vehicle's state variables (``x``, ``y``, ``vx``, ...):
  ``Num``, ``Var``, ``Neg``, ``BinOp`` (``+ - * / ^``).
* **Formulas**: the minimal core ``BoolConst``, ``Predicate``, ``Ref``, ``Not``, ``And``,
  ``Or``, ``Always``, ``Eventually``, ``Until``, and the past-time ``Once``,
  ``Historically``, ``Since``. Sugar (``->``, ``<->``, ``xor``, ``X``, ``R``, ``W``, chained
  comparisons, ``abs`` bands) is desugared by the parser into this core
  (:mod:`stl_preflight.stl.sugar`), so every semantics (robustness, decomposition,
  reachability, MILP) is a function over twelve node types. An ``Or``/``And`` that defines
  ``->`` / ``<->`` remembers it in ``sugar`` (not compared), so the printer writes the
  operator back.

Past-time operators look back from the step ``t`` they are evaluated at: the window of
``O[a,b]``/``H[a,b]``/``S[a,b]`` is ``[t-b, t-a] ∩ [0, t]`` (only what has happened; an
omitted interval is ``[0, ∞)``, i.e. "since the start"). Reachability has no backward
-in-time tube for them: a spec that uses them is decided by the planner (the joint check).

Nodes are never mutated: rewrites build new trees. ``And``/``Or`` hold a tuple of two or
more children; the parser flattens un-parenthesised chains (``a & b & c`` is one ``And``)
and keeps parenthesised ones nested, so ``parse(print(f)) == f``.

Intervals are values (``Interval``) in the spec's time unit (steps or seconds);
``hi=None`` means "the mission horizon". ``Interval.to_steps`` turns one into an
inclusive range of integer steps.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Literal, TypeAlias

TimeUnit: TypeAlias = Literal["step", "s"]
CompareOp: TypeAlias = Literal["<=", "<", ">=", ">", "=="]

# --------------------------------------------------------------------------- expressions


@dataclass(frozen=True)
class Num:
    """A numeric constant."""

    value: float


@dataclass(frozen=True)
class Var:
    """A state variable of the vehicle (canonical name: ``x``, ``y``, ``z``, ``vx``, ...)."""

    name: str


@dataclass(frozen=True)
class Neg:
    """Unary minus."""

    arg: Expr


@dataclass(frozen=True)
class BinOp:
    """``left op right`` with ``op`` one of ``+ - * / ^``."""

    op: Literal["+", "-", "*", "/", "^"]
    left: Expr
    right: Expr


Expr: TypeAlias = Num | Var | Neg | BinOp


def expr_vars(expr: Expr) -> frozenset[str]:
    """The state variables an expression reads."""
    if isinstance(expr, Var):
        return frozenset({expr.name})
    if isinstance(expr, Num):
        return frozenset()
    if isinstance(expr, Neg):
        return expr_vars(expr.arg)
    return expr_vars(expr.left) | expr_vars(expr.right)


def linear_form(expr: Expr) -> tuple[dict[str, float], float] | None:
    """``expr`` as ``(coefficients, constant)`` if it is affine in the variables, else None.

    ``2*x - y + 3`` → ``({"x": 2.0, "y": -1.0}, 3.0)``. Zero coefficients are dropped.
    """
    if isinstance(expr, Num):
        return {}, float(expr.value)
    if isinstance(expr, Var):
        return {expr.name: 1.0}, 0.0
    if isinstance(expr, Neg):
        inner = linear_form(expr.arg)
        if inner is None:
            return None
        return {k: -v for k, v in inner[0].items()}, -inner[1]
    left = linear_form(expr.left)
    right = linear_form(expr.right)
    if left is None or right is None:
        return None
    (lc, lk), (rc, rk) = left, right
    if expr.op in "+-":
        sign = 1.0 if expr.op == "+" else -1.0
        coeffs = dict(lc)
        for name, value in rc.items():
            coeffs[name] = coeffs.get(name, 0.0) + sign * value
        return {k: v for k, v in coeffs.items() if v != 0.0}, lk + sign * rk
    if expr.op == "*":
        if not lc:
            return {k: lk * v for k, v in rc.items() if lk * v != 0.0}, lk * rk
        if not rc:
            return {k: rk * v for k, v in lc.items() if rk * v != 0.0}, lk * rk
        return None
    if expr.op == "/":
        if rc or rk == 0.0:
            return None
        return {k: v / rk for k, v in lc.items()}, lk / rk
    # "^": constant powers only, or x^1 / x^0
    if rc:
        return None
    if not lc:
        return {}, lk**rk
    if rk == 1.0:
        return lc, lk
    if rk == 0.0:
        return {}, 1.0
    return None


# --------------------------------------------------------------------------- intervals


@dataclass(frozen=True)
class Interval:
    """A time interval ``[lo, hi]`` (``hi_open``: ``[lo, hi)``), in the spec's time unit.

    ``hi is None`` means the mission horizon (an interval the LLM left out).
    """

    lo: float = 0.0
    hi: float | None = None
    hi_open: bool = False

    def __post_init__(self) -> None:
        if not math.isfinite(self.lo) or self.lo < 0:
            raise ValueError(f"interval start must be a finite number >= 0, got {self.lo}")
        if self.hi is not None and (not math.isfinite(self.hi) or self.hi < self.lo):
            raise ValueError(
                f"interval end must be finite and >= its start, got [{self.lo}, {self.hi}]"
            )

    def to_steps(
        self, time_unit: TimeUnit, time_step_s: float, horizon_steps: int
    ) -> tuple[int, int]:
        """The inclusive range of integer steps ``(a, b)`` this interval covers.

        Seconds are converted with ``time_step_s``: the steps whose time lies inside the
        interval (``ceil(lo/dt)`` .. ``floor(hi/dt)``; an open end drops its endpoint).
        ``hi=None`` is the horizon. An interval that contains no step gives ``a > b``.
        """
        scale = 1.0 if time_unit == "step" else 1.0 / time_step_s
        lo = self.lo * scale
        a = math.ceil(lo - 1e-9)
        if self.hi is None:
            return a, horizon_steps
        hi = self.hi * scale
        b = math.floor(hi + 1e-9)
        if self.hi_open and abs(hi - b) < 1e-9:
            b -= 1
        return a, b


# --------------------------------------------------------------------------- formulas


@dataclass(frozen=True)
class BoolConst:
    """``true`` or ``false``."""

    value: bool


@dataclass(frozen=True)
class Predicate:
    """A comparison ``lhs op rhs`` of expressions over state variables.

    Robustness: ``lhs <= rhs`` → ``rhs - lhs``; ``lhs >= rhs`` → ``lhs - rhs`` (strict
    comparisons alike); ``lhs == rhs`` → ``-|lhs - rhs|``.
    """

    lhs: Expr
    op: CompareOp
    rhs: Expr


@dataclass(frozen=True)
class Ref:
    """A named formula: an ``atomic_predicates`` entry or a mission region, e.g. ``o1``.

    Semantically transparent (it means ``body``); kept so that printed subformulas read
    like the LLM wrote them (``G[0,60] !o1``).
    """

    name: str
    body: Formula


@dataclass(frozen=True)
class Not:
    arg: Formula


#: how an ``Or`` / ``And`` was written, when it is the definition of an operator that the
#: printer keeps: ``"->"`` for ``Or((Not(a), b))`` written ``a -> b``, ``"<->"`` for
#: ``And((Or((Not(a), b)), Or((a, Not(b)))))`` written ``a <-> b``; ``""`` otherwise.
Sugar: TypeAlias = Literal["", "->", "<->"]


@dataclass(frozen=True)
class And:
    """``args[0] & args[1] & ...``; ``sugar`` (not compared) is how it was written."""

    args: tuple[Formula, ...]
    sugar: Sugar = field(default="", compare=False)


@dataclass(frozen=True)
class Or:
    """``args[0] | args[1] | ...``; ``sugar`` (not compared) is how it was written."""

    args: tuple[Formula, ...]
    sugar: Sugar = field(default="", compare=False)


@dataclass(frozen=True)
class Always:
    """``G[a,b] arg``: ``arg`` holds at every step of the window."""

    interval: Interval
    arg: Formula


@dataclass(frozen=True)
class Eventually:
    """``F[a,b] arg``: ``arg`` holds at some step of the window."""

    interval: Interval
    arg: Formula


@dataclass(frozen=True)
class Until:
    """``left U[a,b] right``: ``right`` at some t' in the window, ``left`` at every step of [0, t']."""

    interval: Interval
    left: Formula
    right: Formula


@dataclass(frozen=True)
class Once:
    """``O[a,b] arg``: ``arg`` held at some step of the past window ``[t-b, t-a] ∩ [0, t]``."""

    interval: Interval
    arg: Formula


@dataclass(frozen=True)
class Historically:
    """``H[a,b] arg``: ``arg`` held at every step of the past window ``[t-b, t-a] ∩ [0, t]``."""

    interval: Interval
    arg: Formula


@dataclass(frozen=True)
class Since:
    """``left S[a,b] right``: ``right`` at some t' of ``[t-b, t-a] ∩ [0, t]``, ``left`` at every step of (t', t]."""

    interval: Interval
    left: Formula
    right: Formula


Formula: TypeAlias = (
    BoolConst
    | Predicate
    | Ref
    | Not
    | And
    | Or
    | Always
    | Eventually
    | Until
    | Once
    | Historically
    | Since
)
PAST = (Once, Historically, Since)
TEMPORAL = (Always, Eventually, Until, *PAST)


def past_steps(
    interval: Interval, time_unit: TimeUnit, time_step_s: float, horizon_steps: int
) -> tuple[int, int | None]:
    """The look-back range ``(a, b)`` in steps of a past-time interval (``b`` None: unbounded).

    The same conversion as :meth:`Interval.to_steps`, except that an omitted end means
    "back to the start" (``[0, ∞)``), not the horizon: ``H φ`` at step 80 of a 60-step
    mission still reads step 0.
    """
    a, b = interval.to_steps(time_unit, time_step_s, horizon_steps)
    return a, (None if interval.hi is None else b)


def has_past(f: Formula) -> bool:
    """True if a past-time operator (``O``, ``H``, ``S``) occurs anywhere in ``f``."""
    return any(isinstance(g, PAST) for g in distinct_nodes(f))


def children(f: Formula) -> tuple[Formula, ...]:
    """The direct sub-formulas of ``f`` (a ``Ref``'s body counts as its child)."""
    if isinstance(f, (BoolConst, Predicate)):
        return ()
    if isinstance(f, Ref):
        return (f.body,)
    if isinstance(f, (Not, Always, Eventually, Once, Historically)):
        return (f.arg,)
    if isinstance(f, (And, Or)):
        return f.args
    return (f.left, f.right)


def walk(f: Formula) -> Iterator[Formula]:
    """Pre-order traversal of ``f`` and everything under it."""
    yield f
    for c in children(f):
        yield from walk(c)


def distinct_nodes(f: Formula) -> Iterator[Formula]:
    """Every distinct node under ``f`` once (by identity), in no particular order.

    The parser shares one body among all references to a predicate, so a formula is a DAG
    whose expansion may be exponential (``p1 = p2 & p2``, ``p2 = p3 & p3``, …); questions
    about the *set* of nodes (is there a temporal operator, which variables, which names)
    are answered on the DAG in linear time, iteratively. ``walk`` expands.
    """
    seen: set[int] = set()
    stack = [f]
    while stack:
        g = stack.pop()
        if id(g) in seen:
            continue
        seen.add(id(g))
        yield g
        stack.extend(children(g))


def unref(f: Formula) -> Formula:
    """Strip any ``Ref`` wrappers at the top of ``f``."""
    while isinstance(f, Ref):
        f = f.body
    return f


def is_temporal_free(f: Formula) -> bool:
    """True if ``f`` is a state formula (no temporal operator anywhere under it)."""
    return not any(isinstance(g, TEMPORAL) for g in distinct_nodes(f))


def state_vars(f: Formula) -> frozenset[str]:
    """All state variables read anywhere in ``f``."""
    out: frozenset[str] = frozenset()
    for g in distinct_nodes(f):
        if isinstance(g, Predicate):
            out |= expr_vars(g.lhs) | expr_vars(g.rhs)
    return out


def refs(f: Formula) -> frozenset[str]:
    """Names of all ``Ref`` nodes in ``f``."""
    return frozenset(g.name for g in distinct_nodes(f) if isinstance(g, Ref))


def conj(args: list[Formula] | tuple[Formula, ...]) -> Formula:
    """``And`` of ``args``, or the single argument, or ``true`` for none."""
    if not args:
        return BoolConst(True)
    if len(args) == 1:
        return args[0]
    return And(tuple(args))


def disj(args: list[Formula] | tuple[Formula, ...]) -> Formula:
    """``Or`` of ``args``, or the single argument, or ``false`` for none."""
    if not args:
        return BoolConst(False)
    if len(args) == 1:
        return args[0]
    return Or(tuple(args))


# --------------------------------------------------------------------------- the spec


@dataclass(frozen=True)
class LooseTemporal:
    """``G[a,b] body ∘ right`` written without parentheses (``∘``: ``& | U -> <->``).

    ``G``/``F`` bind tighter than every binary operator, so this is ``(G[a,b] body) ∘
    right``; when ``right`` has no temporal operator it is outside the ``G`` and holds at
    the start only — often not what the writer meant (``G[0,30] !o1 & !o2``). Positions
    are 0-based offsets into the formula text: the operator, its body, the binary
    operator (``op`` its canonical spelling), ``right`` and its end.
    """

    op_pos: int
    body_pos: int
    bin_pos: int
    op: str
    right_pos: int
    end: int
    temporal: str = "G"  # the unary operator: "G", "F" (or the past-time "O", "H")

    def parts(self, source: str) -> tuple[str, str, str, str]:
        """``(operator, body, binary operator, right)`` as written in ``source``."""
        return (
            source[self.op_pos : self.body_pos].strip(),
            source[self.body_pos : self.bin_pos].strip(),
            source[self.bin_pos : self.right_pos].strip(),
            source[self.right_pos : self.end].strip(),
        )


@dataclass(frozen=True)
class Spec:
    """A parsed spec: the formula (names resolved into ``Ref`` nodes) and its context.

    ``predicates`` keeps the ``atomic_predicates`` texts as the LLM wrote them, so a
    subformula can be handed back as a spec of its own; ``loose`` lists the places where
    the precedence of ``G``/``F`` probably surprised the writer (lint reports them).
    """

    formula: Formula
    predicates: tuple[tuple[str, str], ...] = ()
    time_unit: TimeUnit = "step"
    source: str = ""
    loose: tuple[LooseTemporal, ...] = field(default=(), compare=False)

    def predicate_dict(self) -> dict[str, str]:
        return dict(self.predicates)
