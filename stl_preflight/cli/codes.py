"""The exit statuses of ``stl-preflight``: one per kind of answer, so scripts can branch.

A script that runs ``stl-preflight check spec.json -m corridor`` learns the verdict from
the status alone; ``EXIT_ERROR`` (bad input, a refusal: nothing was done) is never a
verdict. ``pieces_feasible`` counts as undecided: every piece is feasible on its own,
which is necessary but not sufficient for the whole spec (no witness plan was found).
"""

from __future__ import annotations

EXIT_OK = 0  # check: feasible (a witness plan); plan: a verified plan; fly: flown, spec satisfied
EXIT_FAILED = 1  # ran, but did not end well: flown and violated or not completed; demo, agent
EXIT_ERROR = 2  # an error or a refusal (bad spec or mission, gates, not confirmed): nothing done
EXIT_INFEASIBLE = 3  # check: infeasible (proven); plan: infeasible
EXIT_UNDECIDED = 4  # check: marginal or pieces_feasible; plan: no plan within the limits
EXIT_BROKEN_PIPE = 141  # the reader of stdout went away (``| head``): 128 + SIGPIPE

VERDICT_EXIT = {
    "feasible": EXIT_OK,
    "infeasible": EXIT_INFEASIBLE,
    "marginal": EXIT_UNDECIDED,
    "pieces_feasible": EXIT_UNDECIDED,
}
PLAN_EXIT = {
    "planned": EXIT_OK,
    "infeasible": EXIT_INFEASIBLE,
    "no_plan": EXIT_UNDECIDED,
    "timeout": EXIT_UNDECIDED,
    "error": EXIT_FAILED,
}

EPILOG = """\
exit status:
  0  success; check: feasible (a plan satisfies the spec); plan: a verified plan was
     stored; fly: flown and the post-flight check satisfied
  1  ran but did not end well: a flight that violated the spec or did not complete, a
     demo story that did not end as expected, an agent stopped by --max-turns
  2  error or refusal, nothing was done: bad spec/mission/arguments, a flight gate, a
     flight not confirmed
  3  infeasible: check proved the spec cannot be satisfied; plan: infeasible
  4  undecided: check says marginal or pieces_feasible (each piece alone is feasible,
     no joint plan yet); plan: no plan within the time limit
  141  the reader of stdout went away (e.g. `| head`): ended quietly, no traceback
"""
