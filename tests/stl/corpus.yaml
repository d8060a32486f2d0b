# LLM-style specs and what the parser must make of them.
#
# Each entry:
#   id:          unique name
#   spec:        the spec as an LLM would send it (a mapping, or a JSON / formula text)
#   regions:     optional {name: state-predicate text}: map regions (mission region formulas)
#   state_vars:  optional list (default x, y, vx, vy)
#   text:        expected canonical text of the parsed formula (printer.to_text), or
#   error:       expected SpecError: where, message (a substring), position, code (optional)
#   facts:       optional structural facts: time_unit, refs (sorted Ref names in the tree),
#                top (class name of the root), vars (state variables read)

# ------------------------------------------------------------------ valid: the paper's style
- id: paper-school-bus
  spec:
    STL_formula: "G[0,60](!o1 & !o2) & F[0,60](g1)"
    atomic_predicates:
      o1: "x >= 1 & x <= 4 & y >= 3 & y <= 5"
      o2: "x >= 6 & x <= 8 & y >= 1 & y <= 2"
      g1: "x >= 1 & x <= 2 & y >= 9 & y <= 10"
  text: "G[0,60](!o1 & !o2) & F[0,60] g1"
  facts: {time_unit: step, refs: [g1, o1, o2], top: And, vars: [x, y]}

- id: paper-sequence-of-goals
  spec:
    stl_formula: "F[0,20](g1) & F[20,40](g2) & G[0,40](!o1)"
    atomic_predicates:
      g1: "x >= 1 & x <= 2 & y >= 9 & y <= 10"
      g2: "x >= 8 & x <= 9 & y >= 8 & y <= 9"
      o1: "x >= 4 & x <= 6 & y >= 4 & y <= 6"
    time_unit: step
  text: "F[0,20] g1 & F[20,40] g2 & G[0,40] !o1"
  facts: {refs: [g1, g2, o1]}

- id: json-text-spec
  spec: '{"STL_formula": "F[0,10] g1 & G[0,10] !o1", "Atomic_Predicates": {"g1": "x >= 8", "o1": "y <= 1"}}'
  text: "F[0,10] g1 & G[0,10] !o1"

- id: json-in-code-fence
  spec: "```json\n{\"stl_formula\": \"F[0,5] goal\", \"atomic_predicates\": {\"goal\": \"x >= 9\"}}\n```"
  text: "F[0,5] goal"

- id: bare-formula-string
  spec: "G[0,10] (x >= 0 & x <= 10)"
  text: "G[0,10](x >= 0 & x <= 10)"

- id: uppercase-keys-with-spaces
  spec:
    "STL Formula": "F[0,10] g1"
    "Atomic-Predicates": {g1: "x > 5"}
    "Time_Unit": "Steps"
  text: "F[0,10] g1"
  facts: {time_unit: step}

# ------------------------------------------------------------------ spellings of issue 12
- id: abs-band
  spec: {stl_formula: "G[0,10](abs(x - 5) <= 2)"}
  text: "G[0,10](-2 <= x - 5 & x - 5 <= 2)"

- id: unit-in-interval-makes-seconds
  spec: {stl_formula: "F[0,10s] x >= 9"}
  text: "F[0,10](x >= 9)"
  facts: {time_unit: s}

- id: quoted-name
  spec: {stl_formula: "F[0,10] 'g1'", atomic_predicates: {g1: "x >= 9"}}
  text: "F[0,10] g1"

# ------------------------------------------------------------------ comparisons
- id: inline-equality
  spec:
    stl_formula: "F[0,30](x = 9 & y = 9)"
  text: "F[0,30](x == 9 & y == 9)"

- id: double-equals
  spec: {stl_formula: "F[0,30](x == 9.5)"}
  text: "F[0,30](x == 9.5)"

- id: chained-comparison-box
  spec:
    stl_formula: "F[0,20] goal"
    atomic_predicates: {goal: "1 <= x <= 2 & 9 <= y <= 10"}
  text: "F[0,20] goal"
  facts: {vars: [x, y]}

- id: chained-comparison-inline
  spec: {stl_formula: "G[0,10](0 <= x <= 10)"}
  text: "G[0,10](0 <= x & x <= 10)"

- id: strict-and-negative
  spec: {stl_formula: "G[0,10](x > -1 & y < -0.5)"}
  text: "G[0,10](x > -1 & y < -0.5)"

