"""Fixtures for the web console: a running console over a real manager, and a real headless browser.

Zeno's consoles plan with the real ``ModelPlanner`` (prompts, constrained decoding, OC/SRC/CS) over the
torch-free lookup model of ``mmframework.testing.lookup``, which maps commands to tags like the thesis's
rule-based manager; the model path on a really trained model is RAMI's (``rami_model``, trained once).
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

from mmframework.manager.manager import MissionManager
from mmframework.manager.session import open_manager
from mmframework.planning import ModelPlanner
from mmframework.plugins import PluginHost, make_host
from mmframework.testing.components import missing_component
from mmframework.testing.lookup import LookupPlanner
from mmframework.web.server import Console, open_console

ROOT = Path(__file__).resolve().parents[2]
CHROMIUM = Path(os.environ.get("MMF_CHROMIUM", "/usr/bin/chromium"))
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
SCREENSHOTS = ROOT / "out" / "browser-tests"
"""Where the browser tests leave their screenshots (ignored by git)."""
GOAL_AND_GATE = "go to the goal and cross the gate"


@dataclass
class Running:
    """A console serving on a background thread."""

    console: Console
    manager: MissionManager
    session_dir: Path
    thread: threading.Thread

    @property
    def url(self) -> str:
        return self.console.url

    @property
    def base(self) -> str:
        return self.console.url.split("/?", 1)[0]


ServeFactory = Callable[..., Running]


def zeno_planner(host: PluginHost, *, confident: bool) -> ModelPlanner:
    """The real planner over a lookup model; ``confident`` plans every paraphrase alike (no question asked)."""
    spec = host.load_vehicle("zeno_ros")
    plan = "go to received goal, cross gate"
    model = LookupPlanner(plans={GOAL_AND_GATE: plan}, default_plan=plan if confident else "skip")
    return ModelPlanner(host.vehicle_for(spec), model)


@pytest.fixture
def serve(tmp_path: Path) -> Iterator[ServeFactory]:
    """``serve(vehicle, planner=...)`` -> a running console; all are stopped at the end of the test."""
    started: list[Running] = []

    def factory(vehicle: str = "zeno_ros", *, planner: Any = None, host: PluginHost | None = None) -> Running:
        host = host or make_host()
        if planner is None:
            planner = zeno_planner(host, confident=False)
        folder = tmp_path / f"session-{len(started)}"
        manager = open_manager(host, vehicle, session_dir=folder, planner=planner)
        console = open_console(manager, host, [], port=0)
        thread = console.start_in_thread()
        running = Running(console, manager, folder, thread)
        started.append(running)
        return running

    yield factory
    for running in started:
        running.console.stop()
        running.thread.join(10)
        running.manager.close()


def missing_browser(reason: str) -> None:
    """Skip, or fail under CI=true, where the browser tests must run."""
    missing_component(reason, install="make setup-browser installs it")


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    """Debian's headless chromium, driven by Playwright (its own browser download is not reachable here).

    Module-scoped: Playwright's sync API keeps an event loop on the main thread while it runs, which
    ``asyncio.run`` in later tests would trip over.
    """
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        missing_browser("playwright is not installed")
    if not CHROMIUM.is_file():
        missing_browser(f"no chromium at {CHROMIUM}")
    with sync_playwright() as playwright:
        launched = playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        yield launched
        launched.close()


@pytest.fixture(scope="session")
def rami_model(rami_cache: Path) -> Any:
    """The trained RAMI planner model, loaded once and shared by the tests' managers."""
    from mmframework.store import load_planner

    host = make_host()
    before = os.environ.get("MMF_CACHE_DIR")
    os.environ["MMF_CACHE_DIR"] = str(rami_cache)
    try:
        return load_planner(host.vehicle_for(host.load_vehicle("rami_poc")))
    finally:
        if before is None:
            os.environ.pop("MMF_CACHE_DIR", None)
        else:
            os.environ["MMF_CACHE_DIR"] = before
