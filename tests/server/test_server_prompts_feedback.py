"""The feedback prompts (explain_infeasibility, repair_spec) and the small-by-default results.

The report is built with the real ``FeasibilityReport`` model and carries every field the
prompts promise (``PROMISED_FIELDS``); each must appear in the rendered text.
"""

from __future__ import annotations

import copy
import json
from typing import Any

import pytest
from mcp.shared.exceptions import MCPError

from stl_preflight.config import Settings
from stl_preflight.prompts import template_fields
from stl_preflight.prompts.feedback import (
    PROMISED_FIELDS,
    REQUIRED_FIELDS,
    ReportError,
    explain_infeasibility_prompt,
    feedback_fields,
    repair_spec_prompt,
)
from stl_preflight.reach.report import FeasibilityReport
from stl_preflight.server.results import tool_result, trim_report
from stl_preflight.store import Store

SPEC = {
    "stl_formula": "G[0,60](!o1 & !o2) & F[0,60](g3) & F[0,10](g1) & (r U[0,60] g2) & F[0,60](bad)",
    "atomic_predicates": {"r": "x >= 5", "bad": "x >= 20"},
}


def report_data() -> dict[str, Any]:
    """A school-bus report with every kind of finding (validated by the real model)."""
    piece = {"rule": "conjunct", "exact": True, "method": "2d-abstraction"}
    report = FeasibilityReport(
        verdict="infeasible",
        infeasible_ids=["s3", "s6"],
        marginal_ids=["s4"],
        inconclusive_ids=["s5"],
        summary="Infeasible: g3 is walled in; g1 is too far for step 10.",
        mission="school-bus",
        level=1,
        original="G[0,60](!o1 & !o2) & F[0,60] g3 & F[0,10] g1 & (r U[0,60] g2) & F[0,60] bad",
        start={"x": 9.5, "y": 0.5, "vx": 0.0, "vy": 0.0},
        subformulas=[
            {"id": "s1", "text": "G[0,60] !o1", "verdict": "feasible", "conclusive": False,
             "sentence": "s1 is feasible: staying at the start satisfies it.", **piece},
            {"id": "s2", "text": "G[0,60] !o2", "verdict": "feasible", "conclusive": False, **piece},
            {"id": "s3", "text": "F[0,60] g3", "verdict": "infeasible", "conclusive": True,
             "sentence": "s3 (F[0,60] g3) is infeasible: o2 and school block every way to g3.",
             "reasons": [
                 {"kind": "blocked_by", "regions": ["o2", "school"],
                  "message": "removing o2, school (together) would make it feasible"},
                 {"kind": "deadline", "earliest_step": 61, "lower_bound": True,
                  "message": "the earliest feasible deadline is at least step 61 (the window ends at step 60)"},
             ], **piece},
            {"id": "s4", "text": "F[0,10] g1", "verdict": "marginal", "conclusive": False,
             "sentence": "s4 (F[0,10] g1) is marginal: its grid value 0.010 lies inside the tolerance.",
             "reasons": [{"kind": "deadline", "never_within_steps": 120,
                          "message": "the target cannot be reached at any step up to 120"}],
             **piece},
            {"id": "s5", "text": "G[0,60] r", "verdict": "infeasible", "conclusive": False,
             "rule": "split_until", "exact": False, "method": "witness",
             "sentence": "s5 (G[0,60] r) is infeasible: the start already violates it."},
            {"id": "s6", "text": "F[0,60] bad", "verdict": "infeasible", "conclusive": True,
             "sentence": "s6 (F[0,60] bad) is infeasible: bad lies outside the workspace.",
             "reasons": [{"kind": "target_outside_workspace",
                          "message": "the target x >= 20 lies outside the workspace"}],
             **piece},
        ],
        parent_checks=[
            {"id": "s5", "parent_text": "r U[0,60] g2", "verdict": "feasible", "method": "4d-grid",
             "speaks_for_original": True,
             "sentence": "Its un-split parent r U[0,60] g2 is feasible: only the split made s5 infeasible."},
        ],
        lint=[
            {"code": "outside-workspace", "severity": "warning", "names": ["bad"],
             "message": "bad (x >= 20) lies outside the workspace x in [0, 10]",
             "fix": "use a region inside the map"},
            {"code": "shadowed-region", "severity": "info", "names": ["o1"], "message": "o1 shadows"},
        ],
        joint={"status": "infeasible", "conflict_ids": ["s1", "s2"], "minimal": True,
               "message": "s1 and s2 cannot hold together", "level": 1, "conclusive": True},
        grid={"position": {"shape": [101, 101]}},
        timings={"pieces_s": 1.0, "total_s": 1.5},
        report_id="r-0123456789",
    )  # fmt: skip
    return report.model_dump(mode="json")


