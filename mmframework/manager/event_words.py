"""Every manager event in the operator's words: the sentences the terminal chat prints and the console shows.

One place for them, so the chat (``chat.py``) and the web console (``web/console.py`` sends them with each
event) say the same thing. Numbers are rounded as the chat prints them: OC, SRC, CS and decision scores in
whole percent, similarities to 2 decimals, seconds to 1 or 2. Reasons are the sentences of ``Reason.text``.
No event, whatever its fields, comes out as a dump of them: an unknown kind (a session log of another version)
gets its name and its plain values.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from .manager import STOP_WORDS

SHOWN_LINES = 30
"""Vehicle lines of one task that the chat prints."""

_PROMPT_KINDS = {
    "command": "plan",
    "clarification": "plan after your answer",
    "repeat": "plan after the repeat question",
    "failure": "re-plan after the failure",
}
_ACTIONS = {"execute": "runs", "clarify": "asks you first", "skip": "does nothing (skip)"}


@dataclass(frozen=True)
class EventWords:
    """One event in words.

    Attributes:
        title: a short heading (the console's plan card shows it above the tags).
        line: the event in one line.
        details: further lines: a task's vehicle lines, a failure's events, a resumed queue.
        question: the question asked (questions only).
        answer: the operator's answer (questions that were answered).
        decision: what the manager does with a plan, and why (plans only).
    """

    title: str
    line: str
    details: tuple[str, ...] = ()
    question: str | None = None
    answer: str | None = None
    decision: str | None = None

    def as_dict(self) -> dict[str, Any]:
        """The JSON form the console sends with the event."""
        data: dict[str, Any] = {"title": self.title, "line": self.line, "details": list(self.details)}
        for name in ("question", "answer", "decision"):
            value = getattr(self, name)
            if value is not None:
                data[name] = value
        return data

    def lines(self) -> list[str]:
        """The chat's lines: the line, then the details indented."""
        return [self.line, *(f"    {d}" for d in self.details)]


def percent(value: object) -> str:
    """OC, SRC, CS or a decision score as the chat prints it: whole percent."""
    return f"{float(value):.0f}" if isinstance(value, int | float) else "-"


def plain(value: object) -> str:
    """Any JSON value as words: lists joined, mappings as ``name value``, floats to at most 2 decimals."""
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return f"{value:.2f}".rstrip("0").rstrip(".") if abs(value) < 100 else f"{value:.0f}"
    if isinstance(value, str):
        return value
    if isinstance(value, Mapping):
        return "; ".join(f"{str(k).replace('_', ' ')} {plain(v)}" for k, v in value.items()) or "none"
    if isinstance(value, Sequence):
        return ", ".join(plain(v) for v in value) or "none"
    return str(value)


def tag_list(tags: object) -> str:
    """A plan's tags in words."""
    return ", ".join(map(str, tags)) if isinstance(tags, list | tuple) and tags else "(nothing)"


def decision_words(decision: Mapping[str, Any] | None) -> str | None:
    """What the manager does with a plan and why: the action, then the reasons' sentences."""
    if not isinstance(decision, Mapping):
        return None
    action = str(decision.get("action", ""))
    said = _ACTIONS.get(action, action.replace("_", " ") or "undecided")
    reasons = [str(r.get("text", "")) for r in decision.get("reasons") or [] if isinstance(r, Mapping)]
    reasons = [r for r in reasons if r]
    if decision.get("scheme") == "fitted" and decision.get("score") is not None:
        # The fitted score is not CS: say what it was held against.
        reasons.append(f"decision score {percent(decision['score'])}, threshold {plain(decision.get('threshold'))}")
    return said + (f": {'; '.join(reasons)}" if reasons else "")


def _signals(d: Mapping[str, Any]) -> str:
    if d.get("cs") is None:
        return "not scored"
    return f"OC {percent(d.get('oc'))}, SRC {percent(d.get('src'))}, CS {percent(d.get('cs'))}"


def _plan(d: Mapping[str, Any]) -> EventWords:
    title = _PROMPT_KINDS.get(str(d.get("prompt_kind", "command")), "plan")
    decision = decision_words(d.get("decision"))
    line = f"{title}: {tag_list(d.get('tags'))} ({_signals(d)})" + (f" -> {decision}" if decision else "")
    details: list[str] = []
    if isinstance(d.get("similarity"), int | float):
        details.append(f"similarity to the training commands {d['similarity']:.2f}")
    if isinstance(d.get("seconds"), int | float):
        details.append(f"planned in {d['seconds']:.2f} s")
    return EventWords(title, line, tuple(details), decision=decision)


def _asked(title: str) -> Callable[[Mapping[str, Any]], EventWords]:
    def words(d: Mapping[str, Any]) -> EventWords:
        question, answer = str(d.get("question", "")), d.get("answer")
        said = "(none)" if answer in (None, "") else str(answer)
        return EventWords(title, f"{title}: {question} answer: {said}", question=question, answer=said)

    return words


def _rephrase(d: Mapping[str, Any]) -> EventWords:
    question = str(d.get("question", ""))
    return EventWords("rephrase", question, question=question)


def _confirm(d: Mapping[str, Any]) -> EventWords:
    tag, answer = str(d.get("tag", "")), d.get("answer")
    said = "(none)" if answer in (None, "") else str(answer)
    outcome = f"'{tag}' runs: you confirmed it" if d.get("run") else f"'{tag}' dropped: not confirmed"
    return EventWords("confirmation", outcome, question=str(d.get("question", "")), answer=said)


def _kept(d: Mapping[str, Any]) -> EventWords:
    line = f"kept the plan you confirmed: {tag_list(d.get('plan'))} (the re-plan said {tag_list(d.get('replanned'))})"
    return EventWords("confirmed plan kept", line)


def _skip(d: Mapping[str, Any]) -> EventWords:
    plan = d.get("plan") or []
    if isinstance(plan, list) and len(plan) > 1:
        return EventWords("skip", "skip in the plan does nothing; its other tasks run")
    return EventWords("skip", "skip: nothing to do for that request")


def _stop(d: Mapping[str, Any]) -> EventWords:
    text = str(d.get("text", "stop"))
    if text.strip().lower() in STOP_WORDS:
        return EventWords("stop", f"{text}: the running task is interrupted and the queue dropped")
    return EventWords("stop", f"'{text}' is the stop message: the guidance stops and the queue ends")


def _task_start(d: Mapping[str, Any]) -> EventWords:
    return EventWords("task", f"> {d.get('tag')} ...")


def vehicle_lines(events: object) -> list[str]:
    """A task's lines worth the operator's eye: the vehicle's log, warnings and errors."""
    if not isinstance(events, list):
        return []
    return [
        str(e.get("text", ""))
        for e in events
        if isinstance(e, Mapping) and (e.get("topic") == "/rosout" or e.get("level") in {"WARN", "ERROR"})
    ]


def _task_result(d: Mapping[str, Any]) -> EventWords:
    reason = f" ({d['reason']})" if d.get("reason") else ""
    line = f"< {d.get('tag')}: {d.get('status')}{reason}"
    return EventWords("task result", line, tuple(vehicle_lines(d.get("events"))[:SHOWN_LINES]))


def _failure(d: Mapping[str, Any]) -> EventWords:
    details = [str(e) for e in d.get("events") or []]
    if d.get("remaining"):
        details.append(f"still queued: {tag_list(d['remaining'])}")
    return EventWords("failure", f"'{d.get('task')}' failed; re-planning with what happened", tuple(details))


def _replan(d: Mapping[str, Any]) -> EventWords:
    attempt = f" (re-plan {d['attempt']})" if isinstance(d.get("attempt"), int) else ""
    return EventWords("re-plan", f"re-planned after '{d.get('task')}' failed{attempt}: {tag_list(d.get('plan'))}")


def _give_up(d: Mapping[str, Any]) -> EventWords:
    return EventWords("give up", f"'{d.get('task')}' failed again; giving up after {d.get('replans')} re-plans")


def _unknown_outcome(d: Mapping[str, Any]) -> EventWords:
    answer = d.get("answer")
    said = "(none)" if answer in (None, "") else str(answer)
    then = "re-planned as after a failure" if d.get("replan") else "not re-planned, queue dropped"
    line = f"'{d.get('tag')}' may still run on the vehicle: {then}"
    return EventWords("outcome unknown", line, question=str(d.get("question", "")), answer=said)


def _resume(d: Mapping[str, Any]) -> EventWords:
    pending = d.get("pending") or []
    details = [f"queued: {tag_list(pending)}"] if pending else []
    if d.get("completed"):
        details.append(f"completed before: {tag_list(d['completed'])}")
    count = len(pending) if isinstance(pending, list) else 0
    return EventWords("resume", f"resumed the saved session: {count} queued task(s)", tuple(details))


def _seconds(value: object) -> str:
    return f"{float(value):.1f} s" if isinstance(value, int | float) else "a while"


def _link_lost(d: Mapping[str, Any]) -> EventWords:
    line = f"link lost: nothing on {d.get('topic')} for {_seconds(d.get('silent_s'))}"
    if d.get("link_lost_s") is not None:
        line += f" (the link allows {_seconds(d['link_lost_s'])})"
    return EventWords("link lost", line)


def _link_back(d: Mapping[str, Any]) -> EventWords:
    return EventWords("link back", f"link back: {d.get('topic')} heard again after {_seconds(d.get('lost_s'))}")


def _error(d: Mapping[str, Any]) -> EventWords:
    # The traceback stays in the session log (for developers); the operator reads the one line.
    return EventWords("error", f"error: {d.get('text')}; the session goes on")


def _command(d: Mapping[str, Any]) -> EventWords:
    return EventWords("command", str(d.get("text", "")))


_WORDS: dict[str, Callable[[Mapping[str, Any]], EventWords]] = {
    "command": _command,
    "plan": _plan,
    "clarify": _asked("question"),
    "repeat": _asked("repeat question"),
    "rephrase": _rephrase,
    "confirm": _confirm,
    "confirmed_plan_kept": _kept,
    "skip": _skip,
    "stop": _stop,
    "task_start": _task_start,
    "task_result": _task_result,
    "failure": _failure,
    "replan": _replan,
    "give_up": _give_up,
    "unknown_outcome": _unknown_outcome,
    "resume": _resume,
    "link_lost": _link_lost,
    "link_back": _link_back,
    "error": _error,
}

CHAT_QUIET = frozenset({"command", "clarify", "repeat", "rephrase", "error"})
"""Kinds the terminal chat does not print: the operator typed the command and answered the question there, and
the chat prints an error's line itself (``MissionManager.record_failure`` returns it)."""


def _unknown(kind: str, fields: Mapping[str, Any]) -> EventWords:
    title = kind.replace("_", " ") or "event"
    shown = [f"{k.replace('_', ' ')} {plain(v)}" for k, v in fields.items() if not isinstance(v, Mapping)]
    return EventWords(title, title + (f": {'; '.join(shown)}" if shown else ""))


def event_words(event: Mapping[str, Any]) -> EventWords:
    """The words for one event in its JSON form (``ManagerEvent.to_dict()``, a session log's line)."""
    kind = str(event.get("kind", ""))
    words = _WORDS.get(kind)
    if words is not None:
        return words(event)
    return _unknown(kind, {k: v for k, v in event.items() if k not in ("kind", "time", "prompt")})


def described_kinds() -> frozenset[str]:
    """The kinds with words of their own (every ``EVENT_KINDS``; tests check it)."""
    return frozenset(_WORDS)
