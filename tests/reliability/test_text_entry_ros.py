"""The chat of `mmf run zeno_ros --ros` against a live vehicle side: a bad line is refused where it enters and the
next command runs on the vehicle over a real roscore (the link's internals are the link tests' business)."""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

LINK_TESTS = Path(__file__).resolve().parents[1] / "link"
sys.path.insert(0, str(LINK_TESTS))

from ros_graph import RosGraph, require_ros, stop_process  # noqa: E402

from mmframework.manager.session_log import read_session_log  # noqa: E402

DRIVER = LINK_TESTS / "session_driver.py"  # the real manager on the rule model; `chat` reads stdin


@pytest.fixture(scope="module")
def ros_graph(tmp_path_factory: pytest.TempPathFactory) -> Iterator[RosGraph]:
    require_ros()
    graph = RosGraph(Path(tmp_path_factory.mktemp("ros_home")))
    try:
        graph.start_master()
        yield graph
    finally:
        graph.stop_all()


def test_the_chat_over_ros_refuses_bad_lines_and_the_next_command_runs_on_the_vehicle(
    ros_graph: RosGraph, tmp_path: Path
) -> None:
    vehicle = ros_graph.start_vehicle("--speed", "0", name="vehicle-text")
    chat = subprocess.Popen(
        [sys.executable, str(DRIVER), str(tmp_path / "chat"), "chat"],
        env=ros_graph.env,
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        start_new_session=True,
    )
    seen: list[str] = []
    try:
        assert chat.stdin is not None and chat.stdout is not None
        chat.stdin.write(b"go \xff\xfe there\ngo \x1b[2J to the goal\ngo to the goal received from the UAV\n")
        chat.stdin.flush()
        for raw in chat.stdout:
            seen.append(raw.decode("utf-8", "replace").rstrip())
            if "< go to received goal:" in seen[-1]:
                break
        chat.stdin.write(b"/quit\n")
        chat.stdin.close()
        assert chat.wait(60) == 0, seen
        seen += chat.stdout.read().decode("utf-8", "replace").splitlines()
    finally:
        stop_process(chat)  # type: ignore[arg-type]
        if chat.stdout is not None:
            chat.stdout.close()
        stop_process(vehicle)
    # stderr and stdout share the pipe: a banner written between an error and its newline may join its line.
    output = "\n".join(seen)
    assert "error: input line 1 is not UTF-8 text (byte 0xff at column 4); it was ignored" in output
    assert "error: input line 2 holds the control character U+001B" in output
    assert "< go to received goal: SUCCESS" in seen, seen
    assert not any("Traceback" in line for line in seen)
    logged = read_session_log(tmp_path / "chat" / "session.jsonl")
    assert [e["text"] for e in logged if e["kind"] == "command"] == ["go to the goal received from the UAV"]
