# The paper's scenario 1. The facts are fixed: do not "improve" them.
name: school-bus
description: >-
  School-bus pick-ups (the SFF paper, scenario 1). A 10 x 10 m map with grid lines every
  metre. The bus starts at rest in the start box in the bottom-right corner, must pick up
  children at g1, g2 and g3 in any order and come back to the start. It departs at 08:30
  and must be done within 30 minutes (60 steps of 30 s). The school zone is closed to
  traffic from 08:00 to 09:00 every day; the construction zone only begins tomorrow.
workspace: {x: [0, 10], y: [0, 10]}
time_step_s: 30
horizon_steps: 60
clock_start: "08:30"
vehicle: {model: double_integrator, max_speed: 1.0, max_accel: 0.5}
start: {x: 9.5, y: 0.5}
regions:
  - {name: start, box: [9, 10, 0, 1], role: start, description: start and return box (the depot)}
  - {name: o1, box: [1, 4, 3, 5], role: obstacle}
  - {name: o2, box: [4, 7, 6, 10], role: obstacle}
  - {name: o3, box: [7, 9, 2, 4], role: obstacle}
  - {name: g1, box: [1, 2, 9, 10], role: goal, description: pick-up 1}
  - {name: g2, box: [3, 4, 1, 2], role: goal, description: pick-up 2}
  - {name: g3, box: [8, 9, 7, 8], role: goal, description: pick-up 3}
  - name: construction
    box: [4, 5, 0, 6]
    role: obstacle
    active: []
    description: construction zone; construction begins tomorrow, so it is open today
  - name: school
    box: [7, 10, 6, 7]
    role: obstacle
    active_clock: [["08:00", "09:00"]]
    description: school zone, closed 08:00-09:00 every day
examples:
  - name: correct
    command: >-
      Pick up the children at g1, g2 and g3 in any order, avoiding the obstacles and the
      school zone, and be back at the start when the 30 minutes are over.
    spec:
      STL_formula: "G[0,60](!o1 & !o2 & !o3 & !school) & F[0,60](g1) & F[0,60](g2) & F[0,60](g3) & F[60,60](start)"
      atomic_predicates: {}
    expected: infeasible
    note: >-
      The correct translation. g3 lies in the pocket [7,10]x[7,10] enclosed by o2 (left),
      the school zone (below) and the map edges; the school zone is closed for the whole
      mission (08:30-09:00 = steps 0..60), so only F[0,60](g3) is infeasible, blocked by
      o2 and school. The return is phrased F[60,60](start): be in the start box at the
      last step (09:00). F[50,60](start) would also accept a visit to the start that is
      followed by more flying, and G[58,60](start) forbids late pick-ups for no reason.
  - name: without-g3
    command: >-
      Skip g3 today: pick up at g1 and g2 in any order, avoid the obstacles and the school
      zone, and be back at the start at the end.
    spec:
      STL_formula: "G[0,60](!o1 & !o2 & !o3 & !school) & F[0,60](g1) & F[0,60](g2) & F[60,60](start)"
      atomic_predicates: {}
    expected: feasible
    note: >-
      The repair the feedback should suggest. Start -> g2 -> g1 -> start is about 32 m
      (around o1 on its left, back through the gap between o1 and o2 and left of o3);
      the vehicle can fly 1800 m in 60 steps of 30 s. check_feasibility alone says
      pieces_feasible; a plan is the witness that makes it feasible.
  - name: llm-style
    command: >-
      Visit all three pick-up points and get back to the depot by 9:00; stay clear of
      the obstacles and the school zone.
    spec:
      STL_formula: "G[0,60](~o1 && ~o2 && ~o3 && ~school) && F[0,60](g1) && F[0,60](g2) && F[0,60](g3) && F[60,60](start)"
      atomic_predicates:
        o1: "1 <= x <= 4 & 3 <= y <= 5"
        o2: "x >= 4 & x <= 7 & y >= 6 & y <= 10"
        o3: "x >= 7 & x <= 9 & y >= 2 & y <= 4"
        school: "x >= 7 & x <= 10 & y >= 6 & y <= 7"
        g1: "x >= 1 & x <= 2 & y >= 9 & y <= 10"
        g2: "x >= 3 & x <= 4 & y >= 1 & y <= 2"
        g3: "x >= 8 & x <= 9 & y >= 7 & y <= 8"
        start: "x >= 9 & x <= 10 & y >= 0 & y <= 1"
    expected: infeasible
    note: >-
      The paper's LLM output format: every region spelled out inline (chained
      comparisons included). The boxes agree with the map, so lint reports only
      shadowed-region (info) for each name; the verdict is that of `correct`.
  - name: forgot-school
    command: Pick up at g1, g2 and g3 and return to the start, avoiding o1, o2 and o3.
    spec:
      STL_formula: "G[0,60](!o1 & !o2 & !o3) & F[0,60](g1) & F[0,60](g2) & F[0,60](g3) & F[60,60](start)"
      atomic_predicates: {}
    expected: infeasible
    note: >-
      The translation leaves the school zone out, but map obstacles are avoided by every
      tube and every plan whatever the STL says, so F[0,60](g3) is still infeasible.
