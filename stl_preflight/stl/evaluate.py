"""Evaluate expressions and predicates on numpy values (one code path for the monitor, the lint and the grids).

Robustness over a trajectory (:mod:`stl_preflight.stl.robustness`), implicit surfaces on
a reachability grid (:mod:`stl_preflight.reach.surfaces`) and set masks over a map all
read a predicate the same way:

    lhs <= rhs, lhs < rhs  →  rhs − lhs
    lhs >= rhs, lhs > rhs  →  lhs − rhs
    lhs == rhs             →  −|lhs − rhs|

Values are arrays of any (broadcastable) shape or plain floats. Division by zero and
overflow give ±inf/nan quietly; callers decide how to clip. A variable missing from
``values`` is reported through ``missing(name)``, which returns the exception to raise
(each caller knows what the variable should have been).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from stl_preflight.stl.ast import Expr, Neg, Num, Predicate, Var

Value = np.ndarray | float
Missing = Callable[[str], Exception]


def eval_expr(expr: Expr, values: Mapping[str, Any], missing: Missing) -> Value:
    """The value of ``expr`` with state variables taken from ``values``."""
    if isinstance(expr, Num):
        return float(expr.value)
    if isinstance(expr, Var):
        if expr.name not in values:
            raise missing(expr.name)
        value: Value = values[expr.name]
        return value
    if isinstance(expr, Neg):
        return -eval_expr(expr.arg, values, missing)
    left = eval_expr(expr.left, values, missing)
    right = eval_expr(expr.right, values, missing)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        if expr.op == "+":
            return left + right
        if expr.op == "-":
            return left - right
        if expr.op == "*":
            return left * right
        if expr.op == "/":
            return np.divide(left, right)
        return np.power(left, right)


def predicate_margin(p: Predicate, values: Mapping[str, Any], missing: Missing) -> Value:
    """The robustness of one predicate (see the module docstring)."""
    lhs = eval_expr(p.lhs, values, missing)
    rhs = eval_expr(p.rhs, values, missing)
    with np.errstate(invalid="ignore", over="ignore"):
        if p.op in ("<=", "<"):
            return rhs - lhs
        if p.op in (">=", ">"):
            return lhs - rhs
        return -np.abs(lhs - rhs)
