"""The one error root of mmframework; the CLI turns it into one readable line."""

from __future__ import annotations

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
            where = self.file + (f":{self.line}" if self.line else "") + ": "
        field = f"{self.field}: " if self.field else ""
        hint = f" (hint: {self.hint})" if self.hint else ""
        return f"{where}{field}{self.reason}{hint}"


class PluginError(MmfError):
    """A plugin that does not load, or two plugins that register the same name."""


class DatasetError(MmfError):
    """A dataset or external test file that cannot be built or read."""
