"""Tokens of the spec language, and the spellings LLMs use for state variables.

The lexer turns a formula text into a list of :class:`Token` with normalised values, so
the parser sees one spelling per operator:

====================  ==========================================================
token value           spellings accepted
====================  ==========================================================
``&``                 ``&``  ``&&``  ``∧``  ``/\\``  ``and``  ``\\land``  ``\\wedge``
``|``                 ``|``  ``||``  ``∨``  ``\\/``  ``or``  ``\\lor``  ``\\vee``
``!``                 ``!``  ``~``  ``¬``  ``not``  ``negation``  ``\\neg``  ``\\lnot``
``->``                ``->``  ``=>``  ``==>``  ``→``  ``⇒``  ``implies``  ``imply``  ``\\implies``
``<->``               ``<->``  ``<=>``  ``<==>``  ``↔``  ``⇔``  ``iff``  ``equal``  ``\\iff``
``xor``               ``xor``  ``⊕``
``G`` / ``F`` / ``U``  ``G`` ``always`` ``globally`` ``alw`` ``[]`` ``□`` ``◻`` ``\\Box``;
                      ``F`` ``eventually`` ``finally`` ``ev`` ``<>`` ``◇`` ``◊`` ``\\Diamond``;
                      ``U`` ``until`` ``\\mathcal{U}`` (words in any case; ``G_``, ``alw_`` too)
``X`` / ``R`` / ``W``  ``X`` ``next`` ``◯``; ``R`` ``release``; ``W`` ``unless`` (weak until)
``true`` / ``false``  ``true`` ``True`` ``⊤`` ``\\top`` / ``false`` ``⊥`` ``\\bot``
``<= < >= > ==``      ``≤`` ``=<`` ``\\le(q)``, ``≥`` ``\\ge(q)``, ``=`` ``==``
``!=``                ``!=`` ``!==`` ``≠``, and ``<>`` between two expressions (the parser
                      rejects it with a fix); ``<>`` where a formula starts is eventually
``^``                 ``^`` ``**`` (and ``²`` ``³`` become ``^ 2`` / ``^ 3``)
``*`` ``-``           ``*`` ``×`` ``·``; ``-`` ``−``
``in``                ``in`` ``∈`` (ranges: ``x in [1, 4]``)
====================  ==========================================================

Signal notations of other tools are names here: ``x[t]`` and ``x(t)`` are the name ``x``;
``signal(i)`` / ``output(i)`` (FalCAuN) is a ``var`` token ``#i``, the i-th state variable.
A name may contain spaces or hyphens (``white gazebo``, ``flat-roofed building``) when the
spec defines it (``multiword``), and any name may be quoted (``"white gazebo"``). A ``.``
or ``;`` that ends the text, and the two characters ``\\n`` / ``\\t`` that an escaped
JSON string leaves behind, are white space.

Derivatives are recognised here because they contain ``/`` and parentheses:
``dx/dt``, ``d(x)/dt`` and ``\\dot{x}`` become a ``var`` token ``vx``. The other
variable spellings (``x_dot``, ``xdot``, ``ẋ``, ``x'``, ``v_x``, ``vel_x``, ``px``,
``pos_x``) are plain names that :func:`canonical_var` maps, and the parser applies that
map only to names that are not defined predicates or regions.
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Sequence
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
    "negation": "!",
    "implies": "->",
    "imply": "->",
    "iff": "<->",
    "equal": "<->",
    "xor": "xor",
    "always": "G",
    "globally": "G",
    "alw": "G",
    "eventually": "F",
    "finally": "F",
    "ev": "F",
    "until": "U",
    "next": "X",
    "release": "R",
    "unless": "W",
    "true": "true",
    "false": "false",
}
#: single capital letters that are temporal operators (case-sensitive)
TEMPORAL_LETTERS = {"G": "G", "F": "F", "U": "U", "X": "X", "R": "R", "W": "W"}

# ---- past-time operators (issue 12, past-time part) -------------------------------
#: ``O``/``once``, ``H``/``historically``, ``S``/``since`` (words in any case, ``O_``
#: too). A single letter that the spec or the map defines as a name stays that name
#: (the grammar checks, see ``FormulaParser.past_op``).
PAST_KEYWORDS = {"once": "O", "historically": "H", "since": "S"}
PAST_LETTERS = {"O": "O", "H": "H", "S": "S"}
KEYWORDS.update(PAST_KEYWORDS)
TEMPORAL_LETTERS.update(PAST_LETTERS)
# ---- end past-time operators ---------------------------------------------------------

#: operators that take an interval (``alw_[0,5]``: the ``_`` may be glued to the word)
TEMPORAL = frozenset(TEMPORAL_LETTERS)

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
    ("<==>", "<->"),
    ("==>", "->"),
    ("!==", "!="),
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
    ("⊕", "xor"),
    ("◯", "X"),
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
_BOX = re.compile(r"\[\s*\]")
_SIGNAL_AT_T = re.compile(r"\s*(?:\[\s*t\s*\]|\(\s*t\s*\))")
_SIGNAL_INDEX = re.compile(r"(?:signal|output)\s*\(\s*(\d+)\s*\)")
_SEP_WORD = re.compile(rf"[ -]+[{_LETTER}0-9_]+")
_QUOTED = re.compile(r"\"([^\"\n]+)\"|'([^'\n]+)'")
#: tokens after which ``<>`` compares (``x <> 3``); anywhere else it is eventually
_OPERANDS = ("num", "name", "var")
_SUPERSCRIPT = {"²": "2", "³": "3"}

#: operator words of other STL/LTL tools that ours cannot say, and what to write instead
FOREIGN_OPERATORS: dict[str, str] = {
    "rise": "rise(p) (p becomes true) is an edge operator, not in this STL; for 'p becomes "
    "true one step from now' write !p & X p",
    "fall": "fall(p) (p becomes false) is an edge operator, not in this STL; for 'p becomes "
    "false one step from now' write p & X !p",
    "prev": "prev (the previous step) is a past-time operator, not in this STL; state the "
    "requirement forwards from time 0 (X p is p one step later)",
    "s_prev": "s_prev is a past-time operator, not in this STL; X p is p one step later",
    "s_next": "s_next (the next sample in dense time) is not in this STL; X p is p one "
    "time step later",
}
#: names that are spelled like functions; the parser rejects calls to them with a fix
FUNCTIONS = frozenset(
    {"sqrt", "abs", "norm", "min", "max", "exp", "log", "ln", "sin", "cos", "tan", "pow"}
    | {"hypot", "dist", "distance", "fabs", "square", "clip"}
)


def tokenize(
    text: str, *, where: str = "stl_formula", multiword: Sequence[str] = ()
) -> list[Token]:
    """Split ``text`` into tokens (the last one has kind ``end``).

    ``multiword``: the defined names that contain spaces or hyphens; each is one name token
    where it stands as a whole word (the longest one wins). Raises :class:`SpecError`
    (``code="syntax"``) at the first character that starts no token, naming it.
    """
    out: list[Token] = []
    i, n = 0, len(text)
    phrases = _by_first_word(tuple(multiword))
    while i < n:
        ch = text[i]
        m = _SPACE.match(text, i)
        if m:
            i = m.end()
            continue
        if ch == "\\" and text[i + 1 : i + 2] in ("n", "t") and _escaped_space(text, i):
            i += 2
            continue
        if ch in ".;" and not text[i + 1 :].strip():
            break  # a full stop (or rtamt's ';') after the formula
        phrase = _phrase(text, i, phrases)
        if phrase:
            out.append(Token("name", phrase, i, i + len(phrase)))
            i += len(phrase)
            continue
        m = _QUOTED.match(text, i)
        if m:
            out.append(Token("name", (m.group(1) or m.group(2)).strip(), i, m.end()))
            i = m.end()
            continue
        m = _SIGNAL_INDEX.match(text, i)
        if m and (i == 0 or not _is_word_char(text[i - 1])):
            out.append(Token("var", "#" + m.group(1), i, m.end()))
            i = m.end()
            continue
        if text.startswith("<>", i) and not (
            out and (out[-1].kind in _OPERANDS or out[-1].value == ")")
        ):
            out.append(Token("op", "F", i, i + 2))
            i += 2
            continue
        m = _BOX.match(text, i)
        if m:
            out.append(Token("op", "G", i, m.end()))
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
            tok = _word(m.group(), i, m.end())
            at_t = _SIGNAL_AT_T.match(text, m.end()) if tok.kind == "name" else None
            if at_t:  # Breach's x[t], and x(t)
                tok = Token("name", tok.value, i, at_t.end())
            out.append(tok)
            i = tok.end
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
    """A name token, or an operator token for keywords (``G``, ``always``, ``alw_``, ...)."""
    stem = word[:-1] if word.endswith("_") and len(word) > 1 else word
    if stem in TEMPORAL_LETTERS:
        return Token("op", TEMPORAL_LETTERS[stem], pos, end)
    meaning = KEYWORDS.get(stem.lower())
    if meaning is not None and (stem == word or meaning in TEMPORAL):
        return Token("op", meaning, pos, end)
    return Token("name", word, pos, end)


def _escaped_space(text: str, i: int) -> bool:
    """``\\n`` / ``\\t`` at ``i`` is a line break or tab left by JSON escaping, not a LaTeX
    command such as ``\\neg`` or ``\\to``."""
    m = _LATEX_CMD.match(text, i)
    return m is None or m.group(1).lower() not in _LATEX


def _is_word_char(ch: str) -> bool:
    return ch.isalnum() or ch == "_"


@functools.lru_cache(maxsize=16)
def _by_first_word(phrases: tuple[str, ...]) -> tuple[frozenset[str], int]:
    """``phrases`` as a set, and the most words one has: the lexer looks up the few word
    runs that start where it is (linear in the text, however many names there are)."""
    most = max((len(_SEP_WORD.findall(p)) + 1 for p in phrases), default=0)
    return frozenset(phrases), most


def _phrase(text: str, i: int, phrases: tuple[frozenset[str], int]) -> str | None:
    """The longest defined phrase that stands at ``i`` as whole words, or None."""
    known, most = phrases
    if not known or (i > 0 and _is_word_char(text[i - 1])):
        return None
    m = _NAME.match(text, i)
    if m is None:
        return None
    ends: list[int] = []
    j = m.end()
    while len(ends) + 1 < most:
        w = _SEP_WORD.match(text, j)
        if w is None:
            break
        j = w.end()
        ends.append(j)
    for end in reversed(ends):
        if text[i:end] in known:
            return text[i:end]
    return None
    m = _NAME.match(text, i)
    for p in phrases.get(m.group(), ()) if m else ():
        end = i + len(p)
        if text.startswith(p, i) and (end == len(text) or not _is_word_char(text[end])):
            return p
    return None


def _char_fix(ch: str) -> str:
    if ch in "\"'`":
        return 'close the quote on the same line ("white gazebo"), or write the name bare'
    if ch == "#":
        return "remove the comment; the formula is one expression"
    return f"remove {ch!r} or replace it with an operator (& | ! -> G F U)"


def is_keyword(name: str) -> bool:
    """True if ``name`` would be read as an operator rather than as a name.

    Past-time words (``O``, ``H``, ``S``, ``once``, ...) are not: a spec or map that
    defines one as a name gets that name (the grammar's ``_defined_past_letters``).
    """
    tok = _word(name, 0, len(name))
    return tok.kind == "op" and tok.value not in PAST_LETTERS


def is_name(text: str) -> bool:
    """True if ``text`` is one well-formed name (a valid predicate key)."""
    m = _NAME.fullmatch(text)
    return m is not None and not is_keyword(text)


_WORDS = re.compile(rf"[{_LETTER}_][{_LETTER}0-9_]*(?:[ -]+[{_LETTER}0-9_]+)+")


def is_multiword_name(text: str) -> bool:
    """True if ``text`` is several words joined by spaces or hyphens (``white gazebo``,
    ``flat-roofed building``): a predicate key that the lexer reads as one name."""
    return _WORDS.fullmatch(text) is not None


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
