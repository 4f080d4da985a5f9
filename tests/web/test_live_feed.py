"""The live console's feed (web/live.py) on a fake clock: the link's events end when the feed closes.

`mmf serve --ros` closes the feed before the manager; a heartbeat or a silence after that must not emit into the
closed session log (it raised ``ValueError: I/O operation on closed file`` on the transport's thread).
"""

from __future__ import annotations

import time
from typing import Any

from mmframework.web.hub import ConsoleHub
from mmframework.web.live import CHECK_PERIOD_S, LinkLiveness, LiveFeed, LiveScene


class FakeClock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def feed_and_events(clock: FakeClock) -> tuple[LiveFeed, list[tuple[str, dict[str, Any]]]]:
    emitted: list[tuple[str, dict[str, Any]]] = []
    liveness = LinkLiveness("/odom", 3.0, lambda kind, **data: emitted.append((kind, data)), clock())
    return LiveFeed(LiveScene("zeno live", "zeno"), liveness, clock=clock), emitted


def wait_for(emitted: list[tuple[str, dict[str, Any]]], count: int) -> None:
    deadline = time.monotonic() + 30
    while len(emitted) < count and time.monotonic() < deadline:
        time.sleep(CHECK_PERIOD_S)


def test_silence_and_a_heartbeat_are_link_lost_then_link_back_while_open() -> None:
    clock = FakeClock()
    feed, emitted = feed_and_events(clock)
    feed.start(ConsoleHub())
    try:
        feed.heartbeat()
        clock.now += 3.5
        wait_for(emitted, 1)
        feed.heartbeat()
        assert [kind for kind, _ in emitted] == ["link_lost", "link_back"]
        assert emitted[0][1]["silent_s"] >= 3.0 and emitted[1][1]["lost_s"] >= 3.0
    finally:
        feed.close()


def test_after_close_a_heartbeat_emits_no_link_back() -> None:
    clock = FakeClock()
    feed, emitted = feed_and_events(clock)
    feed.start(ConsoleHub())
    feed.heartbeat()
    clock.now += 3.5
    wait_for(emitted, 1)  # lost while open
    feed.close()
    feed.heartbeat()  # the vehicle speaks again after the console closed: no link_back
    clock.now += 10.0
    time.sleep(10 * CHECK_PERIOD_S)
    assert [kind for kind, _ in emitted] == ["link_lost"]
    feed.close()  # a second close (the console's, then the command's) is harmless


def test_a_feed_that_never_started_closes() -> None:
    feed, emitted = feed_and_events(FakeClock())
    feed.close()
    feed.heartbeat()
    assert emitted == []
