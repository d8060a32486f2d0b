"""Decomposition rules, levels, provenance and IDs on explicit ASTs."""

from __future__ import annotations

import pytest

from stl_preflight.errors import NotFoundError, SpecError
from stl_preflight.stl.ast import (
    Always,
    And,
    Eventually,
    Formula,
    Interval,
    Not,
    Num,
    Or,
    Predicate,
    Ref,
    Spec,
    Until,
    Var,
)
from stl_preflight.stl.decompose import decompose, with_ids
from stl_preflight.stl.printer import to_text

X, Y = Var("x"), Var("y")


def box(name: str, x0: float, x1: float, y0: float, y1: float) -> Ref:
    """A map region as the mission helper builds it: a Ref over 4 comparisons."""
    return Ref(
        name,
        And(
            (
                Predicate(X, ">=", Num(x0)),
                Predicate(X, "<=", Num(x1)),
                Predicate(Y, ">=", Num(y0)),
                Predicate(Y, "<=", Num(y1)),
            )
        ),
    )


def triangle(name: str) -> Ref:
    """A convex polygon region: 3 half-planes."""
    return Ref(
        name,
        And(
            (
                Predicate(Y, ">=", Num(0.0)),
                Predicate(X, "<=", Num(4.0)),
                Predicate(Y, "<=", X),
            )
        ),
    )


O1, O2 = box("o1", 1, 4, 3, 5), box("o2", 6, 8, 1, 2)
G1, G2 = box("g1", 1, 2, 9, 10), box("g2", 8, 9, 8, 9)
T1 = box("t1", 4, 5, 0, 6)
R1 = triangle("r1")
A = Predicate(X, ">=", Num(0.0))
B = Predicate(Y, ">=", Num(0.0))
C = Predicate(X, "<=", Num(5.0))
I60, I30 = Interval(0, 60), Interval(0, 30)


def formulas_of(f: Formula | Spec, level: int, **kw: object) -> list[Formula]:
    return [s.formula for s in decompose(f, level, **kw).subformulas]  # type: ignore[arg-type]


# --------------------------------------------------------------------------- the paper's shapes


PAPER = And((Always(I60, And((Not(O1), Not(O2)))), Eventually(I60, G1)))


def test_paper_example_level0_splits_always_exactly() -> None:
    d = decompose(PAPER, 0)
    assert [s.formula for s in d.subformulas] == [
        Always(I60, Not(O1)),
        Always(I60, Not(O2)),
        Eventually(I60, G1),
    ]
    assert d.ids == ("s1", "s2", "s3")
    assert [s.rule for s in d.subformulas] == ["split_always", "split_always", "conjunct"]
    assert d.subformulas[0].rules == ("conjunct", "split_always")
    assert all(s.exact and s.parent is None and s.parent_text is None for s in d.subformulas)
    assert [s.origin for s in d.subformulas] == [0, 0, 1]
    assert d.exact and d.level == 0
    assert d.original == PAPER and d.original_text == to_text(PAPER)
    assert [s.text for s in d.subformulas] == [to_text(s.formula) for s in d.subformulas]


def test_until_is_split_from_level1_only() -> None:
    u = Until(I30, Not(T1), G1)
    assert formulas_of(u, 0) == [u]
    d = decompose(u, 1)
    assert [s.formula for s in d.subformulas] == [Always(I30, Not(T1)), Eventually(I30, G1)]
    for s in d.subformulas:
        assert s.rule == "split_until" and s.rules == ("conjunct", "split_until")
        assert not s.exact and s.parent == u and s.parent_text == to_text(u)
    assert not d.exact


def test_until_head_interval_starts_at_zero_and_keeps_end() -> None:
    u = Until(Interval(5, 10, hi_open=True), A, B)
    assert formulas_of(u, 1) == [
        Always(Interval(0, 10, hi_open=True), A),
        Eventually(Interval(5, 10, hi_open=True), B),
    ]
    horizon = Until(Interval(2, None), A, B)
    assert formulas_of(horizon, 1) == [
        Always(Interval(0, None), A),
        Eventually(Interval(2, None), B),
    ]


def test_eventually_split_from_level2_keeps_goal_under_f() -> None:
    f = Eventually(I30, And((G2, R1)))
    assert formulas_of(f, 1) == [f]
    d = decompose(f, 2)
    # heuristic: the box (4 comparisons) is smaller than the triangle (3 half-planes)
    assert [s.formula for s in d.subformulas] == [Always(I30, R1), Eventually(I30, G2)]
    assert all(s.rule == "split_eventually" and s.parent == f for s in d.subformulas)
    # order of the conjuncts does not change the choice
    assert formulas_of(Eventually(I30, And((R1, G2))), 2) == [
        Always(I30, R1),
        Eventually(I30, G2),
    ]


