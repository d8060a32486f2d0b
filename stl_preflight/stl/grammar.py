"""The formula half of the spec grammar, and name resolution.

Precedence from tightest to loosest (hand-written recursive descent)::

    formula    := iff
    iff        := implies ("<->" iff)?             # right-assoc, loosest
    implies    := or ("->" implies)?               # right-assoc
    or         := and ("|" and)*                   # one n-ary Or per chain
    and        := until ("&" until)*               # one n-ary And per chain
    until      := unary ("U" interval? until)?     # right-assoc
    unary      := ("!" | "G" interval? | "F" interval?) unary | primary
    primary    := "(" formula ")" | comparison | name | "true" | "false"
                | "U" interval? "(" formula "," formula ")"

The comparison and arithmetic rules are in :mod:`stl_preflight.stl.arith`; the
user-facing description is in :mod:`stl_preflight.stl.parser`.
"""

from __future__ import annotations

import difflib
from collections.abc import Mapping, Sequence

from stl_preflight.config import InputLimits
from stl_preflight.errors import SpecBudgetError, SpecError, excerpt
from stl_preflight.stl.arith import ARITH_OPS, CMP_OPS, ExprParser, Soft
from stl_preflight.stl.ast import (
    Always,
    And,
    BinOp,
    BoolConst,
    Eventually,
    Expr,
    Formula,
    Interval,
    LooseTemporal,
    Neg,
    Not,
    Num,
    Or,
    Ref,
    Until,
    Var,
    is_temporal_free,
)
from stl_preflight.stl.budget import too_deep
from stl_preflight.stl.lexer import FUNCTIONS, Token
from stl_preflight.stl.printer import num_text

_UNSUPPORTED = {
    "X": "STL here has no next operator X: write F[1,1] phi for 'phi one step later'",
    "next": "STL here has no next operator: write F[1,1] phi for 'phi one step later'",
    "W": "weak until W is not supported: write (a U[a,b] b) | G[a,b] a",
    "R": "release R is not supported: write it with U and !",
}
_UNITS = frozenset({"s", "sec", "secs", "second", "seconds", "step", "steps", "min", "ms", "h"})


# --------------------------------------------------------------------------- names


class Names:
    """Name resolution shared by the formula and all ``atomic_predicates`` entries.

    Entries are parsed on first use and cached: a formula entry as ``Ref`` body, an
    expression entry as an ``Expr`` alias. Every reference shares the cached body (the
    parsed formula is a DAG; :mod:`stl_preflight.stl.budget` measures its expansion).
    ``stack`` holds the entries being parsed, for cycle detection; ``depth`` the nesting
    level the parser is at, across entries (a reference parses its entry one level down),
    refused beyond ``limits.max_nesting_depth`` before Python's recursion limit is near.
    """

    def __init__(
        self,
        predicates: Mapping[str, str],
        regions: Mapping[str, Formula] | None,
        state_vars: Sequence[str],
        limits: InputLimits | None = None,
    ) -> None:
        self.texts = dict(predicates)
        self.regions = dict(regions or {})
        self.state_vars = tuple(state_vars)
        self.limits = limits if limits is not None else InputLimits()
        self.cache: dict[str, Formula | Expr] = {}
        self.stack: list[str] = []
        self.depth = 0

    def too_deep(self, where: str) -> SpecBudgetError:
        return too_deep(where, self.limits.max_nesting_depth)

    def entry(self, name: str, at: tuple[ExprParser, Token] | None = None) -> Formula | Expr:
        """The parsed entry ``name``; ``at`` (parser, token) locates the reference."""
        if name in self.cache:
            return self.cache[name]
        if name in self.stack:
            cycle = [*self.stack[self.stack.index(name) :], name]
            message = f"cyclic definition: {' -> '.join(cycle)}"
            fix = f"define one of {', '.join(sorted(set(cycle)))} without referring back to the others"
            if at is None:
                raise SpecError(
                    message, where=f"atomic_predicates['{name}']", fix=fix, code="cycle"
                )
            raise at[0].error(message, at[1], fix=fix, code="cycle")
        where = f"atomic_predicates['{name}']"
        if self.depth >= self.limits.max_nesting_depth:
            raise self.too_deep(where)
        self.stack.append(name)
        self.depth += 1
        try:
            text = self.texts[name]
            sub = FormulaParser(text, self, where=where)
            value = sub.parse_entry()
        finally:
            self.stack.pop()
            self.depth -= 1
        if name in self.state_vars and value != Var(name):
            raise SpecError(
                f"atomic_predicates entry {name!r} has the name of a state variable but "
                f"defines something else ({excerpt(text)})",
                where=f"atomic_predicates['{name}']",
                fix=f"rename the entry; {name} always means the state variable",
                code="redefines_variable",
            )
        self.cache[name] = value
        return value

    def known(self) -> list[str]:
        return [*self.texts, *(r for r in self.regions if r not in self.texts)]

    def unknown_fix(self, name: str) -> str:
        names = self.known()
        parts = []
        if name in _UNSUPPORTED and name not in names:
            parts.append(_UNSUPPORTED[name])
        short = [n for n in [*names, *self.state_vars] if len(n) <= 100]
        close = difflib.get_close_matches(name, short, n=1, cutoff=0.6) if len(name) <= 100 else []
        lower = [n for n in names if n.lower() == name.lower()]
        guess = f"did you mean {excerpt((lower or close)[0])}? " if lower or close else ""
        if self.texts:
            parts.append("atomic_predicates: " + _name_list(self.texts))
        if self.regions:
            parts.append("map regions: " + _name_list(self.regions))
        if not names:
            parts.append("no predicates or regions are defined")
        parts.append(f"or define {excerpt(name)} in atomic_predicates")
        parts.append("state variables (inside comparisons): " + ", ".join(self.state_vars))
        return guess + "; ".join(parts)


