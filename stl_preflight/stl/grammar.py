"""The formula half of the spec grammar, and name resolution.

Precedence from tightest to loosest (hand-written recursive descent)::

    formula    := iff
    iff        := implies (("<->" | "xor") iff)?   # right-assoc, loosest
    implies    := or ("->" implies)?               # right-assoc
    or         := and ("|" and)*                   # one n-ary Or per chain
    and        := until ("&" until)*               # one n-ary And per chain
    until      := unary (("U" | "R" | "W" | "S") interval? until)?   # right-assoc; S: since
    unary      := ("!" | "X" | ("G" | "F" | "O" | "H") interval?) unary | primary
    primary    := ("(" formula ")" | comparison | name | "true" | "false"
                | "U" interval? "(" formula "," formula ")") ("==" ("true" | "false"))?
    interval   := "_"? ( "[" bound sep bound ("]" | ")") | "(" bound sep bound ("]" | ")")
                | "{" bound sep bound "}" )         # "(": open start (steps only)
    bound      := constant unit? | "inf" | "infty" | "infinite" | "∞"

The comparison and arithmetic rules are in :mod:`stl_preflight.stl.arith`; the
user-facing description is in :mod:`stl_preflight.stl.parser`.

One module past 500 lines on purpose: ``FormulaParser`` is one recursive-descent parser,
a method per rule above, and ``Names`` is mutually recursive with it (an entry of
``atomic_predicates`` is parsed by a ``FormulaParser`` that resolves names through the same
``Names``); split over files, the precedence chain and its error messages would be read in
pieces. The expression rules are already apart (:mod:`.arith`).
"""

from __future__ import annotations

import difflib
from collections.abc import Mapping, Sequence

from stl_preflight.config import InputLimits
from stl_preflight.errors import SpecBudgetError, SpecError, excerpt
from stl_preflight.stl import sugar
from stl_preflight.stl.arith import ARITH_OPS, CMP_OPS, ExprParser, Soft
from stl_preflight.stl.ast import (
    Always,
    And,
    BinOp,
    BoolConst,
    Eventually,
    Expr,
    Formula,
    Historically,
    Interval,
    LooseTemporal,
    Neg,
    Not,
    Num,
    Once,
    Or,
    Ref,
    Since,
    Until,
    Var,
    is_temporal_free,
    linear_form,
)
from stl_preflight.stl.budget import too_deep
from stl_preflight.stl.clock import UNITS, Clock
from stl_preflight.stl.lexer import FOREIGN_OPERATORS, FUNCTIONS, Token, is_multiword_name
from stl_preflight.stl.printer import num_text

