"""Build ``corpus.yaml``: public STL/LTL formulas, each wrapped the way an LLM client would.

Not run by the tests (they read the committed ``corpus.yaml``); kept so that the corpus can
be rebuilt and its sampling checked. It reads local git mirrors of the source repositories
(``MIRRORS``, one directory per ``owner+name``; ``git clone --mirror`` gives the same).

Sources and sampling (deterministic: ``random.Random(12)``):

* ``nl2tl-gpt3``: NL2TL (Chen et al., EMNLP 2023), the GPT-3 (davinci) generated lifted
  pairs in ``dataset/Word_predict/*.jsonl``: every row's ``logic_ltl_true_natural_order``
  (symbols ``& | -> <-> U G F`` and the word ``negation``), with the row's ``logic_ltl``
  (the same formula in Polish prefix notation) as the reference reading. 150 of 635 rows.
* ``nl2tl-word-infix``: NL2TL's word-infix training format (``imply``, ``equal``,
  ``negation``, ``globally [a,b]``, ...), the test split
  ``Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl``: every row with an
  interval or ``equal``, then others up to 120.
* ``nl2tl-navi``: NL2TL's navigation transfer set (``navi_total_refined.jsonl``), whose
  propositions are multi-word (``acquire_v pear_n``): 60 rows.
* ``rtamt``: every distinct ``spec.spec = '...'`` of rtamt (README, examples, tests); the
  statement syntax ``out = ... ;`` is rtamt's, not the formula's, and is stripped.
* ``breach``: every ``name := formula`` definition of Breach's ``.stl`` requirement files;
  the file's parameters and the other definitions it uses are its ``atomic_predicates``.
* ``falcaun``: FalCAuN's literal STL strings over ``signal(i)`` / ``output(i)`` (``[]``,
  ``<>``, ``alw_``, ``ev_``, ``X``, ``R``) in its sources and ARCH-COMP scripts.

Wrapping: each proposition ``p`` becomes an ``atomic_predicates`` entry (a unit box at a
distinct place), each numeric signal a state variable (``state_vars``). ``expressible``
says whether our STL (future-time, discrete-time, linear predicates) can say it as
meant; ``why`` names what it cannot (rise/fall, past time, time-shifted signals, ...).
"""

from __future__ import annotations

import json
import random
import re
import subprocess
from pathlib import Path
from typing import Any

import yaml

MIRRORS = Path("/work/.mirror")
OUT = Path(__file__).with_name("corpus.yaml")

NL2TL = ("yongchao98/NL2TL", "253ca93c7e02bf9633a9e0fdc4b6157aa00f8882")
NL2TL_INFIX = ("yongchao98/NL2TL", "28f42b134749cdda06fbfb9d3dcb62a4621c3ff1")
NL2TL_NAVI = ("yongchao98/NL2TL", "6becebb09e4a6c180601f649b578afc9839e17d4")
RTAMT = ("nickovic/rtamt", "5e30b7bc1d663719f2767d787ebf9a45953ec3dc")
BREACH = ("decyphir/breach", "1f8a495727eb04bf849175d33963be5e26a8bfdd")
FALCAUN = ("MasWag/FalCAuN", "51cb30567d8a111074d1db8f4c7ef70f975dfe52")
FALCAUN_ARCH = ("MasWag/FalCAuN-ARCH-COMP", "e8b40ee0a4556efc850ffcb87be48b04e19b5d9c")

RNG = random.Random(12)
HEADER = """\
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
"""
PAST = ("once", "historically", "since", "prev", "s_prev", "rise", "fall")


def git(repo: tuple[str, str], *args: str) -> str:
    path = MIRRORS / repo[0].replace("/", "+") / "repo"
    out = subprocess.run(["git", "-C", str(path), *args], capture_output=True, text=True)
    return out.stdout


def show(repo: tuple[str, str], path: str) -> str:
    return git(repo, "show", f"{repo[1]}:{path}")


