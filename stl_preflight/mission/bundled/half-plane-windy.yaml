# The half-plane mission in wind: a disturbance of up to 0.2 m/s^2 on the acceleration (a gust of
# 0.2 m/s on the simulator, WIND_TAU_S = 1 s) and 0.05 m of tracking error. Plans keep
# 0.05 + 0.05 + 0.2/4 = 0.15 m from every boundary and fly with |a| <= 1 - 1.27*0.2 = 0.75
# m/s^2, |v| <= 1 - 0.2*2/(2e) = 0.93 m/s (stl_preflight.mission.wind); the map, the
# examples and their verdicts are the calm mission's (the route has the room).
#
# In the spirit of the SFF paper's scenario 3: two roads and two half planes.
#
# rd1 = [1, 5] x [-7, 7] runs north-south, rd2 = [-7, 7] x [-2, 2] east-west; they cross
# in [1, 5] x [-2, 2]. The half planes are predicate regions, named as the scenario names
# them: Left is x > 0, Right is x < 0. O1 blocks the west half of rd1 above the crossing
# (gap x 2.5..5, 2.5 m wide); t1 is a bay on rd2 just north of g2; g3 is on rd2's west
# arm, in Right.
#
# Distances (vehicle at rest at S = (3, -5), |vx|, |vy| <= 1 m/s, |a| <= 1 m/s^2):
# S -> north on rd1 -> east on rd2 -> g2: ~6 m; g2 -> back west below t1 -> north through
# the gap beside O1 -> g1: ~7 m. The route (~13 m, never in t1, always x >= 3) uses 0.43
# of what 30 s at 1 m/s allows.
name: half-plane-windy
description: >-
  In wind (up to 0.2 m/s^2, tracking error 0.05 m).
  Two crossing roads, rd1 (north-south) and rd2 (east-west). Reach goals g1 and g2 while
  staying on rd1 or rd2, avoid obstacle O1, enter the bay t1 only after g2, and stay in
  the half plane Left (x > 0). Right (x < 0) is the other half plane.
workspace: {x: [-8, 8], y: [-8, 8]}
time_step_s: 1.0
horizon_steps: 30
vehicle: {model: double_integrator, max_speed: 1.0, max_accel: 1.0, disturbance: 0.2, tracking_error_m: 0.05}
start: {x: 3.0, y: -5.0}
regions:
  - {name: rd1, box: [1, 5, -7, 7], role: area, description: north-south road}
  - {name: rd2, box: [-7, 7, -2, 2], role: area, description: east-west road}
  - {name: Left, predicate: "x > 0", role: area, description: the left half plane (x > 0)}
  - {name: Right, predicate: "x < 0", role: area, description: the right half plane (x < 0)}
  - {name: O1, box: [1, 2.5, 3, 4], role: obstacle}
  - {name: g1, box: [3, 4, 4.5, 5.5], role: goal}
  - {name: g2, box: [5.5, 6.5, -1.2, -0.2], role: goal}
  - {name: g3, box: [-6.5, -5.5, -0.5, 0.5], role: goal, description: on rd2 in Right}
  - {name: t1, box: [5.5, 6.5, 0.6, 1.8], role: zone, description: "bay; enter only after g2"}
examples:
  - name: correct
    command: >-
      Reach g1 and g2 within 30 seconds. Stay on road rd1 or rd2, avoid O1, don't enter
      t1 until you've reached g2, and stay in the left half plane.
    spec:
      STL_formula: "G[0,30](rd1 | rd2) & G[0,30](!O1) & G[0,30](Left) & F[0,30](g1) & (!t1 U[0,30] g2)"
      atomic_predicates: {}
    expected: feasible
    note: >-
      Feasible with margin, also after the level-1 rewrite (G[0,30] !t1 & F[0,30] g2):
      the ~13 m route never enters t1 and keeps x >= 3. check_feasibility says
      pieces_feasible; a plan makes it feasible.
  - name: g3-on-the-right
    command: Also stop at g3, but never leave the left half plane.
    spec:
      STL_formula: "G[0,30](rd1 | rd2) & G[0,30](!O1) & G[0,30](Left) & F[0,30](g1) & (!t1 U[0,30] g2) & F[0,30](g3)"
      atomic_predicates: {}
    expected: infeasible
    note: >-
      g3 lies in Right (x <= -5.5) and Left is x > 0, so G[0,30](Left) and F[0,30](g3)
      cannot both hold. Each piece alone is feasible (g3 is ~13 m away along the roads),
      so the per-piece check gives pieces_feasible; the joint check finds the conflict
      between exactly these two pieces.
  - name: too-soon
    command: Get to g1 within 5 seconds, staying on the roads in the left half plane.
    spec:
      STL_formula: "G[0,5](rd1 | rd2) & G[0,5](Left) & F[0,5](g1)"
      atomic_predicates: {}
    expected: infeasible
    note: >-
      g1 starts 9.5 m north of the start; from rest at 1 m/s^2 and 1 m/s the vehicle
      covers at most 4.5 m in 5 s. F[0,5](g1) is infeasible; the earliest feasible
      deadline is about 10 s.
  - name: llm-style
    command: Stay on the roads and on the left side, dodge O1, and hit g1 and g2 within 30 s; t1 only after g2.
    spec:
      STL_formula: "□[0,30] (road1 ∨ road2) ∧ □[0,30] ¬O1 ∧ □[0,30] left ∧ ◇[0,30] g1 ∧ (¬t1 U[0,30] g2)"
      atomic_predicates:
        road1: "x >= 1 & x <= 5 & y >= -7 & y <= 7"
        road2: "-7 <= x <= 7 & -2 <= y <= 2"
        left: "x > 0"
        g1: "x >= 3 & x <= 4 & y >= 4.5 & y <= 5.5"
        g2: "x >= 5.5 & x <= 6.5 & y >= -1.2 & y <= -0.2"
    expected: feasible
    note: >-
      Unicode operators and the LLM's own names for the roads and the half plane; g1 and
      g2 agree with the map (lint: shadowed-region, info only).
