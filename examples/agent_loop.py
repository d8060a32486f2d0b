"""Drive stl-preflight with Claude from your own code: the agent loop in a dozen lines.

    export ANTHROPIC_API_KEY=sk-ant-...        # and optionally STL_PREFLIGHT_MODEL
    .venv/bin/python examples/agent_loop.py "Visit g1 and g2, then come back." school-bus

The same as ``stl-preflight agent "COMMAND" --mission M``. The loop starts the server over
stdio, gives the model the server's tools and the translate_command prompt, and runs
translate → decompose_stl → check_feasibility → feedback, or plan_mission →
execute_on_drone (built-in simulator only) until the model answers.
"""

from __future__ import annotations

import sys

import anyio

from stl_preflight.clients.agent import anthropic_client, run_agent, server_session


async def main(command: str, mission: str) -> None:
    client = anthropic_client()  # a clear error if ANTHROPIC_API_KEY is not set
    async with server_session() as session:
        run = await run_agent(session, command, mission, client=client, log=print)
    for call in run.tool_calls:
        print(f"{call.name}: {'error' if call.is_error else 'ok'}")
    print(run.answer)


if __name__ == "__main__":
    command = sys.argv[1] if len(sys.argv) > 1 else "Pick up at g1, g2 and g3; back by 9:00."
    anyio.run(main, command, sys.argv[2] if len(sys.argv) > 2 else "school-bus")
