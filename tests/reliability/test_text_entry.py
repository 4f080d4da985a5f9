"""Text is checked once, where it enters: a bad line or argument gets one clear error and the session goes on.

The surfaces of issue 36 beside the console (tests/reliability/test_console_frames.py): the terminal chat of
`mmf run` (bytes on stdin), the command line (`mmf plan`), session scripts, and the library's own check.
The chat and scripts run on RAMI's really trained model, where a lone surrogate once reached the tokenizer.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from mmframework.manager.session_log import read_session_log
from mmframework.text import MAX_COMMAND, argument_problem, check_text, strings_problem, text_problem

from .conftest import assert_one_error_line, run_cli

VALID = "receive the waypoint and move to it"


@pytest.mark.parametrize(
    ("value", "problem"),
    [
        ("go \ud800 there", "lone surrogate U+D800 at character 4"),
        ("\udcff", "lone surrogate U+DCFF at character 1"),
        ("go \x1b[31m", "control character U+001B at character 4"),
        ("go\x00", "control character U+0000 at character 3"),
        ("go\r", "control character U+000D"),
        ("a\x7fb", "control character U+007F"),
        ("a\x85b", "control character U+0085"),  # C1: NEL
        ("x" * (MAX_COMMAND + 1), f"is {MAX_COMMAND + 1} characters long; at most {MAX_COMMAND} are allowed"),
        (42, "must be text, got a number"),
        (None, "must be text, got null"),
        ("   ", "is empty"),
    ],
)
def test_text_that_cannot_be_a_command_is_named_precisely(value: object, problem: str) -> None:
    with pytest.raises(Exception, match=r"^the command ") as refused:
        check_text(value, "command")
    assert problem in str(refused.value)


@pytest.mark.parametrize("value", ["go to the gate", "tab\tand\nnewline", "café, Grüße, 海, 🚤", "x" * MAX_COMMAND])
def test_operator_text_passes(value: str) -> None:
    assert text_problem(value, limit=MAX_COMMAND) is None
    assert check_text(value, "command") == value


def test_every_string_of_decoded_json_is_checked_keys_included_and_depth_costs_nothing() -> None:
    assert strings_problem({"a": [{"b": "ok"}, {"c\ud800": 1}]}) == (
        "a.1.(key): the string is not valid Unicode: a lone surrogate U+D800 at character 2"
    )
    assert strings_problem({"memory": {"x": ["fine", "bell\x07"]}}).startswith("memory.x.1: the string holds")  # type: ignore[union-attr]
    deep: object = "ok"
    for _ in range(100_000):
        deep = [deep]
    assert strings_problem(deep) is None


def test_an_argument_that_is_not_utf8_names_the_byte() -> None:
    assert argument_problem("go \udcff there") == "is not UTF-8 text (byte 0xff at character 4)"
    assert argument_problem("go there") is None


@pytest.mark.parametrize(
    ("command", "message"),
    [
        (
            "go \udcff\udcfe there",
            "argument 3 ('go \\udcff\\udcfe there') is not UTF-8 text (byte 0xff at character 4)",
        ),
        ("go \x1b[31m there", "the command holds the control character U+001B at character 4"),
        ("cross " * 50_000, f"the command is 300,000 characters long; at most {MAX_COMMAND} are allowed"),
        ("   ", "the command is empty"),
    ],
    ids=["not_utf8", "escape_sequence", "300_kb", "blank"],
)
def test_mmf_plan_refuses_bad_text_before_anything_loads(
    command: str, message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    # The vehicle does not exist: the refusal comes first, before the spec (let alone the model) loads.
    result = run_cli(capsys, "plan", "no_such_vehicle", command)
    assert_one_error_line(result, contains=message)
    assert "template" not in result.err


def _mmf(args: list[str], env: dict[str, str], stdin: bytes) -> subprocess.CompletedProcess[bytes]:
    return subprocess.run(
        [sys.executable, "-m", "mmframework", *args],
        input=stdin,
        env={**os.environ, **env},
        capture_output=True,
        timeout=600,
    )


def test_the_chat_refuses_bad_lines_and_runs_the_next_command(rami_cache: Path, tmp_path: Path) -> None:
    lines = [
        b"go \xff\xfe there",  # the issue's: `printf 'go \xff\xfe there\n' | mmf run ...`
        b"go \x1b[31m there",
        b"x" * (MAX_COMMAND + 100),
        b"\xed\xa0\x80 go",  # a surrogate encoded in UTF-8 form: not UTF-8 either
        VALID.encode(),
        b"/quit",
    ]
    ran = _mmf(
        ["run", "rami_poc", "--no-confidence", "--session-dir", str(tmp_path / "chat")],
        {"MMF_CACHE_DIR": str(rami_cache)},
        b"\n".join(lines) + b"\n",
    )
    out, err = ran.stdout.decode(), ran.stderr.decode()
    assert ran.returncode == 0, out + err
    assert "Traceback" not in out + err
    errors = [line for line in out.splitlines() if line.startswith("error:")]
    assert errors == [
        "error: input line 1 is not UTF-8 text (byte 0xff at column 4); it was ignored",
        "error: input line 2 holds the control character U+001B at character 4 (only tab and newline are allowed); "
        "it was ignored",
        f"error: input line 3 is {MAX_COMMAND + 100} characters long; at most {MAX_COMMAND} are allowed; "
        "it was ignored",
        "error: input line 4 is not UTF-8 text (byte 0xed at column 1); it was ignored",
    ]
    assert any(line.startswith("= ") for line in out.splitlines())  # the valid command was served to the end
    logged = read_session_log(tmp_path / "chat" / "session.jsonl")
    assert [e["text"] for e in logged if e["kind"] == "command"] == [VALID]
    assert any(e["kind"] == "plan" and e["command"] == VALID for e in logged)


SCRIPT = """name: one command
default_answer: "no"
steps:
  - command: {command}
"""


@pytest.mark.parametrize(
    ("command", "message"),
    [
        # YAML itself refuses a lone surrogate escape: one line with the file and line, before the session
        ('"\\ud800 go"', "bad.yaml:4: YAML syntax error: found invalid Unicode character escape code"),
        ('"go \\e[2J"', "steps.0.command: the command holds the control character U+001B"),
        ("x" * 600, f"steps.0.command: the command is 600 characters long; at most {MAX_COMMAND} are allowed"),
    ],
    ids=["lone_surrogate", "escape_sequence", "too_long"],
)
def test_a_refused_script_leaves_the_session_to_the_next_script(
    command: str,
    message: str,
    rami_cache: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    monkeypatch.setenv("MMF_CACHE_DIR", str(rami_cache))
    bad, good = tmp_path / "bad.yaml", tmp_path / "good.yaml"
    bad.write_text(SCRIPT.format(command=command), encoding="utf-8")
    good.write_text(SCRIPT.format(command=VALID), encoding="utf-8")
    session = ["--session-dir", str(tmp_path / "session"), "--no-confidence"]
    assert_one_error_line(run_cli(capsys, "run", "rami_poc", "--script", str(bad), *session), contains=message)
    assert not (tmp_path / "session" / "session.jsonl").exists()  # refused before the session began
    result = run_cli(capsys, "run", "rami_poc", "--script", str(good), *session)
    assert result.code == 0, result.err
    report = json.loads((tmp_path / "session" / "report.json").read_text(encoding="utf-8"))
    assert report["commands_sent"] == 1 and report["commands"][0]["command"] == VALID
