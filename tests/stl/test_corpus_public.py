"""The public corpus (corpus_public/corpus.yaml: NL-to-STL datasets and monitoring /
falsification tools, with provenance): how much of it we read as written, whether every
rejection's fix works when applied, and whether what we read is what the source meant.

The precedence oracle is the source's own second reading: NL2TL's GPT-3 rows carry the
formula also in Polish prefix notation (``["imply", "globally [175,453]", "equal",
"prop_2", "prop_3", "prop_1"]``), which :func:`_prefix_tree` turns into a tree without
our parser; the word-infix rows carry the natural-order symbol text.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml

from stl_preflight.errors import SpecError, apply_edits
from stl_preflight.stl.ast import (
    Always,
    And,
    BoolConst,
    Eventually,
    Formula,
    Not,
    Or,
    Predicate,
    Ref,
    Until,
)
from stl_preflight.stl.parser import DEFAULT_STATE_VARS, parse_spec
from stl_preflight.stl.printer import to_spec_dict, to_text

CORPUS: list[dict[str, Any]] = yaml.safe_load(
    (Path(__file__).parent / "corpus_public" / "corpus.yaml").read_text()
)
PAST = ("once", "historically", "since")


def _past_time_only(entry: dict[str, Any]) -> bool:
    """Marked inexpressible by build.py only for once / historically / since: the past-time
    operators, which our STL now has (issue 12), so these count as expressible."""
    if entry["id"] in _REAL_VALUED_PAST:
        return False
    m = re.fullmatch(r"past-time or edge operator \((.+)\)", entry.get("why") or "")
    return m is not None and all(w.strip() in PAST for w in m.group(1).split(","))


#: rtamt's past operators over real-valued signals inside arithmetic (``a + b >= once[0,
#: d s] c``): not a formula in any STL of ours, past-time or not
_REAL_VALUED_PAST = frozenset({"rtamt-012"})


EXPRESSIBLE = [e for e in CORPUS if e["expressible"] or _past_time_only(e)]
NOT_EXPRESSIBLE = [e for e in CORPUS if not (e["expressible"] or _past_time_only(e))]


def _parse(spec: dict[str, Any], entry: dict[str, Any]) -> Any:
    return parse_spec(spec, state_vars=entry.get("state_vars", DEFAULT_STATE_VARS))


def _outcome(entry: dict[str, Any]) -> SpecError | None:
    try:
        _parse(entry["spec"], entry)
    except SpecError as err:
        return err
    return None


def test_corpus_has_provenance() -> None:
    assert len(CORPUS) >= 500
    assert len({e["id"] for e in CORPUS}) == len(CORPUS)
    datasets = {e["source"]["dataset"] for e in CORPUS}
    assert len(datasets) >= 6
    for e in CORPUS:
        assert e["source"]["url"].startswith("https://github.com/")
        assert re.search(r"/blob/[0-9a-f]{40}/", e["source"]["url"])
        assert e["written"].strip()
        assert e["expressible"] or e["why"]


def test_accepted_as_written() -> None:
    rejected = [(e["id"], err.message) for e in EXPRESSIBLE if (err := _outcome(e))]
    rate = 1 - len(rejected) / len(EXPRESSIBLE)
    assert rate >= 0.95, f"{rate:.1%} accepted; rejected: {rejected}"


def _apply(spec: dict[str, Any], err: SpecError) -> dict[str, Any] | None:
    """The spec with ``err``'s edits applied to the text they are about, or None."""
    if not err.edits or err.source is None:
        return None
    fixed = apply_edits(err.source, err.edits)
    if err.where == "stl_formula":
        return {**spec, "stl_formula": fixed}
    m = re.fullmatch(r"atomic_predicates\['(.+)'\]", err.where)
    if m is None:
        return None
    return {**spec, "atomic_predicates": {**spec["atomic_predicates"], m.group(1): fixed}}


@pytest.mark.parametrize("entry", EXPRESSIBLE, ids=[e["id"] for e in EXPRESSIBLE])
def test_rejection_fix_applies(entry: dict[str, Any]) -> None:
    """A rejected formula that our STL can express carries its fix as edits, and applying
    them (a few rounds at most) gives a spec that is accepted."""
    spec = entry["spec"]
    for _ in range(4):
        try:
            _parse(spec, entry)
            return
        except SpecError as err:
            assert err.fix, err.message
            fixed = _apply(spec, err)
            assert fixed is not None, f"no machine-applicable fix: {err}"
            spec = fixed
    pytest.fail(f"still rejected after four rounds of fixes: {spec['stl_formula']!r}")


