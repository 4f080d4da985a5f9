"""The web console's figures: page interactive after load, mission event to page, plan latency under watchers.

    .venv/bin/python benchmarks/console_latency.py [--loads 10] [--missions 3] [--commands 6] [--watchers 10]
    .venv/bin/python benchmarks/console_latency.py --ros [--loads 10] [--missions 3] [--speed 2]

Serves real consoles on loopback and drives them with Debian's headless chromium (Playwright), as the browser
tests do. Three figures:

- **interactive after load**: from ``page.goto`` to the page having drawn the session from its ``hello``
  (``body[data-ready]``), over ``--loads`` loads of a Zeno console after one mission (median and max);
- **event to page**: wall-clock ms from a manager event (``ManagerEvent.time``, set when the manager records
  it) to the page's handling of it, over every live event of a Zeno mission (median, p95, max);
- **plan latency with watchers**: the ``seconds`` of each plan event on RAMI's trained model (``mmf train
  rami_poc`` into ``$MMF_CACHE_DIR`` first; any cached schedule), with no browser and with ``--watchers``
  pages watching, in alternating rounds so drift of the machine's load hits both alike (median of each,
  and the ratio).

Zeno's consoles plan with the real planner over the lookup model (as in tests/web/conftest.py), so the
mission is known; the question it asks is answered by an operator that always says yes.

``--ros`` measures the console of `mmf serve zeno_ros --ros` instead (``served_console``, as the command
assembles it) against a private roscore and `mmf vehicle zeno_ros --ros --speed SPEED`, both started here on a
free loopback port: interactive after load and event to page as above, with the missions run on the live
vehicle, and two more figures:

- **odometry to page**: wall-clock ms from a vehicle's odometry stamp (``header.stamp``, set when the vehicle
  side published it) to the page having drawn the map with it, over every pose drawn while the missions ran
  (the page draws at most 20 poses a second: ``web.live.POSE_PERIOD_S``);
- **link lost to page**: seconds from killing the vehicle side (SIGKILL) to the page's "link lost", against the
  link file's ``link_lost_s`` (the silence that declares it).
"""

from __future__ import annotations

import argparse
import os
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from mmframework.manager.operator import Question
from mmframework.manager.session import open_manager
from mmframework.planning import ModelPlanner
from mmframework.plugins import PluginHost, make_host
from mmframework.testing.lookup import LookupPlanner
from mmframework.web.server import Console, open_console

CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
GOAL_AND_GATE = "go to the goal and cross the gate"
RAMI_COMMANDS = [
    "receive the waypoint and move to it",
    "find the yellow buoys and pass through the gate",
    "survey the area and map the buoys",
    "find the given pipeline and check the yellow pipe",
    "close the valve",
    "surface",
]


class AlwaysYes:
    """The operator of a benchmark: confirms every question at once."""

    def answer(self, question: Question) -> str:
        return "yes"


def percentile(values: list[float], share: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, max(0, round(share * len(ordered)) - 1))]


def start(host: PluginHost, vehicle: str, planner: Any, folder: Path) -> tuple[Console, Any]:
    manager = open_manager(host, vehicle, session_dir=folder, planner=planner)
    console = open_console(manager, host, [], port=0)
    console.start_in_thread()
    manager.operator = AlwaysYes()  # after the console set its web operator
    return console, manager


def wait_idle(console: Console, timeout: float = 600) -> None:
    deadline = time.monotonic() + timeout
    time.sleep(0.3)
    while time.monotonic() < deadline:
        state = console.hub.state
        if not state.get("busy") and not state.get("waiting"):
            return
        time.sleep(0.05)
    raise TimeoutError("the manager did not become idle")


def zeno_planner(host: PluginHost) -> ModelPlanner:
    model = LookupPlanner(plans={GOAL_AND_GATE: "go to received goal, cross gate"})
    return ModelPlanner(host.vehicle_for(host.load_vehicle("zeno_ros")), model)