_INFINITY = frozenset({"inf", "infinity", "infty", "infinite", "oo"})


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
        clock: Clock | None = None,
    ) -> None:
        self.texts = dict(predicates)
        self.regions = dict(regions or {})
        self.state_vars = tuple(state_vars)
        self.limits = limits if limits is not None else InputLimits()
        self.clock = clock if clock is not None else Clock()
        #: the defined names with spaces or hyphens, which the lexer reads as one name
        self.multiword = tuple(n for n in [*self.texts, *self.regions] if is_multiword_name(n))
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

    def guess(self, name: str) -> str | None:
        """The defined name (or state variable) ``name`` is most likely a slip for."""
        names = self.known()
        short = [n for n in [*names, *self.state_vars] if len(n) <= 100]
        close = difflib.get_close_matches(name, short, n=1, cutoff=0.6) if len(name) <= 100 else []
        lower = [n for n in names if n.lower() == name.lower()]
        best = lower or close
        return best[0] if best else None

    def unknown_fix(self, name: str) -> str:
        names = self.known()
        parts = []
        if name in FOREIGN_OPERATORS and name not in names:
            parts.append(FOREIGN_OPERATORS[name])
        best = self.guess(name)
        guess = f"did you mean {excerpt(best)}? " if best else ""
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
        self._defined_past_letters()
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
                edits=exc.edits,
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
        if self.at("<->", "xor"):
            at = self._loose_here()
            op = self.take()
            pos = self.tok.pos
            with self.level(op):
                right = self.iff()
            self._note_loose(at, op, pos, right)
            return sugar.iff(left, right) if op.value == "<->" else sugar.xor(left, right)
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
            return sugar.implies(left, right)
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
        if self.at("U", "R", "W") or self.past_op("S"):
            at = self._loose_here()
            op = self.take()
            interval = self.interval()
            pos = self.tok.pos
            with self.level(op):
                right = self.until()
            self._note_loose(at, op, pos, right)
            if op.value == "R":
                return sugar.release(interval, left, right)
            if op.value == "W":
                return sugar.weak_until(interval, left, right)
            if op.value == "S":
                return Since(interval, left, right)
            return Until(interval, left, right)
        return left

    # ---- past-time operators (issue 12, past-time part)
    def past_op(self, *values: str) -> bool:
        """At a past-time operator (``O``, ``H``, ``S``; see :meth:`_defined_past_letters`)."""
        return self.at(*values)

    def _defined_past_letters(self) -> None:
        """A past-time letter that the spec or the map defines (``H``: home) stays a name.

        Run once on the token list: ``O``/``H``/``S`` (and ``once``, ...) written where an
        ``atomic_predicates`` entry or a region of that exact spelling exists become name
        tokens, so every rule (names, comparisons) sees the definition.
        """
        names = self.names
        for k, tok in enumerate(self.toks):
            if tok.kind == "op" and tok.value in ("O", "H", "S"):
                text = self.text[tok.pos : tok.end]
                if text in names.texts or text in names.regions:
                    self.toks[k] = Token("name", text, tok.pos, tok.end)

    def past_unary(self) -> Formula:
        """``O[a,b] φ`` / ``H[a,b] φ``: the prefix forms, parsed like ``F`` / ``G``."""
        tok = self.take()
        interval = self.interval()
        paren, body_pos = self.at("("), self.tok.pos
        with self.level(tok):
            body = self.operand(tok)
        if not paren:  # binds like G/F: lint's temporal-precedence sees a bare body too
            self._loose_end = (self.i, tok.pos, body_pos, str(tok.value))
        return Once(interval, body) if tok.value == "O" else Historically(interval, body)

    # ---- end past-time operators

    def unary(self) -> Formula:
        tok = self.tok
        if self.at("!"):
            self.take()
            with self.level(tok):
                return Not(self.unary())
        if self.at("X"):
            self.take()
            step = self.names.clock.step()
            if step is None:
                raise self.error(
                    f"{self.describe(tok)} (next) is one time step, and the mission's time "
                    "step is not known here",
                    tok,
                    expected="F[d,d] with d the time step in seconds",
                    fix="write F[d,d] with d the mission's time_step_s in seconds, or count "
                    'steps ("time_unit": "step")',
                    code="bad_interval",
                )
            with self.level(tok):
                body = self.operand(tok)
            return sugar.next_step(body, step)
        if self.at("G", "F"):
            self.take()
            interval = self.interval()
            paren, body_pos = self.at("("), self.tok.pos
            with self.level(tok):
                body = self.operand(tok)
            if not paren:
                self._loose_end = (self.i, tok.pos, body_pos, str(tok.value))
            return Always(interval, body) if tok.value == "G" else Eventually(interval, body)
        if self.past_op("O", "H"):
            return self.past_unary()
        if self.past_op("S"):  # S where a formula starts: the prefix form S[a,b](l, r)
            raise self.error(
                "S (since) is written between its two sides",
                tok,
                expected="left S[a,b] right",
                fix="write the since infix: a S[0,5] b (a has held ever since b)",
            )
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
        if self.at("R", "W"):
            raise self.error(
                f"{self.describe(tok)} is a binary operator: it needs a formula on each side",
                tok,
                expected=f"left {tok.value}[a,b] right",
                fix=f"write a {tok.value}[0,5] b",
            )
        return self.truth(self.primary())

    def truth(self, f: Formula) -> Formula:
        """``f == true`` is ``f``; ``f == false`` (and ``f != true``) is ``!f``."""
        if (
            self.at("==", "!=")
            and self.peek().kind == "op"
            and self.peek().value in ("true", "false")
        ):
            negate = (self.take().value == "!=") != (self.take().value == "false")
            return Not(f) if negate else f
        return f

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
        if tok.kind in ("num", "var") or self.at("-", "+", "|"):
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
        if name.lower() in FOREIGN_OPERATORS and name not in names.texts:
            raise self.error(
                f"{excerpt(name)} is an operator of other STL tools that this STL does not have",
                tok,
                expected="& | ! -> <-> G F U X R W with intervals",
                fix=FOREIGN_OPERATORS[name.lower()],
                code="unsupported_operator",
            )
        phrase = self.phrase_at(tok)
        if phrase is not None:
            raise self.error(
                f"unknown name {excerpt(phrase)} (a name with spaces)",
                tok,
                expected="a predicate name, a region name, or a comparison such as x >= 1",
                fix=f"define {excerpt(phrase)} in atomic_predicates (a name may contain spaces "
                f"and hyphens when it is defined there), or write it as one word: "
                f"{_one_word(phrase)}",
                code="unknown_name",
            )
        fix, guess = names.unknown_fix(name), names.guess(name)
        raise self.error(
            f"unknown name {excerpt(name)}",
            tok,
            expected="a predicate name, a region name, or a comparison such as x >= 1",
            fix=fix,
            code="unknown_name",
            edits=((tok.pos, tok.end, guess),) if guess else (),
        )

    def phrase_at(self, tok: Token) -> str | None:
        """The words from ``tok`` on, joined by spaces or hyphens only (``gray pointed-roof
        building``), if there are two or more of them: a name with spaces, undefined."""
        k, end = self.i, tok.end
        while True:
            nxt = self.toks[k + 1]
            gap = self.text[end : nxt.pos]
            if nxt.kind == "name" and gap.strip() in ("", "-") and gap:
                k, end = k + 1, nxt.end
            elif nxt.kind == "op" and nxt.value == "-" and self.toks[k + 2].kind == "name":
                after = self.toks[k + 2]
                if self.text[end : nxt.pos] == "" and self.text[nxt.end : after.pos] == "":
                    k, end = k + 2, after.end
                else:
                    break
            else:
                break
        return self.text[tok.pos : end] if k > self.i else None

    def not_a_number(self, tok: Token) -> None:
        """A formula name used in arithmetic or compared (``o1 >= 3``) is an error."""
        nxt = self.peek()
        if (
            nxt.kind == "op"
            and nxt.value in ("==", "!=")
            and self.peek(2).value in ("true", "false")
        ):
            return  # o1 == true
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
        under = self.tok.kind == "name" and self.tok.value == "_"
        if under:
            self.take()
        brace = self.take() if self.at("{") else None
        if self.at("["):
            opener = self.take()
            lo, hi, hi_open = self.bounds(opener, ("]", ")"))
            if brace is not None:
                self.expect_close("}", brace)
        elif brace is not None:
            lo, hi, hi_open = self.bounds(brace, ("}",))
        elif under and self.at("("):  # S-TaLiRo's open start: <>_(a,b]
            opener = self.take()
            lo, hi, hi_open = self.bounds(opener, ("]", ")"), lo_open=True)
        else:
            if self.at("(") and self.peek().kind == "num" and self.peek(2).value in (",", ":"):
                close = self._closing(self.i)
                raise self.error(
                    "an interval is written with square brackets",
                    self.tok,
                    expected="[a,b] or [a,b)",
                    fix="write the interval as [a,b], e.g. G[0,10] !o1 (or _(a,b) for an "
                    "interval open at both ends)",
                    code="bad_interval",
                    edits=((self.tok.pos, self.tok.end, "["), (close.pos, close.end, "]"))
                    if close is not None
                    else (),
                )
            return Interval(0.0, None)
        return Interval(lo, hi, hi_open=hi_open)

    def _closing(self, k: int) -> Token | None:
        """The ``)`` that closes the ``(`` at token ``k``, or None."""
        depth = 0
        for tok in self.toks[k:]:
            if tok.kind == "op" and tok.value == "(":
                depth += 1
            elif tok.kind == "op" and tok.value == ")":
                depth -= 1
                if depth == 0:
                    return tok
        return None

    def bounds(
        self, opener: Token, closers: tuple[str, ...], *, lo_open: bool = False
    ) -> tuple[float, float | None, bool]:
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
        if lo_open:
            lo = self.open_start(lo, lo_tok)
        if hi is not None and hi < lo:
            raise self.error(
                f"interval [{num_text(lo)},{num_text(hi)}] ends before it starts",
                lo_tok,
                expected="an interval [a,b] with a <= b",
                fix=f"write [{num_text(hi)},{num_text(lo)}] (start first)",
                code="bad_interval",
            )
        return lo, hi, hi_open and hi is not None

    def open_start(self, lo: float, tok: Token) -> float:
        """The first step after ``lo`` (an open start ``(lo, ...``), in steps only."""
        step = self.names.clock.step()
        if self.names.clock.time_unit != "step" or step is None or not float(lo).is_integer():
            raise self.error(
                "an interval open at its start is only supported in whole time steps",
                tok,
                expected="[a,b] or [a,b)",
                fix=f"write the closed start [{num_text(lo)},...] (it adds the one instant "
                f"{num_text(lo)})",
                code="bad_interval",
            )
        return lo + step

    def bound(self, *, allow_inf: bool) -> float | None:
        tok = self.tok
        sign = 1.0
        if self.at("-", "+") and self.peek().kind == "name":
            sign = -1.0 if tok.value == "-" else 1.0
            self.take()
        num_tok = self.tok
        if num_tok.kind == "name" and num_tok.value.lower() in _INFINITY:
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
        value = sign * self.constant(num_tok)
        if self.tok.kind == "name" and self.tok.value in UNITS:
            value = self.with_unit(value, self.take())
        elif value != 0 and self.names.clock.inferred:
            raise self.error(
                "some interval bounds of this formula have a unit (such as s) and this one "
                "has none",
                num_tok,
                expected="a unit on every bound, or none",
                fix=f"write the unit on this bound too ({num_text(value)} s), or drop all the "
                'units and set "time_unit"',
                code="bad_interval",
                edits=((self.toks[self.i - 1].end, self.toks[self.i - 1].end, " s"),),
            )
        if value < 0:
            raise self.error(
                f"interval bound {num_text(value)} is negative: time starts at 0",
                tok,
                expected="a number >= 0",
                fix="intervals are measured from now: use bounds >= 0, e.g. [0,10]",
                code="bad_interval",
            )
        return value

    def constant(self, tok: Token) -> float:
        """A bound: a number, or an expression of numbers and numeric ``atomic_predicates``
        entries (Breach's ``[0, t_end - tau]`` with ``"t_end": "40"``)."""
        if tok.kind == "num" and not (self.peek().kind == "op" and self.peek().value in ARITH_OPS):
            self.take()
            return tok.num
        start = self.i
        try:
            e = self.expr()
        except Soft:
            e = None
        form = linear_form(e) if e is not None else None
        if form is None or form[0]:
            self.i = start
            raise self.error(
                f"expected a number in the interval, found {self.describe(tok)}",
                tok,
                expected="a number (or inf for the end of the mission), or a name defined as one",
                fix="write the interval as [a,b] with numbers in the spec's time_unit, e.g. "
                '[0,10]; a name in a bound must be an atomic_predicates number ("t1": "5")',
                code="bad_interval",
            )
        return form[1]

    def with_unit(self, value: float, unit: Token) -> float:
        converted = self.names.clock.convert(value, unit.value)
        if isinstance(converted, str):
            raise self.error(
                converted,
                unit,
                expected="bounds in the spec's time_unit",
                fix='set "time_unit": "s" and write seconds, or give the bound in whole time '
                "steps of the mission",
                code="bad_interval",
            )
        return converted


def _one_word(phrase: str) -> str:
    return "_".join(w for w in phrase.replace("-", " ").split())