- id: linear-expression
  spec: {stl_formula: "G[0,10](2*x + y <= 3)"}
  text: "G[0,10](2*x + y <= 3)"

- id: implicit-multiplication
  spec: {stl_formula: "G[0,10](2x - 3 y >= -1)"}
  text: "G[0,10](2*x - 3*y >= -1)"

- id: nonlinear-speed-limit
  spec: {stl_formula: "G[0,60](vx^2 + vy^2 <= 1)"}
  text: "G[0,60](vx^2 + vy^2 <= 1)"

- id: python-power-and-disc
  spec: {stl_formula: "G[0,60]((x - 5)**2 + (y - 5)**2 >= 4)"}
  text: "G[0,60]((x - 5)^2 + (y - 5)^2 >= 4)"

- id: parenthesised-arithmetic-vs-formula
  spec: {stl_formula: "G[0,5]((x + 1) <= 3 & (y >= 1 | y <= -1))"}
  text: "G[0,5](x + 1 <= 3 & (y >= 1 | y <= -1))"

- id: unicode-comparisons-and-superscripts
  spec: {stl_formula: "□[0,10](vx² + vy² ≤ 1 ∧ x ≥ 0)"}
  text: "G[0,10](vx^2 + vy^2 <= 1 & x >= 0)"

# ------------------------------------------------------------------ velocities, aliases
- id: velocity-as-derivative
  spec:
    stl_formula: "F[0,20](g1 & stopped)"
    atomic_predicates:
      g1: "x >= 8 & y >= 8"
      stopped: "dx/dt == 0 & dy/dt == 0"
  text: "F[0,20](g1 & stopped)"
  facts: {vars: [vx, vy, x, y]}

- id: velocity-spellings
  spec: {stl_formula: "G[0,10](x_dot <= 1 & ydot >= -1 & v_x >= -1 & vel_y <= 1 & d(x)/dt <= 1 & ẋ >= -2 & y' <= 2)"}
  text: "G[0,10](vx <= 1 & vy >= -1 & vx >= -1 & vy <= 1 & vx <= 1 & vx >= -2 & vy <= 2)"

- id: position-aliases
  spec: {stl_formula: "F[0,10](px >= 8 & pos_y >= 8)"}
  text: "F[0,10](x >= 8 & y >= 8)"

- id: alias-defined-in-predicates
  spec:
    stl_formula: "G[0,30](vx <= 1) & F[0,30] near"
    atomic_predicates:
      vx: "dx/dt"
      dist: "x + y"
      near: "dist <= 3"
  text: "G[0,30](vx <= 1) & F[0,30] near"

- id: expression-alias-inline
  spec:
    stl_formula: "G[0,10](speed2 <= 1)"
    atomic_predicates: {speed2: "vx^2 + vy^2"}
  text: "G[0,10](vx^2 + vy^2 <= 1)"

- id: predicates-referencing-predicates
  spec:
    stl_formula: "G[0,60] safe & F[0,60] g1"
    atomic_predicates:
      o1: "x >= 1 & x <= 4 & y >= 3 & y <= 5"
      o2: "x >= 6 & x <= 8 & y >= 1 & y <= 2"
      safe: "!o1 & !o2"
      g1: "x >= 9 & y >= 9"
  text: "G[0,60] safe & F[0,60] g1"
  facts: {refs: [g1, o1, o2, safe]}

- id: predicate-with-temporal-operator
  spec:
    stl_formula: "F[0,50] patrol"
    atomic_predicates:
      a: "x <= 1"
      b: "x >= 9"
      patrol: "F[0,10] a & F[0,10] b"
  text: "F[0,50] patrol"
  facts: {refs: [a, b, patrol]}

# ------------------------------------------------------------------ operators
- id: word-operators
  spec:
    stl_formula: "always[0,60] (not o1 and not o2) and eventually[0,60] g1"
    atomic_predicates: {o1: "x <= 1", o2: "y <= 1", g1: "x >= 9"}
  text: "G[0,60](!o1 & !o2) & F[0,60] g1"

- id: word-operators-uppercase-globally
  spec:
    stl_formula: "GLOBALLY[0,10] NOT o1 AND FINALLY[0,10] g1 OR g2"
    atomic_predicates: {o1: "x <= 1", g1: "x >= 9", g2: "y >= 9"}
  text: "(G[0,10] !o1 & F[0,10] g1) | g2"

