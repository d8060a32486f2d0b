"""Terminal renderings and rounded results: numbers as the solver justifies them, text uncut."""

from __future__ import annotations

import math

from pydantic import BaseModel

from stl_preflight.clients.tables import lint_lines, num, verdict_table
from stl_preflight.jsonsafe import rounded
from stl_preflight.server.results import tool_result


def test_num_drops_float_noise_and_spells_infinities() -> None:
    assert num(0.04999999999999982) == "0.05"
    assert num(20.499) == "20.499" and num(-4.5, 2) == "-4.5"
    assert num(math.inf) == "inf" and num(-math.inf) == "-inf" and num(None) == "-"
    assert num("-Infinity") == "-Infinity"  # the JSON token passes through


def test_rounded_keeps_structure_tokens_and_large_values() -> None:
    data = {"robustness": 0.04999999999999982, "t": 1766000000.123456789, "n": 3,
            "ok": True, "inf": "Infinity", "xs": [0.1 + 0.2, math.inf]}  # fmt: skip
    out = rounded(data)
    assert out["robustness"] == 0.05 and out["n"] == 3 and out["ok"] is True
    assert abs(out["t"] - 1766000000.123457) < 1e-6  # decimal places, not significant digits
    assert out["inf"] == "Infinity" and out["xs"] == [0.3, math.inf]


def test_structured_tool_results_are_rounded() -> None:
    class Result(BaseModel):
        robustness: float
        waypoints: list[float]

    result = tool_result(Result(robustness=0.04999999999999982, waypoints=[0.1 + 0.2]))
    assert result.structured_content == {"robustness": 0.05, "waypoints": [0.3]}


def test_verdict_table_keeps_the_reason_and_the_lint_fix_whole() -> None:
    reason = "s1 (F[0,5] g1) is infeasible: " + "g1 cannot be reached before step 10; " * 5
    fix = "move the predicate off the boundary: " + "use x >= 3.2 & x <= 3.3 instead; " * 5
    report = {
        "mission": "half-plane", "level": 1, "original": "F[0,5] g1", "verdict": "infeasible",
        "infeasible_ids": ["s1"], "report_id": "r-1",
        "subformulas": [{"id": "s1", "verdict": "infeasible", "conclusive": True,
                         "margin": -4.499999999999, "sentence": reason}],
        "lint": [{"severity": "warning", "code": "zero-area", "message": "x == 3.25 has no area",
                  "names": ["on_line"], "fix": fix}],
    }  # fmt: skip
    text = verdict_table(report)
    assert len(reason) > 100 and len(fix) > 100
    assert reason.strip() in text and f"fix: {fix.strip()}" in text
    assert " -4.5 " in text and "verdict: infeasible; infeasible IDs: s1; report r-1" in text
    assert lint_lines(report["lint"], skip_info=True) == lint_lines(report["lint"])
