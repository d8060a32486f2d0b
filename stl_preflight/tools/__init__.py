"""The tools as plain functions over pydantic models (transport-agnostic).

The MCP server (``stl_preflight.server``), the CLI and the tests call the same functions:

* ``decompose.decompose_stl``          spec → subformulas with stable IDs, rules, exactness
* ``missions.list_missions``           the bundled missions
* ``missions.describe_mission``        a mission: object, text summary, map PNG
* ``feasibility.check_feasibility``    reachability verdicts per subformula (imports JAX)
* ``planning.plan_mission``            a verified MILP trajectory with a plan_id
* ``execute.execute_on_drone``         fly a verified plan; ``flight_status``, ``abort_flight``

Nothing is imported here, so that ``import stl_preflight.tools.decompose`` stays cheap;
the heavy tools import their solvers inside the call.
"""
