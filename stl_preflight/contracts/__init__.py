"""Result models that more than one sibling layer reads: one definition, no dicts.

``reach`` and ``plan`` may not import each other (``tests/test_layers.py``), yet the joint
check is computed in ``plan`` and carried in ``reach``'s report; a stored ``plan`` record
is written by ``plan`` and read by ``vehicle``. Their models live here, a
leaf that imports only pydantic, so every layer can import them.

* :mod:`.joint` — ``JointResult`` (one joint check), ``JointCheck`` (the report's ``joint``
  field: a result with its level, whether it speaks for the original spec, and the exact
  level-0 re-check).
* :mod:`.plan_record` — ``PlanRecord``, the fields of a stored ``plan`` record.
"""

from stl_preflight.contracts.joint import JointCheck, JointRecheck, JointResult, JointStatus
from stl_preflight.contracts.plan_record import PlanRecord

__all__ = ["JointCheck", "JointRecheck", "JointResult", "JointStatus", "PlanRecord"]
