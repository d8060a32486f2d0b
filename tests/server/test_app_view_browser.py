"""The map view in a real headless Chromium (Debian's ``chromium``, driven by Playwright).

Records made by the real tools (a school-bus check, a corridor plan flown on the sim, a
school-bus variant whose school zone closes at step 20) are served by ``stl-preflight
view``'s loopback server. The oracles are the missions' documented geometry (g3 sits in the
pocket that o2 and the school zone close: school-bus.yaml), the plan's own waypoints (the
continuous curve passes through them at their times) and the flight's tracking error. Any
console error, page error or request to anywhere but the view server fails the test.
Screenshots go to a temporary folder, or to ``$STL_PREFLIGHT_SCREENSHOTS``: the README's were
made with ``STL_PREFLIGHT_SCREENSHOTS=docs/img``.
"""

from __future__ import annotations

import math
import os
import shutil
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from stl_preflight.apps import local
from stl_preflight.config import Settings
from stl_preflight.mission.loader import dump_mission, load_mission
from stl_preflight.store import Store

try:
    from playwright import sync_api as playwright_sync
except ImportError:  # pragma: no cover - the dev extra installs it
    playwright_sync = None

pytestmark = [pytest.mark.slow, pytest.mark.e2e, pytest.mark.timeout(600)]

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]