def measure_zeno(browser: Any, loads: int, missions: int, folder: Path) -> tuple[list[float], list[float], list[float]]:
    host = make_host()
    console, manager = start(host, "zeno_ros", zeno_planner(host), folder / "zeno")
    try:
        page = browser.new_page(viewport={"width": 1400, "height": 900})
        page.goto(console.url)
        page.wait_for_selector("body[data-ready='1']")
        for _ in range(missions):  # the repeat question is confirmed: the same missions again
            console.session.submit(GOAL_AND_GATE)
            wait_idle(console)
        time.sleep(0.5)
        latencies = [float(v) for v in page.evaluate("window.mmfConsole.latencies")]
        recorded = [float(v) for v in page.evaluate("window.mmfConsole.recorded")]
        load_times = []
        for _ in range(loads):
            started = time.perf_counter()
            page.goto(console.url)
            page.wait_for_selector("body[data-ready='1']")
            load_times.append(time.perf_counter() - started)
        page.close()
        return load_times, latencies, recorded
    finally:
        console.stop()
        time.sleep(0.5)
        manager.close()


def measure_watchers(browser: Any, commands: int, watchers: int, rounds: int, folder: Path) -> dict[str, list[float]]:
    from mmframework.store import load_planner

    host = make_host()
    spec = host.load_vehicle("rami_poc")
    model = load_planner(host.vehicle_for(spec))
    console, manager = start(host, "rami_poc", ModelPlanner(host.vehicle_for(spec), model), folder / "rami")
    seconds: dict[str, list[float]] = {"none": [], "watched": []}
    try:
        for round_index in range(rounds * 2):
            watched = round_index % 2 == 1
            contexts = [browser.new_context() for _ in range(watchers if watched else 0)]
            for context in contexts:
                page = context.new_page()
                page.goto(console.url)
                page.wait_for_selector("body[data-ready='1']")
            time.sleep(3 if watched else 0)  # watchers that have settled, not ones still starting up
            before = len(console.hub.history)
            for command in RAMI_COMMANDS[:commands]:
                console.session.submit(command)
                wait_idle(console)
            plans = [e for e in console.hub.history[before:] if e["kind"] == "plan"]
            seconds["watched" if watched else "none"] += [float(e["seconds"]) for e in plans]
            for context in contexts:
                context.close()
    finally:
        console.stop()
        time.sleep(0.5)
        manager.close()
    return seconds


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class RosGraph:
    """A private roscore and the vehicle side, each in its own process group, stopped by PID."""

    def __init__(self, home: Path, speed: float) -> None:
        self.home = home
        self.speed = speed
        port = free_port()
        os.environ.update(
            {
                "ROS_MASTER_URI": f"http://127.0.0.1:{port}",
                "ROS_HOME": str(home),
                "ROS_IP": "127.0.0.1",
                "ROS_LOG_DIR": str(home / "log"),
            }
        )
        self.port = port
        self.processes: list[Any] = []

    def spawn(self, args: list[str], log: str, ready: str) -> Any:
        out = (self.home / log).open("w")
        process = subprocess.Popen(args, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
        out.close()
        self.processes.append(process)
        deadline = time.monotonic() + 120
        while ready not in (self.home / log).read_text():
            if process.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"{args[0]} did not start: {(self.home / log).read_text()}")
            time.sleep(0.2)
        return process

    def start(self) -> None:
        self.spawn(["roscore", "-p", str(self.port)], "roscore.log", "started core service")
        vehicle = [sys.executable, "-m", "mmframework", "vehicle", "zeno_ros", "--ros", "--speed", str(self.speed)]
        self.vehicle = self.spawn(vehicle, "vehicle.log", "serving on")
        time.sleep(0.5)  # its subscribers register with the master

    def stop(self) -> None:
        for process in reversed(self.processes):
            if process.poll() is None:
                os.killpg(process.pid, signal.SIGINT)
                try:
                    process.wait(15)
                except subprocess.TimeoutExpired:  # whatever hangs is killed
                    os.killpg(process.pid, signal.SIGKILL)