def source(repo: tuple[str, str], path: str, dataset: str, **more: Any) -> dict[str, Any]:
    return {
        "dataset": dataset,
        "url": f"https://github.com/{repo[0]}/blob/{repo[1]}/{path}",
        **more,
    }


def box(i: int) -> str:
    """A unit box at a distinct place: the meaning of the i-th proposition."""
    return f"x >= {i} & x <= {i + 1} & y >= 0 & y <= 1"


def props_spec(formula: str, props: list[str]) -> dict[str, Any]:
    return {
        "stl_formula": formula,
        "atomic_predicates": {p: box(i) for i, p in enumerate(props)},
    }


# --------------------------------------------------------------------------- NL2TL


def nl2tl_gpt3() -> list[dict[str, Any]]:
    rows = []
    files = git(NL2TL, "ls-tree", "--name-only", "-r", NL2TL[1], "dataset/Word_predict").split()
    for path in files:
        for line in show(NL2TL, path).splitlines():
            if line.strip():
                rows.append((path, json.loads(line)))
    picked = RNG.sample(rows, 150)
    out = []
    for path, row in picked:
        text = row["logic_ltl_true_natural_order"]
        props = sorted(set(re.findall(r"prop_\d+", text)))
        out.append(
            {
                "id": f"nl2tl-gpt3-{Path(path).stem}-{row['id']}",
                "source": source(
                    NL2TL, path, "NL2TL GPT-3 generated (Chen et al. 2023)", row=row["id"]
                ),
                "written": text,
                "spec": props_spec(text, props),
                "expressible": True,
                "reference_prefix": row["logic_ltl"],
            }
        )
    return out


def nl2tl_word_infix() -> list[dict[str, Any]]:
    path = "Data_para_gen_5_11_28_word_infix/combine_test_seq2tree_idea4.jsonl"
    rows = [json.loads(x) for x in show(NL2TL_INFIX, path).splitlines() if x.strip()]
    special = [r for r in rows if any(t.startswith("[") or t == "equal" for t in r["logic_ltl"])]
    rest = [r for r in rows if r not in special]
    picked = special + RNG.sample(rest, max(0, 120 - len(special)))
    out = []
    for row in picked:
        text = " ".join(row["logic_ltl"])
        props = sorted(set(re.findall(r"prop_\d+", text)))
        out.append(
            {
                "id": f"nl2tl-infix-{row['id']}",
                "source": source(
                    NL2TL_INFIX, path, "NL2TL word-infix format (Chen et al. 2023)", row=row["id"]
                ),
                "written": text,
                "spec": props_spec(text, props),
                "expressible": True,
                "reference_text": row["logic_ltl_true_natural_order"],
            }
        )
    return out


def nl2tl_navi() -> list[dict[str, Any]]:
    path = "supple_data/Data_transfer_domain/navi_total_refined.jsonl"
    rows = [json.loads(x) for x in show(NL2TL_NAVI, path).splitlines() if x.strip()]
    out = []
    for row in RNG.sample(rows, 60):
        text = " ".join(row["ltl"])
        names = [" ".join(p) for spec in row["propositions"].values() for p in spec["prop"]]
        out.append(
            {
                "id": f"nl2tl-navi-{row['id']}",
                "source": source(
                    NL2TL_NAVI, path, "NL2TL navigation domain (Chen et al. 2023)", row=row["id"]
                ),
                "written": text,
                "spec": props_spec(text, sorted(set(names))),
                "expressible": True,
            }
        )
    return out


# --------------------------------------------------------------------------- rtamt

_WORD = re.compile(r"[A-Za-z_][A-Za-z_0-9]*")
_RTAMT_OPS = {
    "and", "or", "not", "implies", "iff", "xor", "always", "eventually", "until", "unless",
    "once", "historically", "since", "next", "prev", "rise", "fall", "abs", "sqrt", "exp",
    "pow", "s", "ms", "us", "ns", "s_next", "s_prev", "true", "false",
}  # fmt: skip


