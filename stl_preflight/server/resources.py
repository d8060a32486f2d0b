"""The MCP resources: bundled missions (YAML), the mission schema, and stored records.

``mission://{name}`` (and one listed resource per bundled mission), ``schema://mission``,
and the records tool results link to: ``plan://{plan_id}``, ``report://{report_id}``,
``flight://{flight_id}`` (JSON; an unknown ID is a resource-not-found error).
"""

from __future__ import annotations

import json
from collections.abc import Callable

import yaml
from mcp.server.mcpserver import MCPServer
from mcp.server.mcpserver.exceptions import ResourceError, ResourceNotFoundError

from stl_preflight.errors import NotFoundError, PreflightError
from stl_preflight.server.arguments import excerpt
from stl_preflight.store import Store


def register_resources(server: MCPServer, store: Store) -> None:
    """Add the mission, schema, plan, report and flight resources to ``server``."""
    from stl_preflight.mission.loader import (
        bundled_names,
        dump_mission,
        load_mission,
        mission_schema,
    )

    def mission_yaml(name: str) -> str:
        canonical = name.strip().lower().replace("_", "-")
        if canonical not in bundled_names():
            raise ResourceNotFoundError(
                f"no bundled mission {name!r}; the bundled missions are: {', '.join(bundled_names())}"
            )
        return yaml.safe_dump(
            dump_mission(load_mission(canonical)), sort_keys=False, allow_unicode=True
        )

    server.resource(
        "mission://{name}",
        name="mission",
        description="A bundled mission in the mission format (YAML).",
        mime_type="application/yaml",
    )(mission_yaml)

    def bundled_yaml(name: str) -> Callable[[], str]:
        def read() -> str:
            return mission_yaml(name)

        read.__name__ = f"mission_{name.replace('-', '_')}"
        return read

    for bundled in bundled_names():
        server.resource(
            f"mission://{bundled}",
            name=f"mission {bundled}",
            description=f"The bundled mission {bundled} (YAML).",
            mime_type="application/yaml",
        )(bundled_yaml(bundled))

    def schema() -> str:
        return json.dumps(mission_schema(), indent=2)

    server.resource(
        "schema://mission",
        name="mission schema",
        description="JSON schema of the mission format (tool argument `mission` as an object).",
        mime_type="application/schema+json",
    )(schema)

    def record(kind: str, record_id: str) -> str:
        try:
            body = store.get(kind, record_id)
        except NotFoundError as exc:
            # Not the store's message: on a shared server it would list other clients' IDs.
            raise ResourceNotFoundError(
                f"no {kind} with id {excerpt(record_id)}\nFix: use an id returned by an earlier "
                "call on this server"
            ) from exc
        except PreflightError as exc:  # a record that fails its signature (store.py), a busy store
            raise ResourceError(str(exc)) from exc
        return json.dumps(body, indent=2, sort_keys=True)

    def plan(plan_id: str) -> str:
        return record("plan", plan_id)

    def report(report_id: str) -> str:
        return record("report", report_id)

    def flight(flight_id: str) -> str:
        body = json.loads(record("flight", flight_id))
        body["telemetry_samples"] = len(store.telemetry(flight_id))
        return json.dumps(body, indent=2, sort_keys=True)

    for uri, fn, what in (
        (
            "plan://{plan_id}",
            plan,
            "A stored plan: spec, mission, waypoints, robustness, solver stats.",
        ),
        ("report://{report_id}", report, "A stored feasibility report."),
        (
            "flight://{flight_id}",
            flight,
            "A stored flight: plan_id, backend, status, post-flight check.",
        ),
    ):
        server.resource(
            uri, name=uri.split(":")[0], description=what, mime_type="application/json"
        )(fn)
