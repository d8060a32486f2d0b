"""The position relaxation of a piece that reads velocities: a cheap, sound "infeasible".

A piece such as ``F[0,2](goal & |vx| <= 0.3 & |vy| <= 0.3)`` goes to the 4-D grid because it
reads velocities. But if the vehicle cannot even *be in* ``goal`` by step 2, whatever its
velocity, it is infeasible, and that is a position question the exact shortest-path method
of the 2-D abstraction answers in milliseconds.

**The relaxation** ``relax(g)`` replaces every part of ``g`` that reads a velocity by
``true``: a predicate or a named state formula over ``vx``/``vy``/``vz`` (alone or mixed
with positions), or a negated state formula that does; ``And`` keeps its other arguments,
``Or`` with a ``true`` argument is ``true``; the temporal operators keep their windows.

**Why it is weaker.** ``g`` is in negation normal form (``tubes.nnf``: ``Not`` only directly
above state formulas), so every replaced part occurs with positive polarity, and ``∧``,
``∨``, ``F``, ``G``, ``U`` (both sides) are monotone: making a part true can only make the
whole true more often. Every trajectory that satisfies ``g`` satisfies ``relax(g)``; so

    relax(g) infeasible (no trajectory satisfies it)  ⇒  g infeasible.

``relax(g)`` reads positions only, so its infeasibility comes from the abstraction (sound:
``abstraction.py``). Only ``infeasible`` is taken from it; a feasible relaxation says
nothing about ``g`` (the caller goes on to the 4-D grid).
"""

from __future__ import annotations

from stl_preflight.stl.ast import (
    Always,
    And,
    BoolConst,
    Eventually,
    Formula,
    Or,
    Ref,
    Until,
    is_temporal_free,
    state_vars,
)

VELOCITIES = frozenset({"vx", "vy", "vz"})

_TRUE = BoolConst(True)


def reads_velocity(f: Formula) -> bool:
    return bool(state_vars(f) & VELOCITIES)


def relax(g: Formula) -> Formula:
    """``g`` with every velocity-reading part made ``true`` (module doc); ``g`` in NNF."""
    if not reads_velocity(g):
        return g
    if isinstance(g, And):
        args = tuple(a for a in (relax(a) for a in g.args) if a != _TRUE)
        return _TRUE if not args else args[0] if len(args) == 1 else And(args)
    if isinstance(g, Or):
        args = tuple(relax(a) for a in g.args)
        return _TRUE if _TRUE in args else Or(args)
    if isinstance(g, Ref) and not is_temporal_free(g.body):
        return relax(g.body)
    if isinstance(g, (Always, Eventually)):
        inner = relax(g.arg)
        if inner == _TRUE:
            return _TRUE  # true is weaker than F/G true (an empty F window is false)
        return type(g)(g.interval, inner)
    if isinstance(g, Until):
        return Until(g.interval, relax(g.left), relax(g.right))
    return _TRUE  # a predicate, a named state formula or a negated state formula