def _signals(text: str) -> tuple[list[str], list[str]]:
    """(propositions, numeric signals) of an rtamt formula: a name beside a comparison or
    arithmetic operator is numeric."""
    names = [w for w in dict.fromkeys(_WORD.findall(text)) if w not in _RTAMT_OPS]
    numeric = []
    for w in names:
        beside = rf"(?<![\w.])({w})\s*(?!->)[-+*/<>=!]|(?<!-)[-+*/<>=]\s*{w}(?![\w(])"
        if re.search(beside, text):
            numeric.append(w)
    return [w for w in names if w not in numeric], numeric


def rtamt() -> list[dict[str, Any]]:
    hits = git(RTAMT, "grep", "-n", "-o", "-E", r"spec\.spec *= *['\"][^'\"]+['\"]", RTAMT[1])
    seen: dict[str, tuple[str, int]] = {}
    for line in hits.splitlines():
        _, path, lineno, rest = line.split(":", 3)
        text = re.sub(r"^spec\.spec *= *", "", rest)[1:-1]
        seen.setdefault(text, (path, int(lineno)))
    out = []
    for i, (written, (path, lineno)) in enumerate(sorted(seen.items())):
        body = written.strip().rstrip(";").strip()
        statements = [s for s in body.split(";") if s.strip()]
        why = None
        if len(statements) > 1:
            why = "several rtamt statements (c = ...; d = ...)"
        m = re.match(r"^[A-Za-z_]\w*\s*=(?!=)\s*", body)
        formula = body[m.end() :] if m else body
        words = set(_WORD.findall(formula))
        if why is None and words & set(PAST):
            why = "past-time or edge operator (" + ", ".join(sorted(words & set(PAST))) + ")"
        if why is None and words & {"sqrt", "exp", "pow"}:
            why = "a nonlinear function"
        if why is None and re.search(r"\bd s\b", formula):
            why = "an interval bound that is a signal"
        props, numeric = _signals(formula)
        boolean = r"[<>]|==|\b(and|or|not|implies|iff|xor|always|eventually|until|unless|next)\b|->"
        if (
            why is None
            and not re.search(boolean, formula)
            and (re.search(r"[-+*/]|abs", formula) or re.fullmatch(r"[\d.]+", formula))
        ):
            why = "a real-valued expression, not a formula"
        if (
            why is None
            and "abs" in words
            and not re.search(r"abs\([^()]*\)\s*[<>]=?\s*-?[\d.]+", formula)
        ):
            why = "abs of a formula value"
        if why is None and "s_next" in words:
            why = "s_next (the next sample in dense time)"
        if why is None and re.search(r"\w\s*(<=|>=|<|>)\s*once", formula):
            why = "a comparison of a formula"
        entry: dict[str, Any] = {
            "id": f"rtamt-{i:03d}",
            "source": source(RTAMT, path, "rtamt (Nickovic and Yamaguchi)", line=lineno),
            "written": written,
            "spec": props_spec(formula, props),
            "expressible": why is None,
        }
        if numeric:
            entry["state_vars"] = [*numeric, "x", "y"]  # x, y: where the propositions are
        if why:
            entry["why"] = why
        out.append(entry)
    return out


# --------------------------------------------------------------------------- Breach

_DEF = re.compile(r"^\s*([A-Za-z_]\w*)\s*:=\s*(.+?)\s*$")


