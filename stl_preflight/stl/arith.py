"""Comparisons and arithmetic: the expression half of the spec grammar.

:class:`ExprParser` holds the token cursor, error construction and the rules::

    comparison := expr (cmp expr)+                 # 1 <= x <= 4 → And(1 <= x, x <= 4)
    expr       := term (("+" | "-") term)*
    term       := neg (("*" | "/") neg | neg)*      # juxtaposition: 2x, 2 x, 2(x+1) = 2*...
    neg        := "-" neg | "+" neg | power         # "-3" is the number -3
    power      := atom ("^" neg)?                   # right-assoc; -x^2 = -(x^2)
    atom       := number | variable | alias | "(" expr ")"

A chain must point one way (``a <= b < c``), and a juxtaposed product after a space in
its middle operand (``x >= 1 y <= 2``) is rejected as ambiguous (a missing ``&``?).
``abs(e) op c`` and ``|e| op c`` with a constant ``c`` (either side) become the band
``-c < e < c`` (``>``: the disjunction ``e > c | e < -c``); other functions (``sqrt``,
``abs`` elsewhere, ``norm``, ``min``, ``max``, ...) are rejected with the polynomial form
as the fix; ``!=`` with two strict comparisons as the fix. ``signal(i)`` is the i-th
state variable.

Errors raised as :class:`Soft` are syntax failures the formula parser may backtrack
from (a ``(`` that opens a formula rather than an expression); all others are final.

One module past 500 lines on purpose: ``ExprParser`` is one recursive-descent parser of the
expression rules (comparison chains, arithmetic, the rejected non-polynomial functions and
their fixes), the base class :mod:`.grammar` extends; its rules call each other.
"""

from __future__ import annotations

import difflib
from types import TracebackType
from typing import TYPE_CHECKING

from stl_preflight.errors import SpecError, excerpt
from stl_preflight.stl.ast import (
    And,
    BinOp,
    CompareOp,
    Expr,
    Formula,
    Neg,
    Num,
    Predicate,
    Var,
    linear_form,
)
from stl_preflight.stl.lexer import FOREIGN_OPERATORS, FUNCTIONS, Token, canonical_var, tokenize
from stl_preflight.stl.printer import num_text
from stl_preflight.stl.sugar import abs_band

if TYPE_CHECKING:
    from stl_preflight.stl.grammar import Names

CMP_OPS = ("<=", "<", ">=", ">", "==", "!=")
ARITH_OPS = ("+", "-", "*", "/", "^")


class Soft(SpecError):
    """A syntax failure the parser may backtrack from (the ``(`` ambiguity).

    ``reach``: the token index the failed reading got to (the furthest one is reported).
    """

    reach: int = 0


