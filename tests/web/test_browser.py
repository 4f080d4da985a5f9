"""The console in a real headless chromium (Playwright), end to end through the page.

RAMI runs on a small, really trained model (trained once per session); Zeno's consoles plan with the real
planner over the lookup model (see conftest), so the map test knows which missions run. Screenshots of the
Zeno console are left in ``out/browser-tests/``.
"""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
from pathlib import Path
from typing import Any

import httpx
import pytest

from mmframework.planning import ModelPlanner
from mmframework.plugins import make_host

from .conftest import GOAL_AND_GATE, SCREENSHOTS, ServeFactory, zeno_planner

pytestmark = pytest.mark.slow
WAIT = 60_000  # ms: a hang guard on a loaded machine, not a timing claim


def open_page(browser: Any, url: str) -> Any:
    page = browser.new_page(viewport={"width": 1400, "height": 900})
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.errors = errors
    page.goto(url)
    page.wait_for_selector("body[data-ready='1']", timeout=WAIT)
    return page


def wait_until(page: Any, condition: str) -> None:
    """Poll a JavaScript condition; as a function, since the page's CSP forbids evaluating strings."""
    page.wait_for_function(f"() => ({condition})", timeout=WAIT)


def command(page: Any, text: str) -> None:
    page.fill("#command", text)
    page.click("#send")


def vehicle_at(page: Any) -> str:
    return str(page.get_attribute("#map [data-symbol='arrow']", "data-at"))


def screenshot(page: Any, name: str) -> None:
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SCREENSHOTS / name))


def test_a_command_on_the_trained_model_shows_its_plan_and_confidence_and_runs(
    serve: ServeFactory, browser: Any, rami_model: Any
) -> None:
    host = make_host()
    spec = host.load_vehicle("rami_poc")
    running = serve("rami_poc", planner=ModelPlanner(host.vehicle_for(spec), rami_model), host=host)
    page = open_page(browser, running.url)
    assert page.text_content("#vehicle") == "rami_poc"
    shapes_before = page.get_attribute("#map svg", "data-shapes")
    command(page, "receive the waypoint and move to it")
    page.wait_for_selector("#chat .msg.plan", timeout=WAIT)
    card = page.locator("#chat .msg.plan").first
    signals = {s.get_attribute("data-signal"): s.text_content() for s in card.locator(".signal").all()}
    assert {"oc", "src", "cs"} <= set(signals)
    assert all(re.fullmatch(r"(OC|SRC|CS) \d+", str(signals[k]).strip()) for k in ("oc", "src", "cs"))
    tags = card.locator(".tag").all_text_contents()
    assert tags and set(tags) <= set(spec.tags) | {"(nothing)"}
    # Whatever this small model is unsure of, the question is answered through the page's buttons.
    done = "[...document.querySelectorAll('#chat .msg.system')].some((e) => e.textContent.startsWith('= '))"
    for _ in range(spec.manager.max_clarification_rounds + 2):
        wait_until(page, f"{done} || !document.querySelector('#question').hidden")
        if page.evaluate(done):
            break
        answered = page.locator("#chat .msg.question").count()
        page.locator("#choices button").first.click()
        # The answer is logged (a new dialogue line), or it was the last question and the command ends.
        wait_until(page, f"{done} || document.querySelectorAll('#chat .msg.question').length > {answered}")
    wait_until(page, done)
    logged = [e["kind"] for e in running.console.hub.history]
    assert logged[:2] == ["command", "plan"]
    assert page.locator("#task-log li[data-status]").count() == logged.count("task_result")
    # The page draws the manager's latest scene (states are drawn once per frame: wait for it).
    shapes = len(running.console.hub.state["scene"]["shapes"])
    wait_until(page, f"document.querySelector('#map svg').dataset.shapes === '{shapes}'")
    if running.manager.completed:
        assert str(shapes) != shapes_before  # a completed RAMI task always adds knowledge to the view
    assert page.errors == []


def test_a_clarification_is_answered_with_a_button_and_the_zeno_map_changes(serve: ServeFactory, browser: Any) -> None:
    running = serve()
    page = open_page(browser, running.url)
    start = vehicle_at(page)
    assert page.locator("#map [data-legend='buoy found']").count() == 0
    assert page.locator("#map [data-legend='buoy not found yet']").count() > 0
    command(page, GOAL_AND_GATE)
    page.wait_for_selector("#question:not([hidden])", timeout=WAIT)
    assert page.locator("#question-plan .tag").all_text_contents() == ["go to received goal", "cross gate"]
    assert "confidence" in str(page.text_content("#question-text"))
    screenshot(page, "zeno-question.png")
    page.click("#choices button[data-answer='yes']")
    page.wait_for_selector("#task-log li[data-status='SUCCESS'] >> nth=1", timeout=WAIT)
    wait_until(page, "document.querySelector('#completed').textContent.includes('cross gate')")
    assert page.locator("#chat .msg.question .answer").first.text_content() == "answer: yes"
    assert vehicle_at(page) != start
    found = page.locator("#map [data-legend='buoy found']").count()
    assert found == 2  # the two gate buoys
    assert page.locator("#map [data-legend='Zeno track']").count() == 1
    assert page.locator("#memory tr[data-field='completed_missions'] td").last.text_content() == (
        "go to received goal, cross gate"
    )
    screenshot(page, "zeno-console.png")
    assert page.errors == []


