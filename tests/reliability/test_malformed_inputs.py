"""A corpus of malformed non-spec inputs, each given to the CLI command that reads it.

Every case must end with exit code 1 (or 2), exactly one line on stderr, no traceback, within a time bound
(a FIFO or /dev/zero must not hang a command), and with nothing changed outside the command's output paths.
The commands run in-process through ``mmframework.cli.main``; an alarm bounds each one.
"""

from __future__ import annotations

import json
import os
import signal
import struct
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from types import FrameType

import pytest

from mmframework.testing.components import missing_component

from .conftest import FIXTURE_BAGS, assert_one_error_line, run_cli, snapshot

TIME_BOUND_S = 60  # generous: the slowest case takes about a second; a hang never ends
HUGE = 65 * 1024 * 1024  # over the 64 MiB input limit (written sparse: no disk used)

GOOD_CASE = {
    "command": "cross the gate",
    "memory": {"buoys_found": 1},
    "expected": ["find yellow buoy", "pass through"],
}


@dataclass(frozen=True)
class Reader:
    """A command that reads one kind of input: its arguments around the input path, and what it may write."""

    args: tuple[str, ...]
    outputs: tuple[str, ...] = ()
    file_name: str = "input"
    in_folder: str | None = None  # the input is a file inside this folder, and the folder is what is given

    def command(self, given: str) -> list[str]:
        return [given if a == "{}" else a for a in self.args]


READERS = {
    "test": Reader(("evaluate", "toy_gate", "--test-file", "{}", "--no-confidence", "--out", "reports"), ("reports",)),
    "dev": Reader(("calibrate", "toy_gate", "--dev", "{}")),  # a development file: read as a test file is
    "memory": Reader(("plan", "toy_gate", "cross the gate", "--memory", "{}")),
    "script": Reader(("run", "rami_poc", "--script", "{}", "--session-dir", "sessions"), ("sessions",)),
    "state": Reader(("run", "toy_gate", "--resume", "--session-dir", "{}"), file_name="state.json", in_folder="held"),
    "bag": Reader(("ingest-bag", "{}"), file_name="input.bag"),
    "report": Reader(("suggest-examples", "toy_gate", "--from-report", "{}", "--out", "s.yaml"), ("s.yaml",)),
    "session_log": Reader(("suggest-examples", "toy_gate", "--from-session", "{}", "--out", "s.yaml"), ("s.yaml",)),
}

Maker = Callable[[Path], object]  # writes (or makes) the input at the given path


def _text(text: str) -> Maker:
    return lambda path: path.write_text(text, encoding="utf-8")


def _bytes(data: bytes) -> Maker:
    return lambda path: path.write_bytes(data)


def _fifo(path: Path) -> None:
    os.mkfifo(path)


def _dev_zero(path: Path) -> None:
    path.symlink_to("/dev/zero")


def _loop(path: Path) -> None:
    path.symlink_to(path.name)


def _dangling(path: Path) -> None:
    path.symlink_to(path.with_name("nowhere"))


def _folder(path: Path) -> None:
    path.mkdir()


def _huge(path: Path) -> None:
    with path.open("wb") as handle:
        handle.truncate(HUGE)


def _deep_json(path: Path) -> None:
    path.write_text("[" * 100_000 + "]" * 100_000)


def _fixture_bag(name: str, edit: Callable[[bytes], bytes]) -> Maker:
    def make(path: Path) -> None:
        source = FIXTURE_BAGS / name
        if not source.is_file():
            # shared/ lies beside every CI clone: there a missing fixture is a broken checkout, not a skip.
            missing_component(f"fixture bag {source} not found", install="shared/fixtures/bags beside the checkout")
        path.write_bytes(edit(source.read_bytes()))

    return make


def _ros1_huge_chunk(data: bytes) -> bytes:
    # The first record after the magic line and the 4096-byte bag header is a chunk: its header length is
    # followed by the header, then the data length, which claims almost 4 GiB here.
    start = data.index(b"\n") + 1
    header_len = struct.unpack_from("<I", data, start)[0]
    header_len2_at = start + 4 + header_len  # the bag header record's data length
    chunk_at = header_len2_at + 4 + struct.unpack_from("<I", data, header_len2_at)[0]
    chunk_header_len = struct.unpack_from("<I", data, chunk_at)[0]
    data_len_at = chunk_at + 4 + chunk_header_len
    return data[:data_len_at] + struct.pack("<I", 0xFFFFFFF0) + data[data_len_at + 4 :]


PATH_CASES: dict[str, Maker] = {
    "fifo": _fifo,
    "dev_zero": _dev_zero,
    "symlink_loop": _loop,
    "dangling_symlink": _dangling,
    "missing": lambda path: None,
}