class _Level:
    """``with parser.level(tok):`` one nesting level deeper (``Names.depth``), refused with
    a ``BudgetError`` past ``max_nesting_depth``; the level is given back on every exit,
    so backtracking (a ``Soft`` error) leaves the count right."""

    __slots__ = ("names", "where")

    def __init__(self, names: Names, where: str) -> None:
        self.names = names
        self.where = where

    def __enter__(self) -> None:
        names = self.names
        if names.depth >= names.limits.max_nesting_depth:
            raise names.too_deep(self.where)
        names.depth += 1

    def __exit__(
        self,
        kind: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.names.depth -= 1


class ExprParser:
    """Token cursor over one text, plus the comparison and arithmetic rules."""

    def __init__(self, text: str, names: Names, *, where: str) -> None:
        self.text = text
        self.names = names
        self.where = where
        self.toks = tokenize(text, where=where, multiword=names.multiword)
        self.i = 0
        self.spaced: list[Token] = []  # tokens multiplied by juxtaposition after a space

    # ---- token helpers
    @property
    def tok(self) -> Token:
        return self.toks[self.i]

    def peek(self, k: int = 1) -> Token:
        return self.toks[min(self.i + k, len(self.toks) - 1)]

    def at(self, *values: str) -> bool:
        return self.tok.kind == "op" and self.tok.value in values

    def level(self, tok: Token) -> _Level:
        """One nesting level deeper, at ``tok`` (see :class:`_Level`)."""
        return _Level(self.names, f"{self.where}, character {tok.pos}")

    def take(self) -> Token:
        tok = self.tok
        if tok.kind != "end":
            self.i += 1
        return tok

    def error(
        self,
        message: str,
        tok: Token | int,
        *,
        expected: str | None = None,
        fix: str | None = None,
        code: str = "syntax",
        soft: bool = False,
        edits: tuple[tuple[int, int, str], ...] = (),
    ) -> SpecError:
        cls = Soft if soft else SpecError
        pos = tok if isinstance(tok, int) else tok.pos
        err = cls(
            message,
            source=self.text,
            position=pos,
            expected=expected,
            fix=fix,
            where=self.where,
            code=code,
            edits=edits,
        )
        if isinstance(err, Soft):
            err.reach = self.i
        return err

    def describe(self, tok: Token) -> str:
        return "the end of the text" if tok.kind == "end" else excerpt(self.text[tok.pos : tok.end])

    def expect_close(self, closer: str, opener: Token) -> None:
        if self.at(closer):
            self.take()
            return
        if self.tok.kind == "end":
            raise self.error(
                f"{self.text[opener.pos]!r} at character {opener.pos} is never closed",
                opener,
                expected=f"{closer!r}",
                fix=f"add {closer!r} to close it",
                code="unbalanced",
                soft=True,
            )
        raise self.error(
            f"expected {closer!r} to close {self.text[opener.pos]!r} opened at character "
            f"{opener.pos}, found {self.describe(self.tok)}",
            self.tok,
            expected=f"{closer!r}",
            fix=f"balance the brackets: close the {self.text[opener.pos]!r} at character {opener.pos}",
            code="unbalanced",
            soft=True,
        )

    # ---- comparisons and expressions
    def comparison(self) -> Formula:
        start = self.tok
        self.spaced = []
        band = self.abs_side()
        if band is not None:
            return band
        exprs = [self.expr()]
        if self.at("in") or (self.tok.kind == "name" and self.tok.value.lower() == "in"):
            return self.membership(exprs[0])
        ops: list[CompareOp] = []
        if self.tok.kind == "op" and self.tok.value in CMP_OPS and self.abs_next():
            op_tok = self.take()
            mirrored = self.abs_side(lhs=exprs[0], op=op_tok)
            if mirrored is not None:
                return mirrored
        while self.tok.kind == "op" and self.tok.value in CMP_OPS:
            op_tok = self.take()
            if op_tok.value == "!=":
                raise self.not_equal(start, op_tok)
            ops.append(op_tok.value)  # type: ignore[arg-type]
            if len(ops) >= 2:
                self.check_chain(ops, op_tok)
            self.spaced = []
            exprs.append(self.expr())
        if not ops:
            single = self.i == self.toks.index(start) + 1 and start.kind in ("name", "var")
            what = self.text[start.pos : start.end]
            raise self.error(
                f"{excerpt(what)} is a number (a state variable or expression), not a formula"
                if single
                else f"expected a comparison operator after the expression, found {self.describe(self.tok)}",
                start if single else self.tok,
                expected="<=, <, >=, >, == (or = for ==)",
                fix=f"compare it with a number, e.g. {what} >= 1"
                if single
                else "compare the expression with a number, e.g. x + y <= 3",
                code="bare_variable" if single else "syntax",
                soft=True,
            )
        preds = [Predicate(exprs[k], ops[k], exprs[k + 1]) for k in range(len(ops))]
        return preds[0] if len(preds) == 1 else And(tuple(preds))

    def not_equal(self, start: Token, op_tok: Token) -> SpecError:
        """``a != b`` is refused; the fix (and its edit) is ``!(a == b)``."""
        edits: tuple[tuple[int, int, str], ...] = ()
        try:
            self.expr()
            end = self.toks[self.i - 1].end
            lhs = self.text[start.pos : op_tok.pos].strip()
            rhs = self.text[op_tok.end : end].strip()
            edits = ((start.pos, end, f"!({lhs} == {rhs})"),)
        except SpecError:
            pass  # no right side to quote: the fix text alone
        return self.error(
            "'!=' (not equal) is not supported",
            op_tok,
            expected="<=, <, >=, >, ==",
            fix="use two strict comparisons: (a < b) | (a > b), or !(a == b)",
            code="not_equal",
            edits=edits,
        )

    # ---- abs(e) op c and |e| op c: the band -c < e < c (see stl.sugar.abs_band)
    def abs_next(self) -> bool:
        """The next-but-one token starts ``abs(`` or ``|``."""
        nxt = self.peek()
        return (nxt.kind == "op" and nxt.value == "|") or (
            nxt.kind == "name"
            and nxt.value.lower() in ("abs", "fabs")
            and self.peek(2).value == "("
        )

    def abs_side(self, lhs: Expr | None = None, op: Token | None = None) -> Formula | None:
        """``abs(e) op c`` (or, with ``lhs``/``op`` already read, ``c op abs(e)``) as its
        band, when the other side is a constant and nothing else follows; else None with the
        cursor where it was (the ordinary rules then report ``abs`` with its fix)."""
        start = self.i
        tok = self.tok
        bar = self.at("|")
        if not (bar or (tok.kind == "name" and tok.value.lower() in ("abs", "fabs"))):
            return None
        if not bar and self.peek().value != "(":
            return None
        self.take()
        opener = tok if bar else self.take()
        try:
            inner = self.expr()
            self.expect_close("|" if bar else ")", opener)
        except Soft:
            self.i = start
            return None
        if lhs is None:
            if not (self.tok.kind == "op" and self.tok.value in CMP_OPS and self.tok.value != "!="):
                self.i = start
                return None
            op = self.take()
            other = self.expr_or_none()
        else:
            other = lhs
        form = linear_form(other) if other is not None else None
        if (
            op is None
            or form is None
            or form[0]
            or (self.tok.kind == "op" and self.tok.value in CMP_OPS)
        ):
            self.i = start
            return None
        cmp = op.value if lhs is None else _flip_any(op.value)
        return abs_band(inner, cmp, form[1])  # type: ignore[arg-type]

    def expr_or_none(self) -> Expr | None:
        try:
            return self.expr()
        except Soft:
            return None

    def membership(self, e: Expr) -> Formula:
        """``e in [a, b]`` (also ``∈``, ``(a, b)``, ``[a, b)``) → ``a <= e & e <= b``."""
        in_tok = self.take()
        if not self.at("[", "("):
            raise self.error(
                f"expected an interval after {self.describe(in_tok)}",
                self.tok,
                expected="[a, b]",
                fix="write x in [1, 4] or 1 <= x <= 4",
            )
        opener = self.take()
        lo = self.expr()
        if not self.at(","):
            raise self.error(
                f"expected ',' in the range, found {self.describe(self.tok)}",
                self.tok,
                expected="[a, b]",
                fix="write x in [1, 4] or 1 <= x <= 4",
            )
        self.take()
        hi = self.expr()
        closer = self.tok
        if not self.at("]", ")"):
            self.expect_close("]", opener)
        self.take()
        lo_op: CompareOp = "<" if opener.value == "(" else "<="
        hi_op: CompareOp = "<" if closer.value == ")" else "<="
        return And((Predicate(lo, lo_op, e), Predicate(e, hi_op, hi)))

    def check_chain(self, ops: list[CompareOp], op_tok: Token) -> None:
        """A chain ``a op b op c``: same direction, and no ``1 y`` juxtaposition in ``b``."""
        if self.spaced:
            tok = self.spaced[-1]
            before = self.text[self.toks[self.toks.index(tok) - 1].pos : tok.end]
            raise self.error(
                f"ambiguous {excerpt(before)}: a product, or a missing '&' between two comparisons?",
                tok,
                expected="an operator between the two comparisons",
                fix=f"write {before.replace(' ', '*')} for a product, or join the comparisons with &",
                code="ambiguous",
            )
        kinds = {"<" if op in ("<", "<=") else ">" if op in (">", ">=") else "=" for op in ops}
        if len(kinds) > 1:
            raise self.error(
                "a chained comparison must point one way (a <= b <= c or a >= b >= c)",
                op_tok,
                expected="the same direction on both sides",
                fix="split it into two comparisons joined by &, e.g. x >= 1 & x <= 4",
                code="syntax",
            )

    def expr(self) -> Expr:
        e = self.term()
        while self.at("+", "-"):
            op = self.take().value
            e = BinOp(op, e, self.term())  # type: ignore[arg-type]
        return e

    def term(self) -> Expr:
        e = self.neg()
        while True:
            if self.at("*", "/"):
                op = self.take().value
                e = BinOp(op, e, self.neg())  # type: ignore[arg-type]
            elif self.juxtaposed(e):
                if self.toks[self.i - 1].end < self.tok.pos:
                    self.spaced.append(self.tok)
                e = BinOp("*", e, self.neg())
            else:
                return e

    def juxtaposed(self, left: Expr) -> bool:
        """Implicit multiplication: ``2x``, ``2 x``, ``2(x + 1)``, ``x y``."""
        tok = self.tok
        if tok.kind == "var":
            return True
        if tok.kind == "name":
            return self.expr_name(tok) is not None or (
                tok.value.lower() in FUNCTIONS and self.peek().value == "("
            )
        return self.at("(") and isinstance(left, Num)

    def neg(self) -> Expr:
        if self.at("-"):
            tok = self.take()
            if self.tok.kind == "num" and not (
                self.peek().kind == "op" and self.peek().value == "^"
            ):
                return Num(-self.take().num)
            with self.level(tok):
                return Neg(self.neg())
        if self.at("+"):
            tok = self.take()
            with self.level(tok):
                return self.neg()
        base = self.atom()
        if self.at("^"):
            tok = self.take()
            with self.level(tok):
                return BinOp("^", base, self.neg())
        return base

    def atom(self) -> Expr:
        tok = self.tok
        if tok.kind == "num":
            self.take()
            return Num(tok.num)
        if self.at("("):
            opener = self.take()
            with self.level(opener):
                e = self.expr()
            self.expect_close(")", opener)
            return e
        if tok.kind in ("var", "name"):
            if tok.kind == "name" and tok.value.lower() in FUNCTIONS and self.peek().value == "(":
                # soft for abs: a "(" tried as arithmetic first is retried as a formula,
                # where abs(e) < c is a band
                raise self.function_error(tok, soft=tok.value.lower() in ("abs", "fabs"))
            named = self.expr_name(tok)
            if named is not None:
                self.take()
                return named
            prev = self.toks[self.i - 1] if self.i else None
            nxt = self.peek()
            if tok.kind == "name" and tok.value in self.names.texts:
                raise self.error(
                    f"{excerpt(tok.value)} is a formula, not a number: it cannot be used in arithmetic",
                    tok,
                    expected="a state variable or a number",
                    fix=f"compare state variables, e.g. x >= 1; use {tok.value} on its own as a formula",
                    code="not_an_expression",
                    soft=self.peek(2).value in ("true", "false")  # (a == true)
                    or not (
                        nxt.value in CMP_OPS + ARITH_OPS
                        or (prev and prev.value in CMP_OPS + ARITH_OPS)
                    ),
                )
            clear = nxt.value in CMP_OPS + ARITH_OPS or (
                prev is not None and prev.value in CMP_OPS + ARITH_OPS
            )
            if tok.kind == "var" or clear:
                raise self.unknown_variable(tok)
            raise self.error(
                f"expected a number or a state variable, found {excerpt(tok.value)}",
                tok,
                expected="an arithmetic expression",
                fix=self.names.unknown_fix(tok.value),
                soft=True,
            )
        prev = self.toks[self.i - 1] if self.i else None
        raise self.error(
            f"the text ends after {self.describe(prev)}"
            if tok.kind == "end" and prev is not None
            else f"expected a number or a state variable, found {self.describe(tok)}",
            tok,
            expected="a number, a state variable or '('",
            fix="complete the comparison, e.g. x >= 1",
            soft=True,
        )

    def expr_name(self, tok: Token) -> Expr | None:
        """The expression a name or var token means, or None if it is not one."""
        sv = self.names.state_vars
        name = tok.value
        if tok.kind == "var" and name.startswith("#"):  # signal(i): the i-th state variable
            k = int(name[1:])
            return Var(sv[k]) if k < len(sv) else None
        if tok.kind == "var":
            return Var(name) if name in sv else None
        if name in self.names.texts and not (name in self.names.stack and name in sv):
            value = self.names.entry(name, (self, tok))
            if isinstance(value, (Num, Var, Neg, BinOp)):
                return value
        if name in sv:
            return Var(name)
        if name in self.names.texts or name in self.names.regions:
            return None
        canon = canonical_var(name)
        return Var(canon) if canon is not None and canon in sv else None

    def unknown_variable(self, tok: Token) -> SpecError:
        sv = ", ".join(self.names.state_vars)
        spelled = self.text[tok.pos : tok.end]
        if tok.value.lower() in FOREIGN_OPERATORS:
            return self.error(
                f"{excerpt(spelled)} is an operator of other STL tools that this STL does not have",
                tok,
                expected="a state variable or a number",
                fix=FOREIGN_OPERATORS[tok.value.lower()],
                code="unsupported_operator",
            )
        canon = tok.value if tok.kind == "var" else canonical_var(tok.value)
        if canon is not None and canon != spelled:
            message = f"{excerpt(spelled)} means {canon}, which this vehicle does not have"
        else:
            message = f"unknown variable {excerpt(spelled)}"
        close = (
            difflib.get_close_matches(tok.value, self.names.state_vars, n=1, cutoff=0.5)
            if len(tok.value) <= 100
            else []
        )
        hint = f"did you mean {close[0]!r}? " if close and canon is None else ""
        return self.error(
            message,
            tok,
            expected=f"a state variable ({sv}) or a number",
            fix=f"{hint}the vehicle's state variables are {sv}; or define {excerpt(spelled)} in "
            "atomic_predicates as an expression over them",
            code="unknown_variable",
        )

    def function_error(self, tok: Token, *, soft: bool = False) -> SpecError:
        opener = self.peek()
        depth, k = 0, self.i + 1
        while k < len(self.toks) - 1:
            v = self.toks[k]
            depth += (v.value == "(") - (v.value == ")") if v.kind == "op" else 0
            if depth == 0:
                break
            k += 1
        inner = self.text[opener.end : self.toks[k].pos].strip() if depth == 0 else "..."
        after = self.toks[k + 1 : k + 3] if depth == 0 else []
        fn = tok.value.lower()
        op = after[0].value if len(after) == 2 and after[0].value in CMP_OPS else None
        bound = after[1].num if op and after[1].kind == "num" else None
        parts = [p.strip() for p in inner.split(",")]
        if fn in ("norm", "hypot"):
            inner = " + ".join(f"{p}^2" for p in parts) if len(parts) > 1 else f"({inner})^2"
        if fn in ("sqrt", "norm", "hypot") and bound is not None and op is not None:
            example = f"write {inner} {op} {num_text(bound * bound)}"
        elif fn in ("abs", "fabs") and bound is not None and op in ("<=", "<"):
            example = f"write {num_text(-bound)} {op} {inner} {op} {num_text(bound)}"
        elif fn in ("abs", "fabs") and bound is not None and op in (">=", ">"):
            example = (
                f"write ({inner} {op} {num_text(bound)}) | ({inner} {_flip(op)} {num_text(-bound)})"
            )
        elif fn in ("max", "min") and bound is not None and op is not None:
            join = " & " if (fn == "max") == (op in ("<=", "<")) else " | "
            example = "write " + join.join(f"{p} {op} {num_text(bound)}" for p in parts)
        elif fn in ("max", "min"):
            example = "write one comparison per argument, joined by & or |"
        else:
            example = (
                "rewrite it as a comparison of polynomials (+ - * / ^), e.g. "
                "vx^2 + vy^2 <= 1 instead of sqrt(vx^2 + vy^2) <= 1"
            )
        return self.error(
            f"functions such as {tok.value}(...) are not supported",
            tok,
            expected="a polynomial in the state variables (+ - * / ^ and numbers)",
            fix=f"use the polynomial form: {example}",
            code="function",
            soft=soft,
        )


def _flip(op: str) -> str:
    return {">=": "<=", ">": "<", "<=": ">=", "<": ">"}[op]


def _flip_any(op: str) -> str:
    return "==" if op == "==" else _flip(op)
