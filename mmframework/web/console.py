"""The manager side of the web console: the manager's thread, the web operator and the live state.

The manager runs on its own thread and takes commands from a bounded queue. Its events, the state after each
(memory, tasks, the map) and, while a task runs, a few progress updates a second go to the hub. The web
operator blocks the manager's thread on a question until the browser in control answers, as the terminal
chat does on stdin.
"""

from __future__ import annotations

import contextlib
import logging
import queue
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import partial
from typing import TYPE_CHECKING, Any

from mmframework.errors import MmfError, quote
from mmframework.manager.event_words import event_words, plain
from mmframework.manager.manager import STOP_WORDS
from mmframework.manager.operator import Question
from mmframework.text import MAX_COMMAND, check_text

from .hub import ConsoleHub

if TYPE_CHECKING:
    from mmframework.manager.manager import MissionManager
    from mmframework.manager_events import ManagerEvent
    from mmframework.plugins import PluginHost
    from mmframework.scene import Scene

    from .live import LiveFeed

MAX_TEXT = MAX_COMMAND
"""Longest command or answer, in characters (the limit of every surface)."""
MAX_WAITING = 16
"""Commands that may wait while the manager is busy."""
PROGRESS_PERIOD = 0.25
"""Seconds between live updates while a task runs."""

_LOG = logging.getLogger("mmframework.web")

# The buttons offered for each kind of question; any other kind (e.g. a confirmation) gets yes / no.
CHOICES: dict[str, list[str]] = {
    "clarify": ["yes", "no"],
    "repeat": ["yes, repeat it", "no"],
    "rephrase": ["ok"],
}


class ConsoleError(MmfError):
    """A browser's request the console refuses (too long, no control, queue full)."""


class _Shutdown(Exception):
    """The console is closing while the manager waits for an answer."""


class WebOperator:
    """Answers the manager's questions from the browser in control; blocks the manager thread until then."""

    def __init__(self, hub: ConsoleHub, closing: threading.Event) -> None:
        self.hub = hub
        self.closing = closing
        self._answers: queue.Queue[str] = queue.Queue(maxsize=1)
        self._asking = threading.Event()
        self.stopping: str | None = None

    def answer(self, question: Question) -> str:
        if self.stopping is not None:
            return self.stopping
        while not self._answers.empty():  # an answer to an earlier question that came too late
            self._answers.get_nowait()
        # Asking before the question is out: a browser may answer the moment it sees it.
        self._asking.set()
        self.hub.publish(
            {
                "type": "question",
                "question": {
                    "kind": question.kind,
                    "text": question.text,
                    "plan": list(question.plan),
                    "confidence": question.confidence,
                    "choices": CHOICES.get(question.kind, ["yes", "no"]),
                },
            }
        )
        try:
            while True:
                if self.closing.is_set():
                    raise _Shutdown
                if self.stopping is not None:
                    return self.stopping
                try:
                    return self._answers.get(timeout=0.1)
                except queue.Empty:
                    continue
        finally:
            self._asking.clear()
            self.hub.publish({"type": "question", "question": None})

    @property
    def asking(self) -> bool:
        """Whether the manager is waiting for an answer."""
        return self._asking.is_set()

    def give(self, text: str) -> None:
        """The operator's answer, from the browser."""
        if not self._asking.is_set():
            raise ConsoleError("no question is waiting for an answer")
        try:
            self._answers.put_nowait(text)
        except queue.Full:
            raise ConsoleError("the question is answered already") from None


@dataclass
class _Progress:
    tag: str | None = None
    sent_events: int = 0
    last: float = field(default=0.0)


