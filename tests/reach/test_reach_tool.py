"""check_feasibility on the bundled missions (acceptance), bad inputs, cache, re-checks."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from stl_preflight.config import Settings
from stl_preflight.errors import BudgetError, MissionError, PreflightError
from stl_preflight.mission.loader import load_mission
from stl_preflight.store import Store
from stl_preflight.tools.feasibility import check_feasibility


def _example(mission: str, name: str) -> dict[str, object]:
    (ex,) = [e for e in load_mission(mission).examples if e.name == name]
    return dict(ex.spec)


@pytest.fixture
def store(settings: Settings) -> Store:
    return Store(settings.db_path)


@pytest.fixture
def fine(settings: Settings) -> Settings:
    """The default 0.1 m spacing: the school zone is 1 m thick, so its crossing value (0.5 m)
    must clear the tolerance 1.1·sqrt(0.1) = 0.35 (at 0.25 m it is marginal, honestly)."""
    return settings.replace(reach_spacing_m=0.1)


def test_school_bus_correct_translation_is_infeasible_because_of_g3(
    fine: Settings, store: Store
) -> None:
    spec = {"stl_formula": "G[0,60](!o1 & !o2 & !o3 & !school) & F[0,60](g1) & F[0,60](g2) "
                           "& F[0,60](g3) & F[60,60](start)"}  # fmt: skip
    report = check_feasibility(spec, "school-bus", settings=fine, store=store)
    assert report.verdict == "infeasible"
    (g3,) = [p for p in report.subformulas if p.text == "F[0,60] g3"]
    assert report.infeasible_ids == [g3.id]
    assert g3.conclusive
    blocked = [r for r in g3.reasons if r.kind == "blocked_by"]
    assert blocked and set(blocked[0].regions) == {"school", "o2"}
    assert all(p.verdict == "feasible" for p in report.subformulas if p.id != g3.id)
    # the picture of the infeasible piece is saved and listed
    assert g3.picture is not None and Path(g3.picture).is_file()
    assert report.pictures == [g3.picture]
    assert report.report_id is not None and store.exists("report", report.report_id)


def test_corridor_g2_inside_r1_is_infeasible_with_exactly_that_id(settings: Settings) -> None:
    report = check_feasibility(
        _example("corridor", "g2-in-r1"), "corridor", settings=settings, pictures="none"
    )
    assert report.verdict == "infeasible"
    (piece,) = [p for p in report.subformulas if p.text == "F[0,30](g2 & r1)"]
    assert report.infeasible_ids == [piece.id]
    assert piece.reasons[0].kind == "empty_target"


def test_corridor_feasible_example_is_pieces_feasible(settings: Settings) -> None:
    report = check_feasibility(
        _example("corridor", "correct"), "corridor", settings=settings, pictures="none"
    )
    assert report.verdict == "pieces_feasible"
    assert report.infeasible_ids == []
    # double integrator: the other pieces were decided on the 2-D abstraction (necessary
    # only), by the exact shortest path or the grid
    grid_pieces = [p for p in report.subformulas if p.method != "witness"]
    assert grid_pieces and all(
        p.method in ("2d-abstraction", "shortest-path-abstraction") and p.necessary_only
        for p in grid_pieces
    )


def test_conservative_split_triggers_parent_recheck(settings: Settings, field) -> None:  # type: ignore[no-untyped-def]
    # level 2: F(goal & right) -> G right & F goal; G right is violated at the start, but the
    # un-split parent is feasible (go to the goal, which lies in the right half)
    spec = {"stl_formula": "F[0,10](goal & right)", "atomic_predicates": {"right": "x >= 5"}}
    report = check_feasibility(spec, field(), level=2, settings=settings, pictures="none")
    (g_piece,) = [p for p in report.subformulas if p.text.startswith("G")]
    assert g_piece.verdict == "infeasible" and not g_piece.conclusive
    (parent,) = report.parent_checks
    assert parent.id == g_piece.id and parent.verdict == "feasible" and parent.speaks_for_original
    assert report.infeasible_ids == [] and g_piece.id in report.inconclusive_ids
    assert report.verdict == "pieces_feasible"
    assert any(
        r.kind == "conservative_split" and r.parent_verdict == "feasible" for r in g_piece.reasons
    )


def test_result_cache_recomputes_only_the_edited_piece(
    grid_settings: Settings, store: Store, field
) -> None:  # type: ignore[no-untyped-def]
    settings = grid_settings  # the cache holds grid solves
    mission = field()
    first = check_feasibility(
        {"stl_formula": "F[0,8] goal & F[0,9] (x <= 1)"},
        mission,
        settings=settings,
        store=store,
        pictures="none",
    )
    assert first.solves == 2 and first.cache_hits == 0
    edited = check_feasibility(
        {"stl_formula": "F[0,8] goal & F[0,9] (y <= 1)"},
        mission,
        settings=settings,
        store=store,
        pictures="none",
    )
    hits = {p.text: p.cache_hit for p in edited.subformulas}
    assert hits == {"F[0,8] goal": True, "F[0,9](y <= 1)": False}
    assert [p.verdict for p in edited.subformulas] == [p.verdict for p in first.subformulas]


def test_unknown_mission(settings: Settings) -> None:
    with pytest.raises(MissionError) as err:
        check_feasibility({"stl_formula": "F[0,5] g1"}, "no-such-mission", settings=settings)
    assert "school-bus" in str(err.value)


def test_start_outside_workspace(settings: Settings) -> None:
    with pytest.raises(PreflightError) as err:
        check_feasibility(
            {"stl_formula": "F[0,60] g1"},
            "school-bus",
            start={"x": 12.0, "y": 1.0},
            settings=settings,
        )
    assert err.value.fix is not None and "0 <= x <= 10" in err.value.fix


def test_start_override_moves_the_check(settings: Settings) -> None:
    # from inside the pocket, g3 is reachable
    report = check_feasibility({"stl_formula": "F[0,60] g3"}, "school-bus", start={"x": 8.5, "y": 9.0},
                               settings=settings, pictures="none")  # fmt: skip
    assert report.verdict == "pieces_feasible"


def test_over_budget_grid_names_the_setting(settings: Settings) -> None:
    tight = settings.replace(max_grid_points=1000)
    with pytest.raises(BudgetError) as err:
        check_feasibility({"stl_formula": "F[0,60] g1"}, "school-bus", settings=tight)
    text = str(err.value)
    assert "max_grid_points" in text and "reach_spacing_m" in text and "est." in text


def test_over_budget_horizon_names_the_setting(settings: Settings) -> None:
    with pytest.raises(BudgetError) as err:
        check_feasibility({"stl_formula": "F[0,5000] g1"}, "school-bus", settings=settings)
    assert "max_horizon_steps" in str(err.value)


def test_pictures_on_request(settings: Settings, field) -> None:  # type: ignore[no-untyped-def]
    report = check_feasibility(
        {"stl_formula": "F[0,8] goal"}, field(), settings=settings, pictures="all"
    )
    assert len(report.pictures) == 1 and Path(report.pictures[0]).stat().st_size > 1000


def test_result_cache_survives_a_restart(grid_settings: Settings, store: Store, field) -> None:  # type: ignore[no-untyped-def]
    from stl_preflight.reach.cache import clear_memory

    settings = grid_settings  # the cache holds grid solves
    spec = {"stl_formula": "F[0,8] goal"}
    first = check_feasibility(spec, field(), settings=settings, store=store, pictures="none")
    clear_memory()  # what a new process has: only the Store (queued writes land first)
    again = check_feasibility(
        spec, field(), settings=settings, store=Store(settings.db_path), pictures="none"
    )
    assert not first.subformulas[0].cache_hit and again.subformulas[0].cache_hit
    assert again.subformulas[0].verdict == first.subformulas[0].verdict == "feasible"


def test_reach_time_budget_refuses_an_over_budget_grid_with_the_estimate(
    grid_settings: Settings, field
) -> None:  # type: ignore[no-untyped-def]
    tight = grid_settings.replace(reach_time_limit_s=1e-4)
    with pytest.raises(BudgetError) as err:
        check_feasibility({"stl_formula": "F[0,8] goal"}, field(), settings=tight, pictures="none")
    text = str(err.value)
    assert "reach_time_limit_s" in text and "est." in text
    assert err.value.code == "time_budget"


def test_reach_time_budget_stops_a_running_solve() -> None:
    from stl_preflight.reach.dynamics import SingleIntegrator
    from stl_preflight.reach.grids import position_grid
    from stl_preflight.reach.solver import Problem, Stretch, WallClock, solve

    grid = position_grid({"x": (0.0, 10.0), "y": (0.0, 10.0)}, ("x", "y"), 0.5)
    values = np.zeros(grid.shape, dtype=np.float32)
    with pytest.raises(BudgetError) as err:
        solve(Problem(values, (Stretch(10.0, 0.0),)), grid, SingleIntegrator(2, 1.0),
              budget=WallClock(0.0), label="the test solve")  # fmt: skip
    assert "reach_time_limit_s=0" in str(err.value) and "the test solve" in str(err.value)


def test_parent_check_returns_an_updated_result_and_changes_neither_input(
    settings: Settings, field
) -> None:  # type: ignore[no-untyped-def]
    # the level-2 case above, one layer down: FeasibilityRun.parent_check on the G piece
    from stl_preflight.mission.resolve import parse_for_mission
    from stl_preflight.reach.cache import ResultCache
    from stl_preflight.reach.run import FeasibilityRun, needs_parent, piece_result
    from stl_preflight.stl.decompose import decompose

    mission = field()
    spec = parse_for_mission(
        {"stl_formula": "F[0,10](goal & right)", "atomic_predicates": {"right": "x >= 5"}}, mission
    )
    dec = decompose(spec, 2)
    run = FeasibilityRun(
        mission, spec, mission.start_with(), settings, ResultCache(None, enabled=False), None
    )
    (sub,) = [s for s in dec.subformulas if s.text.startswith("G")]
    before = piece_result(sub, run.check_piece(sub.formula))
    assert needs_parent(sub, before)
    snapshot = before.model_dump()
    parent, after = run.parent_check(sub, before)
    assert before.model_dump() == snapshot  # the input result is untouched
    assert parent.verdict == "feasible" and parent.id == sub.id
    assert not after.conclusive
    assert [r.kind for r in after.reasons] == [
        *(r.kind for r in before.reasons),
        "conservative_split",
    ]
    assert after.sentence.startswith(before.sentence) and parent.sentence in after.sentence


def test_a_piece_without_a_tube_gets_no_picture_and_a_log_line(
    settings: Settings, field, caplog: pytest.LogCaptureFixture
) -> None:  # type: ignore[no-untyped-def]
    # ¬(p U q) has no tube (tubes.nnf raises Unsupported): the picture loop must skip it,
    # say so in the log, and leave the verdict alone (marginal: undecided, not a crash)
    spec = {"stl_formula": "!(x >= 1 U[0,5] goal)"}
    with caplog.at_level("INFO", logger="stl_preflight.reach.pictures"):
        report = check_feasibility(spec, field(), level=0, settings=settings, pictures="all")
    (piece,) = report.subformulas
    assert piece.verdict == "marginal"
    assert piece.picture is None and report.pictures == []
    assert any(
        piece.id in r.getMessage() and "no picture" in r.getMessage() for r in caplog.records
    )
