# The corridor mission in wind: a disturbance of up to 0.2 m/s^2 on the acceleration (a gust of
# 0.2 m/s on the simulator, WIND_TAU_S = 1 s) and 0.05 m of tracking error. Plans keep
# 0.05 + 0.05 + 0.2/4 = 0.15 m from every boundary and fly with |a| <= 1 - 1.27*0.2 = 0.75
# m/s^2, |v| <= 1 - 0.2*2/(2e) = 0.93 m/s (stl_preflight.mission.wind); the map, the
# examples and their verdicts are the calm mission's (the route has the room).
#
# In the spirit of the SFF paper's scenario 2 (an L-shaped pair of corridors).
#
# r1 = [0.5, 11.5] x [0.5, 4.5] (bottom), r2 = [7.5, 11.5] x [0.5, 9.5] (right side); they
# overlap in the junction [7.5, 11.5] x [0.5, 4.5]. O1 hangs from the top of r1, O2 juts in
# from the left of r2, O3 from its right; t1 is the junction's bottom-right corner, t2 the
# top-left corner of r2; g2 sits between t2 and O3 at the top of r2, above r1.
#
# Distances (vehicle at rest at S = (1.5, 2.5), |vx|, |vy| <= 1 m/s, |a| <= 1 m/s^2):
# S -> under O1 (gap y 0.5..2.5, 2 m) -> g1: ~4.5 m; g1 -> over t1 (gap y 2..4.5) -> gap
# right of O2 (x 9..11.5, 2.5 m) -> g2 from below (between t2 and O3, 2 m): ~8 m. The whole
# route, never touching t1 or t2, is ~12.5 m: 0.42 of what 30 s at 1 m/s allows.
name: corridor-windy
description: >-
  In wind (up to 0.2 m/s^2, tracking error 0.05 m).
  Two corridors forming an L: r1 runs left to right along the bottom, r2 runs up the
  right side; the vehicle must always stay inside r1 or r2. Reach goals g1 (in r1) and
  g2 (at the top of r2, outside r1) within T = 30 s, avoiding obstacles O1-O3. The
  restricted zones t1 and t2 may be entered only after g1 (resp. g2) has been reached.
workspace: {x: [0, 12], y: [0, 10]}
time_step_s: 1.0
horizon_steps: 30
vehicle: {model: double_integrator, max_speed: 1.0, max_accel: 1.0, disturbance: 0.2, tracking_error_m: 0.05}
start: {x: 1.5, y: 2.5}
regions:
  - {name: r1, box: [0.5, 11.5, 0.5, 4.5], role: area, description: horizontal corridor}
  - {name: r2, box: [7.5, 11.5, 0.5, 9.5], role: area, description: vertical corridor}
  - {name: O1, box: [3.5, 4.5, 2.5, 4.5], role: obstacle}
  - {name: O2, box: [7.5, 9.0, 5.0, 6.0], role: obstacle}
  - {name: O3, box: [10.5, 11.5, 7.0, 9.5], role: obstacle}
  - {name: g1, box: [5.5, 6.5, 2.0, 3.0], role: goal}
  - {name: g2, box: [9.0, 10.0, 7.5, 8.5], role: goal, description: "inside r2, disjoint from r1"}
  - {name: t1, box: [9.5, 11.5, 0.5, 2.0], role: zone, description: enter only after g1}
  - {name: t2, box: [7.5, 8.5, 7.5, 9.5], role: zone, description: enter only after g2}
examples:
  - name: correct
    command: >-
      Within 30 seconds, visit g1 and g2. Always stay inside corridor r1 or r2, keep away
      from O1, O2 and O3, don't enter t1 before you've been to g1, and don't enter t2
      before you've been to g2.
    spec:
      STL_formula: "G[0,30](r1 | r2) & G[0,30](!O1 & !O2 & !O3) & (!t1 U[0,30] g1) & (!t2 U[0,30] g2)"
      atomic_predicates: {}
    expected: feasible
    note: >-
      Feasible with margin, also after the level-1 rewrite (!t U g -> G !t & F g): the
      route S -> g1 -> g2 of ~12.5 m never touches t1 or t2 and keeps about 1 m from the
      obstacle edges it passes. The until already demands g1 and g2, so no separate
      F g1 / F g2 is needed (after decomposition they would be duplicates anyway).
      check_feasibility says pieces_feasible; a plan makes it feasible.
  - name: g2-in-r1
    command: >-
      Within 30 seconds go to g1 without entering t1 first, and reach g2 while you are
      still in corridor r1; stay in the corridors and avoid the obstacles.
    spec:
      STL_formula: "G[0,30](r1 | r2) & G[0,30](!O1 & !O2 & !O3) & (!t1 U[0,30] g1) & F[0,30](g2 & r1)"
      atomic_predicates: {}
    expected: infeasible
    note: >-
      g2 lies in r2 above r1 (y >= 7.5 > 4.5): g2 & r1 is empty, so exactly the piece
      F[0,30](g2 & r1) is infeasible (lint: empty-target).
  - name: llm-style
    command: Hit g1 and then g2 in under half a minute, staying in the corridors and off the obstacles; t1 and t2 are off-limits until their goal is done.
    spec:
      STL_formula: "always[0,30] (r1 or r2) and always[0,30] not (O1 or O2 or O3) and (not t1 until[0,30] g1) and (not t2 until[0,30] g2)"
      atomic_predicates:
        r1: "0.5 <= x <= 11.5 & 0.5 <= y <= 4.5"
        r2: "7.5 <= x <= 11.5 & 0.5 <= y <= 9.5"
        g1: "x >= 5.5 & x <= 6.5 & y >= 2 & y <= 3"
        g2: "x >= 9 & x <= 10 & y >= 7.5 & y <= 8.5"
      time_unit: s
    expected: feasible
    note: >-
      Word operators, seconds as the time unit (1 s per step here) and inline boxes that
      agree with the map (lint: shadowed-region, info only); obstacles and zones come from
      the map by name.
