"""Hamilton-Jacobi feasibility: is each piece of a decomposed spec satisfiable from the start?

Modules in pipeline order (one ``check_feasibility`` call runs them top to bottom):

* ``run``          ``FeasibilityRun``: the pieces of one call, their parents, the overall verdict
* ``abstraction``  which model checks a piece (2-D speed-limited abstraction or the 4-D vehicle)
* ``grids``, ``dynamics``  the state grid from the workspace; hj_reachability dynamics
* ``budget``       refuse a grid or horizon that is too big, before solving
* ``check``        one piece: state formula, witness, exact method, grid tube; ``Outcome``
* ``exact``, ``paths``, ``polygons``  the exact shortest-path method (single integrator)
* ``tubes``        STL shapes as backward reachable tubes with time-windowed obstacles
* ``surfaces``     state formulas as implicit surfaces (``h = -rho``)
* ``solver``       the HJ solve (chunked, compiled once, early stop); ``cache`` its results
* ``verdicts``     grid value → feasible / infeasible / marginal, with the tolerance band
* ``reasons``, ``explain``  why an infeasible piece is: targets, blocking regions, deadlines
* ``sentences``    one sentence per piece; ``report`` the pydantic report models
* ``pictures``     the tube pictures of a report; ``progress`` the call's progress events

Only this package imports JAX and hj_reachability (``tests/test_layers.py``).
"""
