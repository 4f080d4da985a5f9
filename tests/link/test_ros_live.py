"""The live ROS 1 link against a real roscore: both sides as separate processes (`mmf vehicle`, `mmf send`)."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

from ros_graph import MMF, RosGraph, free_port, stop_process

from mmframework.manager.session_log import read_session_log

GOALS = ["go to NW goal", "go to SE goal"]


def _lines(text: str) -> list[str]:
    return [line.strip() for line in text.splitlines()]


def _texts(out: str) -> list[str]:
    """The logged texts, without the mission numbers (the vehicle numbers every mission it ever ran)."""
    found = [m.group(1) for line in _lines(out) if (m := re.match(r"\[.*?\] \w+\s+.*?: (.*)$", line))]
    return [re.sub(r"^Mission \d+ started", "Mission N started", t) for t in found]


def test_send_over_ros_serves_what_the_in_process_run_serves(ros_graph: RosGraph) -> None:
    vehicle = ros_graph.start_vehicle("--speed", "0")
    try:
        tags = [*GOALS, "map buoy area B", "make move B"]
        live = ros_graph.mmf("send", "zeno_ros", "--ros", *tags)
        local = ros_graph.mmf("send", "zeno_ros", *tags)
        assert live.returncode == local.returncode == 0, live.stdout + live.stderr
        outcomes = [line[3:].split(",")[0].split(" ")[0] for line in _lines(live.stdout) if line.startswith("-> ")]
        assert outcomes == ["SUCCESS"] * 6  # make move B expands to its three colours
        memory = [line for line in _lines(live.stdout) if line.startswith("memory ")]
        assert memory == [line for line in _lines(local.stdout) if line.startswith("memory ")]
        assert "memory buoys_found: none" not in memory
        assert live.stdout.count("ms after sending") == 6
        assert not re.search(r"\[\s*-\d", live.stdout)  # stamps count from each mission's first event (issue 40)
        # The vehicle's own lines came over /rosout under its node names, as the in-process run prints them.
        assert _texts(live.stdout) == _texts(local.stdout)
    finally:
        stop_process(vehicle)


def test_second_manager_is_refused_and_ctrl_c_stops_the_vehicle(ros_graph: RosGraph) -> None:
    vehicle = ros_graph.start_vehicle("--speed", "2", name="vehicle-stop")
    try:
        manager = ros_graph.spawn([*MMF, "send", "zeno_ros", "--ros", "map buoy area A"], "manager-stop.log")
        log = ros_graph.home / "manager-stop.log"
        time.sleep(3.0)
        second = ros_graph.mmf("send", "zeno_ros", "--ros", "go to NW goal", timeout=60)
        assert second.returncode == 1 and "Traceback" not in second.stderr
        assert "another manager already drives this vehicle" in second.stderr
        os.killpg(manager.pid, signal.SIGINT)
        assert manager.wait(30) == 1
        assert "-> ABORTED" in log.read_text()
        after = ros_graph.mmf("send", "zeno_ros", "--ros", "go to NW goal", timeout=60)
        assert after.returncode == 0, after.stdout + after.stderr
    finally:
        stop_process(vehicle)


def test_no_master_is_one_line_naming_ros_master_uri(ros_graph: RosGraph) -> None:
    env_uri = f"http://127.0.0.1:{free_port()}"
    graph = RosGraph(ros_graph.home)
    graph.env["ROS_MASTER_URI"] = env_uri
    result = graph.mmf("send", "zeno_ros", "--ros", "go to NW goal", timeout=30)
    assert result.returncode == 1
    assert "Traceback" not in result.stderr
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and "ROS_MASTER_URI" in lines[0] and env_uri in lines[0], result.stderr
    vehicle = graph.mmf("vehicle", "zeno_ros", "--ros", timeout=30)
    assert vehicle.returncode == 1 and "ROS_MASTER_URI" in vehicle.stderr and "Traceback" not in vehicle.stderr


def test_vehicle_killed_mid_mission_then_restarted(ros_graph: RosGraph) -> None:
    vehicle = ros_graph.start_vehicle("--speed", "4", name="vehicle-killed")
    manager = ros_graph.spawn(
        [*MMF, "send", "zeno_ros", "--ros", "go to NW goal", "map buoy area A"],
        "manager-killed.log",
    )
    log = ros_graph.home / "manager-killed.log"
    deadline = time.monotonic() + 60
    while "== map buoy area A" not in log.read_text() and time.monotonic() < deadline:
        time.sleep(0.1)
    time.sleep(1.0)
    stop_process(vehicle, signal.SIGKILL)
    killed_at = time.monotonic()
    assert manager.wait(30) == 1
    waited = time.monotonic() - killed_at
    out = log.read_text()
    assert "Link to the vehicle lost: nothing on /odom for 3.0 s" in out
    assert "go to NW goal: SUCCESS" not in out and "completed_missions: go to NW goal" in out  # memory kept
    assert waited < 20  # the declared 3 s timeout, not a hang
    restarted = ros_graph.start_vehicle("--speed", "0", name="vehicle-restarted")
    try:
        again = ros_graph.mmf("send", "zeno_ros", "--ros", "go to SE goal")
        assert again.returncode == 0, again.stdout + again.stderr
        assert "-> SUCCESS" in again.stdout
    finally:
        stop_process(restarted)


def test_chat_over_ros_runs_a_request_and_stop_aborts_it(ros_graph: RosGraph, tmp_path: Path) -> None:
    # The terminal chat of `mmf run zeno_ros --ros`, on the rule model: a request runs on the live vehicle,
    # and the operator's "stop" reaches it as the link's stop message while the survey is under way.
    vehicle = ros_graph.start_vehicle("--speed", "2", name="vehicle-chat")
    driver = Path(__file__).parent / "session_driver.py"
    chat = subprocess.Popen(
        [sys.executable, str(driver), str(tmp_path / "chat"), "chat"],
        env=ros_graph.env,
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,
    )
    try:
        assert chat.stdin is not None and chat.stdout is not None
        seen: list[str] = []

        def read_until(text: str) -> None:
            assert chat.stdout is not None
            for line in chat.stdout:
                seen.append(line.rstrip())
                if text in line:
                    return
            raise AssertionError(f"chat ended before {text!r}: {seen}")

        chat.stdin.write("go to the goal received from the UAV\n")
        chat.stdin.flush()
        read_until("< go to received goal: SUCCESS")
        chat.stdin.write("survey the north-east quadrant\n")
        chat.stdin.flush()
        read_until("> NE quadrant survey ...")
        time.sleep(1.0)
        chat.stdin.write("stop\n")
        chat.stdin.flush()
        read_until("< NE quadrant survey: ABORTED")
        chat.stdin.write("/quit\n")
        chat.stdin.close()
        assert chat.wait(60) == 0, seen
    finally:
        stop_process(chat)  # type: ignore[arg-type]
        for pipe in (chat.stdin, chat.stdout):
            if pipe is not None and not pipe.closed:
                pipe.close()
        stop_process(vehicle)
    state = json.loads((tmp_path / "chat" / "state.json").read_text())
    assert state["memory"]["completed_missions"] == ["go to received goal"]
    results = [e for e in read_session_log(tmp_path / "chat" / "session.jsonl") if e["kind"] == "task_result"]
    survey = results[-1]
    assert (survey["tag"], survey["status"]) == ("NE quadrant survey", "ABORTED")
    # The vehicle side itself stopped: its BT manager's /rosout lines say so.
    said = [ev["text"] for ev in survey["events"] if ev.get("node") == "/bt_manager"]
    assert "Stop received - guidance stopped." in said and said[-1] == "Mission aborted."