class ConsoleSession:
    """Runs ``manager`` on its own thread and keeps ``hub`` up to date.

    Args:
        manager: an open manager (``open_manager``); the session sets its operator and event callbacks.
        host: the plugin host, for the vehicle's scene.
        hub: where browsers get the session from; its history should hold the session log so far.
        live: a live vehicle's feed (`mmf serve --ros`): its map replaces the plugin's scene of the world.
    """

    def __init__(
        self, manager: MissionManager, host: PluginHost, hub: ConsoleHub, live: LiveFeed | None = None
    ) -> None:
        self.manager = manager
        self.host = host
        self.hub = hub
        self.live = live
        self.closing = threading.Event()
        self.operator = WebOperator(hub, self.closing)
        self._commands: queue.Queue[str | None] = queue.Queue(maxsize=MAX_WAITING)
        self._waiting: list[str] = []
        self._waiting_lock = threading.Lock()
        self._busy = False
        self._progress = _Progress()
        self._last_state: dict[str, Any] | None = None
        self._thread = threading.Thread(target=self._run, name="mmf-manager", daemon=True)
        manager.operator = self.operator
        manager.on_event = self._on_event
        manager.on_tick = self._on_tick

    # ------------------------------------------------------------------ browser side (any thread)

    def start(self) -> None:
        """Publish the first state and start the manager thread (and the live feed's)."""
        self._publish_state()
        self._thread.start()
        if self.live is not None:
            self.live.start(self.hub)

    def submit(self, text: object) -> None:
        """Queue an operator command; ``stop`` and ``abort`` also interrupt the running task at once."""
        text = _checked(text, "command")
        if text.lower() in STOP_WORDS:
            self.manager.request_stop()
            # A stop while the manager asks answers this command's questions with it (as the terminal chat's
            # next line would), so the command ends; its stop flag keeps anything it still plans from running.
            self.operator.stopping = text
        with self._waiting_lock:
            try:
                self._commands.put_nowait(text)
            except queue.Full:
                raise ConsoleError(f"{MAX_WAITING} commands are waiting already; try again later") from None
            self._waiting.append(text)

    def answer(self, text: object) -> None:
        """The operator's answer to the question the manager is asking."""
        self.operator.give(_checked(text, "answer", allow_empty=True))

    def close(self, timeout: float = 5.0) -> None:
        """Stop the manager thread (the running task is interrupted) and wait for it."""
        self.closing.set()
        if self.live is not None:
            self.live.close()
        self.manager.request_stop()
        with contextlib.suppress(queue.Full):
            self._commands.put_nowait(None)
        self._thread.join(timeout)

    # ------------------------------------------------------------------ manager thread

    def _run(self) -> None:
        try:
            if self.manager.pending:
                self._serve("(resumed queue)", self.manager.run_pending)
            while not self.closing.is_set():
                text = self._commands.get()
                if text is None:
                    return
                with self._waiting_lock:
                    if self._waiting:
                        self._waiting.pop(0)
                self.operator.stopping = None
                self._serve(text, partial(self._handle, text))
        except _Shutdown:
            return

    def _handle(self, command: str) -> str:
        return self.manager.handle(command).status

    def _serve(self, command: str, work: Callable[[], str]) -> None:
        """Run one command on the manager thread; whatever it raises ends the command, never the thread."""
        self._busy = True
        try:
            status = work()
            self.hub.publish({"type": "outcome", "status": status})
        except _Shutdown:
            raise
        except Exception as exc:  # noqa: BLE001 - a plan error, a task error or a bug: the console goes on
            text = self.manager.record_failure(command, exc)  # the session log, with the traceback of a bug
            if not isinstance(exc, MmfError):
                _LOG.error("the manager failed on %s: %s", quote(command, 80), text)
            self.hub.publish({"type": "error", "text": text})
        finally:
            self._busy = False
            self._progress = _Progress()
            try:
                self._publish_state()
            except Exception as exc:  # noqa: BLE001 - e.g. a plugin's describe_scene failing: the state waits
                _LOG.error("the console's state could not be published: %s: %s", type(exc).__name__, exc)

    def _on_event(self, event: ManagerEvent) -> None:
        self.hub.publish({"type": "event", "event": shown_event(event.to_dict())})
        if threading.current_thread() is not self._thread:
            return  # a live link's watch: the manager's thread alone reads its queue and memory for the state
        if event.kind == "task_start":
            self._progress = _Progress(tag=str(event.data.get("tag")))
        self._publish_state()

    def _publish_state(self) -> None:
        # Only a state that changed goes out: most manager steps change no memory, task or map.
        state = self.snapshot()
        if state != self._last_state:
            self._last_state = state
            self.hub.publish({"type": "state", "state": state})

    def _on_tick(self) -> None:
        now = time.monotonic()
        if now - self._progress.last < PROGRESS_PERIOD:
            return
        self._progress.last = now
        events = self.manager.executor.running_events
        fresh = [e.to_dict() for e in events[self._progress.sent_events :]]
        self._progress.sent_events = len(events)
        if fresh:
            self.hub.publish({"type": "progress", "tag": self._progress.tag, "events": fresh})
        self._publish_state()

    def snapshot(self) -> dict[str, Any]:
        """Memory, tasks and the map now (called on the manager's thread, or before it starts)."""
        manager = self.manager
        if self.live is not None:
            scene: Scene | None = self.live.scene()
        else:
            scene = self.host.vehicle_for(manager.spec).describe_scene(manager.executor.world)
        with self._waiting_lock:
            waiting = list(self._waiting)
        memory = manager.memory.as_dict()
        return {
            "vehicle": manager.spec.vehicle.name,
            "memory": memory,
            "memory_words": {name: plain(value) for name, value in memory.items()},
            "completed": list(manager.completed),
            "pending": [p.tag for p in manager.pending],
            "running": self._progress.tag,
            "busy": self._busy,
            "waiting": waiting,
            "threshold": manager.spec.confidence.threshold,
            "scene": scene.to_json_dict() if scene is not None else None,
            "link": self.live.link_state() if self.live is not None else None,
        }


LOG_ONLY = frozenset({"prompt", "traceback"})
"""Event fields that stay in the session log: the page never shows a plan's prompt (most of its size) or a
failure's traceback (for developers)."""


def shown_event(event: Mapping[str, Any]) -> dict[str, Any]:
    """An event as the page gets it: its fields without ``LOG_ONLY`` and its words (``event_words``)."""
    shown = {k: v for k, v in event.items() if k not in LOG_ONLY}
    shown["words"] = event_words(shown).as_dict()
    return shown


def _checked(raw: object, what: str, *, allow_empty: bool = False) -> str:
    """A browser's command or answer, checked where it enters (``mmframework.text``): valid Unicode, no control
    character but tab and newline, at most ``MAX_TEXT`` characters."""
    text = raw.strip() if isinstance(raw, str) else raw
    return check_text(text, what, limit=MAX_TEXT, allow_empty=allow_empty, error=ConsoleError)
