"""``stl-preflight view``: the console script's local page, the loopback server's rules, and
the contour data the view draws (checked against closed-form areas).
"""

from __future__ import annotations

import http.client
import json
import math
import subprocess
from pathlib import Path

import numpy as np
import pytest

from stl_preflight.apps import local
from stl_preflight.apps.data import view_data
from stl_preflight.config import Settings
from stl_preflight.errors import NotFoundError
from stl_preflight.mission import contours
from stl_preflight.store import Store


def shoelace(ring: list[tuple[float, float]]) -> float:
    return 0.5 * sum(
        x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(ring, ring[1:] + ring[:1], strict=True)
    )


def test_contours_of_an_annulus_have_its_area_and_a_hole() -> None:
    xs = np.linspace(-2, 2, 201)
    ys = np.linspace(-2, 2, 161)
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    r = np.hypot(X, Y)
    h = np.maximum(r - 1.5, 0.5 - r)  # < 0 on the annulus 0.5 < r < 1.5
    rings = contours.filled(xs, ys, h, float(h.min()) - 1.0, 0.0)
    areas = sorted(abs(shoelace(ring)) for ring in rings)
    assert len(rings) == 2  # the outer circle and the hole
    assert areas[1] - areas[0] == pytest.approx(math.pi * (1.5**2 - 0.5**2), rel=2e-3)
    edges = contours.lines(xs, ys, h, 0.0)
    radii = [math.hypot(x, y) for line in edges for x, y in line]
    assert len(edges) == 2 and all(min(abs(q - 0.5), abs(q - 1.5)) < 1e-2 for q in radii)


def test_contours_refuse_a_grid_of_the_wrong_shape() -> None:
    with pytest.raises(ValueError, match="shape"):
        contours.filled(np.arange(3.0), np.arange(4.0), np.zeros((4, 3)), -1.0, 0.0)


def test_view_data_of_a_predicate_region_is_its_level_set(store: Store) -> None:
    from stl_preflight.mission.loader import load_mission

    m = load_mission("half-plane")
    preds = {r.name: r.predicate for r in m.regions if r.predicate is not None}
    assert preds, "half-plane.yaml has a predicate region"
    data = view_data(store, "half-plane")
    drawn = {r["name"]: r["rings"] for r in data["mission"]["regions"]}
    # Left is x > 0 on the workspace [-8, 8]²: the half of it, 8 x 16 m (to a grid cell)
    assert preds["Left"] == "x > 0"
    area = sum(abs(shoelace(ring)) for ring in drawn["Left"])
    assert area == pytest.approx(8 * 16, rel=0.02)
    xs = [x for ring in drawn["Left"] for x, _ in ring]
    assert min(xs) == pytest.approx(0.0, abs=0.1) and max(xs) == pytest.approx(8.0, abs=1e-6)


def test_view_data_unknown_refs_name_the_fix(store: Store) -> None:
    for ref in ("r-0000000000", "p-0000000000", "f-0000000000", "nowhere"):
        with pytest.raises(NotFoundError) as err:
            view_data(store, ref)
        assert ref in str(err.value) and err.value.fix


def test_loopback_server_serves_the_page_and_data_and_refuses_other_hosts(store: Store) -> None:
    srv, thread = local.start(store)
    try:
        conn = http.client.HTTPConnection(local.LOOPBACK, srv.port, timeout=10)

        def get(path: str, host: str | None = None) -> tuple[int, bytes, str]:
            headers = {"Host": host} if host else {}
            conn.request("GET", path, headers=headers)
            resp = conn.getresponse()
            return resp.status, resp.read(), resp.getheader("Content-Type") or ""

        status, body, ctype = get("/")
        assert status == 200 and ctype.startswith("text/html")
        assert body.decode() == local.page_html()
        status, body, ctype = get("/data/school-bus")
        assert status == 200 and json.loads(body)["mission"]["name"] == "school-bus"
        status, body, _ = get("/data/r-0000000000")
        assert status == 404 and "r-0000000000" in json.loads(body)["error"]
        assert get("/etc/passwd")[0] == 404
        status, body, _ = get("/data/school-bus", host=f"evil.example:{srv.port}")
        assert status == 403
    finally:
        srv.shutdown()
        srv.server_close()
        thread.join(timeout=5)


def test_page_has_no_external_references() -> None:
    """Offline by construction: no http(s) URL, no font, script or style file in the page."""
    page = local.page_html()
    assert "http://" not in page.replace('"http://www.w3.org/2000/svg"', "")
    assert "https://" not in page
    assert "<script src" not in page and '<link rel="stylesheet"' not in page
    assert "@import" not in page and "@font-face" not in page and "url(" not in page


@pytest.mark.e2e
def test_view_command_prints_a_url_that_serves_the_page(settings: Settings, tmp_path: Path) -> None:
    from server_helpers import console_script, server_env

    cmd = [
        console_script(),
        "view",
        "school-bus",
        "--no-open",
        "--data-dir",
        str(settings.data_dir),
    ]
    errlog = tmp_path / "view-stderr.log"
    with (
        open(errlog, "w", encoding="utf-8") as err,
        subprocess.Popen(
            cmd, stdout=subprocess.PIPE, stderr=err, text=True, env=server_env(settings)
        ) as proc,
    ):
        try:
            assert proc.stdout is not None
            line = proc.stdout.readline()
            assert "http://127.0.0.1:" in line, line + errlog.read_text()
            hostport, _, query = line.split("http://", 1)[1].split()[0].partition("/")
            host, port = hostport.split(":")
            conn = http.client.HTTPConnection(host, int(port), timeout=10)
            conn.request("GET", "/" + query)
            page = conn.getresponse()
            assert page.status == 200 and page.read().decode() == local.page_html()
            conn.request("GET", "/data/school-bus")
            assert json.loads(conn.getresponse().read())["kind"] == "mission"
            conn.close()
        finally:
            proc.terminate()
            proc.wait(timeout=10)


@pytest.mark.e2e
def test_view_command_with_an_unknown_id_fails_with_the_fix(settings: Settings) -> None:
    from server_helpers import console_script, server_env

    done = subprocess.run(
        [
            console_script(),
            "view",
            "p-0000000000",
            "--no-open",
            "--data-dir",
            str(settings.data_dir),
        ],
        capture_output=True,
        text=True,
        env=server_env(settings),
        timeout=60,
    )
    assert done.returncode == 2, done.stderr
    assert "p-0000000000" in done.stderr and "plan_mission" in done.stderr
