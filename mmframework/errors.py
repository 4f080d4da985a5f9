"""The one error root of mmframework; the CLI turns it into one readable line."""

from __future__ import annotations

import re

QUOTE_LIMIT = 200
"""The most characters of an offending value an error message quotes."""


def quote(value: object, limit: int = QUOTE_LIMIT) -> str:
    """``repr(value)`` cut to about ``limit`` characters, saying how long it was: a 10 MB name stays one short line.

    Use it wherever an error quotes a value the user gave (a name, a field, a line of a file).
    """
    text = value if isinstance(value, str) else repr(value)
    if len(text) <= limit:
        return repr(text) if isinstance(value, str) else text
    head = repr(text[:limit]) if isinstance(value, str) else text[:limit]
    return f"{head}... ({len(text):,} characters)"


def shorten(text: str, limit: int = QUOTE_LIMIT) -> str:
    """``text`` cut to ``limit`` characters with a note of its length, every long value in it cut first.

    A quoted value or an unbroken run of more than ``QUOTE_LIMIT`` characters inside ``text`` is cut to
    ``QUOTE_LIMIT`` before the whole is cut, so a message quoting a 10 MB name stays one short line that
    still says what comes after the name.
    """
    length = len(text)
    if length >= QUOTE_LIMIT + _SLACK:
        text = _LONG_QUOTED.sub(lambda m: f"{m[1]}{m[2]}...{m[1]} ({len(m[2]) + len(m[3]):,} characters)", text)
        text = _LONG_WORD.sub(lambda m: f"{m[1]}... ({len(m[0]):,} characters)", text)
    return text if len(text) <= limit else f"{text[:limit]}... ({length:,} characters)"


# Values only a little over the limit are kept whole: cutting them would save less than the note adds.
_SLACK = 20
_LONG_QUOTED = re.compile(rf"(['\"])([^'\"\n]{{{QUOTE_LIMIT}}})([^'\"\n]{{{_SLACK},}})\1")
_LONG_WORD = re.compile(rf"([^\s'\"]{{{QUOTE_LIMIT}}})[^\s'\"]{{{_SLACK},}}")


class MmfError(Exception):
    """Base of every error the CLI reports as one line with exit code 1."""


class SpecError(MmfError):
    """A vehicle spec that does not load or validate.

    The message reads like ``vehicle.yaml:42: operations.2.subtree: unknown subtree``.
    """

    def __init__(
        self,
        message: str,
        *,
        file: str | None = None,
        line: int | None = None,
        field: str | None = None,
        hint: str | None = None,
    ) -> None:
        self.file = file
        self.line = line
        self.field = field
        self.hint = hint
        self.reason = message
        super().__init__(self._format())

    def _format(self) -> str:
        where = ""
        if self.file:
            where = shorten(self.file, 300) + (f":{self.line}" if self.line else "") + ": "
        field = f"{shorten(self.field, 200)}: " if self.field else ""
        hint = f" (hint: {shorten(self.hint, 300)})" if self.hint else ""
        return f"{where}{field}{shorten(self.reason, 1000)}{hint}"


class PluginError(MmfError):
    """A plugin that does not load, or two plugins that register the same name."""


class DatasetError(MmfError):
    """A dataset or external test file that cannot be built or read."""