def breach() -> list[dict[str, Any]]:
    files = [
        f
        for f in git(BREACH, "ls-tree", "-r", "--name-only", BREACH[1]).split()
        if f.endswith(".stl")
    ]
    out = []
    seen: set[str] = set()
    for path in files:
        params: dict[str, str] = {}
        defs: dict[str, str] = {}
        lines = show(BREACH, path).splitlines()
        for lineno, line in enumerate(lines, 1):
            line = line.split("#")[0]
            if re.match(r"^\s*param\b", line):
                for k, v in re.findall(r"(\w+)\s*=\s*([-+\w.]+)", line):
                    params[k] = v
                continue
            m = _DEF.match(line)
            if not m:
                continue
            name, text = m.groups()
            defs[name] = text
            if text in seen:
                continue
            seen.add(text)
            signals = sorted(set(re.findall(r"(\w+)\[t", text)))
            used = _closure(text, defs)
            preds = {
                k: v
                for k, v in params.items()
                if re.search(rf"\b{k}\b", " ".join([text, *used.values()]))
            }
            preds.update({k: v for k, v in used.items() if k != name})
            signals = sorted(
                {s for t in [text, *used.values()] for s in re.findall(r"(\w+)\[t", t)}
            )
            whole = " ".join([text, *used.values()])
            why = None
            if re.search(r"\[t\s*[+-]", whole):
                why = "a time-shifted signal x[t+dt]"
            elif re.search(r"abs\([^)]*\)\s*[<>]=?[^&|]*abs", whole):
                why = "abs on both sides (not a band)"
            elif re.search(r"\bvmin\b", whole) and "vmin" not in params:
                why = "an undefined parameter (vmin)"
            entry: dict[str, Any] = {
                "id": f"breach-{Path(path).stem}-{name}",
                "source": source(BREACH, path, "Breach requirement files (Donzé)", line=lineno),
                "written": text,
                "spec": {"stl_formula": text, "atomic_predicates": preds, "time_unit": "s"},
                "state_vars": signals or ["x"],
                "expressible": why is None,
            }
            if why:
                entry["why"] = why
            out.append(entry)
    return out


def _closure(text: str, defs: dict[str, str]) -> dict[str, str]:
    used: dict[str, str] = {}
    todo = [text]
    while todo:
        t = todo.pop()
        for w in _WORD.findall(t):
            if w in defs and w not in used:
                used[w] = defs[w]
                todo.append(defs[w])
    return used


# --------------------------------------------------------------------------- FalCAuN


def falcaun() -> list[dict[str, Any]]:
    pattern = r'"[^"$%]*(alw|ev|\[\]|<>)(_\[|_\(| |\()[^"$%]*"'
    out = []
    seen: set[str] = set()
    for repo, name in ((FALCAUN, "falcaun"), (FALCAUN_ARCH, "falcaun-arch")):
        hits = git(
            repo,
            "grep",
            "-n",
            "-o",
            "-E",
            pattern,
            repo[1],
            "--",
            "*.java",
            "*.kt",
            "*.kts",
            "*.md",
        )
        for line in hits.splitlines():
            _, path, lineno, rest = line.split(":", 3)
            text = rest[1:-1].split(" is falsified")[0].strip()
            text = re.sub(r"^-e=", "", text)
            if "input" in text or not re.search(r"(signal|output)\(\d\)", text) or text in seen:
                continue
            if re.search(r"\.to|new |\+ *$", text):
                continue
            seen.add(text)
            k = max(int(i) for i in re.findall(r"(?:signal|output)\((\d)\)", text)) + 1
            out.append(
                {
                    "id": f"{name}-{len(out):03d}",
                    "source": source(repo, path, "FalCAuN (Waga)", line=int(lineno)),
                    "written": text,
                    "spec": {"stl_formula": text, "atomic_predicates": {}},
                    "state_vars": [f"s{i}" for i in range(k)],
                    "expressible": True,
                }
            )
    picked = out if len(out) <= 80 else RNG.sample(out, 80)
    return sorted(picked, key=lambda e: e["id"])


def main() -> None:
    entries = nl2tl_gpt3() + nl2tl_word_infix() + nl2tl_navi() + rtamt() + breach() + falcaun()
    seen: dict[str, int] = {}
    for e in entries:  # a row id or a definition name may repeat across files
        n = seen[e["id"]] = seen.get(e["id"], 0) + 1
        if n > 1:
            e["id"] = f"{e['id']}-{n}"
    OUT.write_text(HEADER + yaml.safe_dump(entries, sort_keys=False, allow_unicode=True, width=100))
    print(len(entries), "entries;", sum(e["expressible"] for e in entries), "expressible")


if __name__ == "__main__":
    main()
