"""Reading a vehicle's status message as the link file declares it: fields, or one string field and a pattern."""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cache
from typing import Any

from .spec import LinkState, StatusSection


@dataclass(frozen=True)
class StatusReading:
    """One status as the link reads it.

    Attributes:
        mission_id: the id it carries, when the link declares one.
        tag: the tag it names, when the link declares one.
        word: the vehicle's state word.
        state: what the word means (None: the link file does not list it).
        reason: the reason, when the link declares one.
    """

    mission_id: int | None
    tag: str | None
    word: str
    state: LinkState | None
    reason: str


@cache
def _compiled(pattern: str) -> re.Pattern[str]:
    return re.compile(pattern)


def read_status(section: StatusSection, msg: Any) -> StatusReading | str:
    """The reading of ``msg``, or why it does not read (a text that does not match, an id that is no integer)."""
    if section.pattern is not None and section.text_field is not None:
        text = str(getattr(msg, section.text_field))
        match = _compiled(section.pattern).fullmatch(text)
        if match is None:
            return f"status {text[:200]!r} does not match the link's pattern"
        groups = match.groupdict()
        raw_id, tag, word, reason = groups.get("id"), groups.get("tag"), groups["state"] or "", groups.get("reason")
    else:
        raw_id = getattr(msg, section.id_field) if section.id_field else None
        tag = str(getattr(msg, section.tag_field)) if section.tag_field else None
        word = str(getattr(msg, section.state_field)) if section.state_field else ""
        reason = str(getattr(msg, section.reason_field)) if section.reason_field else None
    mission_id: int | None = None
    if raw_id is not None:
        try:
            mission_id = int(raw_id)
        except (TypeError, ValueError):
            return f"status id {str(raw_id)[:50]!r} is no integer"
    return StatusReading(mission_id, tag, word, section.states.get(word), reason or "")