CONTENT_CASES: list[tuple[str, str, Maker]] = [
    # test files
    ("test", "not_utf8", _bytes(b'{"command": "caf\xe9"}\n')),
    ("test", "deep_nesting", _deep_json),
    ("test", "not_json", _text("{command: cross}\n")),
    ("test", "array_line", _text("[1, 2, 3]\n")),
    ("test", "unknown_tag", _text(json.dumps({**GOOD_CASE, "expected": ["teleport"]}) + "\n")),
    ("test", "missing_expected", _text(json.dumps({"command": "cross the gate"}) + "\n")),
    ("test", "unknown_memory_field", _text(json.dumps({**GOOD_CASE, "memory": {"warp": 1}}) + "\n")),
    ("test", "ten_mb_tag", _text(json.dumps({**GOOD_CASE, "expected": ["x" * 10_000_000]}) + "\n")),
    ("test", "nul_bytes", _bytes(b"\x00" * 64)),
    ("test", "bad_prompt_type", _text(json.dumps({**GOOD_CASE, "prompt_type": "telepathy"}) + "\n")),
    ("test", "huge", _huge),
    ("test", "folder", _folder),
    # text checked where it enters (issue 36): JSON escapes that decode to a lone surrogate or a control character
    ("test", "lone_surrogate_command", _text('{"command": "\\ud800 go", "expected": ["pass through"]}\n')),
    ("test", "lone_surrogate_key", _text('{"command": "go", "expected": ["pass through"], "\\udcff": 1}\n')),
    ("test", "escape_sequence_command", _text('{"command": "go \\u001b[31m", "expected": ["pass through"]}\n')),
    ("test", "nul_in_tag", _text('{"command": "go", "expected": ["pass\\u0000through"]}\n')),
    ("test", "command_300_kb", _text(json.dumps({**GOOD_CASE, "command": "cross " * 50_000}) + "\n")),
    ("test", "huge_integer", _text('{"command": "go", "expected": ["pass through"], "n": ' + "9" * 5000 + "}\n")),
    # development files (issue 36: a TypeError or a UnicodeEncodeError there, as in a test file)
    ("dev", "not_utf8", _bytes(b'{"command": "caf\xe9", "expected": ["pass through"]}\n')),
    ("dev", "lone_surrogate_command", _text('{"command": "\\ud800 go", "expected": ["pass through"]}\n')),
    ("dev", "escape_sequence_command", _text('{"command": "go \\u001b[31m", "expected": ["pass through"]}\n')),
    ("dev", "command_300_kb", _text(json.dumps({**GOOD_CASE, "command": "cross " * 50_000}) + "\n")),
    ("dev", "unknown_tag", _text(json.dumps({**GOOD_CASE, "expected": ["teleport"]}) + "\n")),
    # memory files
    ("memory", "not_utf8", _bytes(b'{"buoys_found": "\xff"}')),
    ("memory", "deep_nesting", _deep_json),
    ("memory", "top_level_list", _text("[1, 2]")),
    ("memory", "not_json", _text("buoys_found = 2")),
    ("memory", "empty", _text("")),
    ("memory", "unknown_field", _text(json.dumps({"warp_drive": True}))),
    ("memory", "ten_mb_field_name", _text(json.dumps({"b" * 10_000_000: 1}))),
    ("memory", "wrong_type", _text(json.dumps({"buoys_found": "many"}))),
    ("memory", "huge", _huge),
    ("memory", "folder", _folder),
    ("memory", "lone_surrogate_field", _text('{"\\ud800": 1}')),
    ("memory", "control_character_field", _text('{"buoys\\u0007found": 1}')),
    # session scripts
    ("script", "not_utf8", _bytes(b"steps:\n  - say: caf\xe9\n")),
    ("script", "not_a_mapping", _text("- just\n- a list\n")),
    ("script", "unknown_key", _text("teleport: now\n")),
    ("script", "bad_yaml", _text("steps: [unclosed\n")),
    ("script", "huge", _huge),
    ("script", "folder", _folder),
    ("script", "lone_surrogate_command", _text('name: s\nsteps:\n  - command: "\\ud800 go"\n')),
    ("script", "bell_in_command", _text('name: s\nsteps:\n  - command: "go \\a to the gate"\n')),
    ("script", "escape_in_answer", _text('name: s\nsteps:\n  - command: go\n    answers: ["\\e[2J yes"]\n')),
    ("script", "command_300_kb", _text("name: s\nsteps:\n  - command: " + "go " * 100_000 + "\n")),
    ("script", "empty_command", _text('name: s\nsteps:\n  - command: "  "\n')),
    ("script", "another_vehicle", _text("name: s\nvehicle: zeno_ros\nsteps:\n  - command: go to the goal\n")),
    # state files
    ("state", "not_json", _text("{memory")),
    ("state", "top_level_list", _text("[]")),
    ("state", "missing_keys", _text(json.dumps({"memory": {}}))),
    ("state", "wrong_types", _text(json.dumps({"memory": "x", "completed": 3, "pending": [{"tag": 1}]}))),
    ("state", "not_utf8", _bytes(b'{"memory": "\xfe"}')),
    ("state", "deep_nesting", _deep_json),
    ("state", "huge", _huge),
    ("state", "pending_strings", _text(json.dumps({"memory": {}, "completed": [], "pending": ["cross the gate"]}))),
    ("state", "pending_tag_number", _text(json.dumps({"memory": {}, "completed": [], "pending": [{"tag": 3}]}))),
    ("state", "completed_numbers", _text(json.dumps({"memory": {}, "completed": [1, 2], "pending": []}))),
    ("state", "memory_list", _text(json.dumps({"memory": [], "completed": [], "pending": []}))),
    (
        "state",
        "pending_lone_surrogate",
        _text('{"memory": {}, "completed": [], "pending": [{"tag": "pass through", "command": "\\ud800"}]}'),
    ),
    (
        "state",
        "pending_command_300_kb",
        _text(json.dumps({"memory": {}, "completed": [], "pending": [{"tag": "t", "command": "x" * 300_000}]})),
    ),
    (
        "state",
        "memory_surrogate_value",
        _text('{"memory": {"buoys_found": "\\udfff"}, "completed": [], "pending": []}'),
    ),
    # bags
    ("bag", "empty", _bytes(b"")),
    ("bag", "text", _text("not a bag at all\n")),
    ("bag", "ros1_huge_chunk", _fixture_bag("ros1/embag_test_2.bag", _ros1_huge_chunk)),
    ("bag", "ros1_cut", _fixture_bag("ros1/embag_test_2.bag", lambda d: d[: len(d) // 2])),
    ("bag", "ros1_bad_utf8", _fixture_bag("ros1/example-unsorted-chunks.bag", lambda d: d[:20] + b"\xf5" + d[21:])),
    # reports and session logs
    ("report", "not_json", _text("{results")),
    ("report", "no_results", _text(json.dumps({"vehicle": "toy_gate"}))),
    ("report", "not_utf8", _bytes(b'{"results": ["\xff"]}')),
    ("report", "deep_nesting", _deep_json),
    ("report", "huge", _huge),
    ("report", "lone_surrogate", _text('{"results": [{"command": "\\ud800"}]}')),
    ("session_log", "not_utf8", _bytes(b'{"kind": "plan", "command": "\xff"}\n')),
    ("session_log", "huge", _huge),
]

MCAP_CASES: list[tuple[str, Callable[[bytes], bytes]]] = [
    ("mcap_cut_to_8_bytes", lambda d: d[:8]),
    ("mcap_cut_in_half", lambda d: d[: len(d) // 2]),
    ("mcap_bad_magic", lambda d: b"XXXXXXXX" + d[8:]),
]


def _all_cases() -> Iterator[tuple[str, str, Maker, str]]:
    for kind in READERS:
        for name, maker in PATH_CASES.items():
            yield kind, name, maker, READERS[kind].file_name
    for kind, name, maker in CONTENT_CASES:
        yield kind, name, maker, READERS[kind].file_name
    for name, edit in MCAP_CASES:
        yield "bag", name, _fixture_bag("ros2/talker_mcap/talker.mcap", edit), "input.mcap"


CASES = list(_all_cases())


class Hang(BaseException):
    """Raised by the alarm: not an Exception, so main() cannot swallow it."""


def test_the_corpus_is_large_enough() -> None:
    assert len(CASES) >= 50


@pytest.mark.parametrize(("kind", "name", "maker", "file_name"), CASES, ids=[f"{c[0]}-{c[1]}" for c in CASES])
def test_malformed_input_gives_one_error_line(
    kind: str,
    name: str,
    maker: Maker,
    file_name: str,
    toy_model: dict[str, str],
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    for key, value in toy_model.items():
        monkeypatch.setenv(key, value)
    monkeypatch.chdir(tmp_path)
    reader = READERS[kind]
    if reader.in_folder is not None:
        (tmp_path / reader.in_folder).mkdir()
        target = tmp_path / reader.in_folder / file_name
        given = reader.in_folder
        outputs = (*reader.outputs, reader.in_folder)  # the session folder gets its lock file
    else:
        target = tmp_path / file_name
        given = file_name
        outputs = reader.outputs
    maker(target)
    before = snapshot(tmp_path)

    def hang(signum: int, frame: FrameType | None) -> None:
        raise Hang(f"mmf {' '.join(reader.command(given))} ran past {TIME_BOUND_S} s")

    previous = signal.signal(signal.SIGALRM, hang)
    signal.alarm(TIME_BOUND_S)
    try:
        result = run_cli(capsys, *reader.command(given))
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    assert_one_error_line(result)
    after = snapshot(tmp_path)
    changed = {p for p in before.keys() | after.keys() if before.get(p) != after.get(p)}
    stray = {p for p in changed if not any(p == o or p.startswith(o + "/") for o in outputs)}
    assert not stray, stray
    for output in reader.outputs:  # an output written despite the error would be a half-done run
        assert not (tmp_path / output).is_file()
    if reader.in_folder is not None:
        assert (target.exists() or target.is_symlink()) == (name != "missing")  # the input is left as it was
