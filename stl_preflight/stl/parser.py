"""The LLM-tolerant parser: spec JSON or formula text → :mod:`stl_preflight.stl.ast`.

Grammar (precedence from tightest to loosest; hand-written recursive descent)::

    formula    := iff
    iff        := implies (("<->" | "xor") iff)?   # right-assoc, loosest
    implies    := or ("->" implies)?               # right-assoc
    or         := and ("|" and)*                   # one n-ary Or per chain
    and        := until ("&" until)*               # one n-ary And per chain
    until      := unary (("U" | "R" | "W") interval? until)?   # right-assoc
    unary      := ("!" | "X" | "G" interval? | "F" interval?) unary | primary
    primary    := ("(" formula ")" | comparison | name | "true" | "false"
                | "U" interval? "(" formula "," formula ")") ("==" ("true" | "false"))?
    comparison := expr (cmp expr)+                 # 1 <= x <= 4 → And(1 <= x, x <= 4)
                | ("abs(" expr ")" | "|" expr "|") cmp constant   # a band, stl.sugar
                | expr ("in" | "∈") "[" expr "," expr ("]" | ")")   # → And(a <= e, e <= b)
    expr       := term (("+" | "-") term)*
    term       := neg (("*" | "/") neg | neg)*      # juxtaposition: 2x, 2 x, 2(x+1) = 2*...
    neg        := "-" neg | "+" neg | power         # "-3" is the number -3
    power      := atom ("^" neg)?                   # right-assoc; -x^2 = -(x^2)
    atom       := number | variable | alias | "(" expr ")"

Unary operators bind tightest: the body of ``G``/``F``/``!`` is the *following unary
expression*, so ``G[0,5] a & b`` is ``And(G[0,5] a, b)``; write ``G[0,5](a & b)`` for
the other reading. Then ``U``, then ``&``, ``|``, ``->``, and ``<->`` loosest.
``a -> b`` is ``Or(Not a, b)``; ``a <-> b`` is ``And(Or(!a, b), Or(a, !b))`` (both
remember the arrow in ``sugar`` for the printer); ``xor``, ``X``, ``R``, ``W`` and the
``abs`` bands are their definitions (:mod:`~stl_preflight.stl.sugar`). The spellings of
other tools and datasets (``negation``, ``imply``, ``equal``, ``alw_[a,b]``, ``[]``, ``<>``,
``signal(i)``, ``x[t]``, names with spaces, ...) are the lexer's
(:mod:`~stl_preflight.stl.lexer`); bounds with units are :mod:`~stl_preflight.stl.clock`'s.
``a & b & c`` is one ``And``; ``(a & b) & c`` keeps the parenthesised ``And`` nested
(so the printer round-trips); a chained comparison is one nested ``And`` of
``Predicate`` s. Intervals: ``[a,b]``, ``[a,b)``, ``[a:b]``, ``_[a,b]``, ``_{[a,b]}``,
``{a,b}``, ``_(a,b]`` (open start, in steps); ``b`` may be ``inf``/``∞``/``infty``/
``infinite`` (= the horizon); a bound may be an expression of numbers and numeric entries,
with a unit (``5 s``); no interval is ``Interval(0, None)``, the mission horizon.

A ``(`` is first tried as the start of an arithmetic comparison (``(x + 1) <= 3``) and,
when that fails, as a parenthesised formula (``(a & b)``).

Names resolve in order: ``atomic_predicates``, then ``regions`` (mission region
formulas), then state variables and their spellings (``vx`` ← ``dx/dt``, ``d(x)/dt``,
``x_dot``, ``xdot``, ``ẋ``, ``x'``, ``v_x``, ``vel_x``; ``x`` ← ``px``, ``pos_x``; see
:func:`~stl_preflight.stl.lexer.canonical_var`). A predicate or region becomes
``Ref(name, body)``. An ``atomic_predicates`` entry whose whole text is an arithmetic
expression (``"dist": "x + y"``, ``"vx": "dx/dt"``) is an expression alias, inlined
where it is compared. A state variable is only valid inside a comparison. Every entry
is checked, used or not; a cycle among entries is an error that shows the cycle.

Rejected with a fix in the error (and, where the fix is a change of the text, with it as
``SpecError.edits``): ``!=`` (``!(a == b)``), operator words of other tools that this STL
lacks (``rise``, ``fall``, ``prev``, ...), functions such as ``sqrt``/``norm``/``max`` and
``abs`` outside a band (the polynomial form is suggested), a chain that
points both ways, ``x >= 1 y <= 2`` (a missing ``&``, or ``1*y``?), intervals with
round brackets, units, negative or reversed bounds. Every error is a
:class:`~stl_preflight.errors.SpecError` with ``where`` (``stl_formula``,
``atomic_predicates['o1']``, ``spec``, ``time_unit``), ``position`` (0-based character
offset into that text), ``expected``, ``fix`` and a ``code``.

Budgets (:class:`~stl_preflight.config.InputLimits`, refused with a ``BudgetError`` that
names the setting): the texts together at most ``max_spec_chars`` (checked before
tokenising); nesting at most ``max_nesting_depth`` levels (counted while parsing, across
predicate references, so the parser itself never nears Python's recursion limit); the
formula with its references expanded at most ``max_formula_nodes`` nodes, exponents at
most ``max_exponent`` and every constant finite (measured on the parsed DAG, see
:mod:`~stl_preflight.stl.budget`). Every tree that a later pass walks comes from here, so
those passes can recurse without a guard of their own.

Layout: :mod:`~stl_preflight.stl.lexer` (tokens, spellings), :mod:`~stl_preflight.stl.arith`
(comparisons and arithmetic), :mod:`~stl_preflight.stl.grammar` (formulas, intervals,
name resolution), this module (the spec JSON and the public functions).
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Mapping, Sequence
from typing import Any

from stl_preflight.config import InputLimits
from stl_preflight.errors import TRUNCATED_FIX, SpecError, did_you_mean, excerpt, json_truncated
from stl_preflight.stl.ast import (
    BoolConst,
    Expr,
    Formula,
    LooseTemporal,
    Spec,
    TimeUnit,
    is_temporal_free,
)
from stl_preflight.stl.budget import check_formula, check_texts, too_deep
from stl_preflight.stl.clock import Clock, WantsSeconds
from stl_preflight.stl.grammar import FormulaParser, Names
from stl_preflight.stl.lexer import is_keyword, is_multiword_name, is_name
from stl_preflight.stl.printer import num_text

__all__ = [
    "ALLOWED_KEYS",
    "DEFAULT_STATE_VARS",
    "normalize_time_unit",
    "parse_entries",
    "parse_formula",
    "parse_spec",
    "parse_state_predicate",
]

DEFAULT_STATE_VARS: tuple[str, ...] = ("x", "y", "vx", "vy")
ALLOWED_KEYS: tuple[str, ...] = ("stl_formula", "atomic_predicates", "time_unit")
_TIME_UNITS: dict[str, TimeUnit] = {
    "step": "step",
    "steps": "step",
    "s": "s",
    "sec": "s",
    "secs": "s",
    "second": "s",
    "seconds": "s",
}

# --------------------------------------------------------------------------- public API


def parse_formula(
    text: str,
    *,
    predicates: Mapping[str, str] | None = None,
    regions: Mapping[str, Formula] | None = None,
    state_vars: Sequence[str] = DEFAULT_STATE_VARS,
    where: str = "stl_formula",
    limits: InputLimits | None = None,
    time_unit: TimeUnit = "step",
    time_step_s: float | None = None,
) -> Formula:
    """Parse one formula text; names resolve to ``predicates`` texts, then ``regions``.

    Interval numbers are in ``time_unit``; a bound with a unit is converted with
    ``time_step_s`` (see :mod:`~stl_preflight.stl.clock`)."""
    limits = limits if limits is not None else InputLimits()
    texts = _predicate_texts(predicates or {})
    text = _text(text, where)
    check_texts({where: text, **_entry_wheres(texts)}, limits)
    clock = Clock(time_unit, explicit=True, time_step_s=time_step_s)
    names = Names(texts, regions, state_vars, limits, clock)
    formula = _parse(text, names, where)[0]
    check_formula(formula, limits, where=where)
    return formula


def parse_entries(
    predicates: Mapping[str, str],
    *,
    regions: Mapping[str, Formula] | None = None,
    state_vars: Sequence[str] = DEFAULT_STATE_VARS,
    limits: InputLimits | None = None,
    time_unit: TimeUnit = "step",
    time_step_s: float | None = None,
) -> dict[str, Formula | Expr]:
    """Every ``atomic_predicates`` entry parsed once, sharing one name table: a formula
    entry → its body, an expression alias → its expression (linear in the entries, where
    parsing each name on its own would re-read all of them). Interval numbers are in
    ``time_unit`` (pass the parsed spec's: it may have been inferred from units)."""
    limits = limits if limits is not None else InputLimits()
    texts = _predicate_texts(predicates)
    check_texts(_entry_wheres(texts), limits)
    clock = Clock(time_unit, explicit=True, time_step_s=time_step_s)
    names = Names(texts, regions, state_vars, limits, clock)
    out: dict[str, Formula | Expr] = {}
    try:
        for name in texts:
            out[name] = names.entry(name)
    except RecursionError:  # a backstop: the parser counts its depth (Names.depth)
        raise names.too_deep("atomic_predicates") from None
    check_formula(BoolConst(True), limits, where="atomic_predicates", entries=out.values())
    return out


def parse_state_predicate(
    text: str,
    state_vars: Sequence[str] = DEFAULT_STATE_VARS,
    *,
    where: str = "predicate",
    limits: InputLimits | None = None,
) -> Formula:
    """Parse a state formula (no temporal operators, no names), e.g. a region's text."""
    f = parse_formula(text, state_vars=state_vars, where=where, limits=limits)
    if not is_temporal_free(f):
        raise SpecError(
            f"{excerpt(text)} contains a temporal operator; a region predicate holds at one instant",
            source=text,
            where=where,
            fix="describe only the set of states, e.g. x >= 1 & x <= 4 & y >= 3 & y <= 5",
            code="temporal_in_state_predicate",
        )
    return f


def spec_object(spec: Mapping[str, Any] | str) -> dict[str, Any]:
    """The spec as a plain dict: objects are copied, JSON text (code fences allowed) parsed.

    A text that is not a JSON object is taken as the formula itself
    (``{"stl_formula": text}``), so a bare formula works too. JSON nested too deeply for
    the decoder (it stops itself with a RecursionError) is refused like any formula nested
    beyond ``max_nesting_depth``.
    """
    if isinstance(spec, Mapping):
        return dict(spec)
    text = _strip_fences(spec)
    if not text.startswith(("{", "[")):
        return {"stl_formula": text}
    try:
        data = json.loads(text)
    except RecursionError:
        raise too_deep("spec", InputLimits().max_nesting_depth) from None
    except json.JSONDecodeError as exc:
        cut = json_truncated(exc)
        raise SpecError(
            (
                "the spec's JSON is truncated (it ends before the object is complete): "
                if cut
                else "the spec is not valid JSON: "
            )
            + exc.msg,
            source=text,
            position=exc.pos,
            where="spec",
            expected='a JSON object {"stl_formula": ..., "atomic_predicates": {...}}',
            fix=TRUNCATED_FIX if cut else "send valid JSON (double quotes, no trailing commas)",
            code="json",
        ) from None
    if not isinstance(data, dict):
        raise SpecError(
            f"the spec must be a JSON object, got {type(data).__name__}",
            where="spec",
            fix='send {"stl_formula": "...", "atomic_predicates": {...}, "time_unit": "step"}',
            code="bad_value",
        )
    return data


def parse_spec(
    spec: Mapping[str, Any] | str,
    *,
    regions: Mapping[str, Formula] | None = None,
    state_vars: Sequence[str] = DEFAULT_STATE_VARS,
    limits: InputLimits | None = None,
    time_step_s: float | None = None,
) -> Spec:
    """Parse the paper's spec JSON (a dict or its JSON text) into a :class:`Spec`.

    Keys are matched case-insensitively (``STL_formula``); a text that is not a JSON
    object is parsed as a bare formula. Every ``atomic_predicates`` entry is checked,
    used or not. ``limits`` (default ``InputLimits()``) are the budgets of the module
    docstring; beyond them a ``BudgetError``. ``time_step_s`` (the mission's) converts
    bounds written with units (``[0, 5 s]``) and gives ``X`` its length in seconds;
    without it and without a ``time_unit``, bounds with units make the spec's unit ``s``
    (:mod:`~stl_preflight.stl.clock`).
    """
    limits = limits if limits is not None else InputLimits()
    if isinstance(spec, str):
        spec = spec_object(spec)  # a bare formula becomes {"stl_formula": text}
    if not isinstance(spec, Mapping):
        raise SpecError(
            f"the spec must be a JSON object, got {type(spec).__name__}",
            where="spec",
            fix='send {"stl_formula": "...", "atomic_predicates": {...}, "time_unit": "step"}',
            code="bad_value",
        )
    fields = _spec_fields(spec)
    formula_text = fields.get("stl_formula")
    if formula_text is None:
        raise SpecError(
            "the spec has no stl_formula",
            where="spec",
            expected="keys " + ", ".join(ALLOWED_KEYS),
            fix='add "stl_formula": "G[0,60] !o1 & F[0,60] g1" (for example)',
            code="missing_formula",
        )
    formula_text = _text(formula_text, "stl_formula")
    raw_preds = fields.get("atomic_predicates") or {}
    if not isinstance(raw_preds, Mapping):
        raise SpecError(
            "atomic_predicates must be an object mapping names to predicate texts",
            where="atomic_predicates",
            fix='write "atomic_predicates": {"o1": "x >= 1 & x <= 4 & y >= 3 & y <= 5"}',
            code="bad_value",
        )
    texts = _predicate_texts(raw_preds)
    check_texts({"stl_formula": formula_text, **_entry_wheres(texts)}, limits)
    given = fields.get("time_unit")
    clock = Clock(normalize_time_unit(given), given is not None, time_step_s)
    try:
        names = Names(texts, regions, state_vars, limits, clock)
        formula, loose = _parse(formula_text, names, "stl_formula", check_all=True)
    except WantsSeconds:
        clock = Clock("s", explicit=False, time_step_s=time_step_s, inferred=True)
        names = Names(texts, regions, state_vars, limits, clock)
        formula, loose = _parse(formula_text, names, "stl_formula", check_all=True)
    check_formula(formula, limits, entries=names.cache.values())
    return Spec(formula, tuple(texts.items()), clock.time_unit, source=formula_text, loose=loose)


def _entry_wheres(texts: Mapping[str, str]) -> dict[str, str]:
    return {f"atomic_predicates['{name}']": text for name, text in texts.items()}


def _parse(
    text: str, names: Names, where: str, *, check_all: bool = False
) -> tuple[Formula, tuple[LooseTemporal, ...]]:
    """Parse ``text`` (and, with ``check_all``, every entry, used or not)."""
    try:
        parser = FormulaParser(text, names, where=where)
        formula = parser.parse_top()
        for name in names.texts if check_all else ():
            names.entry(name)
    except RecursionError:  # a backstop: the parser counts its depth (Names.depth)
        raise names.too_deep(where) from None
    return formula, tuple(parser.loose)


def normalize_time_unit(value: object) -> TimeUnit:
    """``"step"`` (default, also ``steps``) or ``"s"`` (``seconds``, ``sec``, ...)."""
    if value is None:
        return "step"
    unit = _TIME_UNITS.get(str(value).strip().lower()) if isinstance(value, str) else None
    if unit is None:
        raise SpecError(
            f"unknown time_unit {excerpt(value)}",
            where="time_unit",
            expected='"step" or "s"',
            fix='use "step" (intervals count time steps; the default) or "s" (seconds)',
            code="time_unit",
        )
    return unit


#: what LLMs call the spec's keys (underscores removed) → the real key
KEY_ALIASES = {
    "formula": "stl_formula",
    "stl": "stl_formula",
    "spec": "stl_formula",
    "specification": "stl_formula",
    "ltlformula": "stl_formula",
    "predicates": "atomic_predicates",
    "atoms": "atomic_predicates",
    "propositions": "atomic_predicates",
    "atomicpropositions": "atomic_predicates",
    "aps": "atomic_predicates",
    "unit": "time_unit",
    "timeunits": "time_unit",
    "units": "time_unit",
}


def _spec_fields(spec: Mapping[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in spec.items():
        norm = re.sub(r"[\s\-]+", "_", str(key).strip()).lower()
        if norm not in ALLOWED_KEYS:
            meant = KEY_ALIASES.get(norm.replace("_", "")) or did_you_mean(norm, ALLOWED_KEYS)
            if meant in {re.sub(r"[\s\-]+", "_", str(k).strip()).lower() for k in spec}:
                meant = None  # the real key is there too: this one is extra
            raise SpecError(
                f"unknown key {excerpt(key)} in the spec",
                where="spec",
                expected="only the keys " + ", ".join(ALLOWED_KEYS),
                fix=(f"rename {excerpt(key)} to {meant!r}" if meant else f"remove {excerpt(key)}")
                + "; the spec has exactly the keys " + ", ".join(ALLOWED_KEYS),
                code="unknown_key",
            )  # fmt: skip
        if norm in out:
            raise SpecError(
                f"the spec gives {norm} twice",
                where="spec",
                fix=f"keep one {norm} key (keys are matched case-insensitively)",
                code="duplicate_key",
            )
        out[norm] = value
    return out


def _predicate_texts(raw: Mapping[str, Any]) -> dict[str, str]:
    out: dict[str, str] = {}
    for key, value in raw.items():
        name = str(key).strip()
        where = f"atomic_predicates['{name}']"
        if not (is_name(name) or (is_multiword_name(name) and not is_keyword(name))):
            raise SpecError(
                f"{excerpt(name)} is not a usable predicate name",
                where="atomic_predicates",
                fix="use letters, digits and _ starting with a letter, words joined by spaces "
                "or hyphens (white gazebo), and not an operator word such as G, F, U, X, "
                "and, not, always, next",
                code="bad_name",
            )
        if isinstance(value, bool):
            out[name] = "true" if value else "false"
        elif isinstance(value, (int, float)) and math.isfinite(value):
            out[name] = num_text(float(value))
        else:
            out[name] = _text(value, where)
    return out


def _text(value: object, where: str) -> str:
    if not isinstance(value, str):
        raise SpecError(
            f"expected a text, got {type(value).__name__} {excerpt(value)}",
            where=where,
            fix='write the formula as one string, e.g. "x >= 1 & x <= 4"',
            code="bad_value",
        )
    return value


def _strip_fences(text: str) -> str:
    text = text.strip()
    m = re.fullmatch(r"```[A-Za-z]*\s*(.*?)\s*```", text, re.S)
    return m.group(1).strip() if m else text
