"""The broadcast hub between the manager thread and the browsers: history, live messages, control.

The manager thread calls ``publish``; it serialises the message once, records it, and hands it to the event
loop with ``call_soon_threadsafe``, which never blocks. Each browser has a bounded queue; a browser whose queue
is full is cut off (its socket closes with code 1013) rather than slowing anyone down, and a reload or
reconnect gets the whole session again from ``hello``. Messages carry a sequence number so a browser that
connects while a message is on its way never sees it twice.
"""

from __future__ import annotations

import asyncio
import json
import threading
import time
from collections import deque
from dataclasses import dataclass, field
from typing import Any

CLIENT_QUEUE = 512
"""Messages one browser may fall behind by before it is disconnected."""


@dataclass
class Client:
    """One connected browser."""

    id: int
    since: int
    queue: asyncio.Queue[str | None] = field(default_factory=lambda: asyncio.Queue(CLIENT_QUEUE))
    dropped: bool = False


class RateLimit:
    """A token bucket: ``burst`` messages at once, refilled at ``per_second``."""

    def __init__(self, per_second: float, burst: int) -> None:
        self.per_second = per_second
        self.burst = float(burst)
        self.tokens = float(burst)
        self.last = time.monotonic()

    def allow(self) -> bool:
        now = time.monotonic()
        self.tokens = min(self.burst, self.tokens + (now - self.last) * self.per_second)
        self.last = now
        if self.tokens < 1:
            return False
        self.tokens -= 1
        return True


class ConsoleHub:
    """Keeps the session so far and fans new messages out to every browser.

    Args:
        history: the session-log events so far (``read_session_log``), oldest first.
    """

    def __init__(self, history: list[dict[str, Any]] | None = None) -> None:
        self._lock = threading.Lock()
        self._loop: asyncio.AbstractEventLoop | None = None
        self._clients: dict[int, Client] = {}
        self._next_id = 1
        self._seq = 0
        self.history: list[dict[str, Any]] = list(history or [])
        self.state: dict[str, Any] = {}
        self.question: dict[str, Any] | None = None
        self.controller: int | None = None
        self.notices: deque[str] = deque(maxlen=20)

    def bind(self, loop: asyncio.AbstractEventLoop) -> None:
        """The event loop the browsers' sockets run on (set when the server starts)."""
        self._loop = loop

    # ------------------------------------------------------------------ manager thread side

    def publish(self, message: dict[str, Any]) -> None:
        """Record ``message`` and send it to every browser; safe from any thread, never blocks."""
        with self._lock:
            self._seq += 1
            seq = self._seq
            kind = message["type"]
            if kind == "event":
                self.history.append(message["event"])
            elif kind == "state":
                self.state = message["state"]
            elif kind == "question":
                self.question = message["question"]
            elif kind == "scene":  # a live vehicle's map (web/live.py): a reload draws the latest
                self.state = {**self.state, "scene": message["scene"], "link": message["link"]}
            # ``sent``: when the hub had it, after the session log did (benchmarks/console_latency.py).
            text = json.dumps({**message, "seq": seq, "sent": time.time()}, default=str)
            loop = self._loop
        if loop is not None and not loop.is_closed():
            loop.call_soon_threadsafe(self._fan_out, seq, text)

    def _fan_out(self, seq: int, text: str) -> None:
        for client in list(self._clients.values()):
            if client.dropped or seq <= client.since:
                continue
            try:
                client.queue.put_nowait(text)
            except asyncio.QueueFull:
                # Too slow: cut it off instead of buffering without bound; it resyncs on reconnect.
                client.dropped = True
                while not client.queue.empty():
                    client.queue.get_nowait()
                client.queue.put_nowait(None)

    # ------------------------------------------------------------------ event loop side

    def connect(self) -> tuple[Client, dict[str, Any]]:
        """Register a browser; returns it and its ``hello``: the whole session so far and who has control."""
        with self._lock:
            client = Client(self._next_id, self._seq)
            self._next_id += 1
            self._clients[client.id] = client
            took = self.controller is None
            if took:
                self.controller = client.id
            hello = {
                "type": "hello",
                "client": client.id,
                "controller": self.controller,
                "history": list(self.history),
                "state": self.state,
                "question": self.question,
                "seq": self._seq,
            }
        if took:
            self.publish({"type": "control", "controller": client.id})
        return client, hello

    def disconnect(self, client: Client) -> None:
        """Forget a browser; control it held becomes free for the next one to take."""
        with self._lock:
            self._clients.pop(client.id, None)
            freed = self.controller == client.id
            if freed:
                self.controller = None
        if freed:
            self.publish({"type": "control", "controller": None})

    def take_control(self, client: Client) -> None:
        """Give control to ``client`` (an explicit take-over: the previous holder becomes a watcher)."""
        with self._lock:
            self.controller = client.id
        self.publish({"type": "control", "controller": client.id})

    def has_control(self, client: Client) -> bool:
        with self._lock:
            return self.controller == client.id

    @property
    def client_count(self) -> int:
        with self._lock:
            return len(self._clients)
