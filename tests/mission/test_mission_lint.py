"""Each lint code on a crafted spec, and none (beyond the intended) on the bundled examples."""

from __future__ import annotations

from typing import Any

import pytest

from stl_preflight.mission import bundled_missions, lint, load_mission, parse_for_mission
from stl_preflight.mission.lint import CODES, Diagnostic


def codes(spec: dict[str, Any], mission: str = "school-bus") -> list[Diagnostic]:
    return lint(spec, mission)


def only(diags: list[Diagnostic], code: str) -> list[Diagnostic]:
    return [d for d in diags if d.code == code]


INTENDED = {
    ("corridor", "g2-in-r1"): {"empty-target"},
    ("corridor", "llm-style"): {"shadowed-region"},
    ("half-plane", "llm-style"): {"shadowed-region"},
    ("school-bus", "llm-style"): {"shadowed-region"},
}
INTENDED |= {(f"{m}-windy", e): c for (m, e), c in INTENDED.items()}  # the same examples


@pytest.mark.parametrize(
    ("mission", "example"), [(m.name, e.name) for m in bundled_missions() for e in m.examples]
)
def test_bundled_examples_lint_clean_except_intended(mission: str, example: str) -> None:
    m = load_mission(mission)
    ex = next(e for e in m.examples if e.name == example)
    found = {d.code for d in lint(parse_for_mission(ex.spec, m), m)}
    assert found == INTENDED.get((mission, example), set())


def test_region_mismatch_says_which_bound_and_iou() -> None:
    diags = codes(
        {
            "stl_formula": "G[0,60] !o1 & F[0,60] g1",
            "atomic_predicates": {"o1": "x >= 1 & x <= 4 & y >= 3 & y <= 6"},
        }
    )
    (d,) = only(diags, "region-mismatch")
    assert d.severity == "warning" and d.names == ("o1",)
    assert (
        "o1 is [1,4,3,5] on the map but [1,4,3,6] in the spec: ymax differs (6 vs 5), IoU 0.67"
        in d.message
    )
    assert d.fix and "[1,4,3,5]" in d.fix
    assert only(diags, "shadowed-region")[0].severity == "info"


def test_region_mismatch_matches_names_up_to_case_and_on_the_grid() -> None:
    diags = codes(
        {"stl_formula": "G !O1", "atomic_predicates": {"O1": "x >= 1 & x <= 4 & y >= 3 & y <= 5.5"}}
    )
    (d,) = only(diags, "region-mismatch")
    assert "named like the map's o1" in d.message and "ymax differs (5.5 vs 5)" in d.message
    assert not only(diags, "shadowed-region")  # different name: nothing is shadowed
    hp = codes(
        {"stl_formula": "G[0,30] Left", "atomic_predicates": {"Left": "x < 0"}}, "half-plane"
    )
    (d,) = only(hp, "region-mismatch")
    assert "IoU 0.00" in d.message


def test_matching_inline_region_is_only_shadowed() -> None:
    diags = codes(
        {"stl_formula": "G !o1", "atomic_predicates": {"o1": "1 <= x <= 4 & 3 <= y <= 5"}}
    )
    assert [d.code for d in diags] == ["shadowed-region"]


def test_empty_predicate() -> None:
    (d,) = codes({"stl_formula": "F[0,60] bad", "atomic_predicates": {"bad": "x >= 4 & x <= 3"}})
    assert d.code == "empty-predicate" and d.severity == "error" and d.names == ("bad",)
    assert "x >= 4 and x <= 3" in d.message
    inline = codes({"stl_formula": "F[0,60](x >= 4 & x <= 3 & y >= 1)"})
    assert [d.code for d in inline] == ["empty-predicate"]
    grid = codes(
        {"stl_formula": "F[0,60] p", "atomic_predicates": {"p": "x^2 + y^2 <= 1 & x >= 3"}}
    )
    assert [(d.code, d.severity) for d in grid] == [("empty-predicate", "warning")]


def test_zero_area() -> None:
    (d,) = codes({"stl_formula": "F[0,60] p", "atomic_predicates": {"p": "x == 9 & y == 9"}})
    assert d.code == "zero-area" and d.fix and "x >= 8.9 & x <= 9.1" in d.fix
    (d,) = codes({"stl_formula": "F[0,60](x >= 3 & x <= 3 & y >= 1 & y <= 2)"})
    assert d.code == "zero-area"


def test_outside_workspace() -> None:
    (d,) = codes(
        {
            "stl_formula": "F[0,60] p",
            "atomic_predicates": {"p": "x >= 12 & x <= 13 & y >= 1 & y <= 2"},
        }
    )
    assert (d.code, d.severity) == ("outside-workspace", "error")
    (d,) = codes(
        {
            "stl_formula": "F[0,60] p",
            "atomic_predicates": {"p": "x >= 9 & x <= 11 & y >= 1 & y <= 2"},
        }
    )
    assert (d.code, d.severity) == ("outside-workspace", "warning")
    (d,) = codes({"stl_formula": "F[0,60] p", "atomic_predicates": {"p": "(x - 20)^2 + y^2 <= 1"}})
    assert (d.code, d.severity) == ("outside-workspace", "error")


