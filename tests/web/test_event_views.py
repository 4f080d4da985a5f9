"""Every kind of manager event in words on the page: no raw field dump, numbers rounded as the chat prints them.

A real RAMI session makes the manager record every ``EVENT_KINDS`` (tests/manager/every_event.py); a real
console shows them to a real Chromium, once from the session log (as a reload does) and once live.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path
from typing import Any

import pytest

from mmframework.manager.event_words import event_words
from mmframework.manager.session import open_manager
from mmframework.manager_events import EVENT_KINDS
from mmframework.plugins import make_host
from mmframework.web.server import open_console

from .test_browser import WAIT, open_page

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "manager"))

from every_event import every_event

RAW = re.compile(r"[\[\]{}]")
LONG_FLOAT = re.compile(r"\d\.\d{3,}")
OLD_KIND = {"kind": "telemetry_burst", "time": 1.5e9, "values": [1.234567, 2], "nested": {"deep": [1, {"x": 2}]}}
"""A kind no view knows (a session log of another version): its name and plain values, never its structures."""


def visible_faults(text: str) -> list[str]:
    """The lines of ``text`` with a bracket, a brace or a float of more than 2 decimals."""
    return [line for line in text.splitlines() if RAW.search(line) or LONG_FLOAT.search(line)]


@pytest.fixture(scope="module")
def events(tmp_path_factory: pytest.TempPathFactory) -> list[dict[str, Any]]:
    return every_event(make_host(), tmp_path_factory.mktemp("every-event"))


def test_the_session_makes_every_kind_with_raw_numbers_to_round(events: list[dict[str, Any]]) -> None:
    assert {e["kind"] for e in events} == set(EVENT_KINDS)
    # The fields hold what a dump would show: reason lists, long floats (CS of 6 out of 7 paraphrases).
    plans = [e for e in events if e["kind"] == "plan"]
    assert any(isinstance(e["cs"], float) and LONG_FLOAT.search(repr(e["cs"])) for e in plans)
    assert any(e["decision"]["reasons"] for e in plans)


@pytest.mark.slow
def test_every_event_kind_reads_as_words_in_the_page(
    browser: Any, events: list[dict[str, Any]], tmp_path: Path
) -> None:
    host = make_host()
    manager = open_manager(host, "rami_poc", session_dir=tmp_path / "shown")
    console = open_console(manager, host, [*events, OLD_KIND], port=0)
    thread = console.start_in_thread()
    try:
        page = open_page(browser, console.url)
        for event in events:  # the same events again, live
            manager.emit(event["kind"], **{k: v for k, v in event.items() if k not in ("kind", "time")})
        page.wait_for_function(
            f"() => document.querySelectorAll('#chat [data-kind]').length >= {2 * len(events) + 1}", timeout=WAIT
        )
        text = page.inner_text("body")
        assert visible_faults(text) == []
        for kind in EVENT_KINDS:
            assert page.locator(f"#chat [data-kind='{kind}']").count() == 2 * sum(e["kind"] == kind for e in events)
        chat = page.inner_text("#chat")
        for event in events:  # the manager's own words, not the page's guess
            words = event_words(event)
            assert (words.question or words.line if event["kind"] != "plan" else words.decision) in chat
        assert "telemetry burst: values 1.23, 2" in chat
        # A plan's decision is the Reason sentences, and its signals whole percent.
        assert "decision: runs: clear memory always asks before it runs" in chat
        assert page.locator("#chat .msg.plan .signal[data-signal='cs']").first.text_content() == "CS 100"
        assert page.errors == []
    finally:
        console.stop()
        thread.join(10)
        manager.close()
