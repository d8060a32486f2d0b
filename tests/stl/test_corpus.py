"""The corpus of LLM-style specs (corpus.yaml): each parses to its expected canonical text
(and round-trips through the printer), or fails with the expected, actionable SpecError."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from stl_preflight.errors import SpecError
from stl_preflight.stl.ast import Formula, refs, state_vars
from stl_preflight.stl.parser import (
    DEFAULT_STATE_VARS,
    parse_formula,
    parse_spec,
    parse_state_predicate,
)
from stl_preflight.stl.printer import to_spec_dict, to_text

CORPUS: list[dict[str, Any]] = yaml.safe_load((Path(__file__).parent / "corpus.yaml").read_text())
VALID = [e for e in CORPUS if "error" not in e]
BROKEN = [e for e in CORPUS if "error" in e]


def _context(entry: dict[str, Any]) -> tuple[dict[str, Formula], tuple[str, ...]]:
    svars = tuple(entry.get("state_vars", DEFAULT_STATE_VARS))
    regions = {n: parse_state_predicate(t, svars) for n, t in entry.get("regions", {}).items()}
    return regions, svars


def test_corpus_size() -> None:
    ids = [e["id"] for e in CORPUS]
    assert len(ids) == len(set(ids))
    assert len(VALID) >= 40
    assert len(BROKEN) >= 12


@pytest.mark.parametrize("entry", VALID, ids=[e["id"] for e in VALID])
def test_valid_spec(entry: dict[str, Any]) -> None:
    regions, svars = _context(entry)
    spec = parse_spec(entry["spec"], regions=regions, state_vars=svars)
    text = to_text(spec.formula)
    assert text == entry["text"]
    facts = entry.get("facts", {})
    if "time_unit" in facts:
        assert spec.time_unit == facts["time_unit"]
    if "refs" in facts:
        assert sorted(refs(spec.formula)) == facts["refs"]
    if "top" in facts:
        assert type(spec.formula).__name__ == facts["top"]
    if "vars" in facts:
        assert sorted(state_vars(spec.formula)) == facts["vars"]
    # the canonical text reads back as the same tree
    preds = spec.predicate_dict()
    again = parse_formula(text, predicates=preds, regions=regions, state_vars=svars)
    assert again == spec.formula
    # and so does the spec dict the printer builds
    sub = to_spec_dict(spec.formula, preds, time_unit=spec.time_unit)
    assert parse_spec(sub, regions=regions, state_vars=svars).formula == spec.formula


@pytest.mark.parametrize("entry", BROKEN, ids=[e["id"] for e in BROKEN])
def test_broken_spec(entry: dict[str, Any]) -> None:
    regions, svars = _context(entry)
    want = entry["error"]
    with pytest.raises(SpecError) as info:
        parse_spec(entry["spec"], regions=regions, state_vars=svars)
    err = info.value
    assert type(err) is SpecError
    assert err.where == want["where"]
    assert want["message"] in err.message
    if "position" in want:
        assert err.position == want["position"]
    if "code" in want:
        assert err.code == want["code"]
    if "fix" in want:
        assert err.fix is not None and want["fix"] in err.fix
    assert err.fix, "every spec error carries a fix the LLM can apply"
