"""`mmf serve zeno_ros --ros` in a real Chromium, against a real roscore and `mmf vehicle zeno_ros --ros`.

The console is the command's own assembly (``served_console``, through tests/web/live_console_driver.py) on the
rule model; the vehicle side is `mmf vehicle zeno_ros --ros` in its own process. A typed request runs on the
live vehicle and its marker moves on the page; stop reaches the vehicle as the link's stop message (its BT
manager says so over /rosout); a watcher's commands are refused as in-process; a killed vehicle side shows
"link lost" once its heartbeat has been silent for the link file's ``link_lost_s``, and "link back" when a new
one serves.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import httpx
import pytest
from websockets.exceptions import InvalidStatus
from websockets.sync.client import ClientConnection, connect

from mmframework.link.spec import link_path_for, load_link
from mmframework.manager.session_log import read_session_log
from mmframework.plugins import make_host
from mmframework.web.app import MESSAGE_BURST

from .test_browser import WAIT, command, open_page, screenshot, vehicle_at, wait_until

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "link"))

from ros_graph import RosGraph, free_port, require_ros, stop_process

pytestmark = pytest.mark.slow
DRIVER = Path(__file__).parent / "live_console_driver.py"


@dataclass
class LiveConsole:
    graph: RosGraph
    vehicle: subprocess.Popen[str]
    console: subprocess.Popen[str]
    url: str
    session: Path

    @property
    def base(self) -> str:
        return self.url.split("/?", 1)[0]

    @property
    def token(self) -> str:
        return self.url.split("token=", 1)[1]

    def log(self) -> list[dict[str, Any]]:
        return read_session_log(self.session / "session.jsonl")


def link_lost_s() -> float:
    host = make_host()
    return load_link(link_path_for(host.spec_path("zeno_ros"))).file.timeouts.link_lost_s


@pytest.fixture(scope="module")
def live(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveConsole]:
    require_ros()
    home = tmp_path_factory.mktemp("ros_home")
    graph = RosGraph(home)
    try:
        graph.start_master()
        vehicle = graph.start_vehicle("--speed", "2", name="vehicle-console")
        session = home / "session"
        console = graph.spawn([sys.executable, str(DRIVER), str(session)], "console.log")
        deadline = time.monotonic() + 120
        url = ""
        while time.monotonic() < deadline and not url:
            lines = (home / "console.log").read_text().splitlines()
            url = next((line.strip() for line in lines if "?token=" in line), "")
            if console.poll() is not None:
                break
            time.sleep(0.2)
        if not url:
            pytest.fail(f"the live console did not start: {(home / 'console.log').read_text()}")
        yield LiveConsole(graph, vehicle, console, url, session)
    finally:
        graph.stop_all()


def socket(live: LiveConsole, token: str | None, origin: str | None = "same") -> ClientConnection:
    host = live.base.split("//", 1)[1]
    url = f"ws://{host}/ws" + (f"?token={token}" if token is not None else "")
    return connect(url, origin=f"http://{host}" if origin == "same" else origin, open_timeout=10)  # type: ignore[arg-type]


def receive(ws: ClientConnection, kind: str) -> dict[str, Any]:
    while True:
        message: dict[str, Any] = json.loads(ws.recv(timeout=60))
        if message["type"] == kind:
            return message


def test_a_typed_request_runs_on_the_live_vehicle_and_its_marker_moves(live: LiveConsole, browser: Any) -> None:
    page = open_page(browser, live.url)
    wait_until(page, "document.querySelector('#link').dataset.link === 'up'")
    assert "live at" in str(page.text_content("#map-title"))
    assert page.locator("#map [data-legend='safe area']").count() == 1  # the vehicle side's markers, drawn
    start = vehicle_at(page)
    command(page, "go to the goal received from the UAV")
    page.wait_for_selector("#task-log li[data-status='SUCCESS']", timeout=WAIT)
    wait_until(page, f"document.querySelector(\"#map [data-symbol='arrow']\").dataset.at !== '{start}'")
    screenshot(page, "zeno-live-console.png")
    result = next(e for e in live.log() if e["kind"] == "task_result")
    assert (result["tag"], result["status"]) == ("go to received goal", "SUCCESS")
    assert any("ms after it was sent" in ev["text"] for ev in result["events"])  # it went over the link
    moves = page.evaluate("window.mmfConsole.odometry.length")
    assert moves > 0  # the map followed the vehicle's odometry, not only the final state
    assert page.errors == []
    page.close()


def test_stop_reaches_the_vehicle_as_the_links_stop_message(live: LiveConsole, browser: Any) -> None:
    page = open_page(browser, live.url)
    page.wait_for_selector("#control-status[data-control='mine']", timeout=WAIT)
    command(page, "survey the north-east quadrant")
    page.wait_for_selector("#task-log li.running[data-tag='NE quadrant survey']", timeout=WAIT)
    time.sleep(1.0)  # under way on the vehicle
    page.click("#stop")
    page.wait_for_selector("#task-log li[data-status='ABORTED']", timeout=WAIT)
    survey = [e for e in live.log() if e["kind"] == "task_result"][-1]
    assert (survey["tag"], survey["status"]) == ("NE quadrant survey", "ABORTED")
    said = [ev["text"] for ev in survey["events"] if ev.get("node") == "/bt_manager"]
    assert "Stop received - guidance stopped." in said and said[-1] == "Mission aborted."
    assert page.errors == []
    page.close()


def test_a_watchers_commands_are_refused_and_the_gate_holds_under_ros(live: LiveConsole) -> None:
    before = [e for e in live.log() if e["kind"] == "command"]
    with socket(live, live.token) as first, socket(live, live.token) as second:
        hello = receive(first, "hello")
        receive(second, "hello")
        first.send(json.dumps({"type": "take_control"}))
        while receive(second, "control")["controller"] != hello["client"]:
            pass
        second.send(json.dumps({"type": "command", "text": "go to NW goal"}))
        assert "you are watching" in receive(second, "error")["text"]
        second.send(json.dumps({"type": "answer", "text": "yes"}))
        assert "you are watching" in receive(second, "error")["text"]
        for _ in range(MESSAGE_BURST + 5):
            first.send(json.dumps({"type": "take_control"}))
        assert "too many messages" in receive(first, "error")["text"]
    for token, origin in ((None, "same"), ("wrong", "same"), (live.token, "http://evil.example"), (live.token, None)):
        with pytest.raises(InvalidStatus) as refused:
            socket(live, token, origin)
        assert refused.value.response.status_code == 403
    assert httpx.get(live.base + "/api/state").status_code == 401
    time.sleep(1.0)
    assert [e for e in live.log() if e["kind"] == "command"] == before  # nothing a watcher sent reached the manager


def test_a_killed_vehicle_side_shows_link_lost_then_link_back(live: LiveConsole, browser: Any) -> None:
    page = open_page(browser, live.url)
    wait_until(page, "document.querySelector('#link').dataset.link === 'up'")
    declared = link_lost_s()
    live.vehicle.send_signal(signal.SIGKILL)
    killed = time.monotonic()
    live.vehicle.wait(10)
    # A hang guard for a loaded machine, not the figure: benchmarks/console_latency.py --ros times it.
    page.wait_for_selector("#link[data-link='lost']", timeout=(declared + 10) * 1000)
    shown = time.monotonic() - killed
    page.wait_for_selector("#chat [data-kind='link_lost']", timeout=WAIT)
    lost = [e for e in live.log() if e["kind"] == "link_lost"][-1]
    assert lost["topic"] == "/odom" and lost["silent_s"] >= declared == lost["link_lost_s"]
    assert shown >= declared - 0.2  # not before the silence was long enough (a heartbeat comes every 0.1 s)
    assert "link lost: nothing on /odom for" in str(page.text_content("#chat [data-kind='link_lost']"))
    screenshot(page, "zeno-live-link-lost.png")
    live.vehicle = live.graph.start_vehicle("--speed", "2", name="vehicle-console-again")
    page.wait_for_selector("#link[data-link='up']", timeout=WAIT)
    page.wait_for_selector("#chat [data-kind='link_back']", timeout=WAIT)
    assert page.errors == []
    page.close()
    stop_process(live.console)
    assert live.console.returncode in (0, 130)


def test_serve_ros_without_a_master_or_with_world_options_is_one_line(tmp_path: Path) -> None:
    require_ros()
    graph = RosGraph(tmp_path)
    graph.env["ROS_MASTER_URI"] = uri = f"http://127.0.0.1:{free_port()}"
    for extra, said in (([], uri), (["--scenario", "x.yaml"], "mmf vehicle VEHICLE --ros")):
        result = graph.mmf("serve", "zeno_ros", "--ros", "--port", "0", "--session-dir", str(tmp_path), *extra)
        lines = [line for line in result.stderr.splitlines() if line.strip()]
        assert result.returncode == 1 and len(lines) == 1 and said in lines[0], result.stderr
        assert "?token=" not in result.stdout  # no console was opened