def test_empty_target() -> None:
    diags = codes({"stl_formula": "G[0,30](r1 | r2) & F[0,30](g2 & r1)"}, "corridor")
    (d,) = diags
    assert (d.code, d.severity) == ("empty-target", "error")
    assert set(d.names) == {"g2", "r1"} and "y would have to be >= 7.5 and <= 4.5" in d.message


def test_goal_inside_obstacle_respects_time_windows() -> None:
    (d,) = codes({"stl_formula": "F[0,60](x >= 2 & x <= 3 & y >= 4 & y <= 4.5)"})
    assert d.code == "goal-inside-obstacle" and "o1" in d.names
    (d,) = codes({"stl_formula": "F[0,60](x >= 8 & x <= 9 & y >= 6.2 & y <= 6.8)"})
    assert "school" in d.names  # closed for the whole window
    # the construction zone is never active: a target inside it is fine
    assert codes({"stl_formula": "F[0,60](x >= 4.2 & x <= 4.8 & y >= 1 & y <= 2)"}) == []
    assert codes({"stl_formula": "F[0,60] o2"})[0].code == "goal-inside-obstacle"


def test_unused_predicate() -> None:
    diags = codes(
        {
            "stl_formula": "F[0,60] a",
            "atomic_predicates": {"a": "b & y <= 5", "b": "x >= 1", "spare": "x <= 3"},
        }
    )
    assert [(d.code, d.names) for d in diags] == [("unused-predicate", ("spare",))]


def test_expression_alias_is_not_unused() -> None:
    diags = codes(
        {"stl_formula": "F[0,60](g1 & speed <= 0.5)", "atomic_predicates": {"speed": "vx + vy"}}
    )
    assert diags == []


def test_undefined_name_from_a_raw_spec() -> None:
    (d,) = codes({"stl_formula": "F[0,60] g9"})
    assert (d.code, d.severity, d.names) == ("undefined-name", "error", ("g9",))
    assert d.fix and "g1" in d.fix


def test_interval_beyond_horizon_own_and_nested() -> None:
    diags = codes({"stl_formula": "F[0,70] g1 & G[0,50] F[0,20] g2 & F[0,60] g3"})
    beyond = only(diags, "interval-beyond-horizon")
    assert len(beyond) == 2
    assert "ends at step 70" in beyond[0].message
    assert "reaches step 70" in beyond[1].message and "add up" in (beyond[1].fix or "")
    secs = codes({"stl_formula": "F[0,1900] g1", "time_unit": "s"})  # 1900 s > 60 * 30 s
    assert only(secs, "interval-beyond-horizon")


def test_empty_interval() -> None:
    diags = codes({"stl_formula": "F[0.2,0.4] g1 & G[0.2,0.4] g2", "time_unit": "s"})
    assert [(d.code, d.severity) for d in diags] == [
        ("empty-interval", "error"),
        ("empty-interval", "info"),
    ]


def test_codes_are_documented() -> None:
    import importlib

    module = importlib.import_module(
        "stl_preflight.mission.lint"
    )  # the package exports the function

    for code in CODES:
        assert f"``{code}``" in (module.__doc__ or "")


def test_errors_come_first() -> None:
    diags = codes(
        {
            "stl_formula": "F[0,70] bad & G !o1",
            "atomic_predicates": {
                "bad": "x >= 4 & x <= 3",
                "o1": "x >= 1 & x <= 4 & y >= 3 & y <= 5",
            },
        }
    )
    severities = [d.severity for d in diags]
    assert severities == sorted(severities, key=["error", "warning", "info"].index)


def test_velocity_targets_are_not_judged_on_the_position_grid() -> None:
    assert codes({"stl_formula": "F[0,60](vx >= 0.5) & F[0,60](g1 & vy <= -0.2)"}) == []
    (d,) = codes({"stl_formula": "F[0,60](vx >= 0.5 & vx <= 0.2)"})
    assert d.code == "empty-predicate"


def test_temporal_precedence_names_the_slip_and_the_fix() -> None:
    # the LLM meant "always avoid O1 and O2"; as written O2 is avoided at step 0 only
    diags = lint({"stl_formula": "G[0,30] !O1 & !O2 & F[0,30] g1"}, "corridor")
    (d,) = only(diags, "temporal-precedence")
    assert d.severity == "warning"
    assert "(G[0,30] !O1) & !O2" in d.message
    assert "start only" in d.message
    assert d.fix is not None and "G[0,30](!O1 & !O2)" in d.fix
    for ok in ("G[0,30](!O1 & !O2) & F[0,30] g1", "(G[0,30] !O1) & !O2 & F[0,30] g1"):
        assert not only(lint({"stl_formula": ok}, "corridor"), "temporal-precedence")
