"""Inner polyhedral approximations of quadratic predicates (for the MILP only).

A predicate whose ``lhs − rhs`` is a quadratic polynomial in one or two state variables,
``h(v) = vᵀQv + qᵀv + k`` with ``Q`` definite, describes an ellipse (``h <= 0``, ``Q ≻ 0``)
or the outside of one (``Q ≺ 0``). With the robustness margin ``m`` the planner needs
``h(v) <= −m`` (the monitor's robustness of ``h <= 0`` is ``−h``). Writing
``h(v) = (v−c)ᵀQ(v−c) − R'`` the set is ``(v−c)ᵀQ(v−c) <= R' − m``; with
``Q = V diag(λ) Vᵀ`` and ``u = diag(√λ) Vᵀ (v − c)`` it is the disc ``|u| <= ρ``.

* inside a disc → the regular ``K``-gon *inscribed* in it (vertices on the circle):
  ``n_k·u <= ρ cos(π/K)`` for ``n_k = (cos 2πk/K, sin 2πk/K)``, a conjunction;
* outside a disc → outside the ``K``-gon *circumscribed* about it: ``∨_k n_k·u >= ρ``.

Both are subsets of the true set, so a plan of the approximation satisfies the predicate
(with its margin). In one variable the set is an interval (or the outside of one): exact.
Anything else (indefinite ``Q``, degree > 2, three or more variables, division by a
variable) raises :class:`SolverError` naming the predicate.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from stl_preflight.errors import SolverError
from stl_preflight.stl.ast import BinOp, Expr, Neg, Num, Predicate, Var

K_SIDES = 16

Poly = dict[tuple[str, ...], float]


@dataclass(frozen=True)
class Approximation:
    """``kind``: ``inside`` (conjunction of half-planes), ``outside`` (disjunction),
    ``all`` / ``empty`` (the margin-shrunk set is everything / nothing).
    ``halfplanes``: ``(((state index, coef), ...), b)`` meaning ``Σ coef·state <= b``."""

    kind: str
    halfplanes: tuple[tuple[tuple[tuple[int, float], ...], float], ...]
    exact: bool
    note: str


def _mul(a: Poly, b: Poly) -> Poly:
    out: Poly = {}
    for ma, ca in a.items():
        for mb, cb in b.items():
            m = tuple(sorted(ma + mb))
            out[m] = out.get(m, 0.0) + ca * cb
    return {m: c for m, c in out.items() if c != 0.0}


def poly(expr: Expr) -> Poly | None:
    """``expr`` as a polynomial ``{monomial: coefficient}``, or None if it is not one."""
    if isinstance(expr, Num):
        return {(): float(expr.value)} if expr.value != 0 else {}
    if isinstance(expr, Var):
        return {(expr.name,): 1.0}
    if isinstance(expr, Neg):
        inner = poly(expr.arg)
        return None if inner is None else {m: -c for m, c in inner.items()}
    left, right = poly(expr.left), poly(expr.right)
    if left is None or right is None:
        return None
    if expr.op in "+-":
        sign = 1.0 if expr.op == "+" else -1.0
        out = dict(left)
        for m, c in right.items():
            out[m] = out.get(m, 0.0) + sign * c
        return {m: c for m, c in out.items() if c != 0.0}
    if expr.op == "*":
        return _mul(left, right)
    if expr.op == "/":
        if any(m for m in right) or not right:
            return None
        d = right[()]
        return {m: c / d for m, c in left.items()}
    # "^": a non-negative integer constant exponent
    if any(m for m in right):
        return None
    e = right.get((), 0.0)
    if e < 0 or e != int(e) or e > 4:
        return None
    out_p: Poly = {(): 1.0}
    for _ in range(int(e)):
        out_p = _mul(out_p, left)
    return out_p


def _refuse(p: Predicate, why: str) -> SolverError:
    return SolverError(
        f"the MILP planner cannot encode the nonlinear predicate {_text(p)!r}: {why}",
        fix="write it with linear comparisons (e.g. a box 'x >= 1 & x <= 4'), or as a "
        "disc/ellipse 'a*(x-cx)^2 + b*(y-cy)^2 <= r' in at most two state variables",
        code="nonlinear_predicate",
    )


def _text(p: Predicate) -> str:
    from stl_preflight.stl.printer import to_text

    return to_text(p)


def approximate(
    p: Predicate, neg: bool, state_names: Sequence[str], margin: float
) -> Approximation:
    """The inner approximation of ``p`` (or of ``¬p`` when ``neg``) with margin ``margin``."""
    g = poly(BinOp("-", p.lhs, p.rhs))
    if g is None:
        raise _refuse(p, "it is not a polynomial of degree <= 2")
    if p.op == "==":
        raise _refuse(p, "a nonlinear equality has no interior to plan in")
    # canonical h(v) <= 0 with robustness −h
    le = p.op in ("<=", "<")
    sign = 1.0 if le != neg else -1.0
    h = {m: sign * c for m, c in g.items()}
    if any(len(m) > 2 for m in h):
        raise _refuse(p, "its degree is above 2")
    names = sorted({v for m in h for v in m})
    for v in names:
        if v not in state_names:
            raise _refuse(p, f"{v!r} is not a state variable ({', '.join(state_names)})")
    if len(names) > 2:
        raise _refuse(p, "it reads more than two state variables")
    d = len(names)
    pos = {v: i for i, v in enumerate(names)}
    q = np.zeros((d, d))
    lin = np.zeros(d)
    k = h.get((), 0.0)
    for m, c in h.items():
        if len(m) == 2:
            i, j = pos[m[0]], pos[m[1]]
            if i == j:
                q[i, i] += c
            else:
                q[i, j] += c / 2
                q[j, i] += c / 2
        elif len(m) == 1:
            lin[pos[m[0]]] += c
    lam, vecs = np.linalg.eigh(q) if d else (np.zeros(0), np.zeros((0, 0)))
    if d == 0 or np.all(np.abs(lam) < 1e-12):
        raise _refuse(
            p, "it is linear after expansion with a zero quadratic part; write it linearly"
        )
    if np.all(lam > 1e-12):
        inside = True
    elif np.all(lam < -1e-12):
        inside = False
        q, lin, k = -q, -lin, -k  # h <= -m  ⇔  −h >= m
    else:
        raise _refuse(
            p, "its quadratic form is indefinite or degenerate (not an ellipse or its outside)"
        )
    lam, vecs = np.linalg.eigh(q)
    centre = -0.5 * np.linalg.solve(q, lin)
    base = float(centre @ q @ centre - k)  # q-form of (v − c) compared against this
    # inside: (v−c)ᵀQ(v−c) <= base − m ; outside: (v−c)ᵀQ(v−c) >= base + m
    r2 = base - margin if inside else base + margin
    idx = [state_names.index(v) for v in names]
    text = _text(p)
    if inside and r2 < 0:
        return Approximation("empty", (), True, f"{text}: empty after the margin {margin}")
    if not inside and r2 <= 0:
        return Approximation("all", (), True, f"{text}: holds everywhere")
    rho = math.sqrt(max(r2, 0.0))
    t = np.diag(np.sqrt(lam)) @ vecs.T  # u = T (v − c)
    planes: list[tuple[tuple[tuple[int, float], ...], float]] = []
    if d == 1:
        directions = [np.array([1.0]), np.array([-1.0])]
        apothem = rho
        exact = True
    else:
        angles = [2 * math.pi * i / K_SIDES for i in range(K_SIDES)]
        directions = [np.array([math.cos(a), math.sin(a)]) for a in angles]
        apothem = rho * math.cos(math.pi / K_SIDES) if inside else rho
        exact = False
    for n in directions:
        a = n @ t  # n·u = a·(v − c)
        if inside:  # a·v <= apothem + a·c
            planes.append((tuple(zip(idx, a.tolist(), strict=True)), float(apothem + a @ centre)))
        else:  # a·v >= apothem + a·c  ⇔  −a·v <= −(apothem + a·c)
            planes.append(
                (tuple(zip(idx, (-a).tolist(), strict=True)), float(-(apothem + a @ centre)))
            )
    if exact:
        note = f"{text}: encoded exactly as an interval (margin {margin})"
    else:
        shape = "inscribed" if inside else "circumscribed"
        note = (
            f"{text}: planned on an {shape} {K_SIDES}-gon (inner approximation, conservative "
            f"for the plan; margin {margin} built in)"
        )
    return Approximation("inside" if inside else "outside", tuple(planes), exact, note)
