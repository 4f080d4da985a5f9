"""The glider of issue 40, ported exactly as it is with YAML only: string topics, no ids, a status pattern.

``examples/ros_links/string_glider`` declares it (a vehicle spec, a link file, a tags table; no Python, no
message types of its own); ``glider_vehicle.py`` is the glider. Starts are matched to the next status that
names their mission; without a heartbeat topic, the link is lost when the start topic loses its subscriber.
"""

from __future__ import annotations

import os
import signal
import sys
import time
from pathlib import Path

from ros_graph import MMF, RosGraph, stop_process

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "ros_links" / "string_glider"
GLIDER = Path(__file__).resolve().parent / "glider_vehicle.py"


def _glider(graph: RosGraph, name: str) -> object:
    proc = graph.spawn([sys.executable, str(GLIDER)], f"{name}.log")
    deadline = time.monotonic() + 60
    while "glider ready" not in (graph.home / f"{name}.log").read_text():
        assert proc.poll() is None and time.monotonic() < deadline, (graph.home / f"{name}.log").read_text()
        time.sleep(0.05)
    time.sleep(0.3)
    return proc


def _outcomes(out: str) -> list[str]:
    return [line.strip()[3:].split(",")[0].split(" ")[0] for line in out.splitlines() if line.strip().startswith("-> ")]


def test_the_glider_is_ported_with_yaml_only() -> None:
    files = sorted(p.relative_to(EXAMPLE).as_posix() for p in EXAMPLE.rglob("*") if p.is_file())
    assert files == ["ros_link.yaml", "tags.yaml", "vehicle.yaml"]
    assert sum(len((EXAMPLE / f).read_text().splitlines()) for f in files) <= 80  # spec, link file and table


def test_glider_missions_over_string_topics(ros_graph: RosGraph) -> None:
    glider = _glider(ros_graph, "glider")
    spec = str(EXAMPLE / "vehicle.yaml")
    try:
        ran = ros_graph.mmf("send", spec, "--ros", "survey the box", "come home", "go to the waypoint", timeout=120)
        interrupted = ros_graph.spawn([*MMF, "send", spec, "--ros", "survey the box"], "glider-ctrl-c.log")
        log = ros_graph.home / "glider-ctrl-c.log"
        deadline = time.monotonic() + 60
        while "== survey the box" not in log.read_text() and time.monotonic() < deadline:
            time.sleep(0.05)
        time.sleep(0.5)
        os.killpg(interrupted.pid, signal.SIGINT)
        assert interrupted.wait(30) == 1
    finally:
        stop_process(glider)  # type: ignore[arg-type]
    assert ran.returncode == 1, ran.stdout + ran.stderr
    assert _outcomes(ran.stdout) == ["SUCCESS", "SUCCESS", "FAILURE"]
    assert ran.stdout.count("ms after sending") == 3  # each matched to its RUNNING status by name
    assert "memory completed_missions: survey the box, come home" in ran.stdout
    assert "error: 1 of 3 queued missions did not succeed (go to the waypoint: FAILURE)" in ran.stderr
    stopped = log.read_text()
    assert "-> FAILURE" in stopped and "Traceback" not in stopped  # the glider's abort ends in FAILURE


def _link_copy(folder: Path, name: str, replace: dict[str, str], rows: str | None = None) -> Path:
    text = (EXAMPLE / "ros_link.yaml").read_text().replace("start_s: 5.0", "start_s: 1.5")  # fails sooner
    for old, new in replace.items():
        text = text.replace(old, new)
    table = "tags.yaml"
    if rows is not None:
        (folder / f"{name}-tags.yaml").write_text(rows)
        table = f"{name}-tags.yaml"
    text = text.replace("table: tags.yaml", f"table: {table}")
    (folder / f"{name}.yaml").write_text(text)
    if rows is None:
        (folder / "tags.yaml").write_text((EXAMPLE / "tags.yaml").read_text())
    return folder / f"{name}.yaml"


def test_a_type_the_glider_does_not_take_and_a_value_that_does_not_fit_are_one_line(
    ros_graph: RosGraph, tmp_path: Path
) -> None:
    glider = _glider(ros_graph, "glider-types")
    spec = str(EXAMPLE / "vehicle.yaml")
    wrong_type = _link_copy(tmp_path, "int32", {"type: std_msgs/String\n  table": "type: std_msgs/Int32\n  table"})
    rows = "missions:\n  survey the box: {data: 5}\n  go to the waypoint: {}\n  come home: {}\n  abort: {data: abort}\n"
    wrong_value = _link_copy(tmp_path, "value", {}, rows)
    try:
        typed = ros_graph.mmf("send", spec, "--ros", "--link", str(wrong_type), "come home", timeout=120)
        valued = ros_graph.mmf("send", spec, "--ros", "--link", str(wrong_value), "survey the box", timeout=120)
    finally:
        stop_process(glider)  # type: ignore[arg-type]
    # The glider subscribes with std_msgs/String: it refuses the Int32 connection, and the link says why.
    assert typed.returncode == 1 and "Traceback" not in typed.stderr
    assert "/glider subscribe(s) to /glider/start_mission but took no connection from this manager" in typed.stdout
    assert "another message type than std_msgs/Int32" in typed.stdout
    # A table value that does not fit its field: one line, not a ROSSerializationException traceback.
    lines = valued.stderr.strip().splitlines()
    assert valued.returncode == 1 and len(lines) == 1 and "Traceback" not in valued.stderr, valued.stderr
    assert "the message for 'survey the box' does not fit std_msgs/String" in lines[0]
    assert "`mmf validate` checks the table's values against the message" in lines[0]


def test_a_glider_that_dies_is_a_lost_link_and_its_mission_unknown(ros_graph: RosGraph) -> None:
    glider = _glider(ros_graph, "glider-killed")
    manager = ros_graph.spawn([*MMF, "send", str(EXAMPLE / "vehicle.yaml"), "--ros", "survey the box"], "killed.log")
    log = ros_graph.home / "killed.log"
    deadline = time.monotonic() + 60
    while "== survey the box" not in log.read_text() and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(0.3)
    stop_process(glider, signal.SIGKILL)  # type: ignore[arg-type]
    assert manager.wait(30) == 1
    out = log.read_text()
    assert "-> UNKNOWN" in out, out
    assert "Link to the vehicle lost: nothing subscribes to /glider/start_mission for 3.0 s" in out
    assert "may still run on the vehicle" in out
