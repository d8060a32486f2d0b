"""The one progress-callback type every long-running room reports through.

``ProgressFn(done, total, message)``: ``done`` and ``total`` in the caller's unit (seconds
of a time budget for the planner, solver time for reachability, flight seconds for a
flight; ``total`` ``None`` when unknown), ``message`` one line for a person. The MCP
server bridges it to ``notifications/progress`` (``server/workers.py``); the CLI and the
tests pass plain functions. Defined here, at the package root beside ``errors.py`` and
``config.py``, so every layer can import it without importing another layer.
"""

from __future__ import annotations

from collections.abc import Callable

ProgressFn = Callable[[float, float | None, str], None]
