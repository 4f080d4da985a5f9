"""Test and development files as `mmf evaluate` and `mmf calibrate` read them: counted first, then read with
progress, every case's text checked where it enters.

A file over ``fileio.MAX_TEST_LINES`` lines is refused before anything loads (a count of its newlines takes a few
tens of milliseconds on a 46 MB file); a smaller one is read line by line behind a progress bar. Each line
is decoded (``fileio.parse_json``: its strings checked for lone surrogates and control characters), checked
as a case (``dataset.parse_case``), and its command and operator answers are held to the console's limit.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from mmframework.errors import DatasetError
from mmframework.fileio import MAX_TEST_LINES, check_line_count, parse_json, read_input_text
from mmframework.text import MAX_COMMAND, text_problem

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.dataset import Case

READ_PROGRESS_EVERY = 1000
"""Lines between two updates of the reading bar."""

Progress = Callable[[str, int, int], None]


def read_cases(
    path: Path,
    vehicle: Vehicle,
    *,
    what: str = "test file",
    progress: Progress | None = None,
    limit: int = MAX_TEST_LINES,
) -> list[Case]:
    """The cases of a test or development file (JSONL, ``docs/test-file-format.md``); blank lines are skipped.

    Args:
        path: The file.
        vehicle: The vehicle the cases are checked against (memory fields, tags: its plugin's extra operations
            too).
        what: What the file is, in messages.
        progress: Called as ``progress("reading", lines_done, lines)`` for a file of ``READ_PROGRESS_EVERY`` lines
            or more.
        limit: Most lines accepted (``fileio.check_line_count``).

    Raises:
        DatasetError: one line naming the file, the line and the field.
    """
    from mmframework.dataset.testfile import known_tags, parse_case

    total = check_line_count(path, what, limit=limit, error=DatasetError)
    text = read_input_text(path, what, error=DatasetError)
    tags = known_tags(vehicle)
    cases: list[Case] = []
    # A file read in a blink shows no bar: a bad line's error then stays the one line on stderr.
    shown = progress if total >= READ_PROGRESS_EVERY else None
    if shown is not None:
        shown("reading", 0, total)
    # JSON lines end at a newline only: a U+2028 inside a string is no line break (str.splitlines would split it).
    for number, line in enumerate(text.split("\n"), start=1):
        if line.strip():
            where = f"{path}:{number}"
            data = parse_json(line, str(path), what, line=number, error=DatasetError)
            case = parse_case(data, vehicle.spec, where=where, tags=tags)
            _check_operator_text(case, where)
            cases.append(case)
        if shown is not None and (number % READ_PROGRESS_EVERY == 0 or number == total):
            shown("reading", number, total)
    return cases


def _check_operator_text(case: Case, where: str) -> None:
    # What the operator says is held to the console's limit, so a 300 kB command is named as such, not as a
    # prompt template that grew too long.
    for name, value in (("command", case.command), ("clarification", case.clarification), ("repeat", case.repeat)):
        if value is None:
            continue
        problem = text_problem(value, limit=MAX_COMMAND)
        if problem is not None:
            raise DatasetError(f"{where}: {name}: {problem}")


__all__ = ["read_cases"]
