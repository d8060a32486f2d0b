"""MILP planning: a trajectory that satisfies an STL spec, verified before it is stored.

Modules in pipeline order (one ``plan_mission`` call runs them top to bottom):

* ``planner``      entry point: plan a conjunction of pieces on a mission, check the plan
  with the monitor on the original spec (continuous path), store it; ``joint`` plans all
  pieces of a decomposition together for ``check_feasibility``
* ``nnf``          STL → negation normal form over planning steps, hash-consed
* ``problem``      one MILP: vehicle, bounds, map obstacles, STL pieces, objective
* ``dynamics``     exact zero-order-hold discretisation of the vehicle model
* ``limits``       norm speed and acceleration bounds as inscribed polygons
* ``path``         the continuous path between samples (Bernstein control points)
* ``encode``       NNF → sparse MILP rows, vectorised over time; ``bigm`` tight big-M
  constants, ``hull`` the convex-hull encoding of "in one of these boxes", ``rbound``
  robustness ceilings, ``nonlinear`` inner polygons of quadratic predicates
* ``budget``       the MILP's size, estimated before anything is allocated
* ``model``        the MILP container (``A x`` rows, column bounds, integrality)
* ``guide``        a first plan from a 2-D guide path (``visibility``: the exact shortest
  path among the obstacle boxes) that fixes each step's obstacle face: a checked MIP start
* ``solve``        solver choice and the two-phase solve; ``solve_highs``, ``solve_gurobi``
  the backends; ``solution`` what a solve returns
* ``pictures``     PNGs of planned trajectories on the map

stlpy's scenarios and the stlpy bridge used as oracles live in ``bench/_support/``.
"""
