"""Map pictures: a readable PNG of the right size, obstacles shown as they are at a step."""

from __future__ import annotations

import struct
from pathlib import Path

import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from stl_preflight.mission import bundled_names, load_mission
from stl_preflight.mission.draw import draw_map, new_map_figure, render_mission_png, step_label


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", data[16:24])
    return width, height


@pytest.mark.parametrize("name", bundled_names())
def test_render_writes_png_of_requested_size(tmp_path: Path, name: str) -> None:
    out = render_mission_png(load_mission(name), tmp_path / "sub" / f"{name}.png")
    assert out.exists() and out.stat().st_size > 10_000
    assert png_size(out) == (800, 800)
    small = render_mission_png(load_mission(name), tmp_path / "small.png", size_px=(400, 300))
    assert png_size(small) == (400, 300)


def labels(ax) -> list[str]:
    return [t.get_text() for t in ax.texts]


def test_labels_and_time_windows() -> None:
    m = load_mission("school-bus")
    _, ax = new_map_figure(m)
    texts = labels(ax)
    for name in ("o1", "o2", "o3", "g1", "g2", "g3", "start"):
        assert name in texts
    assert "construction (inactive)" in texts  # construction begins tomorrow
    assert any(t.startswith("school") and "08:00-09:00" in t for t in texts)


def test_step_view_and_title() -> None:
    m = load_mission("school-bus")
    _, ax = new_map_figure(m, step=30, highlight=["o2", "school"])
    assert "school" in labels(ax)  # active at 08:45
    assert "08:45" in ax.get_title() and step_label(m, 30) == "step 30 (t = 900 s, 08:45)"
    m2 = m.model_copy(
        update={
            "regions": tuple(
                r.model_copy(update={"active": ((0, 10),)}) if r.name == "o1" else r
                for r in m.regions
            )
        }
    )
    _, ax2 = new_map_figure(m2, step=20)
    assert "o1 (inactive)" in labels(ax2)


def test_predicate_regions_are_drawn_and_labelled() -> None:
    m = load_mission("half-plane")
    fig = Figure()
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    assert draw_map(ax, m) is ax
    texts = labels(ax)
    assert "Left\n(x > 0)" in texts and "Right\n(x < 0)" in texts
    assert ax.get_xlim() == (-8.0, 8.0) and ax.get_ylim() == (-8.0, 8.0)
    fig.canvas.draw()  # renders without error


def test_no_labels() -> None:
    fig = Figure()
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    draw_map(ax, load_mission("corridor"), labels=False)
    assert labels(ax) == []
