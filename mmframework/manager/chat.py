"""The terminal chat of `mmf run VEHICLE`: commands in, plans, questions and task progress out.

A reader thread takes lines from stdin; `stop` and `abort` reach the manager at once (the running subtree
stops at its next tick), everything else is queued for the manager thread, which also takes the operator's
answers from the same queue.
"""

from __future__ import annotations

import queue
import sys
import threading
from collections.abc import Callable
from typing import TextIO

from mmframework.manager_events import ManagerEvent

from .event_words import CHAT_QUIET, event_words, plain
from .manager import STOP_WORDS, MissionManager
from .operator import Question

HELP = """commands: type a request in plain words, or
  /memory   show the mission memory
  /tasks    show completed and queued tasks
  /help     this help
  /quit     leave (state is saved after every task; `mmf run VEHICLE --resume` continues)
  stop      interrupt the running task"""

_EOF = object()


class TerminalOperator:
    """Asks questions on the terminal and takes the answer from the chat's input queue."""

    def __init__(self, lines: queue.Queue[object], write: Callable[[str], None]) -> None:
        self.lines = lines
        self.write = write

    def answer(self, question: Question) -> str:
        self.write(f"? {question.text}")
        line = self.lines.get()
        return "" if line is _EOF else str(line)


def describe(event: ManagerEvent) -> str | None:
    """The chat's lines for a manager event (``event_words``), or None for what the dialogue showed already."""
    if event.kind in CHAT_QUIET:
        return None
    return "\n".join(event_words(event.to_dict()).lines())


def run_chat(manager: MissionManager, stdin: TextIO = sys.stdin, write: Callable[[str], None] = print) -> None:
    """Run the interactive chat until /quit or end of input."""
    lines: queue.Queue[object] = queue.Queue()
    manager.operator = TerminalOperator(lines, write)

    def show(event: ManagerEvent) -> None:
        text = describe(event)
        if text is not None:
            write(text)

    manager.on_event = show

    def read() -> None:
        for raw in stdin:
            line = raw.strip()
            if line.lower() in STOP_WORDS:
                manager.request_stop()
            lines.put(line)
        lines.put(_EOF)

    threading.Thread(target=read, daemon=True).start()
    write(f"mmf chat: {manager.spec.vehicle.name}. /help for help.")
    if manager.pending:
        write(f"resuming {len(manager.pending)} queued task(s)")
        manager.run_pending()
    while True:
        line = lines.get()
        if line is _EOF or line == "/quit":
            return
        text = str(line)
        if not text:
            continue
        if text == "/help":
            write(HELP)
        elif text == "/memory":
            for name, value in manager.memory.as_dict().items():
                write(f"  {name}: {plain(value)}")
        elif text == "/tasks":
            write(f"completed: {', '.join(manager.completed) or '-'}")
            write(f"queued: {', '.join(p.tag for p in manager.pending) or '-'}")
        else:
            outcome = manager.handle(text)
            write(f"= {outcome.status}")