- id: unicode-operators
  spec:
    stl_formula: "□[0,60] ¬o1 ∧ ◇[0,60] g1 ∧ ◊[0,30] (g2 ∨ g1)"
    atomic_predicates: {o1: "x <= 1", g1: "x >= 9", g2: "y >= 9"}
  text: "G[0,60] !o1 & F[0,60] g1 & F[0,30](g2 | g1)"

- id: double-ampersand-and-bars
  spec:
    stl_formula: "G[0,10](!o1 && !o2) || F[0,5] g1"
    atomic_predicates: {o1: "x <= 1", o2: "y <= 1", g1: "x >= 9"}
  text: "G[0,10](!o1 & !o2) | F[0,5] g1"

- id: tilde-negation-and-latex
  spec:
    stl_formula: '\Box_{[0,10]} ~o1 \land \Diamond_{[0,10]} g1'
    atomic_predicates: {o1: "x <= 1", g1: "x >= 9"}
  text: "G[0,10] !o1 & F[0,10] g1"

- id: implication
  spec:
    stl_formula: "G[0,60](o1 -> F[0,10] g1)"
    atomic_predicates: {o1: "x <= 1", g1: "x >= 9"}
  text: "G[0,60](o1 -> F[0,10] g1)"

- id: implication-words-and-arrows
  spec:
    stl_formula: "(a implies b) & (a => b) & (a → b)"
    atomic_predicates: {a: "x <= 1", b: "y <= 1"}
  text: "(a -> b) & (a -> b) & (a -> b)"

- id: iff
  spec:
    stl_formula: "G[0,10](a <-> b)"
    atomic_predicates: {a: "x <= 1", b: "y <= 1"}
  text: "G[0,10](a <-> b)"

- id: true-false-constants
  spec: {stl_formula: "G[0,5] True & F[0,5] ⊤ & !false"}
  text: "G[0,5] true & (F[0,5] true) & !false"

- id: until-infix
  spec:
    stl_formula: "!g1 U[0,30] charged"
    atomic_predicates: {g1: "x >= 9", charged: "x <= 1 & y <= 1"}
  text: "!g1 U[0,30] charged"
  facts: {top: Until}

- id: until-word-and-prefix
  spec:
    stl_formula: "(a until[0,5] b) & U[0,8](a, b)"
    atomic_predicates: {a: "x <= 5", b: "y >= 5"}
  text: "(a U[0,5] b) & (a U[0,8] b)"

- id: precedence-unary-binds-tightest
  spec:
    stl_formula: "G[0,5] a & b"
    atomic_predicates: {a: "x <= 5", b: "y >= 5"}
  text: "(G[0,5] a) & b"
  facts: {top: And}

- id: nested-temporal
  spec:
    stl_formula: "G[0,50] F[0,10] a & F[0,20] G[0,5] b"
    atomic_predicates: {a: "x <= 1", b: "x >= 9"}
  text: "G[0,50] F[0,10] a & F[0,20] G[0,5] b"

- id: nested-and-kept
  spec:
    stl_formula: "(a & b) & c"
    atomic_predicates: {a: "x <= 1", b: "y <= 1", c: "vx <= 1"}
  text: "(a & b) & c"

- id: paper-latex-notation
  spec:
    stl_formula: '\square_{[0,60)} (\neg o1 \wedge \neg o2) \wedge \Diamond_{[0,60)} g1 \wedge (\neg g1 \mathcal{U}_{[0,30)} o2 \vee \top)'
    atomic_predicates: {o1: "x <= 1", o2: "y <= 1", g1: "x >= 9"}
  text: "G[0,60)(!o1 & !o2) & F[0,60) g1 & ((!g1 U[0,30) o2) | true)"

- id: membership-ranges
  spec:
    stl_formula: "F[0,20] goal & G[0,20](vx in [-1, 1])"
    atomic_predicates: {goal: "x ∈ [8, 9] ∧ y in [8, 9)"}
  text: "F[0,20] goal & G[0,20](-1 <= vx & vx <= 1)"

# ------------------------------------------------------------------ intervals
- id: interval-spellings
  spec:
    stl_formula: "G_[0,10] a & F_{[0,10]} a & F[0, 10] a & G[0:10] a & F{0,10} a"
    atomic_predicates: {a: "x <= 1"}
  text: "G[0,10] a & F[0,10] a & F[0,10] a & G[0,10] a & F[0,10] a"