# every promised field → the value of the fixture that must appear in the rendered text
EXPECTED: dict[str, list[str]] = {
    "verdict": ["**infeasible**"],
    "summary": ["g3 is walled in; g1 is too far for step 10."],
    "mission": ["school-bus"],
    "original": ["(r U[0,60] g2) & F[0,60] bad"],
    "infeasible_ids": ["Infeasible IDs: s3, s6"],
    "marginal_ids": ["Marginal IDs (numerically undecided on the grid): s4"],
    "inconclusive_ids": ["Inconclusive IDs", ": s5"],
    "subformulas[].id": ["- s3:", "- s4:", "- s5:", "- s6:", "- s1:", "- s2:"],
    "subformulas[].text": ["`F[0,60] g3`", "`F[0,10] g1`", "`G[0,60] r`", "`F[0,60] bad`"],
    "subformulas[].verdict": ["`F[0,60] g3` — infeasible", "`F[0,10] g1` — marginal"],
    "subformulas[].sentence": ["o2 and school block every way to g3", "the start already violates"],
    "subformulas[].reasons[].message": ["lies outside the workspace", "(together) would make it"],
    "subformulas[].reasons[].regions": [
        "o2 (obstacle, box [4, 7, 6, 10], always)",
        "school (obstacle, box [7, 10, 6, 7], active steps 0-60 (08:30-09:00))",
    ],
    "subformulas[].reasons[].earliest_step": [
        "Earliest feasible deadline: at least step 61 (1830 s from the start, 09:00:30 on the "
        "mission clock); the spec's window ends at step 60"
    ],
    "subformulas[].reasons[].never_within_steps": ["No deadline up to step 120"],
    "parent_checks[].sentence": ["re-check for s5: `r U[0,60] g2` is feasible", "only the split"],
    "joint.conflict_ids": ["feasible one by one but not together: s1, s2"],
    "joint.message": ["s1 and s2 cannot hold together"],
    "lint[].message": ["bad (x >= 20) lies outside the workspace x in [0, 10]"],
    "lint[].fix": ["Fix: use a region inside the map", "1 info finding (shadowed-region)"],
    "report_id": ["report://r-0123456789"],
}


def test_prompts_feedback_render_every_promised_report_field() -> None:
    assert set(EXPECTED) == set(PROMISED_FIELDS)
    explain = explain_infeasibility_prompt(report_data(), command="Pick up at g1, g2, g3.")
    repair = repair_spec_prompt(json.dumps(SPEC), report_data())
    for text in (explain, repair):
        for field, values in EXPECTED.items():
            for value in values:
                assert value in text, f"{field}: {value!r} missing"
        assert "$" not in text.replace("$$", "")
        assert "Mission school-bus" in text and "g3: box [8, 9, 7, 8]" in text  # the map
    assert "Pick up at g1, g2, g3." in explain and "What would make it feasible" in explain
    assert json.dumps(SPEC) in repair and "ids_to_fix" not in repair
    assert "(s3, s6, s4, s5, s1, s2)" in repair  # what the corrected spec must address


def test_prompts_feedback_templates_interpolate_only_known_fields() -> None:
    fields = set(feedback_fields(report_data()))
    explain = template_fields("explain_infeasibility")
    repair = template_fields("repair_spec")
    assert explain <= fields and {"infeasible", "map", "report_ref", "command"} <= explain
    assert repair <= fields | {"spec_json", "time_unit"} and {"spec_json", "ids_to_fix"} <= repair


@pytest.mark.parametrize("missing", REQUIRED_FIELDS)
def test_prompts_feedback_refuse_a_report_without_a_required_field(missing: str) -> None:
    data = report_data()
    del data[missing]
    with pytest.raises(ReportError) as caught:
        explain_infeasibility_prompt(data)
    assert missing in str(caught.value) and "Fix:" in str(caught.value)


def test_prompts_feedback_refuse_bad_json_unknown_ids_and_pieces_without_ids() -> None:
    with pytest.raises(ReportError, match="not valid JSON"):
        explain_infeasibility_prompt('{"verdict": "infeasible",')
    data = report_data()
    data["infeasible_ids"] = ["s9"]
    with pytest.raises(ReportError, match="s9"):
        explain_infeasibility_prompt(data)
    data = report_data()
    del data["subformulas"][2]["text"]
    with pytest.raises(ReportError, match=r"subformulas\[2\].*text"):
        repair_spec_prompt(SPEC, data)
    with pytest.raises(ReportError, match="stl_formula"):
        repair_spec_prompt({"atomic_predicates": {}}, report_data())


