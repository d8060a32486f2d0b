"""decompose_stl and check_feasibility's input stage on hostile specs (issue 18).

Each is refused with a message and a fix before any real work (no grid, no solve), and
never with a RecursionError, OverflowError or ``Unsupported``.
"""

from __future__ import annotations

import time

import pytest

from stl_preflight.config import Settings
from stl_preflight.errors import BudgetError, SpecBudgetError, SpecError
from stl_preflight.tools.decompose import decompose_stl
from stl_preflight.tools.feasibility import check_feasibility


def _doubling(n: int) -> dict[str, object]:
    preds = {f"p{i}": f"p{i + 1} & p{i + 1}" for i in range(n)}
    preds[f"p{n}"] = "x >= 1"
    return {"stl_formula": "G[0,5] p0 & F[0,60] g1", "atomic_predicates": preds}


def test_doubling_predicates_answer_with_the_budget_and_its_estimate(settings: Settings) -> None:
    """40 entries that each reference the next twice: 2^40 copies expanded."""
    # Ref p40 (4 nodes); Ref p_i = 2 Ref p_{i+1} + 2; G adds 1; F g1 is F, Ref, And of
    # four comparisons (3 nodes each) = 15; the top-level And 1
    expanded = (6 * 2**40 - 2 + 1) + 15 + 1
    for call in (
        lambda: decompose_stl(_doubling(40), 1, "school-bus", settings=settings),
        lambda: check_feasibility(_doubling(40), "school-bus", 1, settings=settings),
    ):
        start = time.process_time()
        with pytest.raises(SpecBudgetError) as err:
            call()
        assert time.process_time() - start < 5.0  # generous: it is a DAG walk of 42 entries
        assert err.value.setting == "max_formula_nodes" and err.value.estimate == expanded
        assert err.value.fix


@pytest.mark.parametrize(
    "formula",
    [
        "!" * 999 + "x >= 1",
        " -> ".join(["x >= 1"] * 999),
        " U[0,1] ".join(["x >= 1"] * 999),
        "(" * 400 + "x >= 1" + ")" * 400,
    ],
)
def test_deep_nesting_is_refused_by_every_tool(settings: Settings, formula: str) -> None:
    for call in (
        lambda: decompose_stl({"stl_formula": formula}, 1, "school-bus", settings=settings),
        lambda: decompose_stl({"stl_formula": formula}, 1, settings=settings),
        lambda: check_feasibility({"stl_formula": formula}, "school-bus", 1, settings=settings),
    ):
        with pytest.raises(SpecError) as err:
            call()
        assert isinstance(err.value, BudgetError)
        assert err.value.code == "too_deep" and err.value.setting == "max_nesting_depth"


def test_the_tools_use_the_settings_limits(settings: Settings) -> None:
    tight = settings.replace(max_nesting_depth=10, max_exponent=2.0)
    assert decompose_stl("G[0,5] !!!!g1", 1, "school-bus", settings=settings).subformulas
    with pytest.raises(SpecBudgetError, match="max_nesting_depth = 10"):
        decompose_stl("G[0,5] " + "!" * 12 + "g1", 1, "school-bus", settings=tight)
    with pytest.raises(SpecBudgetError, match="max_exponent = 2"):
        check_feasibility("G[0,5](x^3 <= 1)", "school-bus", 1, settings=tight)


def test_overflowing_exponents_through_the_tools(settings: Settings) -> None:
    for formula in ("G[0,5](x^2^2^2^2^2^2 <= 1)", "G[0,5](2^2^2^2^2^2 <= x)"):
        with pytest.raises(SpecBudgetError) as err:
            decompose_stl(formula, 1, "school-bus", settings=settings)
        assert err.value.setting == "max_exponent"
        with pytest.raises(SpecBudgetError):
            check_feasibility(formula, "school-bus", 1, settings=settings)


def test_negated_until_gets_a_verdict_not_an_unsupported_crash(settings: Settings) -> None:
    """``!(g1 U[0,10] g3)`` has no tube; with every picture requested it is still answered."""
    report = check_feasibility(
        {"stl_formula": "!(g1 U[0,10] g3)"},
        "half-plane",
        1,
        settings=settings.replace(joint_check=False),
        pictures="all",
    )
    (piece,) = report.subformulas
    assert piece.verdict == "marginal" and not report.pictures