def test_eventually_split_uses_set_size_callback() -> None:
    f = Eventually(I30, And((G2, R1)))
    sizes = {"g2": 1.0, "r1": 8.0}
    assert formulas_of(f, 2, set_size=lambda g: sizes[g.name]) == [
        Always(I30, R1),
        Eventually(I30, G2),
    ]
    sizes = {"g2": 9.0, "r1": 8.0}
    assert formulas_of(f, 2, set_size=lambda g: sizes[g.name]) == [
        Always(I30, G2),
        Eventually(I30, R1),
    ]
    # ties → the first conjunct stays under F
    assert formulas_of(f, 2, set_size=lambda g: 1.0) == [Always(I30, R1), Eventually(I30, G2)]


def test_eventually_heuristic_avoids_negations_and_prefers_false() -> None:
    f = Eventually(I30, And((Not(O1), G1)))
    assert formulas_of(f, 2) == [Always(I30, Not(O1)), Eventually(I30, G1)]
    ties = Eventually(I30, And((A, B)))
    assert formulas_of(ties, 2) == [Always(I30, B), Eventually(I30, A)]


def test_nary_splits() -> None:
    g = Always(I60, And((Not(O1), Not(O2), A)))
    assert formulas_of(g, 0) == [Always(I60, Not(O1)), Always(I60, Not(O2)), Always(I60, A)]
    f = Eventually(I30, And((R1, A, G1)))
    assert formulas_of(f, 2) == [Always(I30, R1), Always(I30, A), Eventually(I30, G1)]
    # a parenthesised (nested) conjunction is flattened too
    nested = Always(I60, And((A, And((B, C)))))
    assert formulas_of(nested, 0) == [Always(I60, A), Always(I60, B), Always(I60, C)]


# --------------------------------------------------------------------------- fixpoint


def test_until_then_always_split_fixpoint() -> None:
    u = Until(I30, And((A, B)), C)
    d = decompose(u, 1)
    assert [s.formula for s in d.subformulas] == [
        Always(I30, A),
        Always(I30, B),
        Eventually(I30, C),
    ]
    assert d.subformulas[0].rules == ("conjunct", "split_until", "split_always")
    assert d.subformulas[0].rule == "split_always"
    assert not d.subformulas[0].exact
    assert all(s.parent == u for s in d.subformulas)


def test_nearest_conservative_parent() -> None:
    inner = Eventually(I30, And((G2, R1)))
    u = Until(I30, A, And((G2, R1)))
    d = decompose(u, 2)
    assert [s.formula for s in d.subformulas] == [
        Always(I30, A),
        Always(I30, R1),
        Eventually(I30, G2),
    ]
    assert d.subformulas[0].parent == u
    assert d.subformulas[1].parent == inner and d.subformulas[2].parent == inner
    assert d.subformulas[2].rules == ("conjunct", "split_until", "split_eventually")


def test_rules_apply_at_the_top_only() -> None:
    bu = Until(I30, B, C)
    f = Always(I60, And((A, bu)))
    assert formulas_of(f, 1) == [Always(I60, A), Always(I60, bu)]
    under_not = Not(Always(I60, And((A, B))))
    assert formulas_of(under_not, 2) == [under_not]
    disj = Or((Always(I60, And((A, B))), C))
    assert formulas_of(disj, 2) == [disj]


def test_top_level_conjunction_flattened_with_origin() -> None:
    f = And((And((A, Eventually(I30, G1))), Always(I60, And((B, C)))))
    d = decompose(f, 0)
    assert [s.formula for s in d.subformulas] == [
        A,
        Eventually(I30, G1),
        Always(I60, B),
        Always(I60, C),
    ]
    assert [s.origin for s in d.subformulas] == [0, 1, 2, 2]
    assert [s.rule for s in d.subformulas] == [
        "conjunct",
        "conjunct",
        "split_always",
        "split_always",
    ]


# --------------------------------------------------------------------------- refs


def test_refs_opened_only_to_see_a_conjunction_of_formulas() -> None:
    safe = Ref("safe", And((Not(O1), Not(O2))))
    assert formulas_of(Always(I60, safe), 0) == [Always(I60, Not(O1)), Always(I60, Not(O2))]
    # a region (a conjunction of bare comparisons) is an atom
    assert formulas_of(Always(I60, G1), 2) == [Always(I60, G1)]
    assert formulas_of(Eventually(I60, G1), 2) == [Eventually(I60, G1)]
    # a named goal over regions opens at level 2
    goal = Ref("pickup", And((G2, R1)))
    assert formulas_of(Eventually(I30, goal), 2) == [Always(I30, R1), Eventually(I30, G2)]
    # refs that no rule needs to open stay in the output
    assert formulas_of(And((safe, Eventually(I30, G1))), 0) == [
        Not(O1),
        Not(O2),
        Eventually(I30, G1),
    ]


def test_ref_to_a_temporal_formula_is_rewritten() -> None:
    mission = Ref("patrol", Always(I60, And((A, B))))
    assert formulas_of(mission, 0) == [Always(I60, A), Always(I60, B)]
    reach = Ref("reach", Until(I30, A, B))
    assert formulas_of(reach, 0) == [reach]