@pytest.fixture(scope="module")
def shots(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Where screenshots go: ``$STL_PREFLIGHT_SCREENSHOTS`` (``docs/img`` for the README's),
    else a temporary folder (a test run leaves the repository as it was)."""
    folder = os.environ.get("STL_PREFLIGHT_SCREENSHOTS")
    out = Path(folder) if folder else tmp_path_factory.mktemp("shots")
    out.mkdir(parents=True, exist_ok=True)
    return out


def screenshot(page: Any, path: Path) -> None:
    page.evaluate("window.scrollTo(0, 0)")
    page.screenshot(path=str(path))
    assert path.read_bytes().startswith(b"\x89PNG")


SCHOOL_BUS = {
    "stl_formula": "G[0,60](!o1 & !o2 & !o3 & !school) & F[0,60](g1) & F[0,60](g2) & F[0,60](g3) & F[60,60](start)",
    "atomic_predicates": {},
}
CORRIDOR = {  # corridor.yaml's "correct" example: g1, then g2, t1/t2 only after them
    "stl_formula": "G[0,30](r1 | r2) & G[0,30](!O1 & !O2 & !O3) & (!t1 U[0,30] g1) & (!t2 U[0,30] g2)",
    "atomic_predicates": {},
}


@pytest.fixture(scope="module")
def records(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """A school-bus report, a flown corridor plan and a report on a map with a time window."""
    from stl_preflight.tools.execute import execute_on_drone
    from stl_preflight.tools.feasibility import check_feasibility
    from stl_preflight.tools.planning import plan_mission

    settings = Settings.for_tests(tmp_path_factory.mktemp("view") / "data").replace(
        sim_time_scale=0.0
    )
    store = Store(settings.db_path)
    report = check_feasibility(SCHOOL_BUS, "school-bus", settings=settings, store=store)
    plan = plan_mission(CORRIDOR, "corridor", settings=settings, store=store)
    assert plan.plan_id is not None, plan.message
    flight = execute_on_drone(plan.plan_id, "sim", None, True, settings=settings, store=store)
    windowed = dump_mission(load_mission("school-bus"))
    for r in windowed["regions"]:
        if r["name"] == "school":
            r.pop("active_clock")
            r["active"] = [[0, 20]]
    timed = check_feasibility(
        {"stl_formula": "G[0,60](!o1)", "atomic_predicates": {}},
        windowed,
        settings=settings,
        store=store,
    )
    return {
        "settings": settings,
        "store": store,
        "report": report,
        "plan": plan,
        "plan_record": store.get("plan", plan.plan_id),
        "flight": flight,
        "timed": timed,
    }


@pytest.fixture(scope="module")
def server(records: dict[str, Any]) -> Iterator[local.ViewServer]:
    srv, thread = local.start(records["store"])
    yield srv
    srv.shutdown()
    srv.server_close()
    thread.join(timeout=5)


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    missing = [
        what
        for what, ok in (
            ("chromium (apt-get install -y chromium)", Path(CHROMIUM).is_file()),
            ('playwright (pip install -e ".[dev]")', playwright_sync is not None),
        )
        if not ok
    ]
    if missing:
        (pytest.fail if os.environ.get("CI") else pytest.skip)("needs " + " and ".join(missing))
    assert playwright_sync is not None
    with playwright_sync.sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield b
        b.close()


class Watch:
    """Console errors, page errors and requests outside ``base`` seen by one page."""

    def __init__(self, page: Any, base: str) -> None:
        self.problems: list[str] = []
        page.on(
            "console",
            lambda msg: (
                self.problems.append(f"console {msg.type}: {msg.text}")
                if msg.type in ("error", "warning")
                else None
            ),
        )
        page.on("pageerror", lambda exc: self.problems.append(f"page error: {exc}"))
        page.on(
            "request",
            lambda req: (
                None
                if req.url.startswith(base) or req.url.startswith("data:")
                else self.problems.append(f"request outside the server: {req.url}")
            ),
        )


@pytest.fixture
def page(browser: Any, server: local.ViewServer) -> Iterator[tuple[Any, Watch]]:
    context = browser.new_context(viewport={"width": 1040, "height": 660})
    p = context.new_page()
    watch = Watch(p, f"http://{local.LOOPBACK}:{server.port}/")
    yield p, watch
    context.close()
    assert watch.problems == []


def svg_point(page: Any, x: float, y: float) -> dict[str, float]:
    """Map coordinates (metres) → the SVG's pixel coordinates, by the page's own projection."""
    return page.evaluate(
        "([x, y]) => ({x: window.stlMapView.state.P.px(x), y: window.stlMapView.state.P.py(y)})",
        [x, y],
    )


def inside_fill(page: Any, selector: str, x: float, y: float) -> bool:
    p = svg_point(page, x, y)
    return bool(
        page.eval_on_selector(
            selector,
            "(el, p) => el.isPointInFill(new DOMPoint(p.x, p.y))",
            p,
        )
    )


def test_school_bus_report_highlights_what_blocks_g3(
    page: tuple[Any, Watch], server: local.ViewServer, records: dict[str, Any], shots: Path
) -> None:
    p, _ = page
    report = records["report"]
    assert report.infeasible_ids == ["s7"]
    p.goto(server.url(report.report_id))
    p.wait_for_selector(f'body[data-ready="report:{report.report_id}"]')
    # a verdict that does not speak for itself (a necessary condition only) is starred
    badges = dict(
        p.eval_on_selector_all(
            "button.piece",
            "els => els.map(e => [e.dataset.piece, e.querySelector('.badge').textContent])",
        )
    )
    for piece in report.subformulas:
        star = "*" if not piece.conclusive else ""
        assert badges[piece.id] == piece.verdict + star, (piece.id, piece.method)
    assert any(b.endswith("*") for b in badges.values())  # s5, s6: the 2-D abstraction
    p.click('button.piece[data-piece="s1"]')  # a feasible piece: nothing blocks it
    assert p.eval_on_selector_all("path.region.blocking", "els => els.length") == 0
    p.click('button.piece[data-piece="s7"]')
    blocking = p.eval_on_selector_all(
        "path.region.blocking", "els => els.map(e => e.dataset.region).sort()"
    )
    assert blocking == ["o2", "school"]  # school-bus.yaml: the pocket of g3 is closed by them
    # the tube of F[0,60] g3 at t = 0: g3 itself is a start that works, the real start is not
    assert inside_fill(p, 'path.reach[data-piece="s7"]', 8.5, 7.5)
    assert not inside_fill(p, 'path.reach[data-piece="s7"]', 9.5, 0.5)
    assert not inside_fill(p, 'path.reach[data-piece="s7"]', 2.0, 2.0)
    # construction never opens today (active: []): drawn inactive; o1 always active
    assert "inactive" in p.get_attribute('path[data-region="construction"]', "class")
    assert "inactive" not in p.get_attribute('path[data-region="o1"]', "class")
    screenshot(p, shots / "map-view-school-bus.png")


def test_time_slider_greys_out_a_closed_obstacle(
    page: tuple[Any, Watch], server: local.ViewServer, records: dict[str, Any]
) -> None:
    p, _ = page
    timed = records["timed"]
    p.goto(server.url(timed.report_id))
    p.wait_for_selector(f'body[data-ready="report:{timed.report_id}"]')
    school = 'path[data-region="school"]'
    assert "inactive" not in p.get_attribute(school, "class")  # t = 0: steps 0..20 active
    p.fill("#time", str(20 * 30.0))  # the window's last instant, still closed
    assert "inactive" not in p.get_attribute(school, "class")
    p.fill("#time", str(21 * 30.0))
    assert "inactive" in p.get_attribute(school, "class")
    assert "step 21.0" in p.inner_text("#time-label")


def test_flown_corridor_plan_scrubber_moves_the_vehicle(
    page: tuple[Any, Watch], server: local.ViewServer, records: dict[str, Any], shots: Path
) -> None:
    p, _ = page
    plan, flight, body = records["plan"], records["flight"], records["plan_record"]
    assert flight.status == "completed" and flight.complete
    p.goto(server.url(plan.plan_id))
    p.wait_for_selector(f'body[data-ready="plan:{plan.plan_id}"]')

    def marker(sel: str) -> tuple[float, float]:
        return (
            float(p.get_attribute(sel, "data-x") or "nan"),
            float(p.get_attribute(sel, "data-y") or "nan"),
        )

    wps = body["waypoints"]
    assert marker("#vehicle") == pytest.approx((wps[0]["x"], wps[0]["y"]), abs=1e-3)
    for k in (len(wps) // 3, len(wps) // 2, len(wps) - 1):
        p.fill("#time", str(wps[k]["t_s"]))
        # the continuous curve passes through every waypoint at its time
        assert marker("#vehicle") == pytest.approx((wps[k]["x"], wps[k]["y"]), abs=2e-3)
        flown = marker("#flown-vehicle")
        err = flight.telemetry.max_tracking_error_m or 0.0
        assert math.dist(flown, marker("#vehicle")) <= err + 0.1
    moved = math.dist(marker("#vehicle"), (wps[0]["x"], wps[0]["y"]))
    assert moved > 1.0
    # the post-flight verdict per ID: every piece of the level-1 decomposition satisfied
    from stl_preflight.tools.decompose import decompose_stl

    ids = [s.id for s in decompose_stl(CORRIDOR, 1, "corridor").subformulas]
    shown = p.eval_on_selector_all(
        "#flight-verdicts li",
        "els => els.map(e => [e.dataset.verdictId, e.querySelector('.badge').textContent])",
    )
    assert shown == [[i, "satisfied"] for i in ids]
    # replay: play runs the clock forward and the markers follow; pause stops it
    p.fill("#time", "0")
    p.click("#play")
    p.wait_for_function("() => window.stlMapView.state.t > 3")
    p.click("#play")
    t = p.evaluate("window.stlMapView.state.t")
    p.wait_for_timeout(300)
    assert p.evaluate("window.stlMapView.state.t") == t  # paused
    assert math.dist(marker("#vehicle"), (wps[0]["x"], wps[0]["y"])) > 0.5
    p.fill("#time", str(wps[len(wps) // 2]["t_s"]))
    screenshot(p, shots / "map-view-corridor-flight.png")


def test_unknown_id_shows_the_fix(page: tuple[Any, Watch], server: local.ViewServer) -> None:
    p, watch = page
    p.goto(server.url("r-0000000000"))
    p.wait_for_selector("#status.error")
    assert "no report with id" in p.inner_text("#status") or "r-0000000000" in p.inner_text(
        "#status"
    )
    # the 404 of data/ is the one expected console line; nothing else
    watch.problems[:] = [x for x in watch.problems if "404" not in x]


HOST_PAGE = """<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,">
</head><body><iframe id="view" sandbox="allow-scripts" width="1000" height="640"></iframe>
<script>
// A minimal MCP Apps host: the view's bridge requests are answered as a host answers them,
// resources/read is forwarded to the real server (window.readResource, exposed by the test).
const frame = document.getElementById("view");
window.hostLog = [];
function reply(id, result) { frame.contentWindow.postMessage({jsonrpc: "2.0", id, result}, "*"); }
window.addEventListener("message", async (e) => {
  if (e.source !== frame.contentWindow) return;
  const msg = e.data;
  window.hostLog.push(msg.method || "response");
  if (msg.method === "ui/initialize") {
    reply(msg.id, {protocolVersion: msg.params.protocolVersion, hostInfo: {name: "test-host", version: "1"},
                   hostCapabilities: {serverResources: {}}, hostContext: {theme: "light"}});
  } else if (msg.method === "ui/notifications/initialized") {
    frame.contentWindow.postMessage({jsonrpc: "2.0", method: "ui/notifications/tool-result",
                                     params: window.TOOL_RESULT}, "*");
  } else if (msg.method === "resources/read") {
    const text = await window.readResource(msg.params.uri);
    reply(msg.id, {contents: [{uri: msg.params.uri, mimeType: "application/json", text}]});
  }
});
window.startView = (html, result) => { window.TOOL_RESULT = result; frame.srcdoc = html; };
</script></body></html>"""


def test_view_inside_an_mcp_apps_host_reads_its_data_through_the_bridge(
    browser: Any, records: dict[str, Any]
) -> None:
    """The tool result and ``map://`` come from the real server through the SDK's client."""
    import asyncio
    from concurrent.futures import ThreadPoolExecutor

    import jsonschema
    from mcp import Client

    from stl_preflight.server.app import build_server
    from stl_preflight.server.map_view import MAP_URI

    settings = records["settings"]

    async def session(fn: Any) -> Any:
        async with Client(build_server(settings), mode="2026-07-28") as client:
            return await fn(client)

    async def check_and_page(client: Any) -> tuple[dict[str, Any], str]:
        result = await client.call_tool(
            "check_feasibility", {"spec": SCHOOL_BUS, "mission": "school-bus"}
        )
        page = await client.read_resource(MAP_URI)
        # the reach sets and the mission object (detail=true) keep to the tool's outputSchema
        schema = next(
            t.output_schema
            for t in (await client.list_tools()).tools
            if t.name == "check_feasibility"
        )
        full = await client.call_tool(
            "check_feasibility", {"spec": SCHOOL_BUS, "mission": "school-bus", "detail": True}
        )
        jsonschema.validate(full.structured_content, schema)
        s7 = next(p for p in (full.structured_content or {})["subformulas"] if p["id"] == "s7")
        assert s7["reach_set"]["inside"] and s7["reach_set"]["target"]
        return result.model_dump(mode="json", by_alias=True), page.contents[0].text

    pool = ThreadPoolExecutor(1)  # the MCP client's event loop, beside Playwright's
    result, html = pool.submit(asyncio.run, session(check_and_page)).result(timeout=300)
    assert result["structuredContent"]["infeasible_ids"] == ["s7"]
    assert "reach_set" not in str(result["structuredContent"])  # trimmed by default
    read: list[str] = []

    def read_resource(uri: str) -> str:
        read.append(uri)

        async def one(client: Any) -> str:
            return str((await client.read_resource(uri)).contents[0].text)

        return str(pool.submit(asyncio.run, session(one)).result(timeout=120))

    context = browser.new_context(viewport={"width": 1040, "height": 680})
    p = context.new_page()
    watch = Watch(p, "about:")
    p.expose_function("readResource", read_resource)
    p.set_content(HOST_PAGE)
    p.evaluate("([html, result]) => window.startView(html, result)", [html, result])
    view = p.frame_locator("#view")
    report_id = result["structuredContent"]["report_id"]
    view.locator(f'body[data-ready="report:{report_id}"]').wait_for(timeout=60_000)
    assert read == [f"map://{report_id}"]
    view.locator('button.piece[data-piece="s7"]').click()
    blocking = view.locator("path.region.blocking").evaluate_all(
        "els => els.map(e => e.dataset.region).sort()"
    )
    assert blocking == ["o2", "school"]
    log = p.evaluate("window.hostLog")
    assert log[:3] == ["ui/initialize", "ui/notifications/initialized", "resources/read"]
    context.close()
    pool.shutdown()
    assert watch.problems == []