- id: interval-half-open-and-infinite
  spec:
    stl_formula: "F[0,10) a & G[0,inf] a & G[5,∞] a & F a"
    atomic_predicates: {a: "x <= 1"}
  text: "F[0,10) a & G a & G[5,inf] a & F a"

- id: seconds-time-unit
  spec:
    stl_formula: "F[0,120.5] g1"
    atomic_predicates: {g1: "x >= 9"}
    time_unit: seconds
  text: "F[0,120.5] g1"
  facts: {time_unit: s}

- id: sec-time-unit
  spec: {stl_formula: "F[0,30] x >= 9", time_unit: "sec"}
  text: "F[0,30](x >= 9)"
  facts: {time_unit: s}

# ------------------------------------------------------------------ map regions
- id: region-names-from-mission
  spec: {stl_formula: "G[0,60] !school & F[0,60] home"}
  regions: {school: "x >= 7 & x <= 10 & y >= 6 & y <= 7", home: "x <= 1 & y <= 1"}
  text: "G[0,60] !school & F[0,60] home"
  facts: {refs: [home, school]}

- id: predicate-refers-to-region
  spec:
    stl_formula: "F[0,60] at_home_slow"
    atomic_predicates: {at_home_slow: "home & vx^2 + vy^2 <= 0.25"}
  regions: {home: "x <= 1 & y <= 1"}
  text: "F[0,60] at_home_slow"
  facts: {refs: [at_home_slow, home]}

- id: three-d-vehicle
  spec: {stl_formula: "G[0,10](z >= 0.5 & dz/dt <= 1)"}
  state_vars: [x, y, z, vx, vy, vz]
  text: "G[0,10](z >= 0.5 & vz <= 1)"

# ------------------------------------------------------------------ broken specs
- id: err-unknown-name
  spec:
    stl_formula: "G[0,60](!o1 & !o3)"
    atomic_predicates: {o1: "x <= 1", o2: "y <= 1"}
  error: {where: stl_formula, message: "unknown name 'o3'", position: 15, code: unknown_name, fix: "o1, o2"}

- id: err-unknown-name-lists-regions
  spec: {stl_formula: "F[0,10] scool"}
  regions: {school: "x >= 7"}
  error: {where: stl_formula, message: "unknown name 'scool'", position: 8, fix: "did you mean 'school'"}

- id: err-unknown-variable
  spec: {stl_formula: "G[0,10](altitude >= 1)"}
  error: {where: stl_formula, message: "unknown variable 'altitude'", position: 8, code: unknown_variable, fix: "x, y, vx, vy"}

- id: err-velocity-on-single-integrator
  spec: {stl_formula: "G[0,10](dx/dt <= 1)"}
  state_vars: [x, y]
  error: {where: stl_formula, message: "means vx, which this vehicle does not have", position: 8, code: unknown_variable}

- id: err-unclosed-paren
  spec: {stl_formula: "G[0,60](!o1 & !o2", atomic_predicates: {o1: "x <= 1", o2: "y <= 1"}}
  error: {where: stl_formula, message: "'(' at character 7 is never closed", position: 7, code: unbalanced}

- id: err-extra-close-paren
  spec: {stl_formula: "F[0,10] g1)", atomic_predicates: {g1: "x >= 9"}}
  error: {where: stl_formula, message: "unmatched ')'", position: 10, code: unbalanced}

- id: err-wrong-closer
  spec: {stl_formula: "G[0,10](a & b]", atomic_predicates: {a: "x <= 1", b: "y <= 1"}}
  error: {where: stl_formula, message: "to close '(' opened at character 7", position: 13, code: unbalanced}

- id: err-empty-formula
  spec: {stl_formula: "   "}
  error: {where: stl_formula, message: "the formula is empty", position: 0, code: empty}

- id: err-trailing-garbage
  spec: {stl_formula: "F[0,10] g1 g2", atomic_predicates: {g1: "x >= 9", g2: "y >= 9"}}
  error: {where: stl_formula, message: "unexpected 'g2' after a complete formula", position: 11, code: trailing}

- id: err-interval-reversed
  spec: {stl_formula: "F[10,5] g1", atomic_predicates: {g1: "x >= 9"}}
  error: {where: stl_formula, message: "interval [10,5] ends before it starts", position: 2, code: bad_interval, fix: "[5,10]"}

- id: err-interval-negative
  spec: {stl_formula: "F[-2,5] g1", atomic_predicates: {g1: "x >= 9"}}
  error: {where: stl_formula, message: "negative", position: 2, code: bad_interval}

