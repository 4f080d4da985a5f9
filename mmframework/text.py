"""Text as it enters: commands, answers and the strings of input files, checked once at the door.

A lone surrogate (``"\\ud800"`` in JSON, an undecodable byte in a command-line argument) cannot be encoded,
so a tokenizer, a log line or a UTF-8 file write would fail on it much later, far from where it came in;
a control character (a terminal escape, a NUL) is never part of an operator's words. Every surface (the
console, the chat, the CLI, scripts, test and development files, memory and state files) refuses such
text with one line saying what and where, and the session goes on.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from typing import Any

from mmframework.errors import MmfError

MAX_COMMAND = 500
"""Longest command or answer an operator may give, in characters (the longest shipped test command has 192)."""

# Lone surrogates, then C0 controls but tab and newline, DEL and the C1 controls.
_REFUSED = re.compile("[\ud800-\udfff]|[\x00-\x08\x0b-\x1f\x7f-\x9f]")


def text_problem(value: object, *, limit: int | None = None, allow_empty: bool = True) -> str | None:
    """Why ``value`` is not acceptable text, or None.

    Refuses what is not a string, a lone surrogate (not valid Unicode), a control character other than tab
    and newline (C0, DEL and C1), text longer than ``limit`` characters and, unless ``allow_empty``, blank text.
    """
    if not isinstance(value, str):
        return f"must be text, got {_kind(value)}"
    if limit is not None and len(value) > limit:
        return f"is {len(value):,} characters long; at most {limit:,} are allowed"
    if not allow_empty and not value.strip():
        return "is empty"
    found = _REFUSED.search(value)
    if found is None:
        return None
    code, at = ord(found.group()), found.start() + 1
    if 0xD800 <= code <= 0xDFFF:
        return f"is not valid Unicode: a lone surrogate U+{code:04X} at character {at}"
    return f"holds the control character U+{code:04X} at character {at} (only tab and newline are allowed)"


def check_text(
    value: object,
    what: str,
    *,
    limit: int | None = MAX_COMMAND,
    allow_empty: bool = False,
    error: type[MmfError] = MmfError,
) -> str:
    """``value`` when ``text_problem`` finds nothing wrong, else one error line naming ``what``.

    Raises:
        MmfError: (or ``error``) ``the <what> <problem>``.
    """
    problem = text_problem(value, limit=limit, allow_empty=allow_empty)
    if problem is not None:
        raise error(f"the {what} {problem}")
    assert isinstance(value, str)
    return value


def strings_problem(data: Any) -> str | None:
    """The first string (key or value) of decoded JSON ``data`` that ``text_problem`` refuses, as
    ``<path>: <problem>``; None when every string is fine. Walks without recursion: depth costs nothing."""
    for path, value in _strings(data):
        problem = text_problem(value)
        if problem is not None:
            return f"{path}: the string {problem}" if path else f"the value {problem}"
    return None


def _strings(data: Any) -> Iterator[tuple[str, str]]:
    stack: list[tuple[str, Any]] = [("", data)]
    while stack:
        path, value = stack.pop()
        if isinstance(value, str):
            yield path, value
        elif isinstance(value, dict):
            for key, item in reversed(value.items()):
                if isinstance(key, str):
                    yield (f"{path}.(key)" if path else "(key)"), key
                stack.append((f"{path}.{key}" if path else str(key), item))
        elif isinstance(value, list):
            stack.extend((f"{path}.{i}" if path else str(i), item) for i, item in reversed(list(enumerate(value))))


def bytes_problem(raw: bytes) -> str | None:
    """Why ``raw`` is not UTF-8 text (naming the first bad byte and its column), or None."""
    try:
        raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        return f"is not UTF-8 text (byte 0x{raw[exc.start]:02x} at column {exc.start + 1})"
    return None


def argument_problem(argument: str) -> str | None:
    """Why a command-line argument cannot be read as text, or None.

    Python hands an undecodable byte of ``argv`` over as a lone surrogate (``surrogateescape``); it names the byte.
    """
    for index, char in enumerate(argument):
        code = ord(char)
        if 0xDC80 <= code <= 0xDCFF:
            return f"is not UTF-8 text (byte 0x{code - 0xDC00:02x} at character {index + 1})"
        if 0xD800 <= code <= 0xDFFF:
            return f"is not valid Unicode (a lone surrogate U+{code:04X} at character {index + 1})"
    return None


def _kind(value: object) -> str:
    names = {dict: "an object", list: "an array", bool: "a boolean", int: "a number", float: "a number"}
    return "null" if value is None else names.get(type(value), type(value).__name__)


__all__ = ["MAX_COMMAND", "argument_problem", "bytes_problem", "check_text", "strings_problem", "text_problem"]