def _name_list(names: Sequence[str] | Mapping[str, object], most: int = 30) -> str:
    """``a, b, c`` (each name shortened; at most ``most`` of them, then a count)."""
    items = [n if len(n) <= 40 else excerpt(n, 40) for n in list(names)[:most]]
    more = len(names) - most
    return ", ".join(items) + (f", … ({more} more)" if more > 0 else "")


class FormulaParser(ExprParser):
    """Formula levels, intervals and name lookup on top of :class:`ExprParser`.

    ``loose`` collects every ``G``/``F`` whose unparenthesised body is followed by a
    binary operator with a temporal-free right side (:class:`LooseTemporal`).
    """

    def __init__(self, text: str, names: Names, *, where: str) -> None:
        super().__init__(text, names, where=where)
        self.loose: list[LooseTemporal] = []
        # (token index after the body, operator pos, body pos, "G" or "F")
        self._loose_end: tuple[int, int, int, str] | None = None

    def _loose_here(self) -> tuple[int, int, str] | None:
        """``(op pos, body pos, G/F)`` if an unparenthesised ``G``/``F`` body ends here."""
        end = self._loose_end
        return end[1:] if end is not None and end[0] == self.i else None

    def _note_loose(
        self, at: tuple[int, int, str] | None, op: Token, right_pos: int, right: Formula
    ) -> None:
        if at is not None and is_temporal_free(right):
            self.loose.append(
                LooseTemporal(at[0], at[1], op.pos, op.value, right_pos, self.tok.pos, at[2])
            )

    # ---- entry points
    def parse_top(self) -> Formula:
        if self.tok.kind == "end":
            raise self.error(
                "the formula is empty",
                0,
                expected="a formula such as G[0,10] !o1 & F[0,10] g1",
                fix="write the STL formula",
                code="empty",
            )
        try:
            f = self.iff()
        except Soft as exc:
            raise SpecError(
                exc.message,
                source=exc.source,
                position=exc.position,
                expected=exc.expected,
                fix=exc.fix,
                where=exc.where,
                code=exc.code,
            ) from None
        self.finish()
        return f

    def finish(self) -> None:
        tok = self.tok
        if tok.kind == "end":
            return
        if self.at(")", "]", "}"):
            raise self.error(
                f"unmatched {tok.value!r}: no bracket opened before it is still open",
                tok,
                expected="an operator or the end of the formula",
                fix=f"remove this {tok.value!r} or add the matching opening bracket",
                code="unbalanced",
            )
        raise self.error(
            f"unexpected {self.describe(tok)} after a complete formula",
            tok,
            expected="an operator (&, |, U, ->) or the end of the formula",
            fix=f"join the parts with & or |, or remove {self.describe(tok)}",
            code="trailing",
        )

    def parse_entry(self) -> Formula | Expr:
        """An ``atomic_predicates`` text: an expression alias if it is one, else a formula."""
        if self.tok.kind != "end":
            try:
                e = self.expr()
                if self.tok.kind == "end":
                    return e
            except Soft:
                pass
            self.i = 0
        return self.parse_top()

    # ---- formula levels
    def iff(self) -> Formula:
        left = self.implies()
        if self.at("<->"):
            at = self._loose_here()
            op = self.take()
            pos = self.tok.pos
            with self.level(op):
                right = self.iff()
            self._note_loose(at, op, pos, right)
            return And((Or((Not(left), right)), Or((left, Not(right)))))
        return left

    def implies(self) -> Formula:
        left = self.or_()
        if self.at("->"):
            at = self._loose_here()
            op = self.take()
            pos = self.tok.pos
            with self.level(op):
                right = self.implies()
            self._note_loose(at, op, pos, right)
            return Or((Not(left), right))
        return left

    def or_(self) -> Formula:
        args = [self.and_()]
        while self.at("|"):
            at = self._loose_here()
            op = self.take()
            pos = self.tok.pos
            args.append(self.and_())
            self._note_loose(at, op, pos, args[-1])
        return args[0] if len(args) == 1 else Or(tuple(args))

    def and_(self) -> Formula:
        args = [self.until()]
        while self.at("&"):
            at = self._loose_here()
            op = self.take()
            pos = self.tok.pos
            args.append(self.until())
            self._note_loose(at, op, pos, args[-1])
        return args[0] if len(args) == 1 else And(tuple(args))

    def until(self) -> Formula:
        left = self.unary()
        if self.at("U"):
            at = self._loose_here()
            op = self.take()
            interval = self.interval()
            pos = self.tok.pos
            with self.level(op):
                right = self.until()
            self._note_loose(at, op, pos, right)
            return Until(interval, left, right)
        return left

    def unary(self) -> Formula:
        tok = self.tok
        if self.at("!"):
            self.take()
            with self.level(tok):
                return Not(self.unary())
        if self.at("G", "F"):
            self.take()
            interval = self.interval()
            paren, body_pos = self.at("("), self.tok.pos
            with self.level(tok):
                body = self.operand(tok)
            if not paren:
                self._loose_end = (self.i, tok.pos, body_pos, str(tok.value))
            return Always(interval, body) if tok.value == "G" else Eventually(interval, body)
        if self.at("U"):  # prefix form U[a,b](left, right)
            self.take()
            interval = self.interval()
            if not self.at("("):
                raise self.error(
                    "U needs a formula on each side",
                    tok,
                    expected="left U[a,b] right",
                    fix="write the until infix: a U[0,5] b",
                )
            opener = self.take()
            with self.level(tok):
                left = self.iff()
                if not self.at(","):
                    raise self.error(
                        "U needs a formula on each side",
                        tok,
                        expected="left U[a,b] right",
                        fix="write the until infix: a U[0,5] b",
                    )
                self.take()
                right = self.iff()
                self.expect_close(")", opener)
            return Until(interval, left, right)
        return self.primary()

    def operand(self, op: Token) -> Formula:
        if self.tok.kind == "end" or self.at(")", "&", "|", "->", "<->", ","):
            raise self.error(
                f"{self.text[op.pos : self.tok.pos].strip()!r} has no formula to apply to",
                self.tok,
                expected="a formula after the operator",
                fix=f"write e.g. {self.text[op.pos : self.tok.pos].strip()} !o1",
            )
        return self.unary()

    def primary(self) -> Formula:
        tok = self.tok
        if self.at("("):
            return self.paren()
        if self.at("true", "false"):
            self.take()
            return BoolConst(tok.value == "true")
        if tok.kind in ("num", "var") or self.at("-", "+"):
            return self.comparison()
        if tok.kind == "name":
            return self.name_formula(tok)
        if tok.kind == "end":
            prev = self.toks[self.i - 1] if self.i else None
            after = f" after {self.describe(prev)}" if prev else ""
            raise self.error(
                f"the formula ends{after}",
                tok,
                expected="a formula (a name, a comparison, or an operator such as G[0,10])",
                fix="complete or remove the last operator",
                code="syntax",
                soft=True,
            )
        raise self.error(
            f"expected a formula, found {self.describe(tok)}",
            tok,
            expected="a name, a comparison such as x >= 1, '(', '!', G[a,b] or F[a,b]",
            fix=f"remove {self.describe(tok)} or put a formula before it",
            soft=True,
        )

    def paren(self) -> Formula:
        start = self.i
        try:
            return self.comparison()
        except Soft as first:
            self.i = start
            opener = self.take()
            try:
                with self.level(opener):
                    inner = self.iff()
                self.expect_close(")", opener)
            except Soft as second:
                # report the reading that got further through the text
                further = first.reach > second.reach
                raise (first if further else second) from None
            return inner

    def name_formula(self, tok: Token) -> Formula:
        name = tok.value
        nxt = self.peek()
        names = self.names
        if name in names.texts and not (name in names.stack and name in names.state_vars):
            value = names.entry(name, (self, tok))
            if isinstance(value, (Num, Var, Neg, BinOp)):
                return self.comparison()
            self.not_a_number(tok)
            self.take()
            return Ref(name, value)
        if name in names.regions and name not in names.texts:
            self.not_a_number(tok)
            self.take()
            return Ref(name, names.regions[name])
        is_var = self.expr_name(tok) is not None
        is_call = name.lower() in FUNCTIONS and nxt.kind == "op" and nxt.value == "("
        if is_var or is_call or (nxt.kind == "op" and nxt.value in CMP_OPS + ARITH_OPS):
            return self.comparison()
        raise self.error(
            f"unknown name {excerpt(name)}",
            tok,
            expected="a predicate name, a region name, or a comparison such as x >= 1",
            fix=names.unknown_fix(name),
            code="unknown_name",
        )

    def not_a_number(self, tok: Token) -> None:
        """A formula name used in arithmetic or compared (``o1 >= 3``) is an error."""
        nxt = self.peek()
        if nxt.kind == "op" and nxt.value in CMP_OPS + ARITH_OPS:
            raise self.error(
                f"{excerpt(tok.value)} is a formula, not a number: it cannot be compared or used in arithmetic",
                tok,
                expected=f"{tok.value} on its own, or a comparison of state variables",
                fix=f"use {tok.value} as a formula (e.g. F[0,10] {tok.value}), or compare state "
                f"variables ({', '.join(self.names.state_vars)}) such as x >= 1",
                code="not_an_expression",
            )

    # ---- intervals
    def interval(self) -> Interval:
        """An optional interval after G/F/U; none means ``Interval(0, None)``."""
        if self.tok.kind == "name" and self.tok.value == "_":
            self.take()
        brace = self.take() if self.at("{") else None
        if self.at("["):
            opener = self.take()
            lo, hi, hi_open = self.bounds(opener, ("]", ")"))
            if brace is not None:
                self.expect_close("}", brace)
        elif brace is not None:
            lo, hi, hi_open = self.bounds(brace, ("}",))
        else:
            if self.at("(") and self.peek().kind == "num" and self.peek(2).value in (",", ":"):
                raise self.error(
                    "an interval is written with square brackets",
                    self.tok,
                    expected="[a,b] or [a,b)",
                    fix="write the interval as [a,b], e.g. G[0,10] !o1",
                    code="bad_interval",
                )
            return Interval(0.0, None)
        return Interval(lo, hi, hi_open=hi_open)

    def bounds(self, opener: Token, closers: tuple[str, ...]) -> tuple[float, float | None, bool]:
        lo_tok = self.tok
        lo_value = self.bound(allow_inf=False)
        lo = 0.0 if lo_value is None else lo_value
        if not self.at(",", ":", ";"):
            raise self.error(
                f"expected ',' between the interval bounds, found {self.describe(self.tok)}",
                self.tok,
                expected="',' then the interval end, as in [0,10]",
                fix="write the interval as [a,b] with plain numbers in the spec's time_unit",
                code="bad_interval",
            )
        self.take()
        hi = self.bound(allow_inf=True)
        hi_open = self.at(")") and ")" in closers
        if hi_open:
            self.take()
        else:
            self.expect_close(closers[0], opener)
        if hi is not None and hi < lo:
            raise self.error(
                f"interval [{num_text(lo)},{num_text(hi)}] ends before it starts",
                lo_tok,
                expected="an interval [a,b] with a <= b",
                fix=f"write [{num_text(hi)},{num_text(lo)}] (start first)",
                code="bad_interval",
            )
        return lo, hi, hi_open and hi is not None

    def bound(self, *, allow_inf: bool) -> float | None:
        tok = self.tok
        sign = 1.0
        if self.at("-", "+"):
            sign = -1.0 if tok.value == "-" else 1.0
            self.take()
        num_tok = self.tok
        if num_tok.kind == "name" and num_tok.value.lower() in ("inf", "infinity", "oo"):
            self.take()
            if allow_inf and sign > 0:
                return None
            raise self.error(
                "an interval cannot start at infinity" if not allow_inf else "negative infinity",
                tok,
                expected="a number >= 0",
                fix="start the interval at 0 or later, e.g. [0,10]",
                code="bad_interval",
            )
        if num_tok.kind == "num" and self.peek().kind == "name" and self.peek().value in _UNITS:
            unit = self.peek().value
            raise self.error(
                f"interval bounds are plain numbers, found the unit {unit!r}",
                self.peek(),
                expected="a number without a unit",
                fix='drop the unit; set "time_unit": "s" in the spec for seconds '
                '(the default "step" counts time steps)',
                code="bad_interval",
            )
        if num_tok.kind != "num":
            raise self.error(
                f"expected a number in the interval, found {self.describe(num_tok)}",
                num_tok,
                expected="a number (or inf for the end of the mission)",
                fix="write the interval as [a,b] with plain numbers in the spec's time_unit, e.g. [0,10]",
                code="bad_interval",
            )
        self.take()
        value = sign * num_tok.num
        if value < 0:
            raise self.error(
                f"interval bound {num_text(value)} is negative: time starts at 0",
                tok,
                expected="a number >= 0",
                fix="intervals are measured from now: use bounds >= 0, e.g. [0,10]",
                code="bad_interval",
            )
        return value