- id: err-interval-round-brackets
  spec: {stl_formula: "G(0,10) g1", atomic_predicates: {g1: "x >= 9"}}
  error: {where: stl_formula, message: "square brackets", position: 1, code: bad_interval}

- id: err-not-equal
  spec: {stl_formula: "G[0,10](x != 3)"}
  error: {where: stl_formula, message: "not equal", position: 10, code: not_equal, fix: "two strict comparisons"}

- id: err-sqrt
  spec: {stl_formula: "G[0,10](sqrt(vx^2 + vy^2) <= 1)"}
  error: {where: stl_formula, message: "sqrt(...) are not supported", position: 8, code: function, fix: "vx^2 + vy^2 <= 1"}

- id: err-abs
  spec: {stl_formula: "G[0,10](abs(x - 5) + y <= 2)"}
  error: {where: stl_formula, message: "abs(...)", position: 8, code: function, fix: "polynomial"}

- id: err-in-predicate-entry
  spec:
    stl_formula: "G[0,10] !o1"
    atomic_predicates: {o1: "x >= 1 & x <= "}
  error: {where: "atomic_predicates['o1']", message: "ends after '<='", position: 14}

- id: err-in-nested-predicate-entry
  spec:
    stl_formula: "G[0,10] safe"
    atomic_predicates: {safe: "!o1 & !o2", o1: "x <= 1", o2: "y <= 1 & vz >= 0"}
  error: {where: "atomic_predicates['o2']", message: "unknown variable 'vz'", position: 9, code: unknown_variable}

- id: err-unused-entry-still-checked
  spec:
    stl_formula: "F[0,10] g1"
    atomic_predicates: {g1: "x >= 9", spare: "y >= "}
  error: {where: "atomic_predicates['spare']", message: "ends after '>='", position: 5}

- id: err-cycle
  spec:
    stl_formula: "F[0,10] a"
    atomic_predicates: {a: "b & x >= 1", b: "!a"}
  error: {where: "atomic_predicates['b']", message: "cyclic definition: a -> b -> a", position: 1, code: cycle}

- id: err-unknown-key
  spec: {stl_formula: "F[0,10] x >= 9", explanation: "reach the goal"}
  error: {where: spec, message: "unknown key 'explanation'", code: unknown_key, fix: "stl_formula, atomic_predicates, time_unit"}

- id: err-missing-formula
  spec: {atomic_predicates: {g1: "x >= 9"}}
  error: {where: spec, message: "no stl_formula", code: missing_formula}

- id: err-bad-time-unit
  spec: {stl_formula: "F[0,10] x >= 9", time_unit: "minutes"}
  error: {where: time_unit, message: "unknown time_unit 'minutes'", code: time_unit}

- id: err-invalid-json
  spec: '{"stl_formula": "F[0,10] g1",}'
  error: {where: spec, message: "not valid JSON", position: 29, code: json}

- id: err-bare-variable
  spec: {stl_formula: "G[0,10] x"}
  error: {where: stl_formula, message: "'x' is a number", position: 8, code: bare_variable}

- id: err-missing-operator-chain
  spec: {stl_formula: "G[0,10](x >= 1 y <= 2)"}
  error: {where: stl_formula, message: "ambiguous '1 y'", position: 15, code: ambiguous}

- id: err-unit-on-some-bounds
  spec: {stl_formula: "F[0,10s] x >= 9 & G[0,5] y <= 1"}
  error: {where: stl_formula, message: "this one has none", position: 22, code: bad_interval}

- id: err-quote-not-closed
  spec: {stl_formula: "F[0,10] 'g1", atomic_predicates: {g1: "x >= 9"}}
  error: {where: stl_formula, message: "unexpected character", position: 8, fix: "close the quote"}

- id: err-temporal-operator-without-body
  spec: {stl_formula: "F[0,10] & g1", atomic_predicates: {g1: "x >= 9"}}
  error: {where: stl_formula, message: "has no formula to apply to", position: 8}

- id: err-expression-alias-as-formula
  spec:
    stl_formula: "F[0,10] dist"
    atomic_predicates: {dist: "x + y"}
  error: {where: stl_formula, message: "'dist' is a number", position: 8, code: bare_variable}

- id: err-redefines-state-variable
  spec:
    stl_formula: "F[0,10] x >= 1"
    atomic_predicates: {x: "2*y"}
  error: {where: "atomic_predicates['x']", message: "name of a state variable", code: redefines_variable}