# --------------------------------------------------------------------------- duplicates, ids


def test_exact_duplicates_dropped_keeping_first_position() -> None:
    f = And((Always(I60, And((A, B))), Always(I60, A), Eventually(I30, G1), Always(I60, B)))
    d = decompose(f, 0)
    assert [s.formula for s in d.subformulas] == [
        Always(I60, A),
        Always(I60, B),
        Eventually(I30, G1),
    ]
    assert d.ids == ("s1", "s2", "s3")


def test_duplicate_with_exact_provenance_wins() -> None:
    u = Until(I30, A, B)
    first_exact = decompose(And((Always(I30, A), u)), 1)
    assert [s.formula for s in first_exact.subformulas] == [Always(I30, A), Eventually(I30, B)]
    assert first_exact.subformulas[0].exact and first_exact.subformulas[0].origin == 0
    later_exact = decompose(And((u, Always(I30, A))), 1)
    s1 = later_exact.subformulas[0]
    assert s1.formula == Always(I30, A) and s1.id == "s1"
    assert s1.exact and s1.parent is None and s1.rule == "conjunct" and s1.origin == 1
    assert not later_exact.subformulas[1].exact


def test_ids_stable_and_deterministic() -> None:
    f = And((PAPER, Until(I30, Not(T1), G1), Eventually(I30, And((G2, R1)))))
    for level in (0, 1, 2):
        one, two = decompose(f, level), decompose(f, level)
        assert one == two
        assert one.ids == tuple(f"s{i}" for i in range(1, len(one.subformulas) + 1))
    assert len(decompose(f, 0).subformulas) == 5
    assert len(decompose(f, 1).subformulas) == 6
    assert len(decompose(f, 2).subformulas) == 7


def test_by_id_as_conjunction_and_with_ids() -> None:
    d = decompose(PAPER, 0)
    assert d.by_id("s2").formula == Always(I60, Not(O2))
    with pytest.raises(NotFoundError, match="s1, s2, s3"):
        d.by_id("s9")
    assert d.as_conjunction() == And(
        (Always(I60, Not(O1)), Always(I60, Not(O2)), Eventually(I60, G1))
    )
    single = decompose(Eventually(I60, G1), 2)
    assert single.as_conjunction() == Eventually(I60, G1)
    sub = with_ids(d, ["s3", "s1"])
    assert sub.ids == ("s3", "s1")


def test_spec_input_carries_time_unit() -> None:
    spec = Spec(formula=PAPER, time_unit="s")
    d = decompose(spec, 0)
    assert d.time_unit == "s" and d.original == PAPER


@pytest.mark.parametrize("level", [-1, 3, True, 1.5])
def test_bad_level(level: object) -> None:
    with pytest.raises(SpecError, match="level must be 0, 1 or 2"):
        decompose(PAPER, level)  # type: ignore[arg-type]


# --------------------------------------------------------------------------- with the parser

SPEC = {
    "stl_formula": "G[0,60](!o1 & !o2) & (!t1 U[0,30] g1) & F[0,60](g2 & r1) & G safe",
    "atomic_predicates": {
        "o1": "x >= 1 & x <= 4 & y >= 3 & y <= 5",
        "o2": "x >= 6 & x <= 8 & y >= 1 & y <= 2",
        "t1": "x >= 4 & x <= 5 & y >= 0 & y <= 6",
        "g1": "x >= 1 & x <= 2 & y >= 9 & y <= 10",
        "g2": "x >= 8 & x <= 9 & y >= 8 & y <= 9",
        "r1": "y >= 0 & x <= 4 & y <= x",
        "safe": "!o1 & !o2",
    },
}


@pytest.mark.parametrize(
    ("level", "texts"),
    [
        (0, ["G[0,60] !o1", "G[0,60] !o2", "!t1 U[0,30] g1", "F[0,60](g2 & r1)", "G !o1", "G !o2"]),
        (
            2,
            [
                "G[0,60] !o1",
                "G[0,60] !o2",
                "G[0,30] !t1",
                "F[0,30] g1",
                "G[0,60] r1",
                "F[0,60] g2",
                "G !o1",
                "G !o2",
            ],
        ),
    ],
)
def test_parsed_spec_pieces_read_like_the_llm_wrote_them(level: int, texts: list[str]) -> None:
    from stl_preflight.stl.parser import parse_formula, parse_spec

    spec = parse_spec(SPEC)
    d = decompose(spec, level)
    assert [s.text for s in d.subformulas] == texts
    # every piece can be handed back as a spec of its own
    for s in d.subformulas:
        assert parse_formula(s.text, predicates=spec.predicate_dict()) == s.formula
    if level == 2:
        assert d.by_id("s5").parent_text == "F[0,60](g2 & r1)"
        assert d.by_id("s3").parent_text == "!t1 U[0,30] g1"
