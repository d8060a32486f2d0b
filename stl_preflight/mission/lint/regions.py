"""The spec's ``atomic_predicates`` entries against the map: ``shadowed-region``,
``region-mismatch``, ``unused-predicate``, and the set checks of each entry.

Two boxes are compared exactly (the bounds that differ and the intersection over union);
other sets on the mission grid (IoU of the satisfying cells; above 0.995 is grid noise on
slanted edges and not reported).
"""

from __future__ import annotations

import re
from collections.abc import Mapping

import numpy as np

from stl_preflight.errors import SpecError
from stl_preflight.mission.geometry import box_area, xy_box
from stl_preflight.mission.lint.diagnostic import Context, num
from stl_preflight.mission.lint.sets import check_set
from stl_preflight.stl.ast import BinOp, Formula, Neg, Num, Ref, Spec, Var, is_temporal_free, refs

_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")

__all__ = ["check_entries", "check_unused"]


def _box_list(b: tuple[float, float, float, float]) -> str:
    return "[" + ",".join(num(v) for v in b) + "]"


def _iou_text(iou: float) -> str:
    return f"{iou:.2f}"


def _compare_region(
    ctx: Context, name: str, body: Formula, region_name: str, region_f: Formula
) -> None:
    """region-mismatch when the entry ``name`` and the map region disagree."""
    spec_box, map_box = xy_box(body), xy_box(region_f)
    label = name if name == region_name else f"{name} (named like the map's {region_name})"
    fix = (
        f"delete the atomic_predicates entry {name!r} so that {region_name} means the map "
        f"region, or copy the map's definition"
    )
    if spec_box is not None and map_box is not None:
        if all(abs(a - b) <= 1e-9 for a, b in zip(spec_box, map_box, strict=True)):
            return
        inter = (
            max(spec_box[0], map_box[0]),
            min(spec_box[1], map_box[1]),
            max(spec_box[2], map_box[2]),
            min(spec_box[3], map_box[3]),
        )
        shared = box_area(inter) if inter[0] < inter[1] and inter[2] < inter[3] else 0.0
        union = box_area(spec_box) + box_area(map_box) - shared
        iou = shared / union if union > 0 else 0.0
        diffs = [
            f"{key} differs ({num(s)} vs {num(m)})"
            for key, s, m in zip(("xmin", "xmax", "ymin", "ymax"), spec_box, map_box, strict=True)
            if abs(s - m) > 1e-9
        ]
        ctx.add(
            "region-mismatch",
            "warning",
            f"{label} is {_box_list(map_box)} on the map but {_box_list(spec_box)} in the spec: "
            f"{', '.join(diffs)}, IoU {_iou_text(iou)}",
            (name,) if name == region_name else (name, region_name),
            fix=fix + f" {_box_list(map_box)}",
        )
        return
    a, b = ctx.mask(body), ctx.mask(region_f)
    inter_n = int(np.count_nonzero(a & b))
    union_n = int(np.count_nonzero(a | b))
    if union_n == 0 or inter_n == union_n:
        return
    iou = inter_n / union_n
    if iou >= 0.995:  # grid noise on slanted edges
        return
    cell = ctx.grid.cell
    ctx.add(
        "region-mismatch",
        "warning",
        f"{label} covers a different set in the spec than on the map: IoU {_iou_text(iou)} "
        f"(map {np.count_nonzero(b) * cell:.3g} m², spec {np.count_nonzero(a) * cell:.3g} m², "
        f"shared {inter_n * cell:.3g} m², on the workspace grid)",
        (name,) if name == region_name else (name, region_name),
        fix=fix + ".",
    )


def _entries(ctx: Context, regions: Mapping[str, Formula]) -> dict[str, Formula]:
    """Every formula entry of atomic_predicates → its parsed body (expression aliases skipped).

    The spec was parsed already (every entry, used or not), so this cannot fail on a spec
    from ``parse_spec``; a hand-built ``Spec`` whose entries do not parse gets no entries.
    """
    from stl_preflight.stl.parser import parse_entries

    try:
        parsed = parse_entries(
            ctx.spec.predicate_dict(), regions=regions, state_vars=ctx.mission.state_vars
        )
    except SpecError:
        return {}
    return {name: f for name, f in parsed.items() if not isinstance(f, (Num, Var, Neg, BinOp))}


def check_entries(ctx: Context, regions: Mapping[str, Formula]) -> set[Formula]:
    """shadowed-region, region-mismatch and the set checks of every entry; returns the
    entries' formulas that a set check flagged (as bodies and as ``Ref``s), so the target
    checks do not report them again."""
    flagged: set[Formula] = set()
    lower_regions = {n.lower(): n for n in regions}
    for name, body in _entries(ctx, regions).items():
        region_name = name if name in regions else lower_regions.get(name.lower())
        if name in regions:
            ctx.add(
                "shadowed-region",
                "info",
                f"the spec defines {name}, which is also a map region: the spec's definition is used",
                (name,),
                fix=f"delete the entry {name!r} to use the map's {name}, or rename it",
            )
        if region_name is not None and is_temporal_free(body):
            _compare_region(ctx, name, body, region_name, regions[region_name])
        if check_set(
            ctx, body, f"the predicate {name} ({ctx.spec.predicate_dict()[name]})", (name,)
        ):
            flagged.add(body)
            flagged.add(Ref(name, body))
    return flagged


def _used_names(spec: Spec) -> set[str]:
    """Entries the formula uses: as Refs, by name in its text, or through other entries."""
    texts = spec.predicate_dict()
    used: set[str] = set()
    todo = [n for n in set(_IDENT.findall(spec.source)) | set(refs(spec.formula)) if n in texts]
    while todo:
        name = todo.pop()
        if name in used:
            continue
        used.add(name)
        todo.extend(other for other in _IDENT.findall(texts[name]) if other in texts)
    return used


def check_unused(ctx: Context) -> None:
    """unused-predicate for every entry the formula never reaches."""
    used = _used_names(ctx.spec)
    for name in ctx.spec.predicate_dict():
        if name not in used:
            ctx.add(
                "unused-predicate",
                "warning",
                f"the predicate {name} is defined in atomic_predicates but the formula never uses it",
                (name,),
                fix=f"use {name} in stl_formula (did you forget a part of the command?) or delete it",
            )
