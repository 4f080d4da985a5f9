"""The smaller findings of issue 36 (section 7), one test each: every message names what is wrong and where.

The corrupt manifest is in test_owned_outputs.py (``test_build_dataset_says_what_is_wrong_with_a_manifest``).
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
from pathlib import Path

import httpx
import pytest

from mmframework.text import MAX_COMMAND
from mmframework.web.server import is_loopback

from .conftest import assert_one_error_line, run_cli

GOOD_CASE = {
    "command": "cross the gate",
    "memory": {"buoys_found": 1},
    "expected": ["find yellow buoy", "pass through"],
}
LONG_COMMAND = "cross the gate " * 20_000  # 300 kB


def test_a_300_kb_command_is_named_with_its_limit_not_blamed_on_the_template(
    toy_model: dict[str, str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    for key, value in toy_model.items():
        monkeypatch.setenv(key, value)
    limit = f"is {len(LONG_COMMAND):,} characters long; at most {MAX_COMMAND} are allowed"
    planned = run_cli(capsys, "plan", "toy_gate", LONG_COMMAND)
    assert_one_error_line(planned, contains=f"the command {limit}")
    cases = tmp_path / "cases.jsonl"
    cases.write_text(json.dumps(GOOD_CASE) + "\n" + json.dumps({**GOOD_CASE, "command": LONG_COMMAND}) + "\n")
    evaluated = run_cli(capsys, "evaluate", "toy_gate", "--test-file", str(cases), "--out", str(tmp_path / "r"))
    assert_one_error_line(evaluated, contains=f"{cases}:2: command: {limit}")
    for result in (planned, evaluated):
        assert ".j2" not in result.err and "template" not in result.err


@pytest.mark.parametrize("bind", ["127.0.0.1", "127.0.0.2", "localhost", "::1", "[::1]"])
def test_loopback_addresses_and_names_are_loopback(bind: str) -> None:
    assert is_loopback(bind)


@pytest.mark.parametrize("bind", ["0.0.0.0", "::", "192.0.2.1", "2001:db8::1", "name.invalid"])
def test_other_addresses_are_not(bind: str) -> None:
    assert not is_loopback(bind)


@pytest.mark.parametrize("bind", ["localhost", "::1", "[::1]"])  # the last as a URL writes it
def test_mmf_serve_on_a_loopback_name_does_not_warn(rami_cache: Path, tmp_path: Path, bind: str) -> None:
    env = {**os.environ, "MMF_CACHE_DIR": str(rami_cache)}
    args = [*_MMF, "serve", "rami_poc", "--port", "0", "--host", bind, "--session-dir", str(tmp_path)]
    process = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    lines: list[str] = []
    try:
        assert process.stdout is not None
        for line in process.stdout:
            lines.append(line)
            if "?token=" in line:
                break
        url = lines[-1].strip()
        shown = "[::1]" if ":" in bind else bind
        assert re.fullmatch(rf"http://{re.escape(shown)}:\d+/\?token=[A-Za-z0-9_-]{{40,}}", url), lines
        assert not any("WARNING" in line for line in lines), lines
        # localhost may resolve to ::1 first, where an IPv4 socket does not listen: ask its IPv4 address.
        assert httpx.get(url.replace("localhost", "127.0.0.1"), timeout=10).status_code == 200
    finally:
        process.send_signal(signal.SIGINT)
        rest = process.communicate(timeout=30)[0]
    assert process.returncode == 130 and "Traceback" not in rest


_MMF = [sys.executable, "-m", "mmframework"]


def test_a_script_for_another_vehicle_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    script = tmp_path / "zeno.yaml"
    script.write_text("name: zeno's\nvehicle: zeno_ros\nsteps:\n  - command: go to the goal\n", encoding="utf-8")
    result = run_cli(capsys, "run", "rami_poc", "--script", str(script), "--session-dir", str(tmp_path / "s"))
    assert_one_error_line(result, contains=f"{script}:2: vehicle: the script is written for 'zeno_ros', not 'rami_poc'")
    assert not (tmp_path / "s" / "session.jsonl").exists()


@pytest.mark.parametrize("port", ["70000", "65536", "-1"])
def test_a_port_out_of_range_is_one_line_before_anything_loads(
    port: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # No such vehicle: the port is refused first, before the spec (and the model) load.
    result = run_cli(capsys, "serve", "no_such_vehicle", "--port", port, "--session-dir", str(tmp_path))
    assert_one_error_line(result, contains=f"--port {port}: a TCP port is 0 to 65535")
    assert "OverflowError" not in result.err


@pytest.mark.parametrize(
    ("pending", "message"),
    [
        (["cross the gate"], "pending.0: must be an object with tag and command, got a string"),
        ([{"tag": 3, "command": "cross"}], "pending.0.tag: the tag must be text, got a number"),
        ([{"tag": "pass through"}], "pending.0.command: missing"),
        ([{"tag": "pass through", "command": "go", "params": []}], "pending.0.params: must be an object"),
        ({"tag": "pass through"}, "pending: must be an array of queued tasks, got an object"),
    ],
)
def test_a_resumed_state_with_a_wrong_type_in_pending_names_the_field(
    pending: object,
    message: str,
    toy_model: dict[str, str],
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    for key, value in toy_model.items():
        monkeypatch.setenv(key, value)
    (tmp_path / "s").mkdir()
    state = tmp_path / "s" / "state.json"
    state.write_text(json.dumps({"memory": {}, "completed": [], "pending": pending}), encoding="utf-8")
    result = run_cli(capsys, "run", "toy_gate", "--resume", "--session-dir", str(tmp_path / "s"))
    assert_one_error_line(result, contains=f"{state}: {message}")
    assert "string indices" not in result.err
