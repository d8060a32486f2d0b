# Expected failures of the MCP conformance suite (@modelcontextprotocol/conformance, pinned
# in .ci/conformance) against `stl-preflight serve --transport http`, for both runs: the
# active suite and `--requirements 2026-07-28`. The suite fails the run on any failure not
# listed here AND on any entry listed here that passes (so this list cannot go stale).
# Each group says why; the README's "Protocol conformance" repeats it for users.
server:
  # 1. Fixture scenarios: they call tools, prompts and resources of the suite's reference
  #    "everything" server (test_simple_prompt, test://static-text, test_image_content,
  #    a tool that samples, logs, elicits or reports progress on demand, ...). A production
  #    server does not carry test fixtures; our own equivalents are tested in tests/server/.
  - prompts-get-simple
  - prompts-get-with-args
  - prompts-get-embedded-resource
  - prompts-get-with-image
  - resources-read-text
  - resources-read-binary
  - resources-templates-read
  - tools-call-image
  - tools-call-audio
  - tools-call-embedded-resource
  - tools-call-mixed-content
  - tools-call-with-progress
  - tools-call-with-logging
  - tools-call-sampling
  - tools-call-elicitation
  - elicitation-sep1034-defaults
  - elicitation-sep1330-enums
  - json-schema-2020-12
  - http-custom-header-server-validation
  - input-required-result-basic-elicitation
  - input-required-result-basic-sampling
  - input-required-result-basic-list-roots
  - input-required-result-request-state
  - input-required-result-multiple-input-requests
  - input-required-result-multi-round
  - input-required-result-missing-input-response
  - input-required-result-non-tool-request
  - input-required-result-result-type
  - input-required-result-tampered-state
  - input-required-result-capability-check
  - input-required-result-validate-input
  - server-stateless:sep-2575-missing-capability-http-400
  # 2. Optional capabilities this server does not declare: logging/setLevel (removed in
  #    2026-07-28; the server logs to stderr) and resource subscriptions (its resources
  #    are immutable records and bundled files).
  - logging-set-level
  - resources-subscribe
  - resources-unsubscribe
  # 3. list_changed on the subscription stream is a SHOULD for servers whose lists change;
  #    ours are fixed at start-up (the suite mutates them through a fixture tool).
  - server-stateless:sep-2575-server-sends-prompts-list-changed-on-subscription
  - server-stateless:sep-2575-server-sends-tools-list-changed-on-subscription
  # 4. Unknown tool: answered as a tool result with isError and the names of the tools
  #    (what an LLM can act on, tests/server/test_server_edge.py), not a JSON-RPC error.
  - server-stateless:sep-2575-server-rejects-undeclared-capability
  # 5. The Tasks extension (io.modelcontextprotocol/tasks, SEP-2663; an extension, not
  #    scored for 2026-07-28) is implemented for plan_mission and execute_on_drone
  #    (server/tasks.py, tests/server/test_server_tasks*.py), but these scenarios drive the
  #    suite's reference-server task fixtures (tools that elicit, sample, or require a
  #    task), which a production server does not carry. Not re-run when Tasks landed (no
  #    Node on that machine): the next .ci/run says whether any now passes (then drop it).
  - tasks-lifecycle
  - tasks-capability-negotiation
  - tasks-wire-fields
  - tasks-request-state-removal
  - tasks-mrtr-input
  - tasks-request-headers
  - tasks-dispatch-and-envelope
  - tasks-required-task-error
  - tasks-mrtr-composition
