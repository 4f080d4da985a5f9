"""An actionlib vehicle ported with YAML only, against a real roscore and a SimpleActionServer (action_vehicle.py).

The port is ``examples/ros_links/actionlib_auv``: a vehicle spec, a link file, a tags table and the vehicle's
``.action`` file; no Python. Goals carry the tags' fields, feedback becomes events, the result's verdict,
reason and contacts become the state, the reason and the memory; Ctrl-C and give-up are actionlib cancels.
The busy trial (``action_trials.py``) shows a cancelled goal never runs, even on a server that could not
confirm the cancel in time.
"""

from __future__ import annotations

import os
import re
import signal
import time
from collections.abc import Iterator

import pytest
from action_trials import EXAMPLE, GOAL, ActionBench, busy_trial, slow_trial
from ros_graph import RosGraph, stop_process


@pytest.fixture(scope="module")
def bench(ros_graph: RosGraph) -> Iterator[ActionBench]:
    yield ActionBench(ros_graph)


def test_the_example_is_yaml_only_and_short() -> None:
    files = sorted(p.relative_to(EXAMPLE).as_posix() for p in EXAMPLE.rglob("*") if p.is_file())
    assert files == ["msg/auv_msgs/Mission.action", "ros_link.yaml", "tags.yaml", "vehicle.yaml"]
    # The whole port: the spec, the link file and the table (the .action is the vehicle's own definition).
    assert sum(len((EXAMPLE / f).read_text().splitlines()) for f in files if f.endswith(".yaml")) <= 80


def test_an_actionlib_vehicle_runs_missions_over_yaml_only(bench: ActionBench) -> None:
    server = bench.server("server-port", link=EXAMPLE / "ros_link.yaml")
    try:
        spec = str(EXAMPLE / "vehicle.yaml")
        sent = bench.graph.mmf("send", spec, "--ros", "survey and return", "inspect hull", timeout=120)
        since = time.time()
        interrupted = bench.graph.spawn([*_mmf(), "send", spec, "--ros", "survey area"], "manager-ctrl-c.log")
        bench.wait_journal(GOAL, {"began"}, since)
        os.killpg(interrupted.pid, signal.SIGINT)
        assert interrupted.wait(30) == 1
    finally:
        stop_process(server)
    out = sent.stdout
    assert sent.returncode == 1, out + sent.stderr
    assert [
        line.strip()[3:].split(",")[0].split(" ")[0] for line in out.splitlines() if line.strip().startswith("-> ")
    ] == [
        "SUCCESS",
        "SUCCESS",
        "FAILURE",
    ]
    assert "INFO  /auv/mission: survey: step 6 of 6" in out  # feedback, as events
    assert not re.search(r"\[\s*-\d", out)  # no negative stamps
    assert "ERROR /auv_executive: Mission inspect failed: hull camera fogged." in out  # /rosout of the listed node
    assert "-> FAILURE, started" in out and "(hull camera fogged)" in out  # the result's verdict and detail
    assert "memory contacts_found: wreck, buoy" in out and "memory completed_missions: survey area, return home" in out
    assert "error: 1 of 3 queued missions did not succeed (inspect hull: FAILURE)" in sent.stderr
    ctrl_c = (bench.graph.home / "manager-ctrl-c.log").read_text()
    assert "-> ABORTED" in ctrl_c and "Traceback" not in ctrl_c
    assert [j["event"] for j in bench.read_journal() if j["t"] >= since] == ["began", "preempted"]


def test_a_busy_server_never_runs_a_goal_the_manager_cancelled(bench: ActionBench) -> None:
    server = bench.server("server-busy")
    try:
        trial = busy_trial(bench)
    finally:
        stop_process(server)
    # SimpleActionServer keeps the cancelled goal RECALLING until its station hold ends: no answer in time.
    assert trial.reported == "UNKNOWN", trial
    assert "actionlib cancel sent, and the vehicle did not confirm it dropped it" in trial.reason
    assert [j["event"] for j in trial.journal if j["name"] == GOAL] == ["preempted before it began"]
    assert trial.late_runs == []


def test_a_goal_that_reaches_the_server_late_is_refused_by_its_age(bench: ActionBench) -> None:
    server = bench.server("server-slow", ns="/auv_slow/mission")
    try:
        trial = slow_trial(bench, delay=2.2)  # after start_s (1.5), within cancel_s (2.0)
    finally:
        stop_process(server)
    assert trial.reported == "FAILURE", trial
    assert trial.reason.startswith("the vehicle did not start mission 'survey area' within 1.5 s; the vehicle dropped")
    assert "refused: goal sent 2." in trial.reason or "refused: goal sent 3." in trial.reason
    assert [j["event"] for j in trial.journal if j["name"] == GOAL] == ["refused"]
    assert trial.late_runs == []


def _mmf() -> list[str]:
    from ros_graph import MMF

    return MMF