@pytest.mark.parametrize("entry", NOT_EXPRESSIBLE, ids=[e["id"] for e in NOT_EXPRESSIBLE])
def test_inexpressible_rejection_is_targeted(entry: dict[str, Any]) -> None:
    """What our STL cannot say is rejected (never read as something else), with an error
    that names what it found; another tool's operator word is never "undefined"."""
    err = _outcome(entry)
    if err is None:
        # the past-time operators are issue 12's other half: once parsed, they are read
        assert any(w in entry["why"] for w in PAST), f"accepted: {entry['spec']['stl_formula']}"
        return
    assert err.fix and err.code, err
    for word in ("rise", "fall", "prev", "once", "historically", "since", "s_next"):
        if re.search(rf"\b{word}\b", entry["spec"]["stl_formula"]) and word in entry["why"]:
            assert f"define '{word}'" not in err.fix, err
            assert "balance the brackets" not in err.fix, err


# --------------------------------------------------------------------------- precedence

Shape = tuple[Any, ...]


def _shape(f: Formula) -> Shape:
    """A tree with ``&``/``|`` chains flattened (a & (b & c) and (a & b) & c read alike)."""
    if isinstance(f, Ref):
        return ("ref", f.name)
    if isinstance(f, (And, Or)):
        kind = "and" if isinstance(f, And) else "or"
        return (kind, *_flat(kind, [_shape(a) for a in f.args]))
    if isinstance(f, Not):
        return ("not", _shape(f.arg))
    if isinstance(f, (Always, Eventually)):
        kind = "G" if isinstance(f, Always) else "F"
        return (kind, f.interval.lo, f.interval.hi, _shape(f.arg))
    if isinstance(f, Until):
        return ("U", f.interval.lo, f.interval.hi, _shape(f.left), _shape(f.right))
    if isinstance(f, BoolConst):
        return ("const", f.value)
    assert isinstance(f, Predicate)
    return ("pred", to_text(f))


def _flat(kind: str, args: list[Shape]) -> Iterator[Shape]:
    for a in args:
        if a[0] == kind:
            yield from a[1:]
        else:
            yield a


def _prefix_tree(tokens: list[str]) -> Shape:
    """NL2TL's Polish notation, read by its own definitions (not by our parser)."""
    items = iter(tokens)

    def node() -> Shape:
        tok = next(items)
        word, _, bounds = tok.partition(" ")
        lo, hi = (float(b) for b in bounds.strip("[]").split(",")) if bounds else (0.0, None)
        if word.startswith("prop_"):
            return ("ref", word)
        if word == "negation":
            return ("not", node())
        if word in ("globally", "finally"):
            return ("G" if word == "globally" else "F", lo, hi, node())
        a, b = node(), node()
        if word == "and":
            return ("and", *_flat("and", [a, b]))
        if word == "or":
            return ("or", *_flat("or", [a, b]))
        if word == "imply":
            return ("or", *_flat("or", [("not", a), b]))
        if word == "equal":
            return (
                "and",
                ("or", *_flat("or", [("not", a), b])),
                ("or", *_flat("or", [a, ("not", b)])),
            )
        assert word == "until", tok
        return ("U", lo, hi, a, b)

    tree = node()
    assert next(items, None) is None
    return tree


PREFIX = [e for e in CORPUS if "reference_prefix" in e]
INFIX = [e for e in CORPUS if "reference_text" in e]


def test_precedence_sample_is_large() -> None:
    assert len(PREFIX) >= 100 and len(INFIX) >= 100


@pytest.mark.parametrize("entry", PREFIX, ids=[e["id"] for e in PREFIX])
def test_reads_as_the_prefix_reference(entry: dict[str, Any]) -> None:
    parsed = _parse(entry["spec"], entry).formula
    assert _shape(parsed) == _prefix_tree(entry["reference_prefix"])


@pytest.mark.parametrize("entry", INFIX, ids=[e["id"] for e in INFIX])
def test_word_infix_reads_as_its_symbol_text(entry: dict[str, Any]) -> None:
    words = _parse(entry["spec"], entry)
    symbols = _parse({**entry["spec"], "stl_formula": entry["reference_text"]}, entry)
    assert _shape(words.formula) == _shape(symbols.formula)


@pytest.mark.parametrize("entry", EXPRESSIBLE[::5], ids=[e["id"] for e in EXPRESSIBLE[::5]])
def test_printed_text_reads_back(entry: dict[str, Any]) -> None:
    if _outcome(entry) is not None:
        pytest.skip("rejected as written")
    spec = _parse(entry["spec"], entry)
    again = to_spec_dict(spec.formula, spec.predicate_dict(), time_unit=spec.time_unit)
    assert _parse(again, entry).formula == spec.formula
