"""The ``stl-preflight`` command line (also ``python -m stl_preflight``), one module per idea:

* ``parser``   every subcommand and option, with its help;
* ``codes``    the exit statuses (feasible / failed / error / infeasible / undecided);
* ``main``     ``main()``: settings from the flags, quiet logging, errors as one line,
  a closed stdout (``| head``) without a traceback;
* ``tools``    ``decompose``, ``check``, ``plan``: the tools in-process, rendered as tables;
* ``fly``      ``fly PLAN_ID``: the flight gates, a terminal confirmation, the approval code
  of a real vehicle, waiting for the landing (Ctrl-C aborts the flight).

``serve`` hands over to ``server.transport``; ``demo`` and ``agent`` to ``clients``.
"""

from stl_preflight.cli.main import main

__all__ = ["main"]
