"""The shared result models (``stl_preflight.contracts``) keep the JSON the tools returned as
dicts before they were typed (issue 17): same keys, same values, Literals in the schema."""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from stl_preflight.contracts import JointCheck, JointRecheck, JointResult
from stl_preflight.reach.report import FeasibilityReport

#: The keys of ``report.joint`` when it was ``dict(JointResult.model_dump(), level=…,
#: conclusive=…, [exact_recheck=…])`` (tools/feasibility.py before the contracts).
RESULT_KEYS = {"status", "plan_id", "conflict_ids", "minimal", "message", "robustness",
               "time_s", "solves", "notes"}  # fmt: skip


def test_joint_check_has_the_dict_shape_it_replaced() -> None:
    result = JointResult(status="infeasible", conflict_ids=["s1", "s2"], message="no")
    joint = JointCheck(**result.model_dump(), level=2, conclusive=False)
    assert set(joint.model_dump(mode="json")) == RESULT_KEYS | {"level", "conclusive"}
    recheck = JointRecheck(
        **result.model_dump(exclude={"conflict_ids"}), conflict_texts=["F[0,5] a"]
    )
    dumped = joint.model_copy(update={"exact_recheck": recheck}).model_dump(mode="json")
    assert set(dumped["exact_recheck"]) == RESULT_KEYS - {"conflict_ids"} | {"conflict_texts"}
    assert set(dumped) == RESULT_KEYS | {"level", "conclusive", "exact_recheck"}
    assert dumped["conflict_ids"] == ["s1", "s2"] and dumped["level"] == 2


def test_joint_status_is_a_literal_in_the_tool_schema() -> None:
    with pytest.raises(ValidationError):
        JointResult(status="maybe", message="")  # type: ignore[arg-type]
    schema = FeasibilityReport.model_json_schema()
    check = schema["$defs"]["JointCheck"]
    assert check["properties"]["status"]["enum"] == ["feasible", "infeasible", "unknown"]
    assert {"level", "conclusive", "status", "message"} <= set(check["required"])


def test_joint_dumps_validate_against_the_report_schema() -> None:
    """What the tool sends (``mode="json"``) meets the outputSchema a client checks it with
    (jsonschema, not our models), with and without the level-0 re-check."""
    jsonschema = pytest.importorskip("jsonschema")
    schema = FeasibilityReport.model_json_schema(mode="serialization")
    check = {**schema["$defs"]["JointCheck"], "$defs": schema["$defs"]}
    result = JointResult(status="unknown", message="timed out", robustness=None)
    joint = JointCheck(**result.model_dump(), level=1, conclusive=False)
    recheck = JointRecheck(**result.model_dump(exclude={"conflict_ids"}), conflict_texts=[])
    for value in (joint, joint.model_copy(update={"exact_recheck": recheck})):
        jsonschema.validate(value.model_dump(mode="json"), check)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({**joint.model_dump(mode="json"), "status": "maybe"}, check)
