"""The TBM-1 Zeno session through the real manager over ROS, recorded with the real `rosbag record`.

The manager plans on the rule model (tests/manager/rule_model.py; the default Zeno model takes ~16 min to
train; benchmarks/tbm1_live.py runs this comparison on it). Over ROS it must serve every task the in-process
run serves, re-plan from the failure context the vehicle's /rosout lines give, and the bag must ingest
(`mmf ingest-bag`) to the session log's vehicle lines and the saved memory.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from ros_graph import MMF, RosGraph, stop_process

from mmframework.manager.session_log import read_session_log

DRIVER = Path(__file__).parent / "session_driver.py"
TOPICS = ["/rosout", "/mission_status", "/mission_objects", "/odom"]
VEHICLE_NODES = {"/bt_manager", "/guidance_manager", "/perception"}


def _session(graph: RosGraph, folder: Path, mode: str) -> list[dict[str, Any]]:
    ran = subprocess.run(
        [sys.executable, str(DRIVER), str(folder), mode], env=graph.env, capture_output=True, text=True, timeout=300
    )
    assert ran.returncode == 0, ran.stdout + ran.stderr
    return [e for e in read_session_log(folder / "session.jsonl") if e["kind"] == "task_result"]


def test_tbm1_session_over_ros_matches_in_process_and_its_rosbag(ros_graph: RosGraph, tmp_path: Path) -> None:
    local = _session(ros_graph, tmp_path / "local", "local")
    vehicle = ros_graph.start_vehicle("--speed", "0", name="vehicle-session")
    bag = tmp_path / "session.bag"
    recorder = ros_graph.spawn(["rosbag", "record", "-O", str(bag), *TOPICS], "rosbag.log")
    try:
        time.sleep(2.0)  # rosbag subscribes
        live = _session(ros_graph, tmp_path / "ros", "ros")
        time.sleep(1.0)
    finally:
        stop_process(recorder)
        stop_process(vehicle)
    assert [(r["tag"], r["status"], r["reason"]) for r in live] == [(r["tag"], r["status"], r["reason"]) for r in local]
    assert ("map buoy area A", "FAILURE") in [(r["tag"], r["status"]) for r in live]  # re-planned to area B
    assert all(r["status"] == "SUCCESS" for r in live if r["tag"] != "map buoy area A")
    state = json.loads((tmp_path / "ros" / "state.json").read_text())
    assert state["memory"] == json.loads((tmp_path / "local" / "state.json").read_text())["memory"]
    assert any("ms after it was sent" in ev["text"] for r in live for ev in r["events"])
    logged = [
        ev["text"] for r in live for ev in r["events"] if ev["topic"] == "/rosout" and ev["node"] in VEHICLE_NODES
    ]
    ingested = subprocess.run(
        [*MMF, "ingest-bag", str(bag), "--vehicle", "zeno_ros", "--json"],
        env=ros_graph.env,
        capture_output=True,
        text=True,
    )
    assert ingested.returncode == 0, ingested.stderr
    result = json.loads(ingested.stdout)
    assert [e["text"] for e in result["events"] if e["node"] in VEHICLE_NODES] == logged
    assert result["memory_update"]["buoys_found"] == state["memory"]["buoys_found"]
    assert result["memory_update"]["completed_missions"] == state["memory"]["completed_missions"]


def test_status_for_an_unknown_mission_id_is_ignored_and_noted(ros_graph: RosGraph) -> None:
    vehicle = ros_graph.start_vehicle("--speed", "2", name="vehicle-stray")
    try:
        manager = ros_graph.spawn([*MMF, "send", "zeno_ros", "--ros", "go to NW goal"], "manager-stray.log")
        time.sleep(3.0)
        stray = subprocess.run(
            [sys.executable, str(Path(__file__).parent / "publish_status.py"), "4242"],
            env=ros_graph.env,
            capture_output=True,
            text=True,
            timeout=60,
        )
        assert stray.returncode == 0, stray.stderr
        assert manager.wait(60) == 0
        out = (ros_graph.home / "manager-stray.log").read_text()
        assert "note: ignored a status for unknown mission id 4242 ('go to NW goal', SUCCESS)" in out
        assert "-> SUCCESS" in out
    finally:
        stop_process(vehicle)
