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
    """``text`` cut to ``limit`` characters with a note of its length (for messages quoting a value unquoted)."""
    return text if len(text) <= limit else f"{text[:limit]}... ({len(text):,} characters)"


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
            where = _clip_spec_text(self.file, 300) + (f":{self.line}" if self.line else "") + ": "
        field = f"{_clip_spec_text(self.field, 200)}: " if self.field else ""
        hint = f" (hint: {_clip_spec_text(self.hint, 300)})" if self.hint else ""
        return f"{where}{field}{_clip_spec_text(self.reason, 1000)}{hint}"


class PluginError(MmfError):
    """A plugin that does not load, or two plugins that register the same name."""


class DatasetError(MmfError):
    """A dataset or external test file that cannot be built or read."""


# A quoted value in a spec error: a 10 MB vehicle.name must still give a short line.
_LONG_QUOTED = re.compile(r"(['\"])([^'\"\n]{200})([^'\"\n]{20,})\1")
_LONG_WORD = re.compile(r"([^\s'\"]{200})[^\s'\"]{20,}")


def _clip_spec_text(text: str, limit: int) -> str:
    """``text`` with every quoted value cut to 200 characters, then cut to ``limit`` characters."""
    text = _LONG_QUOTED.sub(lambda m: f"{m[1]}{m[2]}...{m[1]} ({len(m[2]) + len(m[3]):,} characters)", text)
    text = _LONG_WORD.sub(lambda m: f"{m[1]}... ({len(m[0]):,} characters)", text)
    return text if len(text) <= limit else f"{text[:limit]}... ({len(text):,} characters)"