def test_a_reload_shows_the_history_and_a_second_browser_watches(serve: ServeFactory, browser: Any) -> None:
    running = serve(planner=zeno_planner(make_host(), confident=True))
    first = open_page(browser, running.url)
    command(first, GOAL_AND_GATE)
    first.wait_for_selector("#task-log li[data-status='SUCCESS'] >> nth=1", timeout=WAIT)
    first.reload()
    first.wait_for_selector("body[data-ready='1']", timeout=WAIT)
    assert first.locator("#chat .msg.command").all_text_contents() == [GOAL_AND_GATE]
    assert first.locator("#chat .msg.plan").count() == 1
    assert first.locator("#task-log li[data-status='SUCCESS']").count() == 2
    first.wait_for_selector("#control-status[data-control='mine']", timeout=WAIT)
    context = browser.new_context(viewport={"width": 1400, "height": 900})
    second = context.new_page()
    second.goto(running.url)
    second.wait_for_selector("body[data-ready='1']", timeout=WAIT)
    assert second.get_attribute("#control-status", "data-control") == "watching"
    assert second.is_disabled("#command") and second.is_disabled("#stop")
    assert second.locator("#chat .msg.command").all_text_contents() == [GOAL_AND_GATE]
    assert vehicle_at(second) == vehicle_at(first)
    screenshot(second, "zeno-watching.png")
    second.click("#take-control")
    second.wait_for_selector("#control-status[data-control='mine']", timeout=WAIT)
    first.wait_for_selector("#control-status[data-control='watching']", timeout=WAIT)
    assert first.is_disabled("#command")
    context.close()


def test_typed_html_is_shown_as_text(serve: ServeFactory, browser: Any) -> None:
    running = serve(planner=zeno_planner(make_host(), confident=True))
    page = open_page(browser, running.url)
    typed = '<img src=x onerror="window.pwned=1"><b>bold</b>'
    command(page, typed)
    page.wait_for_selector("#chat .msg.command", timeout=WAIT)
    page.wait_for_selector("#chat .msg.system:text-matches('^= ')", timeout=WAIT)
    assert page.locator("#chat .msg.command").first.text_content() == typed
    assert page.locator("#chat img").count() == 0
    assert page.locator("#chat b", has_text="bold").count() == 0  # the page's own <b> are the signal names
    assert page.evaluate("window.pwned") is None


def test_the_page_without_the_token_is_refused(serve: ServeFactory, browser: Any) -> None:
    running = serve()
    page = browser.new_page()
    response = page.goto(running.base + "/")
    assert response is not None and response.status == 401
    page.goto(running.base + "/?token=wrong")
    assert "valid access token" in str(page.text_content("body"))


def test_mmf_serve_prints_one_url_and_warns_when_bound_beyond_loopback(rami_cache: Path, tmp_path: Path) -> None:
    env = {**os.environ, "MMF_CACHE_DIR": str(rami_cache)}
    args = [sys.executable, "-m", "mmframework", "serve", "rami_poc", "--port", "0", "--session-dir", str(tmp_path)]
    process = subprocess.Popen(
        [*args, "--host", "0.0.0.0"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env
    )
    lines: list[str] = []
    try:
        assert process.stdout is not None
        for line in process.stdout:
            lines.append(line)
            if "?token=" in line:
                break
        url = lines[-1].strip()
        assert re.fullmatch(r"http://0\.0\.0\.0:\d+/\?token=[A-Za-z0-9_-]{40,}", url), lines
        assert any(line.startswith("WARNING: the console listens on 0.0.0.0") for line in lines)
        local = url.replace("0.0.0.0", "127.0.0.1")
        assert httpx.get(local, timeout=10).status_code == 200
        assert httpx.get(local.split("?", 1)[0], timeout=10).status_code == 401
    finally:
        process.send_signal(signal.SIGINT)  # the operator's Ctrl-C
        rest = process.communicate(timeout=30)[0]
    # uvicorn shuts down, then hands the interrupt on: mmf's usual exit for Ctrl-C, without a traceback.
    assert process.returncode == 130 and "Traceback" not in rest
