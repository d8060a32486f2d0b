"""Tokens of the spec language, and the spellings LLMs use for state variables.

The lexer turns a formula text into a list of :class:`Token` with normalised values, so
the parser sees one spelling per operator:

====================  ==========================================================
token value           spellings accepted
====================  ==========================================================
``&``                 ``&``  ``&&``  ``∧``  ``/\\``  ``and``  ``\\land``  ``\\wedge``
``|``                 ``|``  ``||``  ``∨``  ``\\/``  ``or``  ``\\lor``  ``\\vee``
``!``                 ``!``  ``~``  ``¬``  ``not``  ``\\neg``  ``\\lnot``
``->``                ``->``  ``=>``  ``→``  ``⇒``  ``implies``  ``\\implies``  ``\\to``
``<->``               ``<->``  ``<=>``  ``↔``  ``⇔``  ``iff``  ``\\iff``
``G`` / ``F`` / ``U``  ``G`` ``always`` ``globally`` ``□`` ``◻`` ``\\Box`` ``\\square``;
                      ``F`` ``eventually`` ``finally`` ``◇`` ``◊`` ``\\Diamond``;
                      ``U`` ``until`` ``\\mathcal{U}`` (words in any case; ``G_`` too)
``true`` / ``false``  ``true`` ``True`` ``⊤`` ``\\top`` / ``false`` ``⊥`` ``\\bot``
``<= < >= > ==``      ``≤`` ``=<`` ``\\le(q)``, ``≥`` ``\\ge(q)``, ``=`` ``==``
``!=``                ``!=`` ``≠`` ``<>`` (the parser rejects it with a fix)
``^``                 ``^`` ``**`` (and ``²`` ``³`` become ``^ 2`` / ``^ 3``)
``*`` ``-``           ``*`` ``×`` ``·``; ``-`` ``−``
``in``                ``in`` ``∈`` (ranges: ``x in [1, 4]``)
====================  ==========================================================

Derivatives are recognised here because they contain ``/`` and parentheses:
``dx/dt``, ``d(x)/dt`` and ``\\dot{x}`` become a ``var`` token ``vx``. The other
variable spellings (``x_dot``, ``xdot``, ``ẋ``, ``x'``, ``v_x``, ``vel_x``, ``px``,
``pos_x``) are plain names that :func:`canonical_var` maps, and the parser applies that
map only to names that are not defined predicates or regions.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Literal

from stl_preflight.errors import SpecError

TokenKind = Literal["num", "name", "var", "op", "end"]


@dataclass(frozen=True)
class Token:
    """One token: ``kind``, normalised ``value``, character span ``[pos, end)``."""

    kind: TokenKind
    value: str
    pos: int
    end: int
    num: float = 0.0


#: words that are operators (compared case-insensitively), and what they mean
KEYWORDS: dict[str, str] = {
    "and": "&",
    "or": "|",
    "not": "!",
    "implies": "->",
    "iff": "<->",
    "always": "G",
    "globally": "G",
    "eventually": "F",
    "finally": "F",
    "until": "U",
    "true": "true",
    "false": "false",
}
#: single capital letters that are temporal operators (case-sensitive)
TEMPORAL_LETTERS = {"G": "G", "F": "F", "U": "U"}

_LATEX = {
    "land": "&",
    "wedge": "&",
    "lor": "|",
    "vee": "|",
    "neg": "!",
    "lnot": "!",
    "implies": "->",
    "rightarrow": "->",
    "to": "->",
    "iff": "<->",
    "leftrightarrow": "<->",
    "le": "<=",
    "leq": "<=",
    "ge": ">=",
    "geq": ">=",
    "neq": "!=",
    "ne": "!=",
    "box": "G",
    "square": "G",
    "diamond": "F",
    "lozenge": "F",
    "top": "true",
    "bot": "false",
    "infty": "inf",
    "cdot": "*",
    "times": "*",
}

# longest first
_SYMBOLS: tuple[tuple[str, str], ...] = (
    ("<->", "<->"),
    ("<=>", "<->"),
    ("&&", "&"),
    ("||", "|"),
    ("/\\", "&"),
    ("\\/", "|"),
    ("->", "->"),
    ("=>", "->"),
    ("<=", "<="),
    ("=<", "<="),
    (">=", ">="),
    ("==", "=="),
    ("!=", "!="),
    ("<>", "!="),
    ("**", "^"),
    ("&", "&"),
    ("|", "|"),
    ("!", "!"),
    ("~", "!"),
    ("<", "<"),
    (">", ">"),
    ("=", "=="),
    ("+", "+"),
    ("-", "-"),
    ("*", "*"),
    ("/", "/"),
    ("^", "^"),
    ("(", "("),
    (")", ")"),
    ("[", "["),
    ("]", "]"),
    ("{", "{"),
    ("}", "}"),
    (",", ","),
    (":", ":"),
    (";", ";"),
    ("∧", "&"),
    ("∨", "|"),
    ("¬", "!"),
    ("→", "->"),
    ("⇒", "->"),
    ("⟹", "->"),
    ("↔", "<->"),
    ("⇔", "<->"),
    ("⟺", "<->"),
    ("≤", "<="),
    ("⩽", "<="),
    ("≥", ">="),
    ("⩾", ">="),
    ("≠", "!="),
    ("−", "-"),
    ("×", "*"),
    ("·", "*"),
    ("⋅", "*"),
    ("□", "G"),
    ("◻", "G"),
    ("☐", "G"),
    ("◇", "F"),
    ("◊", "F"),
    ("♢", "F"),
    ("⋄", "F"),
    ("∈", "in"),
    ("⊤", "true"),
    ("⊥", "false"),
)

_LETTER = "A-Za-z\u00c0-\u024f\u0370-\u03ff\u1e00-\u1eff"
_NAME = re.compile(rf"[{_LETTER}_][{_LETTER}0-9_]*\u0307?'?")
_NUMBER = re.compile(r"(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
_DERIV = re.compile(
    r"d\s*\(\s*([xyz])\s*\)\s*/\s*d\s*t(?![\w])"  # d(x)/dt
    r"|d([xyz])\s*/\s*d\s*t(?![\w])"  # dx/dt
    r"|\\dot\s*\{\s*([xyz])\s*\}"  # \dot{x}
    r"|\\dot\s+([xyz])(?![\w])"  # \dot x
)
_LATEX_CMD = re.compile(r"\\([A-Za-z]+)")
_LATEX_LETTER = re.compile(r"\\(?:mathcal|mathbf|mathrm|mathit|text)\s*\{\s*([GFU])\s*\}")
_SPACE = re.compile(r"\s+")
_SUPERSCRIPT = {"²": "2", "³": "3"}

#: names that are spelled like functions; the parser rejects calls to them with a fix
FUNCTIONS = frozenset(
    {"sqrt", "abs", "norm", "min", "max", "exp", "log", "ln", "sin", "cos", "tan", "pow"}
    | {"hypot", "dist", "distance", "fabs", "square", "clip"}
)


def tokenize(text: str, *, where: str = "stl_formula") -> list[Token]:
    """Split ``text`` into tokens (the last one has kind ``end``).

    Raises :class:`SpecError` (``code="syntax"``) at the first character that starts no
    token, naming it.
    """
    out: list[Token] = []
    i, n = 0, len(text)
    while i < n:
        ch = text[i]
        m = _SPACE.match(text, i)
        if m:
            i = m.end()
            continue
        m = _DERIV.match(text, i)
        if m:
            axis = next(g for g in m.groups() if g)
            out.append(Token("var", "v" + axis, i, m.end()))
            i = m.end()
            continue
        m = _NUMBER.match(text, i)
        if m:
            if not math.isfinite(float(m.group())):
                raise SpecError(
                    f"the number {m.group()} is too large",
                    source=text,
                    position=i,
                    where=where,
                    expected="a finite number",
                    fix="use a number of sensible size (metres, steps, seconds)",
                    code="syntax",
                )
            out.append(Token("num", m.group(), i, m.end(), float(m.group())))
            i = m.end()
            continue
        m = _NAME.match(text, i)
        if m:
            out.append(_word(m.group(), i, m.end()))
            i = m.end()
            continue
        if ch in _SUPERSCRIPT:
            out.append(Token("op", "^", i, i + 1))
            out.append(Token("num", _SUPERSCRIPT[ch], i, i + 1, float(_SUPERSCRIPT[ch])))
            i += 1
            continue
        if ch == "∞":
            out.append(Token("name", "inf", i, i + 1))
            i += 1
            continue
        m = _LATEX_LETTER.match(text, i)
        if m:
            out.append(Token("op", m.group(1), i, m.end()))
            i = m.end()
            continue
        if ch == "\\" and not text.startswith("\\/", i):
            m = _LATEX_CMD.match(text, i)
            meaning = _LATEX.get(m.group(1).lower()) if m else None
            if m is None or meaning is None:
                raise SpecError(
                    f"unknown command {text[i : m.end()] if m else chr(92)!r}",
                    source=text,
                    position=i,
                    where=where,
                    expected="an operator such as &, |, !, G[a,b], F[a,b], U[a,b]",
                    fix="write plain operators: & | ! -> G F U <= >=",
                    code="syntax",
                )
            kind: TokenKind = "name" if meaning == "inf" else "op"
            out.append(Token(kind, meaning, i, m.end()))
            i = m.end()
            continue
        for symbol, value in _SYMBOLS:
            if text.startswith(symbol, i):
                out.append(Token("op", value, i, i + len(symbol)))
                i += len(symbol)
                break
        else:
            raise SpecError(
                f"unexpected character {ch!r}",
                source=text,
                position=i,
                where=where,
                expected="a name, a number, a comparison or an operator",
                fix=_char_fix(ch),
                code="syntax",
            )
    out.append(Token("end", "", n, n))
    return out


def _word(word: str, pos: int, end: int) -> Token:
    """A name token, or an operator token for keywords (``G``, ``always``, ``G_``, ...)."""
    stem = word[:-1] if word.endswith("_") and len(word) > 1 else word
    if stem in TEMPORAL_LETTERS:
        return Token("op", TEMPORAL_LETTERS[stem], pos, end)
    meaning = KEYWORDS.get(stem.lower())
    if meaning is not None and (stem == word or meaning in ("G", "F", "U")):
        return Token("op", meaning, pos, end)
    return Token("name", word, pos, end)


def _char_fix(ch: str) -> str:
    if ch in "\"'`":
        return "remove the quotes: names are written bare, e.g. G[0,10] !o1"
    if ch == "#":
        return "remove the comment; the formula is one expression"
    return f"remove {ch!r} or replace it with an operator (& | ! -> G F U)"


def is_keyword(name: str) -> bool:
    """True if ``name`` would be read as an operator rather than as a name."""
    return _word(name, 0, len(name)).kind == "op"


def is_name(text: str) -> bool:
    """True if ``text`` is one well-formed name (a valid predicate key)."""
    m = _NAME.fullmatch(text)
    return m is not None and not is_keyword(text)


_VELOCITY = re.compile(
    r"(?:v_?|vel_?|velocity_?)([xyz])|([xyz])(?:_?dot|\u0307|'|_vel|_velocity|vel)", re.I
)
_POSITION = re.compile(r"(?:p_?|pos_?|position_?)([xyz])|([xyz])_?pos(?:ition)?", re.I)
_DOTTED = {"ẋ": "x", "ẏ": "y", "ż": "z"}


def canonical_var(name: str) -> str | None:
    """The state variable an alias spelling means, or None.

    ``x_dot``, ``xdot``, ``ẋ``, ``x'``, ``v_x``, ``vel_x``, ``Vx`` → ``vx``;
    ``px``, ``pos_x``, ``x_pos`` → ``x``. Case-insensitive.
    """
    if name in _DOTTED:
        return "v" + _DOTTED[name]
    m = _VELOCITY.fullmatch(name)
    if m:
        return "v" + (m.group(1) or m.group(2)).lower()
    m = _POSITION.fullmatch(name)
    if m:
        return (m.group(1) or m.group(2)).lower()
    return None