def measure_live(browser: Any, loads: int, missions: int, speed: float, folder: Path) -> dict[str, Any]:
    """The console over the live link: loads, event and odometry latencies, and a killed vehicle side."""
    from mmframework.cli.serve import served_console
    from mmframework.cli.session import SessionRequest
    from mmframework.link.spec import link_path_for, load_link

    graph = RosGraph(folder / "ros", speed)
    (folder / "ros").mkdir()
    graph.start()
    host = make_host()
    declared = load_link(link_path_for(host.spec_path("zeno_ros"))).file.timeouts.link_lost_s
    try:
        request = SessionRequest("zeno_ros", session_dir=folder / "live", ros=True)
        with served_console(host, request, planner=zeno_planner(host)) as console:
            console.start_in_thread()
            console.session.manager.operator = AlwaysYes()
            page = browser.new_page(viewport={"width": 1400, "height": 900})
            page.goto(console.url)
            page.wait_for_selector("body[data-ready='1']")
            for _ in range(missions):
                console.session.submit(GOAL_AND_GATE)
                wait_idle(console)
            time.sleep(0.5)
            figures: dict[str, Any] = {
                "latencies": [float(v) for v in page.evaluate("window.mmfConsole.latencies")],
                "recorded": [float(v) for v in page.evaluate("window.mmfConsole.recorded")],
                "odometry": [float(v) for v in page.evaluate("window.mmfConsole.odometry")],
                "link_lost_s": declared,
            }
            load_times = []
            for _ in range(loads):
                started = time.perf_counter()
                page.goto(console.url)
                page.wait_for_selector("body[data-ready='1']")
                load_times.append(time.perf_counter() - started)
            figures["loads"] = load_times
            page.wait_for_selector("#link[data-link='up']")
            os.killpg(graph.vehicle.pid, signal.SIGKILL)
            killed = time.perf_counter()
            page.wait_for_selector("#link[data-link='lost']", timeout=60_000)
            figures["lost_to_page"] = time.perf_counter() - killed
            page.close()
            console.stop()
            time.sleep(0.5)
    finally:
        graph.stop()
    return figures


def print_loads_and_events(loads: list[float], latencies: list[float], recorded: list[float]) -> None:
    print(f"interactive after load: median {statistics.median(loads) * 1000:.0f} ms, max {max(loads) * 1000:.0f} ms")
    print(
        f"event to page ({len(latencies)} events), from the event's creation: median "
        f"{statistics.median(latencies):.1f} ms, p95 {percentile(latencies, 0.95):.1f} ms, "
        f"max {max(latencies):.1f} ms"
    )
    print(
        f"event to page, from the session log having it: median {statistics.median(recorded):.1f} ms, "
        f"p95 {percentile(recorded, 0.95):.1f} ms, max {max(recorded):.1f} ms"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--loads", type=int, default=10)
    parser.add_argument("--missions", type=int, default=3, help="Zeno commands whose events are timed")
    parser.add_argument("--commands", type=int, default=6, help="RAMI commands per round")
    parser.add_argument("--watchers", type=int, default=10)
    parser.add_argument("--rounds", type=int, default=2, help="rounds of each condition, alternating")
    parser.add_argument("--chromium", default="/usr/bin/chromium")
    parser.add_argument("--ros", action="store_true", help="the console of `mmf serve --ros` on a live vehicle side")
    parser.add_argument("--speed", type=float, default=2.0, help="with --ros: the vehicle side's --speed")
    args = parser.parse_args()
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as tmp, sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=args.chromium, args=CHROMIUM_ARGS)
        folder = Path(tmp)
        if args.ros:
            live = measure_live(browser, args.loads, args.missions, args.speed, folder)
            print(f"--ros: mmf serve zeno_ros --ros against mmf vehicle zeno_ros --ros --speed {args.speed:g}")
            print_loads_and_events(live["loads"], live["latencies"], live["recorded"])
            odometry = live["odometry"]
            print(
                f"odometry to page ({len(odometry)} poses drawn): median {statistics.median(odometry):.1f} ms, "
                f"p95 {percentile(odometry, 0.95):.1f} ms, max {max(odometry):.1f} ms"
            )
            lost, declared = live["lost_to_page"], live["link_lost_s"]
            print(f"link lost to page: {lost:.2f} s after SIGKILL (link_lost_s {declared:g})")
            browser.close()
            return
        loads, latencies, recorded = measure_zeno(browser, args.loads, args.missions, folder)
        print_loads_and_events(loads, latencies, recorded)
        seconds = measure_watchers(browser, args.commands, args.watchers, args.rounds, folder)
        none, watched = statistics.median(seconds["none"]), statistics.median(seconds["watched"])
        print(
            f"plan latency: no browser median {none:.3f} s ({len(seconds['none'])} plans), "
            f"{args.watchers} watching median {watched:.3f} s ({len(seconds['watched'])} plans), "
            f"ratio {watched / none:.3f}"
        )
        browser.close()


if __name__ == "__main__":
    main()
