"""The hub between the manager thread and the browsers: no duplicates, no blocking, explicit control."""

from __future__ import annotations

import asyncio
import json
import threading
import time

from mmframework.web.hub import CLIENT_QUEUE, ConsoleHub, RateLimit


def test_a_browser_connecting_gets_the_history_once_and_then_only_new_messages() -> None:
    async def scenario() -> None:
        hub = ConsoleHub([{"kind": "command", "text": "old"}])
        hub.bind(asyncio.get_running_loop())
        hub.publish({"type": "event", "event": {"kind": "plan", "tags": ["a"]}})
        client, hello = hub.connect()  # the plan is already on its way to the loop
        await asyncio.sleep(0.05)
        assert [e["kind"] for e in hello["history"]] == ["command", "plan"]
        hub.publish({"type": "event", "event": {"kind": "task_start", "tag": "a"}})
        await asyncio.sleep(0.05)
        received = []
        while not client.queue.empty():
            received.append(json.loads(client.queue.get_nowait() or "{}"))
        kinds = [m.get("event", {}).get("kind") or m["type"] for m in received]
        assert kinds == ["control", "task_start"]  # its own control grant, then the new event; no plan again

    asyncio.run(scenario())


def test_a_browser_that_falls_behind_is_cut_off_and_the_manager_never_waits() -> None:
    async def scenario() -> None:
        hub = ConsoleHub()
        hub.bind(asyncio.get_running_loop())
        slow, _ = hub.connect()
        fast, _ = hub.connect()
        started = time.perf_counter()

        def manager_thread() -> None:
            for i in range(CLIENT_QUEUE * 3):
                hub.publish({"type": "event", "event": {"kind": "progress", "i": i}})
                if i % 64 == 63:
                    time.sleep(0.002)  # a manager publishes between ticks, not 512 messages in one loop turn

        thread = threading.Thread(target=manager_thread)
        thread.start()
        while thread.is_alive():  # the fast browser keeps reading
            while not fast.queue.empty():
                fast.queue.get_nowait()
            await asyncio.sleep(0)
        thread.join()
        elapsed = time.perf_counter() - started
        # Messages published just before the thread ended still reach the queues on the loop: keep reading.
        settle = time.perf_counter() + 0.05
        while time.perf_counter() < settle:
            while not fast.queue.empty():
                fast.queue.get_nowait()
            await asyncio.sleep(0)
        assert slow.dropped and slow.queue.qsize() == 1 and slow.queue.get_nowait() is None
        assert not fast.dropped
        assert len(hub.history) == CLIENT_QUEUE * 3
        assert elapsed < 30  # a hang guard, not a timing claim

    asyncio.run(scenario())


def test_control_goes_to_the_first_browser_and_moves_only_when_taken() -> None:
    async def scenario() -> None:
        hub = ConsoleHub()
        hub.bind(asyncio.get_running_loop())
        first, hello_first = hub.connect()
        second, hello_second = hub.connect()
        assert hello_first["controller"] == first.id and hello_second["controller"] == first.id
        assert hub.has_control(first) and not hub.has_control(second)
        hub.take_control(second)
        assert hub.has_control(second) and not hub.has_control(first)
        hub.disconnect(second)
        assert hub.controller is None
        third, hello_third = hub.connect()
        assert hello_third["controller"] == third.id

    asyncio.run(scenario())


def test_the_rate_limit_allows_a_burst_then_refuses() -> None:
    limit = RateLimit(per_second=0.001, burst=3)
    assert [limit.allow() for _ in range(5)] == [True, True, True, False, False]
