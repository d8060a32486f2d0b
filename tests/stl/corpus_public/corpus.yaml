# Public STL/LTL formulas, each wrapped the way an LLM client would (built by build.py;
# its docstring says where each comes from and how it was sampled).
#
# Each entry:
#   id, source (dataset, url of the file at the commit read, row or line)
#   written:     the formula as the source writes it
#   spec:        the spec we send (the formula, atomic_predicates, time_unit)
#   state_vars:  the signals (state variables), when not x, y, vx, vy
#   expressible: whether our STL can say it as meant; why: what it cannot say
#   reference_prefix / reference_text: the source's own second reading of the formula
- id: nl2tl-gpt3-output_davinci_loop_1_word-31
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 31
  written: ((negation prop_3 until [10,291] prop_1) or prop_2)
  spec:
    stl_formula: ((negation prop_3 until [10,291] prop_1) or prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - until [10,291]
  - negation
  - prop_3
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_7_word-15
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_7_word.jsonl
    row: 15
  written: (F[182,654] (prop_2 <-> prop_1) <-> prop_3)
  spec:
    stl_formula: (F[182,654] (prop_2 <-> prop_1) <-> prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - finally [182,654]
  - equal
  - prop_2
  - prop_1
  - prop_3
- id: nl2tl-gpt3-output_davinci_loop_2_word-14
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 14
  written: (((prop_2 until [388,683] prop_3) imply prop_4) and prop_1)
  spec:
    stl_formula: (((prop_2 until [388,683] prop_3) imply prop_4) and prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - imply
  - until [388,683]
  - prop_2
  - prop_3
  - prop_4
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-27
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 27
  written: ((globally[348,409] prop_2 imply prop_3) or prop_1)
  spec:
    stl_formula: ((globally[348,409] prop_2 imply prop_3) or prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - imply
  - globally [348,409]
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-13
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 13
  written: ((F[346,798] prop_3 | prop_1) <-> prop_2)
  spec:
    stl_formula: ((F[346,798] prop_3 | prop_1) <-> prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - or
  - finally [346,798]
  - prop_3
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-59
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 59
  written: (((prop_2 imply prop_4) or prop_3) and prop_1)
  spec:
    stl_formula: (((prop_2 imply prop_4) or prop_3) and prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - or
  - imply
  - prop_2
  - prop_4
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-12
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 12
  written: (((prop_4 & prop_1) -> prop_2) U[459,578] prop_3)
  spec:
    stl_formula: (((prop_4 & prop_1) -> prop_2) U[459,578] prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - until [459,578]
  - imply
  - and
  - prop_4
  - prop_1
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-52
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 52
  written: (negation (prop_3 or prop_2) imply prop_1)
  spec:
    stl_formula: (negation (prop_3 or prop_2) imply prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - negation
  - or
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_loop_1_word-40
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 40
  written: ((prop_3 and prop_2) or prop_1)
  spec:
    stl_formula: ((prop_3 and prop_2) or prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - and
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_7_word-20
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_7_word.jsonl
    row: 20
  written: (((prop_2 U[417,741] prop_3) -> prop_1) | prop_4)
  spec:
    stl_formula: (((prop_2 U[417,741] prop_3) -> prop_1) | prop_4)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - imply
  - until [417,741]
  - prop_2
  - prop_3
  - prop_1
  - prop_4
- id: nl2tl-gpt3-output_davinci_loop_1_word-17
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 17
  written: (negation (prop_3 or prop_2) imply prop_1)
  spec:
    stl_formula: (negation (prop_3 or prop_2) imply prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - negation
  - or
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_loop_2_word-88
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 88
  written: (finally (prop_1 imply prop_2) or prop_3)
  spec:
    stl_formula: (finally (prop_1 imply prop_2) or prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - finally
  - imply
  - prop_1
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-37
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 37
  written: ((G[396,450] prop_1 & prop_2) -> prop_3)
  spec:
    stl_formula: ((G[396,450] prop_1 & prop_2) -> prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - and
  - globally [396,450]
  - prop_1
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_loop_2_word-44
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 44
  written: (((prop_1 or prop_3) imply prop_2) equal prop_4)
  spec:
    stl_formula: (((prop_1 or prop_3) imply prop_2) equal prop_4)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - imply
  - or
  - prop_1
  - prop_3
  - prop_2
  - prop_4
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-2
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 2
  written: (((prop_3 | prop_2) -> prop_1) U[246,474] prop_4)
  spec:
    stl_formula: (((prop_3 | prop_2) -> prop_1) U[246,474] prop_4)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - until [246,474]
  - imply
  - or
  - prop_3
  - prop_2
  - prop_1
  - prop_4
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-15
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 15
  written: (G[235,334] (negation prop_2 -> prop_3) & prop_1)
  spec:
    stl_formula: (G[235,334] (negation prop_2 -> prop_3) & prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - globally [235,334]
  - imply
  - negation
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_short_1_word-51
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_short_1_word.jsonl
    row: 51
  written: (negation prop_2 U prop_1)
  spec:
    stl_formula: (negation prop_2 U prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - until
  - negation
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-45
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 45
  written: (((prop_3 equal prop_4) until[333,608] prop_1) imply prop_2)
  spec:
    stl_formula: (((prop_3 equal prop_4) until[333,608] prop_1) imply prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - until [333,608]
  - equal
  - prop_3
  - prop_4
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-33
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 33
  written: (((prop_1 <-> prop_2) | prop_4) | prop_3)
  spec:
    stl_formula: (((prop_1 <-> prop_2) | prop_4) | prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - or
  - equal
  - prop_1
  - prop_2
  - prop_4
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-16
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 16
  written: (globally (prop_3 imply prop_2) and prop_1)
  spec:
    stl_formula: (globally (prop_3 imply prop_2) and prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - globally
  - imply
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-19
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 19
  written: ((negation prop_2 | prop_3) U prop_1)
  spec:
    stl_formula: ((negation prop_2 | prop_3) U prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - until
  - or
  - negation
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-61
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 61
  written: (negation (prop_2 -> prop_3) <-> prop_1)
  spec:
    stl_formula: (negation (prop_2 -> prop_3) <-> prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - negation
  - imply
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_loop_2_word-63
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 63
  written: finally ((prop_1 or prop_2) imply prop_3)
  spec:
    stl_formula: finally ((prop_1 or prop_2) imply prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - finally
  - imply
  - or
  - prop_1
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-8
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 8
  written: (negation (prop_2 <-> prop_3) | prop_1)
  spec:
    stl_formula: (negation (prop_2 <-> prop_3) | prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - negation
  - equal
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_4_word-16
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_4_word.jsonl
    row: 16
  written: (G[205,654] (prop_1 | prop_3) | prop_2)
  spec:
    stl_formula: (G[205,654] (prop_1 | prop_3) | prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - globally [205,654]
  - or
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_loop_1_word-71
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 71
  written: (negation (prop_1 or prop_2) equal prop_3)
  spec:
    stl_formula: (negation (prop_1 or prop_2) equal prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - negation
  - or
  - prop_1
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-14
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 14
  written: ((negation (globally[164,612] prop_3) or prop_1) imply prop_2)
  spec:
    stl_formula: ((negation (globally[164,612] prop_3) or prop_1) imply prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - or
  - negation
  - globally [164,612]
  - prop_3
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_short_1_word-15
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_short_1_word.jsonl
    row: 15
  written: (negation (F prop_1) & prop_2)
  spec:
    stl_formula: (negation (F prop_1) & prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - negation
  - finally
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_4_word-29
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_4_word.jsonl
    row: 29
  written: (((prop_1 U prop_3) | prop_2) | prop_4)
  spec:
    stl_formula: (((prop_1 U prop_3) | prop_2) | prop_4)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - or
  - until
  - prop_1
  - prop_3
  - prop_2
  - prop_4
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-20
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 20
  written: (((prop_3 & prop_2) | prop_1) U[40,406] prop_4)
  spec:
    stl_formula: (((prop_3 & prop_2) | prop_1) U[40,406] prop_4)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - until [40,406]
  - or
  - and
  - prop_3
  - prop_2
  - prop_1
  - prop_4
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_4_word-2
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_4_word.jsonl
    row: 2
  written: (negation (prop_1 & prop_3) | prop_2)
  spec:
    stl_formula: (negation (prop_1 & prop_3) | prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - negation
  - and
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_loop_1_word-67
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 67
  written: (globally [92,225] (prop_3 imply prop_2) and prop_1)
  spec:
    stl_formula: (globally [92,225] (prop_3 imply prop_2) and prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - globally [92,225]
  - imply
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-32
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 32
  written: (G (prop_3 <-> prop_1) -> prop_2)
  spec:
    stl_formula: (G (prop_3 <-> prop_1) -> prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - globally
  - equal
  - prop_3
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_4_word-33
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_4_word.jsonl
    row: 33
  written: (((prop_3 -> prop_4) U[72,144] prop_1) & prop_2)
  spec:
    stl_formula: (((prop_3 -> prop_4) U[72,144] prop_1) & prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - until [72,144]
  - imply
  - prop_3
  - prop_4
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_short_1_word-34
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_short_1_word.jsonl
    row: 34
  written: (negation (F[95,437] prop_1) -> prop_2)
  spec:
    stl_formula: (negation (F[95,437] prop_1) -> prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - negation
  - finally [95,437]
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_short_1_word-55
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_short_1_word.jsonl
    row: 55
  written: (prop_2 U[293,587] prop_1)
  spec:
    stl_formula: (prop_2 U[293,587] prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - until [293,587]
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_4_word-55
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_4_word.jsonl
    row: 55
  written: (((prop_1 | prop_4) U prop_2) -> prop_3)
  spec:
    stl_formula: (((prop_1 | prop_4) U prop_2) -> prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - until
  - or
  - prop_1
  - prop_4
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_loop_2_word-73
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 73
  written: (((prop_1 imply prop_2) until [237,656] prop_3) or prop_4)
  spec:
    stl_formula: (((prop_1 imply prop_2) until [237,656] prop_3) or prop_4)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - until [237,656]
  - imply
  - prop_1
  - prop_2
  - prop_3
  - prop_4
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-5
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 5
  written: (negation (prop_1 U prop_2) | prop_3)
  spec:
    stl_formula: (negation (prop_1 U prop_2) | prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - negation
  - until
  - prop_1
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_loop_2_word-25
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 25
  written: (globally [497,943] (prop_1 imply prop_2) or prop_3)
  spec:
    stl_formula: (globally [497,943] (prop_1 imply prop_2) or prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - globally [497,943]
  - imply
  - prop_1
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_7_word-60
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_7_word.jsonl
    row: 60
  written: (((prop_4 -> prop_2) & prop_3) -> prop_1)
  spec:
    stl_formula: (((prop_4 -> prop_2) & prop_3) -> prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - and
  - imply
  - prop_4
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_loop_2_word-94
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 94
  written: (((prop_3 and prop_2) or prop_4) equal prop_1)
  spec:
    stl_formula: (((prop_3 and prop_2) or prop_4) equal prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - or
  - and
  - prop_3
  - prop_2
  - prop_4
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-34
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 34
  written: (((prop_4 & prop_2) -> prop_1) & prop_3)
  spec:
    stl_formula: (((prop_4 & prop_2) -> prop_1) & prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - imply
  - and
  - prop_4
  - prop_2
  - prop_1
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-53
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 53
  written: (G (prop_3 -> prop_1) -> prop_2)
  spec:
    stl_formula: (G (prop_3 -> prop_1) -> prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - globally
  - imply
  - prop_3
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_loop_2_word-41
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 41
  written: finally ((prop_1 or prop_3) imply prop_2)
  spec:
    stl_formula: finally ((prop_1 or prop_3) imply prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - finally
  - imply
  - or
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-42
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 42
  written: (((prop_3 <-> prop_4) & prop_2) -> prop_1)
  spec:
    stl_formula: (((prop_3 <-> prop_4) & prop_2) -> prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - and
  - equal
  - prop_3
  - prop_4
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_loop_1_word-65
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 65
  written: (globally [171,529] (prop_2 imply prop_1) or prop_3)
  spec:
    stl_formula: (globally [171,529] (prop_2 imply prop_1) or prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - globally [171,529]
  - imply
  - prop_2
  - prop_1
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_4_word-25
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_4_word.jsonl
    row: 25
  written: (((prop_4 -> prop_2) & prop_1) | prop_3)
  spec:
    stl_formula: (((prop_4 -> prop_2) & prop_1) | prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - and
  - imply
  - prop_4
  - prop_2
  - prop_1
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_short_1_word-11
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_short_1_word.jsonl
    row: 11
  written: (G[96,129] (negation prop_1) U[480,686] prop_2)
  spec:
    stl_formula: (G[96,129] (negation prop_1) U[480,686] prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - until [480,686]
  - globally [96,129]
  - negation
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_short_1_word-29
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_short_1_word.jsonl
    row: 29
  written: (G[153,559] (negation prop_1) & prop_2)
  spec:
    stl_formula: (G[153,559] (negation prop_1) & prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - globally [153,559]
  - negation
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_loop_1_word-26
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 26
  written: ((negation prop_2 equal prop_1) equal prop_3)
  spec:
    stl_formula: ((negation prop_2 equal prop_1) equal prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - equal
  - negation
  - prop_2
  - prop_1
  - prop_3
- id: nl2tl-gpt3-output_davinci_loop_1_word-34
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 34
  written: ((prop_1 or prop_3) and prop_2)
  spec:
    stl_formula: ((prop_1 or prop_3) and prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - or
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-62
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 62
  written: (((prop_2 or prop_1) until prop_4) equal prop_3)
  spec:
    stl_formula: (((prop_2 or prop_1) until prop_4) equal prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - until
  - or
  - prop_2
  - prop_1
  - prop_4
  - prop_3
- id: nl2tl-gpt3-output_davinci_loop_2_word-27
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 27
  written: (((prop_3 imply prop_4) until prop_2) or prop_1)
  spec:
    stl_formula: (((prop_3 imply prop_4) until prop_2) or prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - until
  - imply
  - prop_3
  - prop_4
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-32
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 32
  written: (G (prop_2 -> prop_1) <-> prop_3)
  spec:
    stl_formula: (G (prop_2 -> prop_1) <-> prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - globally
  - imply
  - prop_2
  - prop_1
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_4_word-24
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_4_word.jsonl
    row: 24
  written: ((G[11,219] prop_2 | prop_1) <-> prop_3)
  spec:
    stl_formula: ((G[11,219] prop_2 | prop_1) <-> prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - or
  - globally [11,219]
  - prop_2
  - prop_1
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-63
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 63
  written: ((F[220,301] prop_3 -> prop_2) & prop_1)
  spec:
    stl_formula: ((F[220,301] prop_3 -> prop_2) & prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - imply
  - finally [220,301]
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_7_word-7
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_7_word.jsonl
    row: 7
  written: (((prop_1 & prop_2) <-> prop_4) -> prop_3)
  spec:
    stl_formula: (((prop_1 & prop_2) <-> prop_4) -> prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - equal
  - and
  - prop_1
  - prop_2
  - prop_4
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-33
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 33
  written: (negation (prop_1 until[278,585] prop_3) or prop_2)
  spec:
    stl_formula: (negation (prop_1 until[278,585] prop_3) or prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - negation
  - until [278,585]
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-40
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 40
  written: (globally (prop_1 and prop_3) imply prop_2)
  spec:
    stl_formula: (globally (prop_1 and prop_3) imply prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - globally
  - and
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-63
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 63
  written: (((prop_1 imply prop_4) until[102,542] prop_3) or prop_2)
  spec:
    stl_formula: (((prop_1 imply prop_4) until[102,542] prop_3) or prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - until [102,542]
  - imply
  - prop_1
  - prop_4
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_7_word-57
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_7_word.jsonl
    row: 57
  written: (F (prop_3 & prop_2) & prop_1)
  spec:
    stl_formula: (F (prop_3 & prop_2) & prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - finally
  - and
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_4_word-56
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_4_word.jsonl
    row: 56
  written: (F[421,534] (prop_1 | prop_3) -> prop_2)
  spec:
    stl_formula: (F[421,534] (prop_1 | prop_3) -> prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - finally [421,534]
  - or
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-62
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 62
  written: (((prop_2 | prop_4) | prop_3) <-> prop_1)
  spec:
    stl_formula: (((prop_2 | prop_4) | prop_3) <-> prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - or
  - or
  - prop_2
  - prop_4
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-44
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 44
  written: (F[110,262] (prop_2 -> prop_3) <-> prop_1)
  spec:
    stl_formula: (F[110,262] (prop_2 -> prop_3) <-> prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - finally [110,262]
  - imply
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-12
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 12
  written: ((globally[492,921] prop_2 or prop_3) and prop_1)
  spec:
    stl_formula: ((globally[492,921] prop_2 or prop_3) and prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - or
  - globally [492,921]
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-41
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 41
  written: (finally[355,471] (prop_1 or prop_2) equal prop_3)
  spec:
    stl_formula: (finally[355,471] (prop_1 or prop_2) equal prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - finally [355,471]
  - or
  - prop_1
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-49
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 49
  written: (((prop_2 until[226,711] prop_4) imply prop_1) and prop_3)
  spec:
    stl_formula: (((prop_2 until[226,711] prop_4) imply prop_1) and prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - imply
  - until [226,711]
  - prop_2
  - prop_4
  - prop_1
  - prop_3
- id: nl2tl-gpt3-output_davinci_loop_1_word-69
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 69
  written: (((prop_2 or prop_4) equal prop_1) and prop_3)
  spec:
    stl_formula: (((prop_2 or prop_4) equal prop_1) and prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - equal
  - or
  - prop_2
  - prop_4
  - prop_1
  - prop_3
- id: nl2tl-gpt3-output_davinci_loop_1_word-58
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 58
  written: (((prop_2 and prop_1) until [145,609] prop_3) equal prop_4)
  spec:
    stl_formula: (((prop_2 and prop_1) until [145,609] prop_3) equal prop_4)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - until [145,609]
  - and
  - prop_2
  - prop_1
  - prop_3
  - prop_4
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-50
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 50
  written: ((negation prop_1 U prop_2) | prop_3)
  spec:
    stl_formula: ((negation prop_1 U prop_2) | prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - until
  - negation
  - prop_1
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-29
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 29
  written: (((prop_1 -> prop_3) | prop_4) <-> prop_2)
  spec:
    stl_formula: (((prop_1 -> prop_3) | prop_4) <-> prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - or
  - imply
  - prop_1
  - prop_3
  - prop_4
  - prop_2
- id: nl2tl-gpt3-output_davinci_loop_2_word-102
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 102
  written: (((prop_1 imply prop_4) until [454,512] prop_2) and prop_3)
  spec:
    stl_formula: (((prop_1 imply prop_4) until [454,512] prop_2) and prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - until [454,512]
  - imply
  - prop_1
  - prop_4
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_short_1_word-41
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_short_1_word.jsonl
    row: 41
  written: ((prop_1 & prop_3) -> prop_2)
  spec:
    stl_formula: ((prop_1 & prop_3) -> prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - and
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-34
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 34
  written: (((prop_3 & prop_2) | prop_1) <-> prop_4)
  spec:
    stl_formula: (((prop_3 & prop_2) | prop_1) <-> prop_4)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - or
  - and
  - prop_3
  - prop_2
  - prop_1
  - prop_4
- id: nl2tl-gpt3-output_davinci_loop_2_word-4
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 4
  written: (globally [178,555] (prop_2 or prop_3) and prop_1)
  spec:
    stl_formula: (globally [178,555] (prop_2 or prop_3) and prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - globally [178,555]
  - or
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-27
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 27
  written: (((prop_4 <-> prop_3) -> prop_2) & prop_1)
  spec:
    stl_formula: (((prop_4 <-> prop_3) -> prop_2) & prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - imply
  - equal
  - prop_4
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-31
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 31
  written: (((prop_4 U prop_3) <-> prop_1) & prop_2)
  spec:
    stl_formula: (((prop_4 U prop_3) <-> prop_1) & prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - equal
  - until
  - prop_4
  - prop_3
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_short_1_word-38
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_short_1_word.jsonl
    row: 38
  written: (F[292,546] prop_2 U[319,810] prop_1)
  spec:
    stl_formula: (F[292,546] prop_2 U[319,810] prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - until [319,810]
  - finally [292,546]
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-45
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 45
  written: ((negation prop_1 & prop_2) <-> prop_3)
  spec:
    stl_formula: ((negation prop_1 & prop_2) <-> prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - and
  - negation
  - prop_1
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-66
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 66
  written: (((prop_3 and prop_2) equal prop_4) until prop_1)
  spec:
    stl_formula: (((prop_3 and prop_2) equal prop_4) until prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - until
  - equal
  - and
  - prop_3
  - prop_2
  - prop_4
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-13
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 13
  written: ((negation prop_2 & prop_3) -> prop_1)
  spec:
    stl_formula: ((negation prop_2 & prop_3) -> prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - and
  - negation
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_4_word-45
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_4_word.jsonl
    row: 45
  written: (((prop_3 -> prop_4) | prop_1) | prop_2)
  spec:
    stl_formula: (((prop_3 -> prop_4) | prop_1) | prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - or
  - imply
  - prop_3
  - prop_4
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-29
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 29
  written: (F (prop_1 | prop_3) & prop_2)
  spec:
    stl_formula: (F (prop_1 | prop_3) & prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - finally
  - or
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-49
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 49
  written: ((F[398,447] prop_1 <-> prop_2) & prop_3)
  spec:
    stl_formula: ((F[398,447] prop_1 <-> prop_2) & prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - equal
  - finally [398,447]
  - prop_1
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_4_word-19
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_4_word.jsonl
    row: 19
  written: (G[402,429] (prop_1 | prop_2) & prop_3)
  spec:
    stl_formula: (G[402,429] (prop_1 | prop_2) & prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - globally [402,429]
  - or
  - prop_1
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_loop_2_word-98
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 98
  written: ((negation prop_1 until [360,720] prop_3) equal prop_2)
  spec:
    stl_formula: ((negation prop_1 until [360,720] prop_3) equal prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - until [360,720]
  - negation
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-38
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 38
  written: (F[88,168] (prop_2 | prop_3) -> prop_1)
  spec:
    stl_formula: (F[88,168] (prop_2 | prop_3) -> prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - finally [88,168]
  - or
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_short_1_word-44
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_short_1_word.jsonl
    row: 44
  written: ((prop_3 & prop_1) -> prop_2)
  spec:
    stl_formula: ((prop_3 & prop_1) -> prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - and
  - prop_3
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_7_word-23
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_7_word.jsonl
    row: 23
  written: (((prop_3 | prop_1) <-> prop_4) | prop_2)
  spec:
    stl_formula: (((prop_3 | prop_1) <-> prop_4) | prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - equal
  - or
  - prop_3
  - prop_1
  - prop_4
  - prop_2
- id: nl2tl-gpt3-output_davinci_loop_1_word-56
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 56
  written: (((prop_2 until prop_1) or prop_3) equal prop_4)
  spec:
    stl_formula: (((prop_2 until prop_1) or prop_3) equal prop_4)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - or
  - until
  - prop_2
  - prop_1
  - prop_3
  - prop_4
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-21
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 21
  written: (((prop_1 until[111,293] prop_3) imply prop_2) equal prop_4)
  spec:
    stl_formula: (((prop_1 until[111,293] prop_3) imply prop_2) equal prop_4)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - imply
  - until [111,293]
  - prop_1
  - prop_3
  - prop_2
  - prop_4
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-54
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 54
  written: (((prop_3 | prop_1) | prop_2) | prop_4)
  spec:
    stl_formula: (((prop_3 | prop_1) | prop_2) | prop_4)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - or
  - or
  - prop_3
  - prop_1
  - prop_2
  - prop_4
- id: nl2tl-gpt3-output_davinci_loop_1_word-72
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 72
  written: (globally (prop_2 imply prop_1) and prop_3)
  spec:
    stl_formula: (globally (prop_2 imply prop_1) and prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - globally
  - imply
  - prop_2
  - prop_1
  - prop_3
- id: nl2tl-gpt3-output_davinci_loop_1_word-16
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 16
  written: (((prop_3 imply prop_1) and prop_4) or prop_2)
  spec:
    stl_formula: (((prop_3 imply prop_1) and prop_4) or prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - and
  - imply
  - prop_3
  - prop_1
  - prop_4
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-46
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 46
  written: (globally[68,386] (prop_3 equal prop_2) or prop_1)
  spec:
    stl_formula: (globally[68,386] (prop_3 equal prop_2) or prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - globally [68,386]
  - equal
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-17
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 17
  written: ((G[135,487] prop_3 -> prop_1) -> prop_2)
  spec:
    stl_formula: ((G[135,487] prop_3 -> prop_1) -> prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - imply
  - globally [135,487]
  - prop_3
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_loop_2_word-96
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 96
  written: ((negation prop_1 imply prop_3) and prop_2)
  spec:
    stl_formula: ((negation prop_1 imply prop_3) and prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - imply
  - negation
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_7_word-28
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_7_word.jsonl
    row: 28
  written: (negation (prop_2 -> prop_3) | prop_1)
  spec:
    stl_formula: (negation (prop_2 -> prop_3) | prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - negation
  - imply
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_loop_1_word-12
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 12
  written: ((negation prop_3 until [109,379] prop_1) or prop_2)
  spec:
    stl_formula: ((negation prop_3 until [109,379] prop_1) or prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - until [109,379]
  - negation
  - prop_3
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_loop_1_word-33
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 33
  written: (((prop_3 imply prop_2) and prop_4) or prop_1)
  spec:
    stl_formula: (((prop_3 imply prop_2) and prop_4) or prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - and
  - imply
  - prop_3
  - prop_2
  - prop_4
  - prop_1
- id: nl2tl-gpt3-output_davinci_loop_1_word-38
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 38
  written: negation ((prop_2 equal prop_3) until [180,452] prop_1)
  spec:
    stl_formula: negation ((prop_2 equal prop_3) until [180,452] prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - negation
  - until [180,452]
  - equal
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-49
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 49
  written: (F[369,497] (prop_1 <-> prop_2) | prop_3)
  spec:
    stl_formula: (F[369,497] (prop_1 <-> prop_2) | prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - finally [369,497]
  - equal
  - prop_1
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-38
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 38
  written: (((prop_1 <-> prop_4) U[340,628] prop_2) & prop_3)
  spec:
    stl_formula: (((prop_1 <-> prop_4) U[340,628] prop_2) & prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - until [340,628]
  - equal
  - prop_1
  - prop_4
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_loop_1_word-21
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 21
  written: (negation (prop_2 and prop_3) and prop_1)
  spec:
    stl_formula: (negation (prop_2 and prop_3) and prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - negation
  - and
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_loop_2_word-85
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 85
  written: (negation (prop_3 and prop_2) or prop_1)
  spec:
    stl_formula: (negation (prop_3 and prop_2) or prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - negation
  - and
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-53
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 53
  written: (G (prop_1 | prop_3) | prop_2)
  spec:
    stl_formula: (G (prop_1 | prop_3) | prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - globally
  - or
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-60
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 60
  written: (F (prop_3 & prop_2) -> prop_1)
  spec:
    stl_formula: (F (prop_3 & prop_2) -> prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - finally
  - and
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_loop_2_word-24
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 24
  written: (((prop_1 imply prop_3) equal prop_2) imply prop_4)
  spec:
    stl_formula: (((prop_1 imply prop_3) equal prop_2) imply prop_4)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - equal
  - imply
  - prop_1
  - prop_3
  - prop_2
  - prop_4
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-7
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 7
  written: (((prop_2 U prop_4) <-> prop_3) & prop_1)
  spec:
    stl_formula: (((prop_2 U prop_4) <-> prop_3) & prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - equal
  - until
  - prop_2
  - prop_4
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_7_word-14
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_7_word.jsonl
    row: 14
  written: (((prop_3 <-> prop_1) | prop_4) | prop_2)
  spec:
    stl_formula: (((prop_3 <-> prop_1) | prop_4) | prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - or
  - equal
  - prop_3
  - prop_1
  - prop_4
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-18
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 18
  written: (globally[450,560] (prop_3 equal prop_1) imply prop_2)
  spec:
    stl_formula: (globally[450,560] (prop_3 equal prop_1) imply prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - globally [450,560]
  - equal
  - prop_3
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_loop_2_word-37
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 37
  written: (negation (prop_1 until [411,850] prop_3) imply prop_2)
  spec:
    stl_formula: (negation (prop_1 until [411,850] prop_3) imply prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - negation
  - until [411,850]
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-51
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 51
  written: (((prop_4 U prop_1) & prop_2) & prop_3)
  spec:
    stl_formula: (((prop_4 U prop_1) & prop_2) & prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - and
  - until
  - prop_4
  - prop_1
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-9
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 9
  written: (G[268,362] (prop_2 <-> prop_3) -> prop_1)
  spec:
    stl_formula: (G[268,362] (prop_2 <-> prop_3) -> prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - globally [268,362]
  - equal
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_loop_1_word-59
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 59
  written: ((prop_1 equal prop_2) and prop_3)
  spec:
    stl_formula: ((prop_1 equal prop_2) and prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - equal
  - prop_1
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-41
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 41
  written: (F (prop_2 <-> prop_1) <-> prop_3)
  spec:
    stl_formula: (F (prop_2 <-> prop_1) <-> prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - finally
  - equal
  - prop_2
  - prop_1
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-57
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 57
  written: (((prop_2 U prop_4) | prop_3) | prop_1)
  spec:
    stl_formula: (((prop_2 U prop_4) | prop_3) | prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - or
  - until
  - prop_2
  - prop_4
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_4_word-58
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_4_word.jsonl
    row: 58
  written: (negation (prop_3 & prop_1) U prop_2)
  spec:
    stl_formula: (negation (prop_3 & prop_1) U prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - until
  - negation
  - and
  - prop_3
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-38
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 38
  written: (((prop_1 equal prop_3) until[431,557] prop_2) and prop_4)
  spec:
    stl_formula: (((prop_1 equal prop_3) until[431,557] prop_2) and prop_4)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - until [431,557]
  - equal
  - prop_1
  - prop_3
  - prop_2
  - prop_4
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-25
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 25
  written: (F[374,419] (prop_2 <-> prop_3) | prop_1)
  spec:
    stl_formula: (F[374,419] (prop_2 <-> prop_3) | prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - finally [374,419]
  - equal
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-25
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 25
  written: (((prop_2 <-> prop_4) -> prop_3) -> prop_1)
  spec:
    stl_formula: (((prop_2 <-> prop_4) -> prop_3) -> prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - imply
  - equal
  - prop_2
  - prop_4
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_7_word-70
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_7_word.jsonl
    row: 70
  written: (((prop_3 <-> prop_2) U prop_1) & prop_4)
  spec:
    stl_formula: (((prop_3 <-> prop_2) U prop_1) & prop_4)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - until
  - equal
  - prop_3
  - prop_2
  - prop_1
  - prop_4
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_7_word-26
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_7_word.jsonl
    row: 26
  written: (((prop_3 U[391,525] prop_2) & prop_1) & prop_4)
  spec:
    stl_formula: (((prop_3 U[391,525] prop_2) & prop_1) & prop_4)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - and
  - until [391,525]
  - prop_3
  - prop_2
  - prop_1
  - prop_4
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_7_word-67
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_7_word.jsonl
    row: 67
  written: (F (prop_1 & prop_2) <-> prop_3)
  spec:
    stl_formula: (F (prop_1 & prop_2) <-> prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - finally
  - and
  - prop_1
  - prop_2
  - prop_3
- id: nl2tl-gpt3-output_davinci_loop_2_word-86
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 86
  written: ((negation prop_2 until prop_3) and prop_1)
  spec:
    stl_formula: ((negation prop_2 until prop_3) and prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - until
  - negation
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_4_word-57
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_4_word.jsonl
    row: 57
  written: (negation (prop_2 -> prop_1) -> prop_3)
  spec:
    stl_formula: (negation (prop_2 -> prop_1) -> prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - negation
  - imply
  - prop_2
  - prop_1
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_short_1_word-2
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_short_1_word.jsonl
    row: 2
  written: ((prop_3 | prop_2) U[237,246] prop_1)
  spec:
    stl_formula: ((prop_3 | prop_2) U[237,246] prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - until [237,246]
  - or
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_7_word-9
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_7_word.jsonl
    row: 9
  written: (((prop_4 | prop_2) | prop_3) U prop_1)
  spec:
    stl_formula: (((prop_4 | prop_2) | prop_3) U prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - until
  - or
  - or
  - prop_4
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-61
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 61
  written: (G[223,578] (prop_2 <-> prop_1) <-> prop_3)
  spec:
    stl_formula: (G[223,578] (prop_2 <-> prop_1) <-> prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - globally [223,578]
  - equal
  - prop_2
  - prop_1
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-48
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 48
  written: (((prop_1 <-> prop_3) & prop_2) -> prop_4)
  spec:
    stl_formula: (((prop_1 <-> prop_3) & prop_2) -> prop_4)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - and
  - equal
  - prop_1
  - prop_3
  - prop_2
  - prop_4
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-54
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 54
  written: (F (prop_1 -> prop_3) -> prop_2)
  spec:
    stl_formula: (F (prop_1 -> prop_3) -> prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - finally
  - imply
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_7_word-61
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_7_word.jsonl
    row: 61
  written: (negation (prop_1 | prop_3) <-> prop_2)
  spec:
    stl_formula: (negation (prop_1 | prop_3) <-> prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - negation
  - or
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-48
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 48
  written: ((negation prop_1 <-> prop_3) U prop_2)
  spec:
    stl_formula: ((negation prop_1 <-> prop_3) U prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - until
  - equal
  - negation
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-1
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 1
  written: (((prop_4 & prop_3) -> prop_2) | prop_1)
  spec:
    stl_formula: (((prop_4 & prop_3) -> prop_2) | prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - imply
  - and
  - prop_4
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-19
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 19
  written: (globally[496,504] (prop_3 or prop_2) and prop_1)
  spec:
    stl_formula: (globally[496,504] (prop_3 or prop_2) and prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - globally [496,504]
  - or
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_loop_1_word-30
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 30
  written: negation (finally [300,344] ((prop_2 imply prop_3) and prop_1))
  spec:
    stl_formula: negation (finally [300,344] ((prop_2 imply prop_3) and prop_1))
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - negation
  - finally [300,344]
  - and
  - imply
  - prop_2
  - prop_3
  - prop_1
- id: nl2tl-gpt3-output_davinci_loop_2_word-30
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_2_word.jsonl
    row: 30
  written: (negation (prop_3 imply prop_2) until prop_1)
  spec:
    stl_formula: (negation (prop_3 imply prop_2) until prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - until
  - negation
  - imply
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_loop_1_word-3
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 3
  written: ((negation prop_2 imply prop_1) or prop_3)
  spec:
    stl_formula: ((negation prop_2 imply prop_1) or prop_3)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - imply
  - negation
  - prop_2
  - prop_1
  - prop_3
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_8_word-47
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_8_word.jsonl
    row: 47
  written: (negation (prop_3 and prop_1) until prop_2)
  spec:
    stl_formula: (negation (prop_3 and prop_1) until prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - until
  - negation
  - and
  - prop_3
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_4_word-23
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_4_word.jsonl
    row: 23
  written: (F (prop_1 <-> prop_3) <-> prop_2)
  spec:
    stl_formula: (F (prop_1 <-> prop_3) <-> prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - finally
  - equal
  - prop_1
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_6_word-33
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_6_word.jsonl
    row: 33
  written: ((G[64,323] prop_3 -> prop_2) <-> prop_1)
  spec:
    stl_formula: ((G[64,323] prop_3 -> prop_2) <-> prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - imply
  - globally [64,323]
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-16
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 16
  written: (negation (prop_3 & prop_2) <-> prop_1)
  spec:
    stl_formula: (negation (prop_3 & prop_2) <-> prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - negation
  - and
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_7_word-55
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_7_word.jsonl
    row: 55
  written: (((prop_3 | prop_1) | prop_4) -> prop_2)
  spec:
    stl_formula: (((prop_3 | prop_1) | prop_4) -> prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - or
  - or
  - prop_3
  - prop_1
  - prop_4
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_short_1_word-48
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_short_1_word.jsonl
    row: 48
  written: (negation prop_1 <-> prop_2)
  spec:
    stl_formula: (negation prop_1 <-> prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - negation
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_3_word-24
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_3_word.jsonl
    row: 24
  written: (negation (prop_3 | prop_2) -> prop_1)
  spec:
    stl_formula: (negation (prop_3 | prop_2) -> prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - negation
  - or
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-9
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 9
  written: (G (prop_3 <-> prop_1) <-> prop_2)
  spec:
    stl_formula: (G (prop_3 <-> prop_1) <-> prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - equal
  - globally
  - equal
  - prop_3
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_long_5_word-35
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_long_5_word.jsonl
    row: 35
  written: (((prop_4 -> prop_3) U prop_1) | prop_2)
  spec:
    stl_formula: (((prop_4 -> prop_3) U prop_1) | prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - or
  - until
  - imply
  - prop_4
  - prop_3
  - prop_1
  - prop_2
- id: nl2tl-gpt3-output_davinci_loop_1_word-29
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_loop_1_word.jsonl
    row: 29
  written: (((prop_1 or prop_4) equal prop_3) and prop_2)
  spec:
    stl_formula: (((prop_1 or prop_4) equal prop_3) and prop_2)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - and
  - equal
  - or
  - prop_1
  - prop_4
  - prop_3
  - prop_2
- id: nl2tl-gpt3-output_davinci_gen_ltl_short_1_word-42
  source:
    dataset: NL2TL GPT-3 generated (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/253ca93c7e02bf9633a9e0fdc4b6157aa00f8882/dataset/Word_predict/output_davinci_gen_ltl_short_1_word.jsonl
    row: 42
  written: ((prop_3 | prop_2) -> prop_1)
  spec:
    stl_formula: ((prop_3 | prop_2) -> prop_1)
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_prefix:
  - imply
  - or
  - prop_3
  - prop_2
  - prop_1
- id: nl2tl-infix-37
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 37
  written: ( ( negation prop_1 equal prop_3 ) and prop_2 )
  spec:
    stl_formula: ( ( negation prop_1 equal prop_3 ) and prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: ((negation prop_1 <-> prop_3) & prop_2)
- id: nl2tl-infix-1269
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 1269
  written: globally ( ( prop_1 and prop_2 ) imply globally [0,20] ( finally [0,8] prop_3 ) )
  spec:
    stl_formula: globally ( ( prop_1 and prop_2 ) imply globally [0,20] ( finally [0,8] prop_3 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 & prop_2) -> G[0,20] (F[0,8] prop_3))
- id: nl2tl-infix-67
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 67
  written: ( globally [92,225] ( prop_3 imply prop_2 ) and prop_1 )
  spec:
    stl_formula: ( globally [92,225] ( prop_3 imply prop_2 ) and prop_1 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (globally [92,225] (prop_3 imply prop_2) and prop_1)
- id: nl2tl-infix-1552
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 1552
  written: globally ( prop_1 imply ( prop_3 until [9,31] prop_2 ) )
  spec:
    stl_formula: globally ( prop_1 imply ( prop_3 until [9,31] prop_2 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (prop_1 -> (prop_3 U[9,31] prop_2))
- id: nl2tl-infix-1631
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 1631
  written: globally ( ( prop_1 and prop_2 ) imply finally [46,56] ( globally [2,8] prop_3 ) )
  spec:
    stl_formula: globally ( ( prop_1 and prop_2 ) imply finally [46,56] ( globally [2,8] prop_3 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 & prop_2) -> F[46,56] (G[2,8] prop_3))
- id: nl2tl-infix-23
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 23
  written: ( ( prop_1 until prop_2 ) equal prop_3 )
  spec:
    stl_formula: ( ( prop_1 until prop_2 ) equal prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: ((prop_1 U prop_2) <-> prop_3)
- id: nl2tl-infix-2250
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 2250
  written: globally ( prop_1 imply ( prop_3 until [1,11] prop_2 ) )
  spec:
    stl_formula: globally ( prop_1 imply ( prop_3 until [1,11] prop_2 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (prop_1 -> (prop_3 U[1,11] prop_2))
- id: nl2tl-infix-42
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 42
  written: ( ( ( prop_3 equal prop_4 ) and prop_2 ) imply prop_1 )
  spec:
    stl_formula: ( ( ( prop_3 equal prop_4 ) and prop_2 ) imply prop_1 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_3 <-> prop_4) & prop_2) -> prop_1)
- id: nl2tl-infix-42-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 42
  written: ( ( ( prop_1 imply prop_3 ) until [1,163] prop_2 ) or prop_4 )
  spec:
    stl_formula: ( ( ( prop_1 imply prop_3 ) until [1,163] prop_2 ) or prop_4 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_1 imply prop_3) until [1,163] prop_2) or prop_4)
- id: nl2tl-infix-35
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 35
  written: ( ( globally [26,159] ( negation prop_2 ) and prop_1 ) and prop_3 )
  spec:
    stl_formula: ( ( globally [26,159] ( negation prop_2 ) and prop_1 ) and prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: ((G[26,159] (negation prop_2) & prop_1) & prop_3)
- id: nl2tl-infix-58
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 58
  written: ( finally ( prop_2 equal prop_3 ) or prop_1 )
  spec:
    stl_formula: ( finally ( prop_2 equal prop_3 ) or prop_1 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (F (prop_2 <-> prop_3) | prop_1)
- id: nl2tl-infix-48
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 48
  written: globally ( ( prop_1 or prop_2 ) imply finally [59,100] prop_3 )
  spec:
    stl_formula: globally ( ( prop_1 or prop_2 ) imply finally [59,100] prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 | prop_2) -> F[59,100] prop_3)
- id: nl2tl-infix-7657
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 7657
  written: globally ( ( prop_1 and prop_2 ) imply globally [58,67] prop_3 )
  spec:
    stl_formula: globally ( ( prop_1 and prop_2 ) imply globally [58,67] prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 & prop_2) -> G[58,67] prop_3)
- id: nl2tl-infix-39
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 39
  written: ( ( ( prop_2 imply prop_4 ) equal prop_3 ) and prop_1 )
  spec:
    stl_formula: ( ( ( prop_2 imply prop_4 ) equal prop_3 ) and prop_1 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_2 -> prop_4) <-> prop_3) & prop_1)
- id: nl2tl-infix-18
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 18
  written: ( globally [450,560] ( prop_3 equal prop_1 ) imply prop_2 )
  spec:
    stl_formula: ( globally [450,560] ( prop_3 equal prop_1 ) imply prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (globally[450,560] (prop_3 equal prop_1) imply prop_2)
- id: nl2tl-infix-2310
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 2310
  written: globally ( ( prop_1 and prop_2 ) imply finally [18,72] ( globally [1,4] prop_3 ) )
  spec:
    stl_formula: globally ( ( prop_1 and prop_2 ) imply finally [18,72] ( globally [1,4] prop_3 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 & prop_2) -> F[18,72] (G[1,4] prop_3))
- id: nl2tl-infix-1761
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 1761
  written: globally ( ( prop_1 and prop_2 ) imply globally [28,48] ( finally prop_3 ) )
  spec:
    stl_formula: globally ( ( prop_1 and prop_2 ) imply globally [28,48] ( finally prop_3 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 & prop_2) -> G[28,48] (F prop_3))
- id: nl2tl-infix-10
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 10
  written: ( ( ( prop_3 equal prop_1 ) until prop_4 ) imply prop_2 )
  spec:
    stl_formula: ( ( ( prop_3 equal prop_1 ) until prop_4 ) imply prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_3 equal prop_1) until prop_4) imply prop_2)
- id: nl2tl-infix-38
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 38
  written: ( finally [47,200] ( prop_3 or prop_1 ) equal prop_2 )
  spec:
    stl_formula: ( finally [47,200] ( prop_3 or prop_1 ) equal prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (F[47,200] (prop_3 | prop_1) <-> prop_2)
- id: nl2tl-infix-4
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 4
  written: ( globally [178,555] ( prop_2 or prop_3 ) and prop_1 )
  spec:
    stl_formula: ( globally [178,555] ( prop_2 or prop_3 ) and prop_1 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (globally [178,555] (prop_2 or prop_3) and prop_1)
- id: nl2tl-infix-1726
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 1726
  written: globally ( ( prop_1 or prop_2 ) imply finally [40,75] prop_3 )
  spec:
    stl_formula: globally ( ( prop_1 or prop_2 ) imply finally [40,75] prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 | prop_2) -> F[40,75] prop_3)
- id: nl2tl-infix-1
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 1
  written: ( ( ( prop_4 equal prop_2 ) and prop_3 ) imply prop_1 )
  spec:
    stl_formula: ( ( ( prop_4 equal prop_2 ) and prop_3 ) imply prop_1 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_4 <-> prop_2) & prop_3) -> prop_1)
- id: nl2tl-infix-41
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 41
  written: ( negation ( prop_1 and prop_3 ) equal prop_2 )
  spec:
    stl_formula: ( negation ( prop_1 and prop_3 ) equal prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (negation (prop_1 & prop_3) <-> prop_2)
- id: nl2tl-infix-12
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 12
  written: ( ( ( prop_3 equal prop_4 ) or prop_1 ) or prop_2 )
  spec:
    stl_formula: ( ( ( prop_3 equal prop_4 ) or prop_1 ) or prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_3 <-> prop_4) | prop_1) | prop_2)
- id: nl2tl-infix-7545
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 7545
  written: globally ( prop_1 imply globally [14,15] ( finally [0,27] prop_2 ) )
  spec:
    stl_formula: globally ( prop_1 imply globally [14,15] ( finally [0,27] prop_2 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (prop_1 -> G[14,15] (F[0,27] prop_2))
- id: nl2tl-infix-30
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 30
  written: ( ( prop_2 or prop_1 ) until [37,110] prop_3 )
  spec:
    stl_formula: ( ( prop_2 or prop_1 ) until [37,110] prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: ((prop_2 | prop_1) U[37,110] prop_3)
- id: nl2tl-infix-7585
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 7585
  written: globally ( prop_1 imply globally [9,23] ( finally prop_2 ) )
  spec:
    stl_formula: globally ( prop_1 imply globally [9,23] ( finally prop_2 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (prop_1 -> G[9,23] (F prop_2))
- id: nl2tl-infix-43
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 43
  written: ( ( ( prop_1 equal prop_4 ) and prop_2 ) imply prop_3 )
  spec:
    stl_formula: ( ( ( prop_1 equal prop_4 ) and prop_2 ) imply prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_1 <-> prop_4) & prop_2) -> prop_3)
- id: nl2tl-infix-45
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 45
  written: ( ( ( prop_3 equal prop_4 ) until [333,608] prop_1 ) imply prop_2 )
  spec:
    stl_formula: ( ( ( prop_3 equal prop_4 ) until [333,608] prop_1 ) imply prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_3 equal prop_4) until[333,608] prop_1) imply prop_2)
- id: nl2tl-infix-3
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 3
  written: ( finally ( prop_2 equal prop_1 ) imply prop_3 )
  spec:
    stl_formula: ( finally ( prop_2 equal prop_1 ) imply prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (F (prop_2 <-> prop_1) -> prop_3)
- id: nl2tl-infix-33
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 33
  written: ( ( prop_2 until [319,738] prop_1 ) equal prop_3 )
  spec:
    stl_formula: ( ( prop_2 until [319,738] prop_1 ) equal prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: ((prop_2 U[319,738] prop_1) <-> prop_3)
- id: nl2tl-infix-2112
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 2112
  written: globally ( ( prop_1 or prop_2 ) imply globally [34,40] prop_3 )
  spec:
    stl_formula: globally ( ( prop_1 or prop_2 ) imply globally [34,40] prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 | prop_2) -> G[34,40] prop_3)
- id: nl2tl-infix-31
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 31
  written: ( ( globally [149,154] prop_2 imply prop_1 ) or prop_3 )
  spec:
    stl_formula: ( ( globally [149,154] prop_2 imply prop_1 ) or prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: ((G[149,154] prop_2 -> prop_1) | prop_3)
- id: nl2tl-infix-7658
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 7658
  written: globally ( ( prop_1 and prop_2 ) imply globally [0,56] prop_3 )
  spec:
    stl_formula: globally ( ( prop_1 and prop_2 ) imply globally [0,56] prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 & prop_2) -> G[0,56] prop_3)
- id: nl2tl-infix-69
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 69
  written: ( ( ( prop_2 or prop_4 ) equal prop_1 ) and prop_3 )
  spec:
    stl_formula: ( ( ( prop_2 or prop_4 ) equal prop_1 ) and prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_2 or prop_4) equal prop_1) and prop_3)
- id: nl2tl-infix-21
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 21
  written: globally ( ( prop_1 and prop_2 ) imply finally [46,56] ( globally [2,8] prop_3 ) )
  spec:
    stl_formula: globally ( ( prop_1 and prop_2 ) imply finally [46,56] ( globally [2,8] prop_3 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 & prop_2) -> F[46,56] (G[2,8] prop_3))
- id: nl2tl-infix-5
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 5
  written: ( ( prop_3 equal prop_2 ) and prop_1 )
  spec:
    stl_formula: ( ( prop_3 equal prop_2 ) and prop_1 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: ((prop_3 <-> prop_2) & prop_1)
- id: nl2tl-infix-7587
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 7587
  written: globally ( prop_1 imply globally [18,63] ( finally prop_2 ) )
  spec:
    stl_formula: globally ( prop_1 imply globally [18,63] ( finally prop_2 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (prop_1 -> G[18,63] (F prop_2))
- id: nl2tl-infix-41-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 41
  written: ( finally [355,471] ( prop_1 or prop_2 ) equal prop_3 )
  spec:
    stl_formula: ( finally [355,471] ( prop_1 or prop_2 ) equal prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (finally[355,471] (prop_1 or prop_2) equal prop_3)
- id: nl2tl-infix-1953
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 1953
  written: globally ( ( prop_1 or prop_2 ) imply globally [46,58] prop_3 )
  spec:
    stl_formula: globally ( ( prop_1 or prop_2 ) imply globally [46,58] prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 | prop_2) -> G[46,58] prop_3)
- id: nl2tl-infix-26
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 26
  written: ( ( ( prop_4 and prop_1 ) until prop_2 ) equal prop_3 )
  spec:
    stl_formula: ( ( ( prop_4 and prop_1 ) until prop_2 ) equal prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_4 and prop_1) until prop_2) equal prop_3)
- id: nl2tl-infix-39-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 39
  written: globally ( ( prop_1 or prop_2 ) imply finally [4,28] prop_3 )
  spec:
    stl_formula: globally ( ( prop_1 or prop_2 ) imply finally [4,28] prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 | prop_2) -> F[4,28] prop_3)
- id: nl2tl-infix-59
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 59
  written: ( ( ( prop_3 equal prop_1 ) imply prop_4 ) imply prop_2 )
  spec:
    stl_formula: ( ( ( prop_3 equal prop_1 ) imply prop_4 ) imply prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_3 <-> prop_1) -> prop_4) -> prop_2)
- id: nl2tl-infix-46
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 46
  written: ( ( ( prop_1 and prop_2 ) equal prop_4 ) until prop_3 )
  spec:
    stl_formula: ( ( ( prop_1 and prop_2 ) equal prop_4 ) until prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_1 and prop_2) equal prop_4) until prop_3)
- id: nl2tl-infix-7603
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 7603
  written: globally ( ( prop_1 and prop_2 ) imply globally [6,16] prop_3 )
  spec:
    stl_formula: globally ( ( prop_1 and prop_2 ) imply globally [6,16] prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 & prop_2) -> G[6,16] prop_3)
- id: nl2tl-infix-63
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 63
  written: ( ( ( prop_1 imply prop_4 ) until [102,542] prop_3 ) or prop_2 )
  spec:
    stl_formula: ( ( ( prop_1 imply prop_4 ) until [102,542] prop_3 ) or prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_1 imply prop_4) until[102,542] prop_3) or prop_2)
- id: nl2tl-infix-12-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 12
  written: ( ( negation prop_3 until [109,379] prop_1 ) or prop_2 )
  spec:
    stl_formula: ( ( negation prop_3 until [109,379] prop_1 ) or prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: ((negation prop_3 until [109,379] prop_1) or prop_2)
- id: nl2tl-infix-43-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 43
  written: globally ( ( prop_1 and prop_2 ) imply ( prop_4 until [4,49] prop_3 ) )
  spec:
    stl_formula: globally ( ( prop_1 and prop_2 ) imply ( prop_4 until [4,49] prop_3 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 & prop_2) -> (prop_4 U[4,49] prop_3))
- id: nl2tl-infix-51
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 51
  written: ( ( negation prop_1 and prop_2 ) equal prop_3 )
  spec:
    stl_formula: ( ( negation prop_1 and prop_2 ) equal prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: ((negation prop_1 & prop_2) <-> prop_3)
- id: nl2tl-infix-49
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 49
  written: ( finally [369,497] ( prop_1 equal prop_2 ) or prop_3 )
  spec:
    stl_formula: ( finally [369,497] ( prop_1 equal prop_2 ) or prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (F[369,497] (prop_1 <-> prop_2) | prop_3)
- id: nl2tl-infix-30-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 30
  written: globally ( prop_1 imply globally [24,31] prop_2 )
  spec:
    stl_formula: globally ( prop_1 imply globally [24,31] prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (prop_1 -> G[24,31] prop_2)
- id: nl2tl-infix-1165
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 1165
  written: globally ( ( prop_1 and prop_2 ) imply globally [12,29] ( finally [54,81] prop_3 ) )
  spec:
    stl_formula: globally ( ( prop_1 and prop_2 ) imply globally [12,29] ( finally [54,81] prop_3 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 & prop_2) -> G[12,29] (F[54,81] prop_3))
- id: nl2tl-infix-1870
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 1870
  written: globally ( prop_1 imply ( prop_3 until [26,73] prop_2 ) )
  spec:
    stl_formula: globally ( prop_1 imply ( prop_3 until [26,73] prop_2 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (prop_1 -> (prop_3 U[26,73] prop_2))
- id: nl2tl-infix-31-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 31
  written: ( ( ( prop_4 until prop_3 ) equal prop_1 ) and prop_2 )
  spec:
    stl_formula: ( ( ( prop_4 until prop_3 ) equal prop_1 ) and prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_4 U prop_3) <-> prop_1) & prop_2)
- id: nl2tl-infix-9
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 9
  written: ( globally ( prop_3 equal prop_1 ) equal prop_2 )
  spec:
    stl_formula: ( globally ( prop_3 equal prop_1 ) equal prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (G (prop_3 <-> prop_1) <-> prop_2)
- id: nl2tl-infix-9-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 9
  written: ( ( ( prop_4 equal prop_1 ) or prop_2 ) imply prop_3 )
  spec:
    stl_formula: ( ( ( prop_4 equal prop_1 ) or prop_2 ) imply prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_4 equal prop_1) or prop_2) imply prop_3)
- id: nl2tl-infix-26-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 26
  written: ( ( ( prop_3 until [391,525] prop_2 ) and prop_1 ) and prop_4 )
  spec:
    stl_formula: ( ( ( prop_3 until [391,525] prop_2 ) and prop_1 ) and prop_4 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_3 U[391,525] prop_2) & prop_1) & prop_4)
- id: nl2tl-infix-7544
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 7544
  written: globally ( prop_1 imply globally [36,57] ( finally [20,47] prop_2 ) )
  spec:
    stl_formula: globally ( prop_1 imply globally [36,57] ( finally [20,47] prop_2 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (prop_1 -> G[36,57] (F[20,47] prop_2))
- id: nl2tl-infix-34
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 34
  written: ( negation ( finally [95,437] prop_1 ) imply prop_2 )
  spec:
    stl_formula: ( negation ( finally [95,437] prop_1 ) imply prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: (negation (F[95,437] prop_1) -> prop_2)
- id: nl2tl-infix-1761-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 1761
  written: globally ( ( prop_1 and prop_2 ) imply globally [28,48] ( finally prop_3 ) )
  spec:
    stl_formula: globally ( ( prop_1 and prop_2 ) imply globally [28,48] ( finally prop_3 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 & prop_2) -> G[28,48] (F prop_3))
- id: nl2tl-infix-46-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 46
  written: ( ( negation prop_3 equal prop_1 ) and prop_2 )
  spec:
    stl_formula: ( ( negation prop_3 equal prop_1 ) and prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: ((negation prop_3 <-> prop_1) & prop_2)
- id: nl2tl-infix-24
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 24
  written: ( ( ( prop_1 imply prop_3 ) equal prop_2 ) imply prop_4 )
  spec:
    stl_formula: ( ( ( prop_1 imply prop_3 ) equal prop_2 ) imply prop_4 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_1 imply prop_3) equal prop_2) imply prop_4)
- id: nl2tl-infix-1675
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 1675
  written: globally ( ( prop_1 or prop_2 ) imply finally [4,28] prop_3 )
  spec:
    stl_formula: globally ( ( prop_1 or prop_2 ) imply finally [4,28] prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 | prop_2) -> F[4,28] prop_3)
- id: nl2tl-infix-44
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 44
  written: ( finally [110,262] ( prop_2 imply prop_3 ) equal prop_1 )
  spec:
    stl_formula: ( finally [110,262] ( prop_2 imply prop_3 ) equal prop_1 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (F[110,262] (prop_2 -> prop_3) <-> prop_1)
- id: nl2tl-infix-63-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 63
  written: ( finally [2,246] ( prop_3 imply prop_2 ) and prop_1 )
  spec:
    stl_formula: ( finally [2,246] ( prop_3 imply prop_2 ) and prop_1 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (F[2,246] (prop_3 -> prop_2) & prop_1)
- id: nl2tl-infix-56
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 56
  written: globally ( prop_1 imply ( prop_3 until [10,82] prop_2 ) )
  spec:
    stl_formula: globally ( prop_1 imply ( prop_3 until [10,82] prop_2 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (prop_1 -> (prop_3 U[10,82] prop_2))
- id: nl2tl-infix-19
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 19
  written: ( ( ( prop_4 imply prop_3 ) until [379,673] prop_1 ) and prop_2 )
  spec:
    stl_formula: ( ( ( prop_4 imply prop_3 ) until [379,673] prop_1 ) and prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_4 imply prop_3) until [379,673] prop_1) and prop_2)
- id: nl2tl-infix-43-3
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 43
  written: ( ( prop_2 until [117,349] prop_1 ) imply prop_3 )
  spec:
    stl_formula: ( ( prop_2 until [117,349] prop_1 ) imply prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: ((prop_2 U[117,349] prop_1) -> prop_3)
- id: nl2tl-infix-7544-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 7544
  written: globally ( prop_1 imply globally [36,57] ( finally [20,47] prop_2 ) )
  spec:
    stl_formula: globally ( prop_1 imply globally [36,57] ( finally [20,47] prop_2 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (prop_1 -> G[36,57] (F[20,47] prop_2))
- id: nl2tl-infix-14
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 14
  written: ( ( ( prop_3 equal prop_1 ) or prop_4 ) or prop_2 )
  spec:
    stl_formula: ( ( ( prop_3 equal prop_1 ) or prop_4 ) or prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_3 <-> prop_1) | prop_4) | prop_2)
- id: nl2tl-infix-32
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 32
  written: globally ( ( prop_1 or prop_2 ) imply globally [46,58] prop_3 )
  spec:
    stl_formula: globally ( ( prop_1 or prop_2 ) imply globally [46,58] prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 | prop_2) -> G[46,58] prop_3)
- id: nl2tl-infix-1619
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 1619
  written: globally ( ( prop_1 and prop_2 ) imply finally [11,70] ( globally [44,75] prop_3 ) )
  spec:
    stl_formula: globally ( ( prop_1 and prop_2 ) imply finally [11,70] ( globally [44,75] prop_3 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 & prop_2) -> F[11,70] (G[44,75] prop_3))
- id: nl2tl-infix-68
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 68
  written: ( negation ( globally [379,745] ( prop_1 or prop_3 ) ) or prop_2 )
  spec:
    stl_formula: ( negation ( globally [379,745] ( prop_1 or prop_3 ) ) or prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (negation (G[379,745] (prop_1 | prop_3)) | prop_2)
- id: nl2tl-infix-7
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 7
  written: ( ( ( prop_1 and prop_2 ) equal prop_4 ) imply prop_3 )
  spec:
    stl_formula: ( ( ( prop_1 and prop_2 ) equal prop_4 ) imply prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_1 & prop_2) <-> prop_4) -> prop_3)
- id: nl2tl-infix-25
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 25
  written: globally ( ( prop_1 or prop_2 ) imply finally [23,38] prop_3 )
  spec:
    stl_formula: globally ( ( prop_1 or prop_2 ) imply finally [23,38] prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 | prop_2) -> F[23,38] prop_3)
- id: nl2tl-infix-34-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 34
  written: ( ( ( prop_3 and prop_2 ) or prop_1 ) equal prop_4 )
  spec:
    stl_formula: ( ( ( prop_3 and prop_2 ) or prop_1 ) equal prop_4 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_3 & prop_2) | prop_1) <-> prop_4)
- id: nl2tl-infix-35-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 35
  written: ( globally [86,251] ( prop_2 or prop_1 ) and prop_3 )
  spec:
    stl_formula: ( globally [86,251] ( prop_2 or prop_1 ) and prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (globally[86,251] (prop_2 or prop_1) and prop_3)
- id: nl2tl-infix-6
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 6
  written: ( ( negation prop_1 equal prop_2 ) until prop_3 )
  spec:
    stl_formula: ( ( negation prop_1 equal prop_2 ) until prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: ((negation prop_1 <-> prop_2) U prop_3)
- id: nl2tl-infix-2281
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 2281
  written: globally ( ( prop_1 and prop_2 ) imply globally [4,47] prop_3 )
  spec:
    stl_formula: globally ( ( prop_1 and prop_2 ) imply globally [4,47] prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 & prop_2) -> G[4,47] prop_3)
- id: nl2tl-infix-4-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 4
  written: ( globally [145,584] ( prop_1 or prop_2 ) or prop_3 )
  spec:
    stl_formula: ( globally [145,584] ( prop_1 or prop_2 ) or prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (G[145,584] (prop_1 | prop_2) | prop_3)
- id: nl2tl-infix-19-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 19
  written: ( ( globally [192,240] prop_3 or prop_1 ) equal prop_2 )
  spec:
    stl_formula: ( ( globally [192,240] prop_3 or prop_1 ) equal prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: ((G[192,240] prop_3 | prop_1) <-> prop_2)
- id: nl2tl-infix-94
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 94
  written: ( ( ( prop_3 and prop_2 ) or prop_4 ) equal prop_1 )
  spec:
    stl_formula: ( ( ( prop_3 and prop_2 ) or prop_4 ) equal prop_1 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_3 and prop_2) or prop_4) equal prop_1)
- id: nl2tl-infix-99
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 99
  written: ( finally [456,953] ( prop_1 imply prop_2 ) or prop_3 )
  spec:
    stl_formula: ( finally [456,953] ( prop_1 imply prop_2 ) or prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (finally [456,953] (prop_1 imply prop_2) or prop_3)
- id: nl2tl-infix-14-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 14
  written: globally ( ( prop_1 until prop_2 ) imply globally [22,84] prop_3 )
  spec:
    stl_formula: globally ( ( prop_1 until prop_2 ) imply globally [22,84] prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 U prop_2) -> G[22,84] prop_3)
- id: nl2tl-infix-3-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 3
  written: ( negation ( prop_3 or prop_1 ) imply prop_2 )
  spec:
    stl_formula: ( negation ( prop_3 or prop_1 ) imply prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: (negation (prop_3 or prop_1) imply prop_2)
- id: nl2tl-infix-5871
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 5871
  written: ( prop_1 until finally prop_2 )
  spec:
    stl_formula: ( prop_1 until finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: (prop_1 U F prop_2)
- id: nl2tl-infix-49-2
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 49
  written: globally ( prop_1 imply ( prop_2 until prop_3 ) )
  spec:
    stl_formula: globally ( prop_1 imply ( prop_2 until prop_3 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (prop_1 -> (prop_2 U prop_3))
- id: nl2tl-infix-3261
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 3261
  written: finally ( prop_1 or finally prop_2 )
  spec:
    stl_formula: finally ( prop_1 or finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 | F prop_2)
- id: nl2tl-infix-6658
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 6658
  written: finally ( prop_1 until prop_2 )
  spec:
    stl_formula: finally ( prop_1 until prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 U prop_2)
- id: nl2tl-infix-8887
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 8887
  written: finally ( prop_1 or globally prop_2 )
  spec:
    stl_formula: finally ( prop_1 or globally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 | G prop_2)
- id: nl2tl-infix-5526
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 5526
  written: ( prop_1 and finally prop_2 )
  spec:
    stl_formula: ( prop_1 and finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: (prop_1 & F prop_2)
- id: nl2tl-infix-3421
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 3421
  written: finally ( prop_1 and finally prop_2 )
  spec:
    stl_formula: finally ( prop_1 and finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 & F prop_2)
- id: nl2tl-infix-5909
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 5909
  written: finally ( prop_1 and prop_2 )
  spec:
    stl_formula: finally ( prop_1 and prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 & prop_2)
- id: nl2tl-infix-5736
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 5736
  written: finally ( prop_1 and finally prop_2 )
  spec:
    stl_formula: finally ( prop_1 and finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 & F prop_2)
- id: nl2tl-infix-1204
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 1204
  written: globally ( prop_1 imply ( prop_2 and prop_3 ) )
  spec:
    stl_formula: globally ( prop_1 imply ( prop_2 and prop_3 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (prop_1 -> (prop_2 & prop_3))
- id: nl2tl-infix-5772
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 5772
  written: finally ( prop_1 until finally prop_2 )
  spec:
    stl_formula: finally ( prop_1 until finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 U F prop_2)
- id: nl2tl-infix-8072
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 8072
  written: finally ( prop_1 and finally prop_2 )
  spec:
    stl_formula: finally ( prop_1 and finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 & F prop_2)
- id: nl2tl-infix-7716
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 7716
  written: globally ( prop_1 imply ( prop_2 or prop_3 ) )
  spec:
    stl_formula: globally ( prop_1 imply ( prop_2 or prop_3 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (prop_1 -> (prop_2 | prop_3))
- id: nl2tl-infix-1436
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 1436
  written: globally ( ( prop_1 and prop_2 ) imply ( prop_3 or prop_4 ) )
  spec:
    stl_formula: globally ( ( prop_1 and prop_2 ) imply ( prop_3 or prop_4 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 & prop_2) -> (prop_3 | prop_4))
- id: nl2tl-infix-4827
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 4827
  written: finally ( prop_1 or finally prop_2 )
  spec:
    stl_formula: finally ( prop_1 or finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 | F prop_2)
- id: nl2tl-infix-2437
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 2437
  written: globally ( prop_1 and finally prop_2 )
  spec:
    stl_formula: globally ( prop_1 and finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (prop_1 & F prop_2)
- id: nl2tl-infix-710
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 710
  written: finally ( prop_1 and prop_2 )
  spec:
    stl_formula: finally ( prop_1 and prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 & prop_2)
- id: nl2tl-infix-6096
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 6096
  written: ( prop_1 imply finally prop_2 )
  spec:
    stl_formula: ( prop_1 imply finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: (prop_1 -> F prop_2)
- id: nl2tl-infix-3824
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 3824
  written: ( prop_1 or finally prop_2 )
  spec:
    stl_formula: ( prop_1 or finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: (prop_1 | F prop_2)
- id: nl2tl-infix-4787
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 4787
  written: globally ( prop_1 or finally prop_2 )
  spec:
    stl_formula: globally ( prop_1 or finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (prop_1 | F prop_2)
- id: nl2tl-infix-531
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 531
  written: finally ( prop_1 or finally prop_2 )
  spec:
    stl_formula: finally ( prop_1 or finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 | F prop_2)
- id: nl2tl-infix-860
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 860
  written: ( prop_1 and prop_2 )
  spec:
    stl_formula: ( prop_1 and prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: (prop_1 & prop_2)
- id: nl2tl-infix-171
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 171
  written: finally ( prop_1 and globally ( negation prop_2 ) )
  spec:
    stl_formula: finally ( prop_1 and globally ( negation prop_2 ) )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 & G (negation prop_2))
- id: nl2tl-infix-3918
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 3918
  written: finally ( prop_1 and finally prop_2 )
  spec:
    stl_formula: finally ( prop_1 and finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 & F prop_2)
- id: nl2tl-infix-3533
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 3533
  written: finally ( prop_1 and negation prop_2 )
  spec:
    stl_formula: finally ( prop_1 and negation prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 & negation prop_2)
- id: nl2tl-infix-49-3
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 49
  written: ( ( ( prop_3 and prop_1 ) until prop_4 ) and prop_2 )
  spec:
    stl_formula: ( ( ( prop_3 and prop_1 ) until prop_4 ) and prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
      prop_4: x >= 3 & x <= 4 & y >= 0 & y <= 1
  expressible: true
  reference_text: (((prop_3 & prop_1) U prop_4) & prop_2)
- id: nl2tl-infix-3132
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 3132
  written: ( prop_1 or finally prop_2 )
  spec:
    stl_formula: ( prop_1 or finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: (prop_1 | F prop_2)
- id: nl2tl-infix-6804
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 6804
  written: finally ( prop_1 and prop_2 )
  spec:
    stl_formula: finally ( prop_1 and prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 & prop_2)
- id: nl2tl-infix-7807
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 7807
  written: ( prop_1 until finally prop_2 )
  spec:
    stl_formula: ( prop_1 until finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: (prop_1 U F prop_2)
- id: nl2tl-infix-7833
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 7833
  written: globally ( finally ( prop_1 ) or finally prop_2 )
  spec:
    stl_formula: globally ( finally ( prop_1 ) or finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (F (prop_1) | F prop_2)
- id: nl2tl-infix-8343
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 8343
  written: finally ( prop_1 or finally prop_2 )
  spec:
    stl_formula: finally ( prop_1 or finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 | F prop_2)
- id: nl2tl-infix-7177
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 7177
  written: ( finally ( prop_1 ) imply finally prop_2 )
  spec:
    stl_formula: ( finally ( prop_1 ) imply finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: (F (prop_1) -> F prop_2)
- id: nl2tl-infix-9030
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 9030
  written: globally ( prop_1 or prop_2 )
  spec:
    stl_formula: globally ( prop_1 or prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: G (prop_1 | prop_2)
- id: nl2tl-infix-3237
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 3237
  written: finally ( prop_1 and finally prop_2 )
  spec:
    stl_formula: finally ( prop_1 and finally prop_2 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
  reference_text: F (prop_1 & F prop_2)
- id: nl2tl-infix-7505
  source:
    dataset: NL2TL word-infix format (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/28f42b134749cdda06fbfb9d3dcb62a4621c3ff1/Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl
    row: 7505
  written: globally ( ( prop_1 and prop_2 ) imply prop_3 )
  spec:
    stl_formula: globally ( ( prop_1 and prop_2 ) imply prop_3 )
    atomic_predicates:
      prop_1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      prop_2: x >= 1 & x <= 2 & y >= 0 & y <= 1
      prop_3: x >= 2 & x <= 3 & y >= 0 & y <= 1
  expressible: true
  reference_text: G ((prop_1 & prop_2) -> prop_3)
- id: nl2tl-navi-4628
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 4628
  written: take_v orange_n and finally ( travel_v house_n )
  spec:
    stl_formula: take_v orange_n and finally ( travel_v house_n )
    atomic_predicates:
      take_v orange_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      travel_v house_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-5098
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 5098
  written: finally ( venture_to_v flag_n ) and finally ( go_past_v house_n )
  spec:
    stl_formula: finally ( venture_to_v flag_n ) and finally ( go_past_v house_n )
    atomic_predicates:
      go_past_v house_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      venture_to_v flag_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-5477
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 5477
  written: finally ( obtain_v orange_n ) or globally ( touch_v flag_n )
  spec:
    stl_formula: finally ( obtain_v orange_n ) or globally ( touch_v flag_n )
    atomic_predicates:
      obtain_v orange_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      touch_v flag_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1116
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1116
  written: keep_v apple_n and go_to_v orange_bin_n
  spec:
    stl_formula: keep_v apple_n and go_to_v orange_bin_n
    atomic_predicates:
      go_to_v orange_bin_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      keep_v apple_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-4232
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 4232
  written: finally ( grab_v pear_n ) or finally ( stop_by_v trash_can_n )
  spec:
    stl_formula: finally ( grab_v pear_n ) or finally ( stop_by_v trash_can_n )
    atomic_predicates:
      grab_v pear_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      stop_by_v trash_can_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1710
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1710
  written: finally ( got_to_v house_n ) or come_to_v tree_n
  spec:
    stl_formula: finally ( got_to_v house_n ) or come_to_v tree_n
    atomic_predicates:
      come_to_v tree_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      got_to_v house_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-2410
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 2410
  written: globally ( negation ( drop_v pear_n ) ) imply finally ( arrive_at_v tree_n )
  spec:
    stl_formula: globally ( negation ( drop_v pear_n ) ) imply finally ( arrive_at_v tree_n )
    atomic_predicates:
      arrive_at_v tree_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      drop_v pear_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-2727
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 2727
  written: finally ( go_v home_n ) and finally ( go_to_v flag_n )
  spec:
    stl_formula: finally ( go_v home_n ) and finally ( go_to_v flag_n )
    atomic_predicates:
      go_to_v flag_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      go_v home_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-2027
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 2027
  written: finally ( acquire_v pear_n ) or finally ( get_close_v tree_n )
  spec:
    stl_formula: finally ( acquire_v pear_n ) or finally ( get_close_v tree_n )
    atomic_predicates:
      acquire_v pear_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      get_close_v tree_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-4403
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 4403
  written: globally ( negation ( drop_v orange_n ) ) and finally ( go_to_v apple_n )
  spec:
    stl_formula: globally ( negation ( drop_v orange_n ) ) and finally ( go_to_v apple_n )
    atomic_predicates:
      drop_v orange_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      go_to_v apple_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-2733
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 2733
  written: globally ( negation ( let_go_v ) ) and globally ( negation ( let_go_v orange_n ) )
  spec:
    stl_formula: globally ( negation ( let_go_v ) ) and globally ( negation ( let_go_v orange_n ) )
    atomic_predicates:
      let_go_v: x >= 0 & x <= 1 & y >= 0 & y <= 1
      let_go_v orange_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-5429
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 5429
  written: get_hold_of_v pear_n or finally ( go_past_v house_n )
  spec:
    stl_formula: get_hold_of_v pear_n or finally ( go_past_v house_n )
    atomic_predicates:
      get_hold_of_v pear_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      go_past_v house_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1262
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1262
  written: finally ( reach_v flag_n ) and finally ( go_by_v waste_basket_n )
  spec:
    stl_formula: finally ( reach_v flag_n ) and finally ( go_by_v waste_basket_n )
    atomic_predicates:
      go_by_v waste_basket_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      reach_v flag_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-5337
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 5337
  written: finally ( grab_v orange_n ) or globally ( finally ( go_to_v waste_basket_n ) )
  spec:
    stl_formula: finally ( grab_v orange_n ) or globally ( finally ( go_to_v waste_basket_n ) )
    atomic_predicates:
      go_to_v waste_basket_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      grab_v orange_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-3740
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 3740
  written: finally ( proceed_to_v flag_n ) and finally ( be_near_v tree_n )
  spec:
    stl_formula: finally ( proceed_to_v flag_n ) and finally ( be_near_v tree_n )
    atomic_predicates:
      be_near_v tree_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      proceed_to_v flag_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1860
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1860
  written: drop_v orange_n or collect_v pear_n
  spec:
    stl_formula: drop_v orange_n or collect_v pear_n
    atomic_predicates:
      collect_v pear_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      drop_v orange_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-3787
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 3787
  written: finally ( travel_by_v tree_n ) and finally ( visit_v house_n )
  spec:
    stl_formula: finally ( travel_by_v tree_n ) and finally ( visit_v house_n )
    atomic_predicates:
      travel_by_v tree_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      visit_v house_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-4614
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 4614
  written: finally ( venture_to_v waste_basket_n ) until finally ( shift_to_v flag_n )
  spec:
    stl_formula: finally ( venture_to_v waste_basket_n ) until finally ( shift_to_v flag_n )
    atomic_predicates:
      shift_to_v flag_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      venture_to_v waste_basket_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-4982
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 4982
  written: finally ( go_to_v tree_n ) and move_to_v trash_can_n
  spec:
    stl_formula: finally ( go_to_v tree_n ) and move_to_v trash_can_n
    atomic_predicates:
      go_to_v tree_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      move_to_v trash_can_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-5967
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 5967
  written: get_hold_of_v pear_n and finally ( go_to_v trash_bin_n )
  spec:
    stl_formula: get_hold_of_v pear_n and finally ( go_to_v trash_bin_n )
    atomic_predicates:
      get_hold_of_v pear_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      go_to_v trash_bin_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-2382
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 2382
  written: come_to_v tree_n and finally ( go_near_v house_n )
  spec:
    stl_formula: come_to_v tree_n and finally ( go_near_v house_n )
    atomic_predicates:
      come_to_v tree_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      go_near_v house_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-2481
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 2481
  written: finally ( go_to_v trash_receptacle_n ) until finally ( journey_to_v flag_n )
  spec:
    stl_formula: finally ( go_to_v trash_receptacle_n ) until finally ( journey_to_v flag_n )
    atomic_predicates:
      go_to_v trash_receptacle_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      journey_to_v flag_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-5134
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 5134
  written: finally ( move_past_v trash_can_n ) or finally ( show_yourself_near_v house_n )
  spec:
    stl_formula: finally ( move_past_v trash_can_n ) or finally ( show_yourself_near_v house_n )
    atomic_predicates:
      move_past_v trash_can_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      show_yourself_near_v house_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-3617
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 3617
  written: put_in_v bucket_n and finally ( venture_to_v waste_basket_n )
  spec:
    stl_formula: put_in_v bucket_n and finally ( venture_to_v waste_basket_n )
    atomic_predicates:
      put_in_v bucket_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      venture_to_v waste_basket_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-2718
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 2718
  written: finally ( grasp_v pear_n ) imply globally ( touch_v flag_n )
  spec:
    stl_formula: finally ( grasp_v pear_n ) imply globally ( touch_v flag_n )
    atomic_predicates:
      grasp_v pear_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      touch_v flag_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1036
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1036
  written: finally ( reach_v tree_n ) or finally ( seize_v orange_n )
  spec:
    stl_formula: finally ( reach_v tree_n ) or finally ( seize_v orange_n )
    atomic_predicates:
      reach_v tree_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      seize_v orange_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1127
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1127
  written: finally ( withhold_v apple_n ) imply finally ( present_at_v flag_n )
  spec:
    stl_formula: finally ( withhold_v apple_n ) imply finally ( present_at_v flag_n )
    atomic_predicates:
      present_at_v flag_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      withhold_v apple_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1430
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1430
  written: globally ( finally ( go_to_v apple_trashcan_n ) ) or finally ( clutch_v orange_n )
  spec:
    stl_formula: globally ( finally ( go_to_v apple_trashcan_n ) ) or finally ( clutch_v orange_n )
    atomic_predicates:
      clutch_v orange_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      go_to_v apple_trashcan_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1984
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1984
  written: finally ( go_by_v waste_basket_n ) or finally ( withhold_v apple_n )
  spec:
    stl_formula: finally ( go_by_v waste_basket_n ) or finally ( withhold_v apple_n )
    atomic_predicates:
      go_by_v waste_basket_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      withhold_v apple_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-2242
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 2242
  written: finally ( got_to_v house_n ) or reach_v house_n
  spec:
    stl_formula: finally ( got_to_v house_n ) or reach_v house_n
    atomic_predicates:
      got_to_v house_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      reach_v house_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-5338
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 5338
  written: acquire_v orange_n or reach_v trash_can_n
  spec:
    stl_formula: acquire_v orange_n or reach_v trash_can_n
    atomic_predicates:
      acquire_v orange_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      reach_v trash_can_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1468
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1468
  written: finally ( venture_to_v house_n ) or secure_v apple_n
  spec:
    stl_formula: finally ( venture_to_v house_n ) or secure_v apple_n
    atomic_predicates:
      secure_v apple_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      venture_to_v house_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1627
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1627
  written: negation ( let_go_v orange_n ) until finally ( snag_v orange_n )
  spec:
    stl_formula: negation ( let_go_v orange_n ) until finally ( snag_v orange_n )
    atomic_predicates:
      let_go_v orange_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      snag_v orange_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1154
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1154
  written: finally ( move_near_v tree_n ) and keep_v apple_n
  spec:
    stl_formula: finally ( move_near_v tree_n ) and keep_v apple_n
    atomic_predicates:
      keep_v apple_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      move_near_v tree_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-2390
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 2390
  written: finally ( grab_v flag_n ) and finally ( go_to_v transh_can_n )
  spec:
    stl_formula: finally ( grab_v flag_n ) and finally ( go_to_v transh_can_n )
    atomic_predicates:
      go_to_v transh_can_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      grab_v flag_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1280
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1280
  written: finally ( visit_v house_n ) and finally ( venture_to_v flag_n )
  spec:
    stl_formula: finally ( visit_v house_n ) and finally ( venture_to_v flag_n )
    atomic_predicates:
      venture_to_v flag_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      visit_v house_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-4522
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 4522
  written: finally ( secure_v pear_n ) or finally ( collect_v orange_n )
  spec:
    stl_formula: finally ( secure_v pear_n ) or finally ( collect_v orange_n )
    atomic_predicates:
      collect_v orange_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      secure_v pear_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-5579
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 5579
  written: finally ( go_to_v apple_n ) imply seize_v apple_n
  spec:
    stl_formula: finally ( go_to_v apple_n ) imply seize_v apple_n
    atomic_predicates:
      go_to_v apple_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      seize_v apple_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-3101
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 3101
  written: gather_v orange_n or finally ( journey_to_v tree_n )
  spec:
    stl_formula: gather_v orange_n or finally ( journey_to_v tree_n )
    atomic_predicates:
      gather_v orange_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      journey_to_v tree_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-2268
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 2268
  written: keep_v apple_n or finally ( start_going_to_v house_n )
  spec:
    stl_formula: keep_v apple_n or finally ( start_going_to_v house_n )
    atomic_predicates:
      keep_v apple_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      start_going_to_v house_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-2322
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 2322
  written: snatch_up_v pear_n or finally ( migrate_to_v tree_n )
  spec:
    stl_formula: snatch_up_v pear_n or finally ( migrate_to_v tree_n )
    atomic_predicates:
      migrate_to_v tree_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      snatch_up_v pear_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1799
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1799
  written: finally ( withhold_v apple_n ) or finally ( present_at_v flag_n )
  spec:
    stl_formula: finally ( withhold_v apple_n ) or finally ( present_at_v flag_n )
    atomic_predicates:
      present_at_v flag_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      withhold_v apple_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1864
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1864
  written: finally ( grab_v orange_n ) or globally ( negation ( let_go_v orange_n ) )
  spec:
    stl_formula: finally ( grab_v orange_n ) or globally ( negation ( let_go_v orange_n ) )
    atomic_predicates:
      grab_v orange_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      let_go_v orange_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1063
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1063
  written: move_to_v trashcan_n or finally ( lay_hold_of_v apple_n )
  spec:
    stl_formula: move_to_v trashcan_n or finally ( lay_hold_of_v apple_n )
    atomic_predicates:
      lay_hold_of_v apple_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      move_to_v trashcan_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1694
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1694
  written: finally ( go_by_v house_n ) or finally ( visit_v waste_basket_n )
  spec:
    stl_formula: finally ( go_by_v house_n ) or finally ( visit_v waste_basket_n )
    atomic_predicates:
      go_by_v house_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      visit_v waste_basket_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1803
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1803
  written: drop_v orange_n and finally ( go_by_v flag_n )
  spec:
    stl_formula: drop_v orange_n and finally ( go_by_v flag_n )
    atomic_predicates:
      drop_v orange_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      go_by_v flag_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1735
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1735
  written: finally ( track_towards_v tree_n ) until finally ( venture_v flag_n )
  spec:
    stl_formula: finally ( track_towards_v tree_n ) until finally ( venture_v flag_n )
    atomic_predicates:
      track_towards_v tree_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      venture_v flag_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1564
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1564
  written: finally ( got_to_v house_n ) or finally ( lay_hold_of_v apple_n )
  spec:
    stl_formula: finally ( got_to_v house_n ) or finally ( lay_hold_of_v apple_n )
    atomic_predicates:
      got_to_v house_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      lay_hold_of_v apple_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1740
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1740
  written: finally ( go_by_v waste_basket_n ) until finally ( present_at_v flag_n )
  spec:
    stl_formula: finally ( go_by_v waste_basket_n ) until finally ( present_at_v flag_n )
    atomic_predicates:
      go_by_v waste_basket_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      present_at_v flag_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1547
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1547
  written: go_by_v waste_bin_n imply go_by_v waste_bin_n
  spec:
    stl_formula: go_by_v waste_bin_n imply go_by_v waste_bin_n
    atomic_predicates:
      go_by_v waste_bin_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-2022
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 2022
  written: finally ( grab_v flag_n ) or snatch_up_v pear_n
  spec:
    stl_formula: finally ( grab_v flag_n ) or snatch_up_v pear_n
    atomic_predicates:
      grab_v flag_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      snatch_up_v pear_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1170
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1170
  written: finally ( journey_by_v flag_n ) or finally ( clutch_v orange_n )
  spec:
    stl_formula: finally ( journey_by_v flag_n ) or finally ( clutch_v orange_n )
    atomic_predicates:
      clutch_v orange_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      journey_by_v flag_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1648
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1648
  written: finally ( bring_v pear_n ) or finally ( present_at_v flag_n )
  spec:
    stl_formula: finally ( bring_v pear_n ) or finally ( present_at_v flag_n )
    atomic_predicates:
      bring_v pear_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      present_at_v flag_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1768
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1768
  written: grab_hold_v pear_n or globally ( finally ( go_to_v apple_trashcan_n ) )
  spec:
    stl_formula: grab_hold_v pear_n or globally ( finally ( go_to_v apple_trashcan_n ) )
    atomic_predicates:
      go_to_v apple_trashcan_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      grab_hold_v pear_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-2365
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 2365
  written: finally ( start_going_to_v house_n ) and globally ( hold_on_v pear_n )
  spec:
    stl_formula: finally ( start_going_to_v house_n ) and globally ( hold_on_v pear_n )
    atomic_predicates:
      hold_on_v pear_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      start_going_to_v house_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-4669
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 4669
  written: finally ( go_near_v pear_n ) or finally ( seize_v pear_n )
  spec:
    stl_formula: finally ( go_near_v pear_n ) or finally ( seize_v pear_n )
    atomic_predicates:
      go_near_v pear_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      seize_v pear_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-3503
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 3503
  written: finally ( go_visit_v house_n ) and finally ( make_contact_v flag_n )
  spec:
    stl_formula: finally ( go_visit_v house_n ) and finally ( make_contact_v flag_n )
    atomic_predicates:
      go_visit_v house_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      make_contact_v flag_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1900
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1900
  written: grasp_v orange_n or finally ( getting_v pear_n )
  spec:
    stl_formula: grasp_v orange_n or finally ( getting_v pear_n )
    atomic_predicates:
      getting_v pear_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      grasp_v orange_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-1252
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 1252
  written: finally ( withhold_v apple_n ) and finally ( withhold_v apple_n )
  spec:
    stl_formula: finally ( withhold_v apple_n ) and finally ( withhold_v apple_n )
    atomic_predicates:
      withhold_v apple_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: nl2tl-navi-2048
  source:
    dataset: NL2TL navigation domain (Chen et al. 2023)
    url: https://github.com/yongchao98/NL2TL/blob/6becebb09e4a6c180601f649b578afc9839e17d4/supple_data/Data_transfer_domain/navi_total_refined.jsonl
    row: 2048
  written: finally ( visit_v flag_n ) imply finally ( venture_to_v waste_basket_n )
  spec:
    stl_formula: finally ( visit_v flag_n ) imply finally ( venture_to_v waste_basket_n )
    atomic_predicates:
      venture_to_v waste_basket_n: x >= 0 & x <= 1 & y >= 0 & y <= 1
      visit_v flag_n: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-000
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/issues/test_issue_170_dense_time.py
    line: 16
  written: ((historically[0,5] x==1) and (y==1)) -> (eventually[0,1] (x==0))
  spec:
    stl_formula: ((historically[0,5] x==1) and (y==1)) -> (eventually[0,1] (x==0))
    atomic_predicates: {}
  expressible: false
  state_vars:
  - x
  - y
  - x
  - y
  why: past-time or edge operator (historically)
- id: rtamt-001
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/issues/test_issue_170_dense_time.py
    line: 130
  written: ((historically[0:5] x==1) and y==1) -> (eventually[0:1] (x==0))
  spec:
    stl_formula: ((historically[0:5] x==1) and y==1) -> (eventually[0:1] (x==0))
    atomic_predicates: {}
  expressible: false
  state_vars:
  - x
  - y
  - x
  - y
  why: past-time or edge operator (historically)
- id: rtamt-002
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/issues/test_issue_boolean_dense.py
    line: 21
  written: (eventually[0,11](req>=3)) or (always[0,0.5](gnt>=5))
  spec:
    stl_formula: (eventually[0,11](req>=3)) or (always[0,0.5](gnt>=5))
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-003
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/issues/test_issue_170_dense_time.py
    line: 100
  written: (historically[0:5] x==1) and y==1
  spec:
    stl_formula: (historically[0:5] x==1) and y==1
    atomic_predicates: {}
  expressible: false
  state_vars:
  - x
  - y
  - x
  - y
  why: past-time or edge operator (historically)
- id: rtamt-004
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/issues/test_issue_170_dense_time.py
    line: 161
  written: (once[1:1] (historically[0:5] x==1) and once[1:1] y==1) -> (once[0:1] (x==0))
  spec:
    stl_formula: (once[1:1] (historically[0:5] x==1) and once[1:1] y==1) -> (once[0:1] (x==0))
    atomic_predicates: {}
  expressible: false
  state_vars:
  - x
  - y
  - x
  - y
  why: past-time or edge operator (historically, once)
- id: rtamt-005
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/issues/test_issue_170_dense_time.py
    line: 55
  written: (x==0)
  spec:
    stl_formula: (x==0)
    atomic_predicates: {}
  expressible: true
  state_vars:
  - x
  - x
  - y
- id: rtamt-006
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/issues/test_issue_170_dense_time.py
    line: 40
  written: (x==1)
  spec:
    stl_formula: (x==1)
    atomic_predicates: {}
  expressible: true
  state_vars:
  - x
  - x
  - y
- id: rtamt-007
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/features/ia-semantics/ia_stl_discrete_time_offline_python.py
    line: 21
  written: (x>=0.25) and (y>=1.25);
  spec:
    stl_formula: (x>=0.25) and (y>=1.25)
    atomic_predicates: {}
  expressible: true
  state_vars:
  - x
  - y
  - x
  - y
- id: rtamt-008
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/features/ia-semantics/ia_stl_discrete_time_offline_python.py
    line: 39
  written: (x>=0.25) or (y>=1.25)
  spec:
    stl_formula: (x>=0.25) or (y>=1.25)
    atomic_predicates: {}
  expressible: true
  state_vars:
  - x
  - y
  - x
  - y
- id: rtamt-009
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/issues/test_issue_170_dense_time.py
    line: 70
  written: (y==1)
  spec:
    stl_formula: (y==1)
    atomic_predicates: {}
  expressible: true
  state_vars:
  - y
  - x
  - y
- id: rtamt-010
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/basic/monitor_stl_discrete_time_offline_python.py
    line: 17
  written: a + b >= - 2;
  spec:
    stl_formula: a + b >= - 2
    atomic_predicates: {}
  expressible: true
  state_vars:
  - a
  - b
  - x
  - y
- id: rtamt-011
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/features/constants/constants_1.py
    line: 18
  written: a + b >= c;
  spec:
    stl_formula: a + b >= c
    atomic_predicates: {}
  expressible: true
  state_vars:
  - a
  - b
  - c
  - x
  - y
- id: rtamt-012
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/features/constants/constants_2.py
    line: 19
  written: a + b >= once[0, d s] c;
  spec:
    stl_formula: a + b >= once[0, d s] c
    atomic_predicates:
      d: x >= 0 & x <= 1 & y >= 0 & y <= 1
      c: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: false
  state_vars:
  - a
  - b
  - x
  - y
  why: past-time or edge operator (once)
- id: rtamt-013
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/README.md
    line: 344
  written: a>=2
  spec:
    stl_formula: a>=2
    atomic_predicates: {}
  expressible: true
  state_vars:
  - a
  - x
  - y
- id: rtamt-014
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/documentation/example_usage_stl_dense_time_online.py
    line: 18
  written: a>=2;
  spec:
    stl_formula: a>=2
    atomic_predicates: {}
  expressible: true
  state_vars:
  - a
  - x
  - y
- id: rtamt-015
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/issues/test_issue_foceta.py
    line: 18
  written: always((dist<=0.5) implies (vel == 0.0))
  spec:
    stl_formula: always((dist<=0.5) implies (vel == 0.0))
    atomic_predicates: {}
  expressible: true
  state_vars:
  - dist
  - vel
  - x
  - y
- id: rtamt-016
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_object_vars.py
    line: 18
  written: always(a>=2)
  spec:
    stl_formula: always(a>=2)
    atomic_predicates: {}
  expressible: true
  state_vars:
  - a
  - x
  - y
- id: rtamt-017
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_browsing_monitoring_results.py
    line: 50
  written: c = (a>=2 and b<=3); d = (b<=5)
  spec:
    stl_formula: (a>=2 and b<=3); d = (b<=5)
    atomic_predicates: {}
  expressible: false
  state_vars:
  - a
  - b
  - d
  - x
  - y
  why: several rtamt statements (c = ...; d = ...)
- id: rtamt-018
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/features/unless_operator/unless.py
    line: 18
  written: c = (a>=2) unless[1,2] (b>=-2);
  spec:
    stl_formula: (a>=2) unless[1,2] (b>=-2)
    atomic_predicates: {}
  expressible: true
  state_vars:
  - a
  - b
  - x
  - y
- id: rtamt-019
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_browsing_monitoring_results.py
    line: 74
  written: c = a and b
  spec:
    stl_formula: a and b
    atomic_predicates:
      a: x >= 0 & x <= 1 & y >= 0 & y <= 1
      b: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-020
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_browsing_monitoring_results.py
    line: 21
  written: c = always(a>=2 and b<=3); d = always(b<=5)
  spec:
    stl_formula: always(a>=2 and b<=3); d = always(b<=5)
    atomic_predicates: {}
  expressible: false
  state_vars:
  - a
  - b
  - d
  - x
  - y
  why: several rtamt statements (c = ...; d = ...)
- id: rtamt-021
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/features/timing_bounds/timing_bounds_discrete_time.py
    line: 79
  written: c = always[0:0.02s](a>=0);
  spec:
    stl_formula: always[0:0.02s](a>=0)
    atomic_predicates: {}
  expressible: true
  state_vars:
  - a
  - x
  - y
- id: rtamt-022
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/features/timing_bounds/timing_bounds_discrete_time.py
    line: 42
  written: c = always[0:100ms](a>=0);
  spec:
    stl_formula: always[0:100ms](a>=0)
    atomic_predicates: {}
  expressible: true
  state_vars:
  - a
  - x
  - y
- id: rtamt-023
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/features/timing_bounds/timing_bounds_discrete_time.py
    line: 24
  written: c = always[0:1](a>=0);
  spec:
    stl_formula: always[0:1](a>=0)
    atomic_predicates: {}
  expressible: true
  state_vars:
  - a
  - x
  - y
- id: rtamt-024
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/features/modular_specs/modular_1.py
    line: 19
  written: c >= - 2;
  spec:
    stl_formula: c >= - 2
    atomic_predicates: {}
  expressible: true
  state_vars:
  - c
  - x
  - y
- id: rtamt-025
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/basic/monitor_stl_dense_time_online_python.py
    line: 20
  written: c=a>=2;
  spec:
    stl_formula: a>=2
    atomic_predicates: {}
  expressible: true
  state_vars:
  - a
  - x
  - y
- id: rtamt-026
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/README.md
    line: 567
  written: d = c >= - 2;
  spec:
    stl_formula: c >= - 2
    atomic_predicates: {}
  expressible: true
  state_vars:
  - c
  - x
  - y
- id: rtamt-027
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/README.md
    line: 606
  written: eventually[0,1] (a >= b)
  spec:
    stl_formula: eventually[0,1] (a >= b)
    atomic_predicates: {}
  expressible: true
  state_vars:
  - a
  - b
  - x
  - y
- id: rtamt-028
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/README.md
    line: 302
  written: eventually[0,1] (a >= b);
  spec:
    stl_formula: eventually[0,1] (a >= b)
    atomic_predicates: {}
  expressible: true
  state_vars:
  - a
  - b
  - x
  - y
- id: rtamt-029
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/issues/test_issue_170_dense_time.py
    line: 115
  written: eventually[0:1] (x==0)
  spec:
    stl_formula: eventually[0:1] (x==0)
    atomic_predicates: {}
  expressible: true
  state_vars:
  - x
  - x
  - y
- id: rtamt-030
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_object_vars.py
    line: 39
  written: historically[0,1](a>=2)
  spec:
    stl_formula: historically[0,1](a>=2)
    atomic_predicates: {}
  expressible: false
  state_vars:
  - a
  - x
  - y
  why: past-time or edge operator (historically)
- id: rtamt-031
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/issues/test_issue_170_dense_time.py
    line: 85
  written: historically[0:5] x==1
  spec:
    stl_formula: historically[0:5] x==1
    atomic_predicates: {}
  expressible: false
  state_vars:
  - x
  - x
  - y
  why: past-time or edge operator (historically)
- id: rtamt-032
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/offline_monitors/offline_monitor_dense_time.py
    line: 73
  written: out = ((req >= 3) implies eventually[0:5] (gnt >= 3));
  spec:
    stl_formula: ((req >= 3) implies eventually[0:5] (gnt >= 3))
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-033
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/offline_monitors/offline_monitor_dense_time_with_constants_and_subspecs.py
    line: 21
  written: out = ((req >= threshold) implies response);
  spec:
    stl_formula: ((req >= threshold) implies response)
    atomic_predicates:
      response: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
  state_vars:
  - req
  - threshold
  - x
  - y
- id: rtamt-034
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/features/timing_bounds/timing_bounds_dense_time.py
    line: 18
  written: out = ((req>=3) implies (eventually[0:5.1s](gnt>=3)));
  spec:
    stl_formula: ((req>=3) implies (eventually[0:5.1s](gnt>=3)))
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-035
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/features/timing_bounds/timing_bounds_dense_time.py
    line: 38
  written: out = ((req>=3) implies (eventually[0:5100ms](gnt>=3)));
  spec:
    stl_formula: ((req>=3) implies (eventually[0:5100ms](gnt>=3)))
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-036
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/offline_monitors/offline_monitor_dense_time.py
    line: 25
  written: out = ((req>=3) implies (eventually[0:5](gnt>=3)));
  spec:
    stl_formula: ((req>=3) implies (eventually[0:5](gnt>=3)))
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-037
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/online_monitors/online_monitor_dense_time.py
    line: 32
  written: out = ((req>=3) implies (eventually[1:2](gnt>=3)));
  spec:
    stl_formula: ((req>=3) implies (eventually[1:2](gnt>=3)))
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-038
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_ltl_discrete_time_online_specification.py
    line: 75
  written: out = (req - gnt)
  spec:
    stl_formula: (req - gnt)
    atomic_predicates: {}
  expressible: false
  state_vars:
  - req
  - gnt
  - x
  - y
  why: a real-valued expression, not a formula
- id: rtamt-039
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_iastl_dense_time_online_specification.py
    line: 16
  written: out = (req >= 3) implies (gnt >= 0)
  spec:
    stl_formula: (req >= 3) implies (gnt >= 0)
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-040
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/issues/test_issue_156_until_key_error_problem.py
    line: 14
  written: out = (req) until (gnt and req)
  spec:
    stl_formula: (req) until (gnt and req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
      gnt: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-041
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/README.md
    line: 486
  written: out = (req>=3) implies (eventually[0.5:1.5](gnt>=3));
  spec:
    stl_formula: (req>=3) implies (eventually[0.5:1.5](gnt>=3))
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-042
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/README.md
    line: 423
  written: out = (req>=3) implies (eventually[0:5](gnt>=3));
  spec:
    stl_formula: (req>=3) implies (eventually[0:5](gnt>=3))
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-043
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/README.md
    line: 503
  written: out = (req>=3) implies (eventually[500:1500](gnt>=3));
  spec:
    stl_formula: (req>=3) implies (eventually[500:1500](gnt>=3))
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-044
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/documentation/time_units_8.py
    line: 15
  written: out = (req>=3) implies (eventually[500s:1500s](gnt>=3));
  spec:
    stl_formula: (req>=3) implies (eventually[500s:1500s](gnt>=3))
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-045
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 27
  written: out = 5
  spec:
    stl_formula: '5'
    atomic_predicates: {}
  expressible: false
  why: a real-valued expression, not a formula
- id: rtamt-046
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 137
  written: out = abs(req)
  spec:
    stl_formula: abs(req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: a real-valued expression, not a formula
- id: rtamt-047
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_discrete_time_offline_specification.py
    line: 256
  written: out = always req
  spec:
    stl_formula: always req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-048
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/README.md
    line: 382
  written: out = always((req>=3) implies (eventually[0:5](gnt>=3)));
  spec:
    stl_formula: always((req>=3) implies (eventually[0:5](gnt>=3)))
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-049
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/README.md
    line: 520
  written: out = always((req>=3) implies (eventually[500:1500](gnt>=3)));
  spec:
    stl_formula: always((req>=3) implies (eventually[500:1500](gnt>=3)))
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-050
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/README.md
    line: 536
  written: out = always((req>=3) implies (eventually[500s:1500s](gnt>=3)));
  spec:
    stl_formula: always((req>=3) implies (eventually[500s:1500s](gnt>=3)))
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-051
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 333
  written: out = always(req)
  spec:
    stl_formula: always(req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-052
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_online_specification.py
    line: 725
  written: out = always[0,1] req
  spec:
    stl_formula: always[0,1] req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-053
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 527
  written: out = always[0,1](req)
  spec:
    stl_formula: always[0,1](req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-054
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_offline_specification.py
    line: 226
  written: out = always[0:1](req)
  spec:
    stl_formula: always[0:1](req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-055
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 40
  written: out = c
  spec:
    stl_formula: c
    atomic_predicates:
      c: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-056
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_discrete_time_offline_specification.py
    line: 304
  written: out = eventually req
  spec:
    stl_formula: eventually req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-057
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 353
  written: out = eventually(req)
  spec:
    stl_formula: eventually(req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-058
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/issues/test_issue_157.py
    line: 34
  written: out = eventually[0, 500] (p1 or p2)
  spec:
    stl_formula: eventually[0, 500] (p1 or p2)
    atomic_predicates:
      p1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      p2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-059
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/issues/test_issue_157.py
    line: 18
  written: out = eventually[0, 50] (p1 or p2)
  spec:
    stl_formula: eventually[0, 50] (p1 or p2)
    atomic_predicates:
      p1: x >= 0 & x <= 1 & y >= 0 & y <= 1
      p2: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-060
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_online_specification.py
    line: 735
  written: out = eventually[0,1] req
  spec:
    stl_formula: eventually[0,1] req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-061
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 456
  written: out = eventually[0,1](req)
  spec:
    stl_formula: eventually[0,1](req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-062
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_offline_specification.py
    line: 241
  written: out = eventually[0:1](req)
  spec:
    stl_formula: eventually[0:1](req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-063
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_offline_specification.py
    line: 256
  written: out = eventually[0:5](req)
  spec:
    stl_formula: eventually[0:5](req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-064
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_offline_specification.py
    line: 422
  written: out = exp(req)
  spec:
    stl_formula: exp(req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: a nonlinear function
- id: rtamt-065
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 692
  written: out = fall(req)
  spec:
    stl_formula: fall(req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (fall)
- id: rtamt-066
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_online_specification.py
    line: 232
  written: out = historically req
  spec:
    stl_formula: historically req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (historically)
- id: rtamt-067
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/examples/sensitivity_analysis_simulink/monitor.m
    line: 15
  written: out = historically((rise(pc >= 0.9)) implies (eventually[0:100] always[0:100] (abs(pc - lep)
    <= 3)))
  spec:
    stl_formula: historically((rise(pc >= 0.9)) implies (eventually[0:100] always[0:100] (abs(pc - lep)
      <= 3)))
    atomic_predicates: {}
  expressible: false
  state_vars:
  - pc
  - lep
  - x
  - y
  why: past-time or edge operator (historically, rise)
- id: rtamt-068
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 373
  written: out = historically(req)
  spec:
    stl_formula: historically(req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (historically)
- id: rtamt-069
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_discrete_time_offline_specification.py
    line: 391
  written: out = historically[0,1] req
  spec:
    stl_formula: historically[0,1] req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (historically)
- id: rtamt-070
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 558
  written: out = historically[0,1](req)
  spec:
    stl_formula: historically[0,1](req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (historically)
- id: rtamt-071
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_reset_cpp.py
    line: 498
  written: out = historically[0:1](req)
  spec:
    stl_formula: historically[0:1](req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (historically)
- id: rtamt-072
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_online_specification.py
    line: 406
  written: out = historically[1,2] req
  spec:
    stl_formula: historically[1,2] req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (historically)
- id: rtamt-073
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 578
  written: out = historically[1,2](req)
  spec:
    stl_formula: historically[1,2](req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (historically)
- id: rtamt-074
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_offline_specification.py
    line: 468
  written: out = next req
  spec:
    stl_formula: next req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-075
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 197
  written: out = next(req)
  spec:
    stl_formula: next(req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-076
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_online_specification.py
    line: 608
  written: out = not req
  spec:
    stl_formula: not req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-077
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 652
  written: out = not(req)
  spec:
    stl_formula: not(req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-078
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_online_specification.py
    line: 255
  written: out = once req
  spec:
    stl_formula: once req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (once)
- id: rtamt-079
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 393
  written: out = once(req)
  spec:
    stl_formula: once(req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (once)
- id: rtamt-080
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_online_specification.py
    line: 287
  written: out = once[0,1] req
  spec:
    stl_formula: once[0,1] req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (once)
- id: rtamt-081
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 487
  written: out = once[0,1](req)
  spec:
    stl_formula: once[0,1](req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (once)
- id: rtamt-082
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_reset_cpp.py
    line: 480
  written: out = once[0:1](req)
  spec:
    stl_formula: once[0:1](req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (once)
- id: rtamt-083
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_discrete_time_offline_specification.py
    line: 379
  written: out = once[1,2] req
  spec:
    stl_formula: once[1,2] req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (once)
- id: rtamt-084
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 507
  written: out = once[1,2](req)
  spec:
    stl_formula: once[1,2](req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (once)
- id: rtamt-085
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_online_specification.py
    line: 319
  written: out = once[1,3] req
  spec:
    stl_formula: once[1,3] req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (once)
- id: rtamt-086
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_offline_specification.py
    line: 437
  written: out = pow(2, req)
  spec:
    stl_formula: pow(2, req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: a nonlinear function
- id: rtamt-087
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_reset.py
    line: 104
  written: out = pow(2,req)
  spec:
    stl_formula: pow(2,req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: a nonlinear function
- id: rtamt-088
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_discrete_time_offline_specification.py
    line: 130
  written: out = pow(2.2,req)
  spec:
    stl_formula: pow(2.2,req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: a nonlinear function
- id: rtamt-089
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_online_specification.py
    line: 590
  written: out = pow(3,req)
  spec:
    stl_formula: pow(3,req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: a nonlinear function
- id: rtamt-090
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_offline_specification.py
    line: 478
  written: out = prev req
  spec:
    stl_formula: prev req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (prev)
- id: rtamt-091
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 177
  written: out = prev(req)
  spec:
    stl_formula: prev(req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (prev)
- id: rtamt-092
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_reset_cpp.py
    line: 31
  written: out = req
  spec:
    stl_formula: req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-093
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_online_specification.py
    line: 961
  written: out = req !== 2
  spec:
    stl_formula: req !== 2
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - x
  - y
- id: rtamt-094
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 819
  written: out = req !== gnt
  spec:
    stl_formula: req !== gnt
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-095
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 96
  written: out = req * gnt
  spec:
    stl_formula: req * gnt
    atomic_predicates: {}
  expressible: false
  state_vars:
  - req
  - gnt
  - x
  - y
  why: a real-valued expression, not a formula
- id: rtamt-096
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_online_specification.py
    line: 472
  written: out = req + 2
  spec:
    stl_formula: req + 2
    atomic_predicates: {}
  expressible: false
  state_vars:
  - req
  - x
  - y
  why: a real-valued expression, not a formula
- id: rtamt-097
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 54
  written: out = req + gnt
  spec:
    stl_formula: req + gnt
    atomic_predicates: {}
  expressible: false
  state_vars:
  - req
  - gnt
  - x
  - y
  why: a real-valued expression, not a formula
- id: rtamt-098
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 75
  written: out = req - gnt
  spec:
    stl_formula: req - gnt
    atomic_predicates: {}
  expressible: false
  state_vars:
  - req
  - gnt
  - x
  - y
  why: a real-valued expression, not a formula
- id: rtamt-099
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 313
  written: out = req -> gnt
  spec:
    stl_formula: req -> gnt
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
      gnt: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-100
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 117
  written: out = req / gnt
  spec:
    stl_formula: req / gnt
    atomic_predicates: {}
  expressible: false
  state_vars:
  - req
  - gnt
  - x
  - y
  why: a real-valued expression, not a formula
- id: rtamt-101
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_online_specification.py
    line: 829
  written: out = req < 2
  spec:
    stl_formula: req < 2
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - x
  - y
- id: rtamt-102
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 735
  written: out = req < gnt
  spec:
    stl_formula: req < gnt
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-103
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_online_specification.py
    line: 796
  written: out = req <= 2
  spec:
    stl_formula: req <= 2
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - x
  - y
- id: rtamt-104
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 714
  written: out = req <= gnt
  spec:
    stl_formula: req <= gnt
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-105
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_online_specification.py
    line: 928
  written: out = req == 2
  spec:
    stl_formula: req == 2
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - x
  - y
- id: rtamt-106
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 798
  written: out = req == gnt
  spec:
    stl_formula: req == gnt
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-107
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_online_specification.py
    line: 895
  written: out = req > 2
  spec:
    stl_formula: req > 2
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - x
  - y
- id: rtamt-108
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 777
  written: out = req > gnt
  spec:
    stl_formula: req > gnt
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-109
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_dense_time_online_specification.py
    line: 862
  written: out = req >= 2
  spec:
    stl_formula: req >= 2
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - x
  - y
- id: rtamt-110
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 756
  written: out = req >= gnt
  spec:
    stl_formula: req >= gnt
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-111
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 229
  written: out = req and gnt
  spec:
    stl_formula: req and gnt
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
      gnt: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-112
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 271
  written: out = req iff gnt
  spec:
    stl_formula: req iff gnt
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
      gnt: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-113
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_reset_cpp.py
    line: 332
  written: out = req implies gnt
  spec:
    stl_formula: req implies gnt
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
      gnt: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-114
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 250
  written: out = req or gnt
  spec:
    stl_formula: req or gnt
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
      gnt: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-115
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 414
  written: out = req since gnt
  spec:
    stl_formula: req since gnt
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
      gnt: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (since)
- id: rtamt-116
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 632
  written: out = req since[0,1] gnt
  spec:
    stl_formula: req since[0,1] gnt
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
      gnt: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (since)
- id: rtamt-117
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_reset_cpp.py
    line: 517
  written: out = req since[0:1] gnt
  spec:
    stl_formula: req since[0:1] gnt
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
      gnt: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (since)
- id: rtamt-118
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 435
  written: out = req until gnt
  spec:
    stl_formula: req until gnt
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
      gnt: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-119
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 599
  written: out = req until[0,1] gnt
  spec:
    stl_formula: req until[0,1] gnt
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
      gnt: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-120
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_reset_cpp.py
    line: 536
  written: out = req until[0:1] gnt
  spec:
    stl_formula: req until[0:1] gnt
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
      gnt: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-121
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 610
  written: out = req until[1,2] gnt
  spec:
    stl_formula: req until[1,2] gnt
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
      gnt: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-122
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 292
  written: out = req xor gnt
  spec:
    stl_formula: req xor gnt
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
      gnt: x >= 1 & x <= 2 & y >= 0 & y <= 1
  expressible: true
- id: rtamt-123
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_sampling_time_units.py
    line: 19
  written: out = req<=2 and gnt>=3
  spec:
    stl_formula: req<=2 and gnt>=3
    atomic_predicates: {}
  expressible: true
  state_vars:
  - req
  - gnt
  - x
  - y
- id: rtamt-124
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 672
  written: out = rise(req)
  spec:
    stl_formula: rise(req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (rise)
- id: rtamt-125
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_discrete_time_offline_specification.py
    line: 178
  written: out = s_next req
  spec:
    stl_formula: s_next req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: s_next (the next sample in dense time)
- id: rtamt-126
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_discrete_time_online_specification.py
    line: 248
  written: out = s_next(req)
  spec:
    stl_formula: s_next(req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: s_next (the next sample in dense time)
- id: rtamt-127
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_discrete_time_offline_specification.py
    line: 154
  written: out = s_prev req
  spec:
    stl_formula: s_prev req
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (s_prev)
- id: rtamt-128
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_stl_discrete_time_online_specification.py
    line: 197
  written: out = s_prev(req)
  spec:
    stl_formula: s_prev(req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: past-time or edge operator (s_prev)
- id: rtamt-129
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/python/api/test_ltl_discrete_time_online_specification.py
    line: 157
  written: out = sqrt(abs(req))
  spec:
    stl_formula: sqrt(abs(req))
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: a nonlinear function
- id: rtamt-130
  source:
    dataset: rtamt (Nickovic and Yamaguchi)
    url: https://github.com/nickovic/rtamt/blob/5e30b7bc1d663719f2767d787ebf9a45953ec3dc/tests/cpp/test_stl_discrete_time_online_specification_cpp.py
    line: 157
  written: out = sqrt(req)
  spec:
    stl_formula: sqrt(req)
    atomic_predicates:
      req: x >= 0 & x <= 1 & y >= 0 & y <= 1
  expressible: false
  why: a nonlinear function
- id: breach-Data_Spec-phi
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/data/Data_Spec.stl
    line: 4
  written: alw ( ( x[t] >= 5 and g[t] <= 2 ) => ev_[0,1] g[t] >= 3 )
  spec:
    stl_formula: alw ( ( x[t] >= 5 and g[t] <= 2 ) => ev_[0,1] g[t] >= 3 )
    atomic_predicates: {}
    time_unit: s
  state_vars:
  - g
  - x
  expressible: true
- id: breach-AFC_example_spec-AF_abs_ok
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/falsification/AFC_example_spec.stl
    line: 9
  written: abs(AF[t]- AFref[t]) <  tol*af_ref
  spec:
    stl_formula: abs(AF[t]- AFref[t]) <  tol*af_ref
    atomic_predicates:
      tol: '0.01'
      af_ref: '14.7'
    time_unit: s
  state_vars:
  - AF
  - AFref
  expressible: true
- id: breach-AFC_example_spec-AF_above_ref
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/falsification/AFC_example_spec.stl
    line: 12
  written: AF[t]- AFref[t] >  tol*af_ref
  spec:
    stl_formula: AF[t]- AFref[t] >  tol*af_ref
    atomic_predicates:
      tol: '0.01'
      af_ref: '14.7'
    time_unit: s
  state_vars:
  - AF
  - AFref
  expressible: true
- id: breach-AFC_example_spec-AF_below_ref
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/falsification/AFC_example_spec.stl
    line: 13
  written: AF[t]- AFref[t] < -tol*af_ref
  spec:
    stl_formula: AF[t]- AFref[t] < -tol*af_ref
    atomic_predicates:
      tol: '0.01'
      af_ref: '14.7'
    time_unit: s
  state_vars:
  - AF
  - AFref
  expressible: true
- id: breach-AFC_example_spec-AF_ok
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/falsification/AFC_example_spec.stl
    line: 14
  written: not (AF_above_ref or AF_below_ref)
  spec:
    stl_formula: not (AF_above_ref or AF_below_ref)
    atomic_predicates:
      tol: '0.01'
      af_ref: '14.7'
      AF_above_ref: AF[t]- AFref[t] >  tol*af_ref
      AF_below_ref: AF[t]- AFref[t] < -tol*af_ref
    time_unit: s
  state_vars:
  - AF
  - AFref
  expressible: true
- id: breach-AFC_example_spec-Step_up
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/falsification/AFC_example_spec.stl
    line: 25
  written: scale*(Pedal_Angle[t+dt]-Pedal_Angle[t])> scale*Step_Thresh
  spec:
    stl_formula: scale*(Pedal_Angle[t+dt]-Pedal_Angle[t])> scale*Step_Thresh
    atomic_predicates:
      dt: '0.1'
      scale: '1'
      Step_Thresh: '0.1'
    time_unit: s
  state_vars:
  - Pedal_Angle
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-AFC_example_spec-Step_down
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/falsification/AFC_example_spec.stl
    line: 26
  written: scale*(Pedal_Angle[t]-Pedal_Angle[t+dt])> scale*Step_Thresh
  spec:
    stl_formula: scale*(Pedal_Angle[t]-Pedal_Angle[t+dt])> scale*Step_Thresh
    atomic_predicates:
      dt: '0.1'
      scale: '1'
      Step_Thresh: '0.1'
    time_unit: s
  state_vars:
  - Pedal_Angle
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-AFC_example_spec-Step
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/falsification/AFC_example_spec.stl
    line: 27
  written: Step_up or Step_down
  spec:
    stl_formula: Step_up or Step_down
    atomic_predicates:
      dt: '0.1'
      scale: '1'
      Step_Thresh: '0.1'
      Step_up: scale*(Pedal_Angle[t+dt]-Pedal_Angle[t])> scale*Step_Thresh
      Step_down: scale*(Pedal_Angle[t]-Pedal_Angle[t+dt])> scale*Step_Thresh
    time_unit: s
  state_vars:
  - Pedal_Angle
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-AFC_example_spec-Overshoot_req
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/falsification/AFC_example_spec.stl
    line: 30
  written: alw_[t_start,t_end-tau]  ( Step_up => alw_[0,tau] (not (AF_above_ref)))
  spec:
    stl_formula: alw_[t_start,t_end-tau]  ( Step_up => alw_[0,tau] (not (AF_above_ref)))
    atomic_predicates:
      tol: '0.01'
      af_ref: '14.7'
      t_start: '10'
      t_end: '40'
      dt: '0.1'
      tau: '2'
      scale: '1'
      Step_Thresh: '0.1'
      Step_up: scale*(Pedal_Angle[t+dt]-Pedal_Angle[t])> scale*Step_Thresh
      AF_above_ref: AF[t]- AFref[t] >  tol*af_ref
    time_unit: s
  state_vars:
  - AF
  - AFref
  - Pedal_Angle
  - alw_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-Autotrans_Spec-speed_low
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 11
  written: speed[t]< v_low
  spec:
    stl_formula: speed[t]< v_low
    atomic_predicates:
      v_low: '30'
    time_unit: s
  state_vars:
  - speed
  expressible: true
- id: breach-Autotrans_Spec-gear3
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 12
  written: gear[t] == 3
  spec:
    stl_formula: gear[t] == 3
    atomic_predicates: {}
    time_unit: s
  state_vars:
  - gear
  expressible: true
- id: breach-Autotrans_Spec-gear3_and_speed_low
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 13
  written: (gear3) and (speed_low)
  spec:
    stl_formula: (gear3) and (speed_low)
    atomic_predicates:
      v_low: '30'
      gear3: gear[t] == 3
      speed_low: speed[t]< v_low
    time_unit: s
  state_vars:
  - gear
  - speed
  expressible: true
- id: breach-Autotrans_Spec-never_gear3_and_speed_low
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 14
  written: alw (not (gear3_and_speed_low))
  spec:
    stl_formula: alw (not (gear3_and_speed_low))
    atomic_predicates:
      v_low: '30'
      gear3_and_speed_low: (gear3) and (speed_low)
      gear3: gear[t] == 3
      speed_low: speed[t]< v_low
    time_unit: s
  state_vars:
  - gear
  - speed
  expressible: true
- id: breach-Autotrans_Spec-gear2
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 19
  written: gear[t]==2
  spec:
    stl_formula: gear[t]==2
    atomic_predicates: {}
    time_unit: s
  state_vars:
  - gear
  expressible: true
- id: breach-Autotrans_Spec-shift2
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 20
  written: (not gear2) and ev_[0.01,.02](gear2)
  spec:
    stl_formula: (not gear2) and ev_[0.01,.02](gear2)
    atomic_predicates:
      gear2: gear[t]==2
    time_unit: s
  state_vars:
  - gear
  expressible: true
- id: breach-Autotrans_Spec-stay2_for_t1
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 21
  written: ev_[0,0.04] (alw_[0, t1] gear2 )
  spec:
    stl_formula: ev_[0,0.04] (alw_[0, t1] gear2 )
    atomic_predicates:
      t1: '1'
      gear2: gear[t]==2
    time_unit: s
  state_vars:
  - gear
  expressible: true
- id: breach-Autotrans_Spec-alw_stay2_for_t1
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 22
  written: alw ( shift2 => stay2_for_t1)
  spec:
    stl_formula: alw ( shift2 => stay2_for_t1)
    atomic_predicates:
      t1: '1'
      shift2: (not gear2) and ev_[0.01,.02](gear2)
      stay2_for_t1: ev_[0,0.04] (alw_[0, t1] gear2 )
      gear2: gear[t]==2
    time_unit: s
  state_vars:
  - gear
  expressible: true
- id: breach-Autotrans_Spec-speed_bnded
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 28
  written: speed[t] < vmax
  spec:
    stl_formula: speed[t] < vmax
    atomic_predicates:
      vmax: '150'
    time_unit: s
  state_vars:
  - speed
  expressible: true
- id: breach-Autotrans_Spec-RPM_bnded
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 29
  written: RPM[t] < rpm_max
  spec:
    stl_formula: RPM[t] < rpm_max
    atomic_predicates:
      rpm_max: '5000'
    time_unit: s
  state_vars:
  - RPM
  expressible: true
- id: breach-Autotrans_Spec-shiftn3
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 30
  written: (gear3) and ev_[0.01,.02](not gear3)
  spec:
    stl_formula: (gear3) and ev_[0.01,.02](not gear3)
    atomic_predicates:
      gear3: gear[t] == 3
    time_unit: s
  state_vars:
  - gear
  expressible: true
- id: breach-Autotrans_Spec-phi1
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 31
  written: (alw (speed_bnded)) and (alw (RPM_bnded))
  spec:
    stl_formula: (alw (speed_bnded)) and (alw (RPM_bnded))
    atomic_predicates:
      vmax: '150'
      rpm_max: '5000'
      speed_bnded: speed[t] < vmax
      RPM_bnded: RPM[t] < rpm_max
    time_unit: s
  state_vars:
  - RPM
  - speed
  expressible: true
- id: breach-Autotrans_Spec-phi2
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 32
  written: ev (alw_[0, t1] (gear2))
  spec:
    stl_formula: ev (alw_[0, t1] (gear2))
    atomic_predicates:
      t1: '1'
      gear2: gear[t]==2
    time_unit: s
  state_vars:
  - gear
  expressible: true
- id: breach-Autotrans_Spec-phi_vmaxmin
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 34
  written: (alw_[0, 25] (speed[t]<vmax)) and (alw_[25, 50] (speed[t] > vmin))
  spec:
    stl_formula: (alw_[0, 25] (speed[t]<vmax)) and (alw_[25, 50] (speed[t] > vmin))
    atomic_predicates:
      vmax: '150'
    time_unit: s
  state_vars:
  - speed
  expressible: false
  why: an undefined parameter (vmin)
- id: breach-Autotrans_Spec-phi_brake
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 35
  written: (ev_[0, 25] ((speed[t]>100) and (alw (speed[t] > vmin)))) or (alw (speed[t]<100))
  spec:
    stl_formula: (ev_[0, 25] ((speed[t]>100) and (alw (speed[t] > vmin)))) or (alw (speed[t]<100))
    atomic_predicates: {}
    time_unit: s
  state_vars:
  - speed
  expressible: false
  why: an undefined parameter (vmin)
- id: breach-Autotrans_Spec-phi_100
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 36
  written: not ( (ev_[0, t1] (speed[t]>100)) and (alw (RPM[t]< rpm_min)) )
  spec:
    stl_formula: not ( (ev_[0, t1] (speed[t]>100)) and (alw (RPM[t]< rpm_min)) )
    atomic_predicates:
      t1: '1'
      rpm_min: '4000'
    time_unit: s
  state_vars:
  - RPM
  - speed
  expressible: true
- id: breach-Autotrans_Spec-phi_return3
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Debug/workflow/Autotrans_Spec.stl
    line: 37
  written: alw ( shiftn3 => (alw_[0.1, t1+.1] (not gear3) ))
  spec:
    stl_formula: alw ( shiftn3 => (alw_[0.1, t1+.1] (not gear3) ))
    atomic_predicates:
      t1: '1'
      shiftn3: (gear3) and ev_[0.01,.02](not gear3)
      gear3: gear[t] == 3
    time_unit: s
  state_vars:
  - gear
  expressible: true
- id: breach-spec-shiftn2
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/Automatic_Transmission/spec.stl
    line: 7
  written: (gear2) and ev_[0.01,.02](not gear2)
  spec:
    stl_formula: (gear2) and ev_[0.01,.02](not gear2)
    atomic_predicates:
      gear2: gear[t]==2
    time_unit: s
  state_vars:
  - gear
  expressible: true
- id: breach-spec-phi_stay2
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/Automatic_Transmission/spec.stl
    line: 9
  written: alw ( shift2 => stay_in_2_for_t1)
  spec:
    stl_formula: alw ( shift2 => stay_in_2_for_t1)
    atomic_predicates:
      t1: '1'
      shift2: (not gear2) and ev_[0.01,.02](gear2)
      stay_in_2_for_t1: ev_[0,0.04] (alw_[0, t1] gear2 )
      gear2: gear[t]==2
    time_unit: s
  state_vars:
  - gear
  expressible: true
- id: breach-spec-gear3
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/Automatic_Transmission/spec.stl
    line: 20
  written: gear[t]==3
  spec:
    stl_formula: gear[t]==3
    atomic_predicates: {}
    time_unit: s
  state_vars:
  - gear
  expressible: true
- id: breach-spec-gear4
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/Automatic_Transmission/spec.stl
    line: 23
  written: gear[t]==4
  spec:
    stl_formula: gear[t]==4
    atomic_predicates: {}
    time_unit: s
  state_vars:
  - gear
  expressible: true
- id: breach-spec-shiftn4
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/Automatic_Transmission/spec.stl
    line: 24
  written: (gear4) and ev_[0.01,.02](not gear4)
  spec:
    stl_formula: (gear4) and ev_[0.01,.02](not gear4)
    atomic_predicates:
      gear4: gear[t]==4
    time_unit: s
  state_vars:
  - gear
  expressible: true
- id: breach-spec-phi_return2
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/Automatic_Transmission/spec.stl
    line: 32
  written: alw ( shiftn2 => (alw_[0.1, t1+.1] (not gear2) ))
  spec:
    stl_formula: alw ( shiftn2 => (alw_[0.1, t1+.1] (not gear2) ))
    atomic_predicates:
      t1: '1'
      shiftn2: (gear2) and ev_[0.01,.02](not gear2)
      gear2: gear[t]==2
    time_unit: s
  state_vars:
  - gear
  expressible: true
- id: breach-spec-phi_return4
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/Automatic_Transmission/spec.stl
    line: 34
  written: alw ( shiftn4 => (alw_[0.1, t1+.1] (not gear4) ))
  spec:
    stl_formula: alw ( shiftn4 => (alw_[0.1, t1+.1] (not gear4) ))
    atomic_predicates:
      t1: '1'
      shiftn4: (gear4) and ev_[0.01,.02](not gear4)
      gear4: gear[t]==4
    time_unit: s
  state_vars:
  - gear
  expressible: true
- id: breach-SDT_req-notsat
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/SigmaDelta/SDT_req.stl
    line: 5
  written: alw (abs(OutSat[t])< sat_val)
  spec:
    stl_formula: alw (abs(OutSat[t])< sat_val)
    atomic_predicates:
      sat_val: '2'
    time_unit: s
  state_vars:
  - OutSat
  expressible: true
- id: breach-SDT_req-up
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/SigmaDelta/SDT_req.stl
    line: 8
  written: In1[t]>1.9
  spec:
    stl_formula: In1[t]>1.9
    atomic_predicates: {}
    time_unit: s
  state_vars:
  - In1
  expressible: true
- id: breach-SDT_req-up_next
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/SigmaDelta/SDT_req.stl
    line: 9
  written: ev_[7.5*time_scale, 12.5*time_scale] (up)
  spec:
    stl_formula: ev_[7.5*time_scale, 12.5*time_scale] (up)
    atomic_predicates:
      time_scale: 1e-8
      up: In1[t]>1.9
    time_unit: s
  state_vars:
  - In1
  expressible: true
- id: breach-SDT_req-first_up
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/SigmaDelta/SDT_req.stl
    line: 10
  written: ev_[0, 12.5*time_scale] up
  spec:
    stl_formula: ev_[0, 12.5*time_scale] up
    atomic_predicates:
      time_scale: 1e-8
      up: In1[t]>1.9
    time_unit: s
  state_vars:
  - In1
  expressible: true
- id: breach-SDT_req-down
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/SigmaDelta/SDT_req.stl
    line: 12
  written: In1[t]<0.1
  spec:
    stl_formula: In1[t]<0.1
    atomic_predicates: {}
    time_unit: s
  state_vars:
  - In1
  expressible: true
- id: breach-SDT_req-down_next
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/SigmaDelta/SDT_req.stl
    line: 13
  written: ev_[7.5*time_scale, 12.5*time_scale] (down)
  spec:
    stl_formula: ev_[7.5*time_scale, 12.5*time_scale] (down)
    atomic_predicates:
      time_scale: 1e-8
      down: In1[t]<0.1
    time_unit: s
  state_vars:
  - In1
  expressible: true
- id: breach-SDT_req-first_down
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/SigmaDelta/SDT_req.stl
    line: 14
  written: ev_[0, 12.5*time_scale] down
  spec:
    stl_formula: ev_[0, 12.5*time_scale] down
    atomic_predicates:
      time_scale: 1e-8
      down: In1[t]<0.1
    time_unit: s
  state_vars:
  - In1
  expressible: true
- id: breach-SDT_req-per
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/SigmaDelta/SDT_req.stl
    line: 16
  written: alw_[0, tend] (up => up_next) and alw_[0, tend] (down => down_next)
  spec:
    stl_formula: alw_[0, tend] (up => up_next) and alw_[0, tend] (down => down_next)
    atomic_predicates:
      tend: '.3e-6'
      time_scale: 1e-8
      up: In1[t]>1.9
      up_next: ev_[7.5*time_scale, 12.5*time_scale] (up)
      down: In1[t]<0.1
      down_next: ev_[7.5*time_scale, 12.5*time_scale] (down)
    time_unit: s
  state_vars:
  - In1
  expressible: true
- id: breach-specs-phi
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/helicopter_lee_seshia/specs.stl
    line: 2
  written: ev_[0,tau] ( alw_[0,3] (abs(theta_dot[t]-psi[t]) < 0.01 ))
  spec:
    stl_formula: ev_[0,tau] ( alw_[0,3] (abs(theta_dot[t]-psi[t]) < 0.01 ))
    atomic_predicates:
      tau: '5'
    time_unit: s
  state_vars:
  - psi
  - theta_dot
  expressible: true
- id: breach-NNspecs-far_ref
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/simple_ML_controller/NNspecs.stl
    line: 3
  written: abs(Pos[t] - Ref[t]) >= max_over
  spec:
    stl_formula: abs(Pos[t] - Ref[t]) >= max_over
    atomic_predicates:
      max_over: '1'
    time_unit: s
  state_vars:
  - Pos
  - Ref
  expressible: true
- id: breach-NNspecs-never_far_ref
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/simple_ML_controller/NNspecs.stl
    line: 4
  written: alw_[0, t_end] (not (far_ref) )
  spec:
    stl_formula: alw_[0, t_end] (not (far_ref) )
    atomic_predicates:
      max_over: '1'
      t_end: '20'
      far_ref: abs(Pos[t] - Ref[t]) >= max_over
    time_unit: s
  state_vars:
  - Pos
  - Ref
  expressible: true
- id: breach-NNspecs-close_ref
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/simple_ML_controller/NNspecs.stl
    line: 8
  written: abs(Pos[t] - Ref[t]) <= c_abs+ c_rel*abs(Ref[t])
  spec:
    stl_formula: abs(Pos[t] - Ref[t]) <= c_abs+ c_rel*abs(Ref[t])
    atomic_predicates:
      c_abs: '0.01'
      c_rel: '0.1'
    time_unit: s
  state_vars:
  - Pos
  - Ref
  expressible: false
  why: abs on both sides (not a band)
- id: breach-NNspecs-stay_close_ref
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/simple_ML_controller/NNspecs.stl
    line: 9
  written: alw_[0, tau0] (close_ref)
  spec:
    stl_formula: alw_[0, tau0] (close_ref)
    atomic_predicates:
      c_abs: '0.01'
      c_rel: '0.1'
      tau0: '1'
      close_ref: abs(Pos[t] - Ref[t]) <= c_abs+ c_rel*abs(Ref[t])
    time_unit: s
  state_vars:
  - Pos
  - Ref
  expressible: false
  why: abs on both sides (not a band)
- id: breach-NNspecs-reach_ref_in_tau
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/simple_ML_controller/NNspecs.stl
    line: 13
  written: ev_[0, tau] (stay_close_ref)
  spec:
    stl_formula: ev_[0, tau] (stay_close_ref)
    atomic_predicates:
      c_abs: '0.01'
      c_rel: '0.1'
      tau0: '1'
      tau: '2'
      stay_close_ref: alw_[0, tau0] (close_ref)
      close_ref: abs(Pos[t] - Ref[t]) <= c_abs+ c_rel*abs(Ref[t])
    time_unit: s
  state_vars:
  - Pos
  - Ref
  expressible: false
  why: abs on both sides (not a band)
- id: breach-NNspecs-alw_reach_ref_in_tau
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Examples/Simulink/simple_ML_controller/NNspecs.stl
    line: 16
  written: alw_[0, t_end-tau] ((not close_ref) => reach_ref_in_tau)
  spec:
    stl_formula: alw_[0, t_end-tau] ((not close_ref) => reach_ref_in_tau)
    atomic_predicates:
      t_end: '20'
      c_abs: '0.01'
      c_rel: '0.1'
      tau0: '1'
      tau: '2'
      close_ref: abs(Pos[t] - Ref[t]) <= c_abs+ c_rel*abs(Ref[t])
      reach_ref_in_tau: ev_[0, tau] (stay_close_ref)
      stay_close_ref: alw_[0, tau0] (close_ref)
    time_unit: s
  state_vars:
  - Pos
  - Ref
  expressible: false
  why: abs on both sides (not a band)
- id: breach-AFC_settling_spec-AF_settled
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/AFC_settling_spec.stl
    line: 4
  written: abs(AF[t+dt]-AF[t])<epsi*dt
  spec:
    stl_formula: abs(AF[t+dt]-AF[t])<epsi*dt
    atomic_predicates:
      dt: '0.1'
      epsi: 1e-2
    time_unit: s
  state_vars:
  - AF
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-AFC_settling_spec-AF_stable
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/AFC_settling_spec.stl
    line: 5
  written: alw_[0, 1] (AF_settled)
  spec:
    stl_formula: alw_[0, 1] (AF_settled)
    atomic_predicates:
      dt: '0.1'
      epsi: 1e-2
      AF_settled: abs(AF[t+dt]-AF[t])<epsi*dt
    time_unit: s
  state_vars:
  - AF
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-AFC_settling_spec-AF_will_be_stable
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/AFC_settling_spec.stl
    line: 6
  written: ev_[0,9] (AF_stable)
  spec:
    stl_formula: ev_[0,9] (AF_stable)
    atomic_predicates:
      dt: '0.1'
      epsi: 1e-2
      AF_stable: alw_[0, 1] (AF_settled)
      AF_settled: abs(AF[t+dt]-AF[t])<epsi*dt
    time_unit: s
  state_vars:
  - AF
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-AFC_settling_spec-AF_alw_settle
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/AFC_settling_spec.stl
    line: 7
  written: alw_[10, 30] (AF_will_be_stable)
  spec:
    stl_formula: alw_[10, 30] (AF_will_be_stable)
    atomic_predicates:
      dt: '0.1'
      epsi: 1e-2
      AF_will_be_stable: ev_[0,9] (AF_stable)
      AF_stable: alw_[0, 1] (AF_settled)
      AF_settled: abs(AF[t+dt]-AF[t])<epsi*dt
    time_unit: s
  state_vars:
  - AF
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-AFC_simple_spec-AF_alw_ok
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/AFC_simple_spec.stl
    line: 13
  written: alw_[t_start, t_end] (AF_ok)
  spec:
    stl_formula: alw_[t_start, t_end] (AF_ok)
    atomic_predicates:
      tol: '0.01'
      af_ref: '14.7'
      t_start: '10'
      t_end: '40'
      AF_ok: not (AF_above_ref or AF_below_ref)
      AF_above_ref: AF[t]- AFref[t] >  tol*af_ref
      AF_below_ref: AF[t]- AFref[t] < -tol*af_ref
    time_unit: s
  state_vars:
  - AF
  - AFref
  - alw_
  expressible: true
- id: breach-AFC_simple_spec-control_mode_check
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/AFC_simple_spec.stl
    line: 17
  written: (controller_mode[t] == 1)
  spec:
    stl_formula: (controller_mode[t] == 1)
    atomic_predicates: {}
    time_unit: s
  state_vars:
  - controller_mode
  expressible: true
- id: breach-AFC_simple_spec-AF_ok_controller
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/AFC_simple_spec.stl
    line: 18
  written: alw_[t_0, t_end] (control_mode_check => AF_ok)
  spec:
    stl_formula: alw_[t_0, t_end] (control_mode_check => AF_ok)
    atomic_predicates:
      tol: '0.01'
      af_ref: '14.7'
      t_end: '40'
      t_0: '1'
      control_mode_check: (controller_mode[t] == 1)
      AF_ok: not (AF_above_ref or AF_below_ref)
      AF_above_ref: AF[t]- AFref[t] >  tol*af_ref
      AF_below_ref: AF[t]- AFref[t] < -tol*af_ref
    time_unit: s
  state_vars:
  - AF
  - AFref
  - alw_
  - controller_mode
  expressible: true
- id: breach-AFC_simple_spec-AF_ok_check
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/AFC_simple_spec.stl
    line: 21
  written: alw_[t_0, t_end] (check[t]>0  => AF_ok)
  spec:
    stl_formula: alw_[t_0, t_end] (check[t]>0  => AF_ok)
    atomic_predicates:
      tol: '0.01'
      af_ref: '14.7'
      t_end: '40'
      t_0: '1'
      AF_ok: not (AF_above_ref or AF_below_ref)
      AF_above_ref: AF[t]- AFref[t] >  tol*af_ref
      AF_below_ref: AF[t]- AFref[t] < -tol*af_ref
    time_unit: s
  state_vars:
  - AF
  - AFref
  - alw_
  - check
  expressible: true
- id: breach-AFC_simple_spec-AF_overshoot_req
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/AFC_simple_spec.stl
    line: 25
  written: alw_[t_start, t_end] ( AF_above_ref => ev_[0, t_stab] ( AF_abs_ok )  )
  spec:
    stl_formula: alw_[t_start, t_end] ( AF_above_ref => ev_[0, t_stab] ( AF_abs_ok )  )
    atomic_predicates:
      tol: '0.01'
      af_ref: '14.7'
      t_start: '10'
      t_end: '40'
      t_stab: '0.5'
      AF_above_ref: AF[t]- AFref[t] >  tol*af_ref
      AF_abs_ok: abs(AF[t]- AFref[t]) <  tol*af_ref
    time_unit: s
  state_vars:
  - AF
  - AFref
  - alw_
  expressible: true
- id: breach-stlib-bounded
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 11
  written: abs(x_[t]) < x_max
  spec:
    stl_formula: abs(x_[t]) < x_max
    atomic_predicates:
      x_max: '100'
    time_unit: s
  state_vars:
  - x_
  expressible: true
- id: breach-stlib-zero
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 14
  written: x_[t]==0.
  spec:
    stl_formula: x_[t]==0.
    atomic_predicates: {}
    time_unit: s
  state_vars:
  - x_
  expressible: true
- id: breach-stlib-x_eq_y
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 15
  written: x_[t]==y_[t]
  spec:
    stl_formula: x_[t]==y_[t]
    atomic_predicates: {}
    time_unit: s
  state_vars:
  - x_
  - y_
  expressible: true
- id: breach-stlib-stable
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 16
  written: abs(x_[t+dt] - x_[t])/dt < epsi
  spec:
    stl_formula: abs(x_[t+dt] - x_[t])/dt < epsi
    atomic_predicates:
      dt: '0.1'
      epsi: 1e-10
    time_unit: s
  state_vars:
  - x_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-inc
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 17
  written: (x_[t+dt] - x_[t])/dt > epsi
  spec:
    stl_formula: (x_[t+dt] - x_[t])/dt > epsi
    atomic_predicates:
      dt: '0.1'
      epsi: 1e-10
    time_unit: s
  state_vars:
  - x_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-dec
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 18
  written: (x_[t] - x_[t+dt])/dt > epsi
  spec:
    stl_formula: (x_[t] - x_[t+dt])/dt > epsi
    atomic_predicates:
      dt: '0.1'
      epsi: 1e-10
    time_unit: s
  state_vars:
  - x_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-rise
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 21
  written: x_[t+d]-x_[t] > a
  spec:
    stl_formula: x_[t+d]-x_[t] > a
    atomic_predicates:
      d: '0.2'
      a: '0.1'
    time_unit: s
  state_vars:
  - x_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-fall
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 22
  written: x_[t]-x_[t+d] > a
  spec:
    stl_formula: x_[t]-x_[t+d] > a
    atomic_predicates:
      d: '0.2'
      a: '0.1'
    time_unit: s
  state_vars:
  - x_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-spike
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 23
  written: rise and (ev_[0, 2*d] fall)
  spec:
    stl_formula: rise and (ev_[0, 2*d] fall)
    atomic_predicates:
      d: '0.2'
      a: '0.1'
      rise: x_[t+d]-x_[t] > a
      fall: x_[t]-x_[t+d] > a
    time_unit: s
  state_vars:
  - x_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-valley
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 24
  written: fall and (ev_[0, 2*d] rise)
  spec:
    stl_formula: fall and (ev_[0, 2*d] rise)
    atomic_predicates:
      d: '0.2'
      a: '0.1'
      fall: x_[t]-x_[t+d] > a
      rise: x_[t+d]-x_[t] > a
    time_unit: s
  state_vars:
  - x_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-ring_twice
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 28
  written: ring_once and ev_[2*d, 4*d] (ring_once)
  spec:
    stl_formula: ring_once and ev_[2*d, 4*d] (ring_once)
    atomic_predicates:
      d: '0.2'
      a: '0.1'
      ring_once: rise and (ev_[0, 2*d] fall)
      rise: x_[t+d]-x_[t] > a
      fall: x_[t]-x_[t+d] > a
    time_unit: s
  state_vars:
  - x_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-step_up
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 31
  written: x_step_[t+dt]-x_step_[t]> r
  spec:
    stl_formula: x_step_[t+dt]-x_step_[t]> r
    atomic_predicates:
      dt: '0.1'
      r: '0.02'
    time_unit: s
  state_vars:
  - x_step_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-step_down
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 32
  written: x_step_[t]-x_step_[t+dt]> r
  spec:
    stl_formula: x_step_[t]-x_step_[t+dt]> r
    atomic_predicates:
      dt: '0.1'
      r: '0.02'
    time_unit: s
  state_vars:
  - x_step_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-step
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 33
  written: step_up or step_down
  spec:
    stl_formula: step_up or step_down
    atomic_predicates:
      dt: '0.1'
      r: '0.02'
      step_up: x_step_[t+dt]-x_step_[t]> r
      step_down: x_step_[t]-x_step_[t+dt]> r
    time_unit: s
  state_vars:
  - x_step_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-overshoot
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 36
  written: x_[t]-x_ref_[t] > c
  spec:
    stl_formula: x_[t]-x_ref_[t] > c
    atomic_predicates:
      c: '1.'
    time_unit: s
  state_vars:
  - x_
  - x_ref_
  expressible: true
- id: breach-stlib-undershoot
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 39
  written: x_ref_[t]-x[t] > c
  spec:
    stl_formula: x_ref_[t]-x[t] > c
    atomic_predicates:
      c: '1.'
    time_unit: s
  state_vars:
  - x
  - x_ref_
  expressible: true
- id: breach-stlib-close_ref
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 42
  written: abs(x_[t]-x_ref_[t]) < c
  spec:
    stl_formula: abs(x_[t]-x_ref_[t]) < c
    atomic_predicates:
      c: '1.'
    time_unit: s
  state_vars:
  - x_
  - x_ref_
  expressible: true
- id: breach-stlib-reach
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 43
  written: ev_[0, tau] (close_ref)
  spec:
    stl_formula: ev_[0, tau] (close_ref)
    atomic_predicates:
      tau: '3.'
      c: '1.'
      close_ref: abs(x_[t]-x_ref_[t]) < c
    time_unit: s
  state_vars:
  - x_
  - x_ref_
  expressible: true
- id: breach-stlib-reach_rising
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 44
  written: undershoot =>  (inc until_[0, tau] close_ref)
  spec:
    stl_formula: undershoot =>  (inc until_[0, tau] close_ref)
    atomic_predicates:
      dt: '0.1'
      tau: '3.'
      epsi: 1e-10
      c: '1.'
      undershoot: x_ref_[t]-x[t] > c
      inc: (x_[t+dt] - x_[t])/dt > epsi
      close_ref: abs(x_[t]-x_ref_[t]) < c
    time_unit: s
  state_vars:
  - x
  - x_
  - x_ref_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-reach_falling
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 45
  written: overshoot  =>  (dec until_[0, tau] close_ref)
  spec:
    stl_formula: overshoot  =>  (dec until_[0, tau] close_ref)
    atomic_predicates:
      dt: '0.1'
      tau: '3.'
      epsi: 1e-10
      c: '1.'
      overshoot: x_[t]-x_ref_[t] > c
      dec: (x_[t] - x_[t+dt])/dt > epsi
      close_ref: abs(x_[t]-x_ref_[t]) < c
    time_unit: s
  state_vars:
  - x_
  - x_ref_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-alw_zero
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 48
  written: alw_[t_start, t_end] (zero)
  spec:
    stl_formula: alw_[t_start, t_end] (zero)
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      zero: x_[t]==0.
    time_unit: s
  state_vars:
  - alw_
  - x_
  expressible: true
- id: breach-stlib-alw_bounded
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 51
  written: alw_[t_start,t_end] (bounded)
  spec:
    stl_formula: alw_[t_start,t_end] (bounded)
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      x_max: '100'
      bounded: abs(x_[t]) < x_max
    time_unit: s
  state_vars:
  - alw_
  - x_
  expressible: true
- id: breach-stlib-alw_x_eq_y
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 54
  written: alw_[t_start, t_end] (x_eq_y)
  spec:
    stl_formula: alw_[t_start, t_end] (x_eq_y)
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      x_eq_y: x_[t]==y_[t]
    time_unit: s
  state_vars:
  - alw_
  - x_
  - y_
  expressible: true
- id: breach-stlib-alw_stable
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 55
  written: alw_[t_start, t_end] (stable)
  spec:
    stl_formula: alw_[t_start, t_end] (stable)
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      dt: '0.1'
      epsi: 1e-10
      stable: abs(x_[t+dt] - x_[t])/dt < epsi
    time_unit: s
  state_vars:
  - alw_
  - x_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-alw_inc
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 56
  written: alw_[t_start,t_end] (inc)
  spec:
    stl_formula: alw_[t_start,t_end] (inc)
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      dt: '0.1'
      epsi: 1e-10
      inc: (x_[t+dt] - x_[t])/dt > epsi
    time_unit: s
  state_vars:
  - alw_
  - x_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-alw_dec
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 57
  written: alw_[t_start, t_end] (dec)
  spec:
    stl_formula: alw_[t_start, t_end] (dec)
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      dt: '0.1'
      epsi: 1e-10
      dec: (x_[t] - x_[t+dt])/dt > epsi
    time_unit: s
  state_vars:
  - alw_
  - x_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-ev_spike
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 60
  written: ev_[t_start, t_end-2*d] (spike)
  spec:
    stl_formula: ev_[t_start, t_end-2*d] (spike)
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      d: '0.2'
      a: '0.1'
      spike: rise and (ev_[0, 2*d] fall)
      rise: x_[t+d]-x_[t] > a
      fall: x_[t]-x_[t+d] > a
    time_unit: s
  state_vars:
  - ev_
  - x_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-ev_spike_or_valley
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 61
  written: ev_[t_start, t_end-2*d] (spike or valley)
  spec:
    stl_formula: ev_[t_start, t_end-2*d] (spike or valley)
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      d: '0.2'
      a: '0.1'
      spike: rise and (ev_[0, 2*d] fall)
      valley: fall and (ev_[0, 2*d] rise)
      fall: x_[t]-x_[t+d] > a
      rise: x_[t+d]-x_[t] > a
    time_unit: s
  state_vars:
  - ev_
  - x_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-ev_ring_once
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 62
  written: ev_[t_start, t_end-4*d] (ring_once)
  spec:
    stl_formula: ev_[t_start, t_end-4*d] (ring_once)
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      d: '0.2'
      a: '0.1'
      ring_once: rise and (ev_[0, 2*d] fall)
      rise: x_[t+d]-x_[t] > a
      fall: x_[t]-x_[t+d] > a
    time_unit: s
  state_vars:
  - ev_
  - x_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-ev_ring_twice
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 63
  written: ev_[t_start, t_end-4*d] (ring_twice)
  spec:
    stl_formula: ev_[t_start, t_end-4*d] (ring_twice)
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      d: '0.2'
      a: '0.1'
      ring_twice: ring_once and ev_[2*d, 4*d] (ring_once)
      ring_once: rise and (ev_[0, 2*d] fall)
      rise: x_[t+d]-x_[t] > a
      fall: x_[t]-x_[t+d] > a
    time_unit: s
  state_vars:
  - ev_
  - x_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-ev_step
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 64
  written: ev_[t_start, t_end-4*d] (step)
  spec:
    stl_formula: ev_[t_start, t_end-4*d] (step)
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      dt: '0.1'
      r: '0.02'
      d: '0.2'
      step: step_up or step_down
      step_up: x_step_[t+dt]-x_step_[t]> r
      step_down: x_step_[t]-x_step_[t+dt]> r
    time_unit: s
  state_vars:
  - ev_
  - x_step_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-ev_settling
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 65
  written: ev_[t_start,t_end-tau] (step and ev_[c_s, c_s+tau] (not close_ref))
  spec:
    stl_formula: ev_[t_start,t_end-tau] (step and ev_[c_s, c_s+tau] (not close_ref))
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      dt: '0.1'
      tau: '3.'
      r: '0.02'
      c: '1.'
      c_s: '0.01'
      step: step_up or step_down
      close_ref: abs(x_[t]-x_ref_[t]) < c
      step_up: x_step_[t+dt]-x_step_[t]> r
      step_down: x_step_[t]-x_step_[t+dt]> r
    time_unit: s
  state_vars:
  - ev_
  - x_
  - x_ref_
  - x_step_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-ev_overshoot
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 66
  written: ev_[t_start,t_end-tau] ((step) and ev_[0, tau](overshoot))
  spec:
    stl_formula: ev_[t_start,t_end-tau] ((step) and ev_[0, tau](overshoot))
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      dt: '0.1'
      tau: '3.'
      r: '0.02'
      c: '1.'
      step: step_up or step_down
      overshoot: x_[t]-x_ref_[t] > c
      step_up: x_step_[t+dt]-x_step_[t]> r
      step_down: x_step_[t]-x_step_[t+dt]> r
    time_unit: s
  state_vars:
  - ev_
  - x_
  - x_ref_
  - x_step_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-ev_undershoot
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 67
  written: ev_[t_start,t_end-tau] (step and ev_[0, tau](undershoot))
  spec:
    stl_formula: ev_[t_start,t_end-tau] (step and ev_[0, tau](undershoot))
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      dt: '0.1'
      tau: '3.'
      r: '0.02'
      c: '1.'
      step: step_up or step_down
      undershoot: x_ref_[t]-x[t] > c
      step_up: x_step_[t+dt]-x_step_[t]> r
      step_down: x_step_[t]-x_step_[t+dt]> r
    time_unit: s
  state_vars:
  - ev_
  - x
  - x_ref_
  - x_step_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-alw_pwc
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 69
  written: alw_[t_start, t_end-12*dt] (not stable => alw_[2*dt, 10*dt] stable)
  spec:
    stl_formula: alw_[t_start, t_end-12*dt] (not stable => alw_[2*dt, 10*dt] stable)
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      dt: '0.1'
      epsi: 1e-10
      stable: abs(x_[t+dt] - x_[t])/dt < epsi
    time_unit: s
  state_vars:
  - alw_
  - x_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-alw_steps_and_spikes
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 70
  written: alw_[t_start, t_end-2*tau] (step => ev_[0, tau] (spike or valley))
  spec:
    stl_formula: alw_[t_start, t_end-2*tau] (step => ev_[0, tau] (spike or valley))
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      dt: '0.1'
      tau: '3.'
      r: '0.02'
      d: '0.2'
      a: '0.1'
      step: step_up or step_down
      spike: rise and (ev_[0, 2*d] fall)
      valley: fall and (ev_[0, 2*d] rise)
      fall: x_[t]-x_[t+d] > a
      rise: x_[t+d]-x_[t] > a
      step_up: x_step_[t+dt]-x_step_[t]> r
      step_down: x_step_[t]-x_step_[t+dt]> r
    time_unit: s
  state_vars:
  - alw_
  - x_
  - x_step_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-alw_reach
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 71
  written: alw_[t_start, t_end] (reach)
  spec:
    stl_formula: alw_[t_start, t_end] (reach)
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      tau: '3.'
      c: '1.'
      reach: ev_[0, tau] (close_ref)
      close_ref: abs(x_[t]-x_ref_[t]) < c
    time_unit: s
  state_vars:
  - alw_
  - x_
  - x_ref_
  expressible: true
- id: breach-stlib-alw_reach_rising
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 72
  written: alw_[t_start, t_end] (reach_rising)
  spec:
    stl_formula: alw_[t_start, t_end] (reach_rising)
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      dt: '0.1'
      tau: '3.'
      epsi: 1e-10
      c: '1.'
      reach_rising: undershoot =>  (inc until_[0, tau] close_ref)
      undershoot: x_ref_[t]-x[t] > c
      inc: (x_[t+dt] - x_[t])/dt > epsi
      close_ref: abs(x_[t]-x_ref_[t]) < c
    time_unit: s
  state_vars:
  - alw_
  - x
  - x_
  - x_ref_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: breach-stlib-alw_reach_falling
  source:
    dataset: Breach requirement files (Donzé)
    url: https://github.com/decyphir/breach/blob/1f8a495727eb04bf849175d33963be5e26a8bfdd/Ext/Specs/STLib/stlib.stl
    line: 73
  written: alw_[t_start, t_end] (reach_falling)
  spec:
    stl_formula: alw_[t_start, t_end] (reach_falling)
    atomic_predicates:
      t_start: '0'
      t_end: '40'
      dt: '0.1'
      tau: '3.'
      epsi: 1e-10
      c: '1.'
      reach_falling: overshoot  =>  (dec until_[0, tau] close_ref)
      overshoot: x_[t]-x_ref_[t] > c
      dec: (x_[t] - x_[t+dt])/dt > epsi
      close_ref: abs(x_[t]-x_ref_[t]) < c
    time_unit: s
  state_vars:
  - alw_
  - x_
  - x_ref_
  expressible: false
  why: a time-shifted signal x[t+dt]
- id: falcaun-001
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 29
  written: '[] ([] (output(0) < 1.5))'
  spec:
    stl_formula: '[] ([] (output(0) < 1.5))'
    atomic_predicates: {}
  state_vars:
  - s0
  expressible: true
- id: falcaun-004
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 44
  written: '[] ([] (<> (output(0) < 1.5)))'
  spec:
    stl_formula: '[] ([] (<> (output(0) < 1.5)))'
    atomic_predicates: {}
  state_vars:
  - s0
  expressible: true
- id: falcaun-005
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 86
  written: (([] (output(0) < 3.0)) && ([] (output(1) > 3.5))) && (output(2) < 4.0)
  spec:
    stl_formula: (([] (output(0) < 3.0)) && ([] (output(1) > 3.5))) && (output(2) < 4.0)
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-007
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 101
  written: (([] (output(0) < 3.0)) && ([] (<> (output(1) > 3.5)))) && (output(2) < 4.0)
  spec:
    stl_formula: (([] (output(0) < 3.0)) && ([] (<> (output(1) > 3.5)))) && (output(2) < 4.0)
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-012
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 144
  written: ([]_[0, 7] (output(0) < 4.5)) && (output(1) > 5.0)
  spec:
    stl_formula: ([]_[0, 7] (output(0) < 4.5)) && (output(1) > 5.0)
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-013
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 151
  written: ([]_[0, 5] (output(0) < 4.5)) && (output(1) > 5.0)
  spec:
    stl_formula: ([]_[0, 5] (output(0) < 4.5)) && (output(1) > 5.0)
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-014
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 168
  written: (output(0) < 5.5) && (<>_[2, 10] (output(1) > 6.0))
  spec:
    stl_formula: (output(0) < 5.5) && (<>_[2, 10] (output(1) > 6.0))
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-016
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 180
  written: (output(0) < 5.5) && ([]_[1, 16] (output(1) > 6.0))
  spec:
    stl_formula: (output(0) < 5.5) && ([]_[1, 16] (output(1) > 6.0))
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-017
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 187
  written: (output(0) < 5.5) && ([]_[1, 9] (output(1) > 6.0))
  spec:
    stl_formula: (output(0) < 5.5) && ([]_[1, 9] (output(1) > 6.0))
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-018
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 194
  written: (output(0) < 5.5) && ([]_[1, 5] (output(1) > 6.0))
  spec:
    stl_formula: (output(0) < 5.5) && ([]_[1, 5] (output(1) > 6.0))
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-021
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 215
  written: (output(0) < 5.5) && (<>_[2, 6] (output(1) > 6.0))
  spec:
    stl_formula: (output(0) < 5.5) && (<>_[2, 6] (output(1) > 6.0))
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-024
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 250
  written: ([] (output(0) < 6.5)) && (output(1) > 7.0)
  spec:
    stl_formula: ([] (output(0) < 6.5)) && (output(1) > 7.0)
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-027
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 272
  written: ([]_[0, 4] (output(0) < 6.5)) && (output(1) > 7.0)
  spec:
    stl_formula: ([]_[0, 4] (output(0) < 6.5)) && (output(1) > 7.0)
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-028
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 279
  written: ([]_[0, 2] (output(0) < 6.5)) && (output(1) > 7.0)
  spec:
    stl_formula: ([]_[0, 2] (output(0) < 6.5)) && (output(1) > 7.0)
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-032
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 302
  written: ([]_[3, 10] ( output(1) > 2.200000 )) && [] ( <> ( output(2) < 5.100000 ) )
  spec:
    stl_formula: ([]_[3, 10] ( output(1) > 2.200000 )) && [] ( <> ( output(2) < 5.100000 ) )
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-036
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 326
  written: ([]_[3, 10] ( output(1) > 2.200000 )) && [] ( [] ( <> ( output(2) < 5.100000 ) ) )
  spec:
    stl_formula: ([]_[3, 10] ( output(1) > 2.200000 )) && [] ( [] ( <> ( output(2) < 5.100000 ) ) )
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-037
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 333
  written: ([]_[2, 12] ( output(1) > 2.200000 )) && [] ( <> ( output(2) < 5.100000 ) )
  spec:
    stl_formula: ([]_[2, 12] ( output(1) > 2.200000 )) && [] ( <> ( output(2) < 5.100000 ) )
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-039
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 354
  written: (X (output(0) < 3.5)) && (<> output(1) > 9.0)
  spec:
    stl_formula: (X (output(0) < 3.5)) && (<> output(1) > 9.0)
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-041
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 359
  written: ([] (output(0) < 3.5)) && (<> output(1) > 9.0)
  spec:
    stl_formula: ([] (output(0) < 3.5)) && (<> output(1) > 9.0)
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-045
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 384
  written: (X (output(0) < 3.5)) && ([] (<> output(1) > 9.0))
  spec:
    stl_formula: (X (output(0) < 3.5)) && ([] (<> output(1) > 9.0))
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-046
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/AdaptiveSTLListTest.java
    line: 393
  written: ([]_[0, 8] (output(0) < 3.5)) && (<> output(1) > 9.0)
  spec:
    stl_formula: ([]_[0, 8] (output(0) < 3.5)) && (<> output(1) > 9.0)
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-049
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/SGAMapperTest.java
    line: 27
  written: <> (signal(1) == -20)
  spec:
    stl_formula: <> (signal(1) == -20)
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-051
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/SGAMapperTest.java
    line: 29
  written: ev_[10,20] (signal(1) == -20)
  spec:
    stl_formula: ev_[10,20] (signal(1) == -20)
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-052
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/SGAMapperTest.java
    line: 30
  written: '[] ((signal(2) != 4 && X (signal(2) == 4)) -> []_[0,1] (signal(2) == 4))'
  spec:
    stl_formula: '[] ((signal(2) != 4 && X (signal(2) == 4)) -> []_[0,1] (signal(2) == 4))'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-053
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/SGAMapperTest.java
    line: 31
  written: '[] ((signal(2) == 4) -> signal(0) > 10)'
  spec:
    stl_formula: '[] ((signal(2) == 4) -> signal(0) > 10)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-054
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/SGAMapperTest.java
    line: 32
  written: alw((signal(1) < 4.2) || (X (signal(1) > 4.2)))
  spec:
    stl_formula: alw((signal(1) < 4.2) || (X (signal(1) > 4.2)))
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-056
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/StaticSTLListTest.java
    line: 60
  written: alw_[0, 20] (signal(0) < 120)
  spec:
    stl_formula: alw_[0, 20] (signal(0) < 120)
    atomic_predicates: {}
  state_vars:
  - s0
  expressible: true
- id: falcaun-057
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/StaticSTLListTest.java
    line: 61
  written: alw_[0, 10] (signal(1) < 4750)
  spec:
    stl_formula: alw_[0, 10] (signal(1) < 4750)
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-058
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/parser/LTLFormulaHelperTest.java
    line: 43
  written: '[] ( output(0) < 120.0 )'
  spec:
    stl_formula: '[] ( output(0) < 120.0 )'
    atomic_predicates: {}
  state_vars:
  - s0
  expressible: true
- id: falcaun-061
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/parser/LTLFormulaHelperTest.java
    line: 98
  written: '[] ( ( output(0) < 100.0 ) -> ( output(1) > -20.0 ) )'
  spec:
    stl_formula: '[] ( ( output(0) < 100.0 ) -> ( output(1) > -20.0 ) )'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-063
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/parser/LTLFormulaHelperTest.java
    line: 118
  written: '[] ( output(2) == 2.0 )'
  spec:
    stl_formula: '[] ( output(2) == 2.0 )'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-069
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/parser/STLCostTest.java
    line: 204
  written: ((alw_[0, 15] (signal(1) < 3000.0)) -> (alw_[0, 2] (signal(0) < 35.0)))
  spec:
    stl_formula: ((alw_[0, 15] (signal(1) < 3000.0)) -> (alw_[0, 2] (signal(0) < 35.0)))
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-071
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/core/src/test/java/net/maswag/falcaun/parser/STLParserTest.java
    line: 82
  written: alw((signal(1) < 4770) || (X (signal(1) > 600)))
  spec:
    stl_formula: alw((signal(1) < 4770) || (X (signal(1) > 600)))
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-075
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl1.kts
    line: 50
  written: '[] (signal(0) < 110)'
  spec:
    stl_formula: '[] (signal(0) < 110)'
    atomic_predicates: {}
  state_vars:
  - s0
  expressible: true
- id: falcaun-076
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl1.kts
    line: 51
  written: '[] (signal(0) < 115)'
  spec:
    stl_formula: '[] (signal(0) < 115)'
    atomic_predicates: {}
  state_vars:
  - s0
  expressible: true
- id: falcaun-077
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl1.kts
    line: 52
  written: '[] (signal(0) < 120)'
  spec:
    stl_formula: '[] (signal(0) < 120)'
    atomic_predicates: {}
  state_vars:
  - s0
  expressible: true
- id: falcaun-079
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl2.kts
    line: 52
  written: '[] (signal(0) < 90 && signal(1) < 4700)'
  spec:
    stl_formula: '[] (signal(0) < 90 && signal(1) < 4700)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-080
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl2.kts
    line: 53
  written: '[] (signal(0) < 95 && signal(1) < 4600)'
  spec:
    stl_formula: '[] (signal(0) < 95 && signal(1) < 4600)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-083
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl2.kts
    line: 56
  written: '[] (signal(0) < 100 && signal(1) < 4700)'
  spec:
    stl_formula: '[] (signal(0) < 100 && signal(1) < 4700)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-085
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl2.kts
    line: 58
  written: '[] (signal(0) < 105 && signal(1) < 4700)'
  spec:
    stl_formula: '[] (signal(0) < 105 && signal(1) < 4700)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-087
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl22.kts
    line: 53
  written: '[]_[6,10] (signal(0) < 90 && signal(1) < 4700)'
  spec:
    stl_formula: '[]_[6,10] (signal(0) < 90 && signal(1) < 4700)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-089
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl22.kts
    line: 55
  written: '[]_[6,10] (signal(0) < 95 && signal(1) < 4700)'
  spec:
    stl_formula: '[]_[6,10] (signal(0) < 95 && signal(1) < 4700)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-092
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl22.kts
    line: 58
  written: '[]_[6,10] (signal(0) < 105 && signal(1) < 4600)'
  spec:
    stl_formula: '[]_[6,10] (signal(0) < 105 && signal(1) < 4600)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-093
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl22.kts
    line: 59
  written: '[]_[6,10] (signal(0) < 105 && signal(1) < 4700)'
  spec:
    stl_formula: '[]_[6,10] (signal(0) < 105 && signal(1) < 4700)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-099
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl22.kts
    line: 65
  written: '[]_[11,15] (signal(0) < 100 && signal(1) < 4700)'
  spec:
    stl_formula: '[]_[11,15] (signal(0) < 100 && signal(1) < 4700)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-101
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl22.kts
    line: 67
  written: '[]_[11,15] (signal(0) < 105 && signal(1) < 4700)'
  spec:
    stl_formula: '[]_[11,15] (signal(0) < 105 && signal(1) < 4700)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-102
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl22.kts
    line: 68
  written: '[]_[16,20] (signal(0) < 90 && signal(1) < 4600)'
  spec:
    stl_formula: '[]_[16,20] (signal(0) < 90 && signal(1) < 4600)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-104
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl22.kts
    line: 70
  written: '[]_[16,20] (signal(0) < 95 && signal(1) < 4600)'
  spec:
    stl_formula: '[]_[16,20] (signal(0) < 95 && signal(1) < 4600)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-106
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl22.kts
    line: 72
  written: '[]_[16,20] (signal(0) < 100 && signal(1) < 4600)'
  spec:
    stl_formula: '[]_[16,20] (signal(0) < 100 && signal(1) < 4600)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-110
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl3.kts
    line: 50
  written: '[] (signal(0) < 85 || signal(1) < 4600)'
  spec:
    stl_formula: '[] (signal(0) < 85 || signal(1) < 4600)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-111
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl3.kts
    line: 51
  written: '[] (signal(0) < 85 || signal(1) < 4650)'
  spec:
    stl_formula: '[] (signal(0) < 85 || signal(1) < 4650)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-112
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl3.kts
    line: 52
  written: '[] (signal(0) < 90 || signal(1) < 4600)'
  spec:
    stl_formula: '[] (signal(0) < 90 || signal(1) < 4600)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-113
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl3.kts
    line: 53
  written: '[] (signal(0) < 90 || signal(1) < 4650)'
  spec:
    stl_formula: '[] (signal(0) < 90 || signal(1) < 4650)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-114
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl3.kts
    line: 54
  written: '[] (signal(0) < 95 || signal(1) < 4600)'
  spec:
    stl_formula: '[] (signal(0) < 95 || signal(1) < 4600)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-115
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl3.kts
    line: 55
  written: '[] (signal(0) < 95 || signal(1) < 4650)'
  spec:
    stl_formula: '[] (signal(0) < 95 || signal(1) < 4650)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-116
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl3.kts
    line: 56
  written: '[] (signal(0) < 100 || signal(1) < 4600)'
  spec:
    stl_formula: '[] (signal(0) < 100 || signal(1) < 4600)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-117
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl3.kts
    line: 57
  written: '[] (signal(0) < 100 || signal(1) < 4650)'
  spec:
    stl_formula: '[] (signal(0) < 100 || signal(1) < 4650)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  expressible: true
- id: falcaun-118
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl4.kts
    line: 50
  written: '[] ((signal(2) == 1 -> signal(0) < 35) && (signal(2) == 2 -> signal(0) < 65))'
  spec:
    stl_formula: '[] ((signal(2) == 1 -> signal(0) < 35) && (signal(2) == 2 -> signal(0) < 65))'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-121
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl4.kts
    line: 53
  written: '[] ((signal(2) == 1 -> signal(0) < 40) && (signal(2) == 2 -> signal(0) < 70))'
  spec:
    stl_formula: '[] ((signal(2) == 1 -> signal(0) < 40) && (signal(2) == 2 -> signal(0) < 70))'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-122
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl42.kts
    line: 50
  written: '[]_[0,10] ((signal(2) == 1 -> signal(0) < 35) && (signal(2) == 2 -> signal(0) < 65))'
  spec:
    stl_formula: '[]_[0,10] ((signal(2) == 1 -> signal(0) < 35) && (signal(2) == 2 -> signal(0) < 65))'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-124
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl42.kts
    line: 52
  written: '[]_[0,10] ((signal(2) == 1 -> signal(0) < 40) && (signal(2) == 2 -> signal(0) < 65))'
  spec:
    stl_formula: '[]_[0,10] ((signal(2) == 1 -> signal(0) < 40) && (signal(2) == 2 -> signal(0) < 65))'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-126
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl42.kts
    line: 54
  written: '[]_[11,20] ((signal(2) == 1 -> signal(0) < 35) && (signal(2) == 2 -> signal(0) < 65))'
  spec:
    stl_formula: '[]_[11,20] ((signal(2) == 1 -> signal(0) < 35) && (signal(2) == 2 -> signal(0) < 65))'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-128
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl42.kts
    line: 56
  written: '[]_[11,20] ((signal(2) == 1 -> signal(0) < 40) && (signal(2) == 2 -> signal(0) < 65))'
  spec:
    stl_formula: '[]_[11,20] ((signal(2) == 1 -> signal(0) < 40) && (signal(2) == 2 -> signal(0) < 65))'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-132
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl42.kts
    line: 60
  written: '[]_[21,30] ((signal(2) == 1 -> signal(0) < 40) && (signal(2) == 2 -> signal(0) < 65))'
  spec:
    stl_formula: '[]_[21,30] ((signal(2) == 1 -> signal(0) < 40) && (signal(2) == 2 -> signal(0) < 65))'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-133
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl42.kts
    line: 61
  written: '[]_[21,30] ((signal(2) == 1 -> signal(0) < 40) && (signal(2) == 2 -> signal(0) < 70))'
  spec:
    stl_formula: '[]_[21,30] ((signal(2) == 1 -> signal(0) < 40) && (signal(2) == 2 -> signal(0) < 70))'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-139
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl6.kts
    line: 52
  written: '[] (signal(2) == 3 -> <>_[0,1] (signal(0) > 20))'
  spec:
    stl_formula: '[] (signal(2) == 3 -> <>_[0,1] (signal(0) > 20))'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-140
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl6.kts
    line: 53
  written: '[] (signal(2) == 3 -> <>_[0,2] (signal(0) > 20))'
  spec:
    stl_formula: '[] (signal(2) == 3 -> <>_[0,2] (signal(0) > 20))'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-142
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl6.kts
    line: 55
  written: '[] (signal(2) == 3 -> <>_[0,4] (signal(0) > 20))'
  spec:
    stl_formula: '[] (signal(2) == 3 -> <>_[0,4] (signal(0) > 20))'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-143
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl6.kts
    line: 56
  written: '[] (signal(2) == 3 -> <>_[0,5] (signal(0) > 20))'
  spec:
    stl_formula: '[] (signal(2) == 3 -> <>_[0,5] (signal(0) > 20))'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-144
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl6.kts
    line: 57
  written: '[] (signal(2) == 3 -> <>_[0,6] (signal(0) > 20))'
  spec:
    stl_formula: '[] (signal(2) == 3 -> <>_[0,6] (signal(0) > 20))'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-145
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl6.kts
    line: 58
  written: '[] (signal(2) == 3 -> <>_[0,7] (signal(0) > 20))'
  spec:
    stl_formula: '[] (signal(2) == 3 -> <>_[0,7] (signal(0) > 20))'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-147
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl6.kts
    line: 60
  written: '[] (signal(2) == 3 -> <>_[0,9] (signal(0) > 20))'
  spec:
    stl_formula: '[] (signal(2) == 3 -> <>_[0,9] (signal(0) > 20))'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-152
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl72.kts
    line: 53
  written: '[] ((signal(0) < 105 && signal(2) < 3) || signal(1) < 4600)'
  spec:
    stl_formula: '[] ((signal(0) < 105 && signal(2) < 3) || signal(1) < 4600)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-159
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl8.kts
    line: 57
  written: '[] ((signal(0) < 50)  -> ([]_[0,10] (signal(0) < 60)))'
  spec:
    stl_formula: '[] ((signal(0) < 50)  -> ([]_[0,10] (signal(0) < 60)))'
    atomic_predicates: {}
  state_vars:
  - s0
  expressible: true
- id: falcaun-161
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl8.kts
    line: 59
  written: '[] ((signal(0) < 50)  -> ([]_[0,8] (signal(0) < 90)))'
  spec:
    stl_formula: '[] ((signal(0) < 50)  -> ([]_[0,8] (signal(0) < 90)))'
    atomic_predicates: {}
  state_vars:
  - s0
  expressible: true
- id: falcaun-163
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/emsoft2025/AT/stl8.kts
    line: 61
  written: '[] ((signal(0) < 50)  -> ([]_[0,10] (signal(0) < 90)))'
  spec:
    stl_formula: '[] ((signal(0) < 50)  -> ([]_[0,10] (signal(0) < 90)))'
    atomic_predicates: {}
  state_vars:
  - s0
  expressible: true
- id: falcaun-167
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/kotlin/ATS1-python.kts
    line: 56
  written: '[] (signal(0) < 60)'
  spec:
    stl_formula: '[] (signal(0) < 60)'
    atomic_predicates: {}
  state_vars:
  - s0
  expressible: true
- id: falcaun-170
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/kotlin/ATS2.kts
    line: 32
  written: '[]((signal(2) == 3) -> signal(0) > 20)'
  spec:
    stl_formula: '[]((signal(2) == 3) -> signal(0) > 20)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-173
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/kotlin/ATS2.kts
    line: 35
  written: '[]((signal(2) == 3) -> signal(0) > 27.5)'
  spec:
    stl_formula: '[]((signal(2) == 3) -> signal(0) > 27.5)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
- id: falcaun-174
  source:
    dataset: FalCAuN (Waga)
    url: https://github.com/MasWag/FalCAuN/blob/51cb30567d8a111074d1db8f4c7ef70f975dfe52/example/kotlin/ATS2.kts
    line: 36
  written: '[]((signal(2) == 3) -> signal(0) > 30)'
  spec:
    stl_formula: '[]((signal(2) == 3) -> signal(0) > 30)'
    atomic_predicates: {}
  state_vars:
  - s0
  - s1
  - s2
  expressible: true