def test_prompts_feedback_work_without_a_loadable_map() -> None:
    data = report_data()
    data["mission"] = "my-own-field"
    text = explain_infeasibility_prompt(data)
    assert "the mission map is not available here" in text and "Infeasible IDs: s3, s6" in text
    assert "Blocked by: o2; school (" in text and "box [4, 7, 6, 10]" not in text


def test_server_results_trim_reports_but_keep_the_schema_and_link_the_record() -> None:
    data = report_data()
    trimmed = copy.deepcopy(data)
    omitted = trim_report(trimmed)
    FeasibilityReport.model_validate(trimmed)  # still the tool's outputSchema
    assert "grid" not in trimmed and trimmed["timings"] == {"total_s": 1.5}
    assert [d["code"] for d in trimmed["lint"]] == ["outside-workspace"]
    assert all("tolerance" not in p for p in trimmed["subformulas"])
    assert trimmed["infeasible_ids"] == data["infeasible_ids"] and omitted
    result = tool_result(FeasibilityReport.model_validate(data), trim=trim_report, detail=False)
    kinds = [c.type for c in result.content]
    assert kinds == ["text", "text", "resource_link"]
    assert result.content[-1].uri == "report://r-0123456789"  # type: ignore[union-attr]
    full = tool_result(FeasibilityReport.model_validate(data), trim=trim_report, detail=True)
    assert (full.structured_content or {})["grid"] == data["grid"]


@pytest.mark.anyio
@pytest.mark.e2e
@pytest.mark.timeout(180)
async def test_server_feedback_prompts_take_a_report_id_or_json(
    connect: Any, settings: Settings
) -> None:
    data = report_data()
    report_id = Store(settings.db_path).put("report", {**data, "report_id": None})
    async with connect() as session:
        prompts = {p.name: p for p in (await session.list_prompts()).prompts}
        by_id = await session.get_prompt("explain_infeasibility", {"report": report_id})
        by_uri = await session.get_prompt(
            "explain_infeasibility", {"report": f"report://{report_id}", "command": "Go."}
        )
        by_json = await session.get_prompt("explain_infeasibility", {"report": json.dumps(data)})
        repair = await session.get_prompt(
            "repair_spec", {"spec": json.dumps(SPEC), "report": report_id}
        )
        with pytest.raises(MCPError) as unknown:
            await session.get_prompt("explain_infeasibility", {"report": "r-doesnotexist"})
        broken = {k: v for k, v in data.items() if k != "subformulas"}
        with pytest.raises(MCPError) as lacking:
            await session.get_prompt("explain_infeasibility", {"report": json.dumps(broken)})
        with pytest.raises(MCPError) as moon:
            await session.get_prompt("translate_command", {"command": "Go.", "mission": "moon"})
    args = {p: {(a.name, a.required) for a in prompts[p].arguments or []} for p in prompts}
    assert args["explain_infeasibility"] == {
        ("report", True),
        ("command", False),
        ("mission", False),
    }
    assert args["repair_spec"] == {("spec", True), ("report", True), ("mission", False)}

    def text(result: Any) -> str:
        return str(result.messages[0].content.text)

    assert f"report://{report_id}" in text(by_id) and "Infeasible IDs: s3, s6" in text(by_id)
    assert "Go." in text(by_uri) and "Infeasible IDs: s3, s6" in text(by_json)
    assert "```json" in text(repair) and json.dumps(SPEC) in text(repair)
    assert "no stored report 'r-doesnotexist'" in str(unknown.value)
    assert "subformulas" in str(lacking.value) and "Fix:" in str(lacking.value)
    assert "school-bus" in str(moon.value)  # the bundled names, not "Error rendering prompt"


def test_prompts_feedback_explain_a_conflict_that_only_the_joint_check_sees() -> None:
    data = report_data()
    data.update(infeasible_ids=[], marginal_ids=[], inconclusive_ids=[], parent_checks=[])
    text = explain_infeasibility_prompt(data)
    assert "(no piece alone; the pieces in the joint conflict below cannot hold together)" in text
    assert "feasible one by one but not together: s1, s2 (a minimal conflicting set)" in text
    assert "- s1: `G[0,60] !o1` — feasible (in the conflict)" in text
