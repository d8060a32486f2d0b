"""Test and benchmark support that is not part of the package (not in the wheel).

* ``scenarios``: stlpy's six benchmark scenarios as our missions and specs;
* ``stlpy_bridge``: our formulas and problems in stlpy's terms (robustness and its MICP).

Both are used by ``bench/planning.py`` and, as oracles, by ``tests/plan/``. Import them as
``from _support import scenarios`` with ``bench/`` on ``sys.path``: a script run as
``python bench/planning.py`` from the repo root has it there already; a test inserts it
(``sys.path.insert(0, <repo>/bench)``, as ``tests/server/test_server_fuzz.py`` does).
"""
