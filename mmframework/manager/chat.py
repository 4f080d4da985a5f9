"""The terminal chat of `mmf run VEHICLE`: commands in, plans, questions and task progress out.

A reader thread takes lines from stdin; `stop` and `abort` reach the manager at once (the running subtree
stops at its next tick), everything else is queued for the manager thread, which also takes the operator's
answers from the same queue.
"""

from __future__ import annotations

import queue
import sys
import threading
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from functools import partial
from typing import TextIO

from mmframework.manager_events import ManagerEvent
from mmframework.text import MAX_COMMAND, bytes_problem, text_problem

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


def _one_line_at_a_time(write: Callable[[str], None]) -> Callable[[str], None]:
    """``write`` under a lock: print writes a line and its newline apart, so two threads could join lines."""
    lock = threading.Lock()

    def locked(text: str) -> None:
        with lock:
            write(text)

    return locked


def describe(event: ManagerEvent) -> str | None:
    """The chat's lines for a manager event (``event_words``), or None for what the dialogue showed already."""
    if event.kind in CHAT_QUIET:
        return None
    return "\n".join(event_words(event.to_dict()).lines())


def run_chat(manager: MissionManager, stdin: TextIO = sys.stdin, write: Callable[[str], None] = print) -> None:
    """Run the interactive chat until /quit or end of input."""
    write = _one_line_at_a_time(write)  # the reader thread's errors and the manager's lines share the terminal
    lines: queue.Queue[object] = queue.Queue()
    manager.operator = TerminalOperator(lines, write)

    def show(event: ManagerEvent) -> None:
        text = describe(event)
        if text is not None:
            write(text)

    manager.on_event = show

    def read() -> None:
        try:
            for number, line in _checked_lines(stdin):
                if isinstance(line, _Refused):
                    # Text is checked where it enters: the line is dropped with one error, and the chat goes on
                    # (a question still waits for a good answer).
                    write(f"error: input line {number} {line.problem}; it was ignored")
                    continue
                if line.lower() in STOP_WORDS:
                    manager.request_stop()
                lines.put(line)
        finally:
            lines.put(_EOF)  # whatever ends the input, the chat ends instead of waiting for ever

    threading.Thread(target=read, daemon=True).start()
    write(f"mmf chat: {manager.spec.vehicle.name}. /help for help.")
    if manager.pending:
        write(f"resuming {len(manager.pending)} queued task(s)")
        _serve(manager, "(resumed queue)", manager.run_pending, write, show_status=False)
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
            _serve(manager, text, partial(_status, manager, text), write)


def _status(manager: MissionManager, command: str) -> str:
    return manager.handle(command).status


def _serve(
    manager: MissionManager,
    command: str,
    work: Callable[[], str],
    write: Callable[[str], None],
    *,
    show_status: bool = True,
) -> None:
    """Run one command; an error ends the command with one line, never the chat."""
    try:
        status = work()
    except Exception as exc:  # noqa: BLE001 - a failing command (or plugin) must not end the operator's session
        write(f"error: {manager.record_failure(command, exc)}")
        return
    if show_status:
        write(f"= {status}")


@dataclass(frozen=True)
class _Refused:
    problem: str


def _checked_lines(stdin: TextIO) -> Iterator[tuple[int, str | _Refused]]:
    """Numbered input lines, stripped, or why a line was refused (not UTF-8, a control character, too long).

    The bytes under a text stream are read when there are any, so a byte that is not UTF-8 refuses its own
    line instead of ending the whole input with a UnicodeDecodeError.
    """
    source: Iterable[bytes | str] = getattr(stdin, "buffer", None) or stdin
    for number, raw in enumerate(source, start=1):
        if isinstance(raw, bytes):
            problem = bytes_problem(raw)
            if problem is not None:
                yield number, _Refused(problem)
                continue
            raw = raw.decode("utf-8")
        line = raw.strip()
        problem = text_problem(line, limit=MAX_COMMAND)
        yield number, (line if problem is None else _Refused(problem))
