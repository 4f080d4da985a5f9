"""At-most-once starts against a real roscore: no mission runs after the manager reported it failed or dropped.

One trial of each kind (``at_most_once.py``; ``benchmarks/ros_at_most_once.py`` runs 50 and more): a vehicle
busy with a mission of a manager that was killed with SIGKILL (its dead node is cleaned up, and the new
manager's start is cancelled while it waits), a vehicle whose starts arrive after the manager gave up (it
refuses them by their age), and a vehicle killed and restarted while the start waited (the restarted side
answers the cancel for an id it never saw). An independent recorder of the vehicle's statuses is the judge.
"""

from __future__ import annotations

import os
import signal
import time
from collections.abc import Iterator

import pytest
from at_most_once import BUSY_TAG, MMF, SLOW_TOPIC, START_S, TAG, Bench, Trial, restarted_trial, slow_trial
from ros_graph import RosGraph, stop_process


@pytest.fixture(scope="module")
def bench(ros_graph: RosGraph) -> Iterator[Bench]:
    made = Bench(ros_graph)
    try:
        yield made
    finally:
        made.close()


def test_killed_manager_is_cleaned_up_and_a_start_behind_its_mission_is_dropped(bench: Bench) -> None:
    graph = bench.graph
    vehicle = bench.vehicle(bench.link, "vehicle-killed-manager")
    try:
        since = time.time()
        first = graph.spawn([*MMF, "send", "zeno_ros", "--ros", "--link", str(bench.link), BUSY_TAG], "first.log")
        bench.wait_status(BUSY_TAG, {"RUNNING"}, since)
        os.killpg(first.pid, signal.SIGKILL)  # its node stays registered as the publisher of /zeno/simm
        first.wait(10)
        trial = Trial("busy", "behind a killed manager's mission")
        bench.run_manager(trial, "second.log")
        bench.settle(trial, since)
    finally:
        stop_process(vehicle)
    second = (graph.home / "second.log").read_text()
    assert f"note: cleaned up /mmf_manager_{first.pid}: the master listed it as publishing /zeno/simm" in second
    assert "did not answer" in second and "another manager" not in second
    assert trial.reported == "FAILURE", second
    assert trial.reason.startswith(f"the vehicle did not start mission '{TAG}' within {START_S} s; the vehicle dropped")
    assert "cancelled before it began" in trial.reason
    assert trial.late_runs == [] and not [s for s in trial.statuses if s["tag"] == TAG and s["state"] == "RUNNING"]
    assert [s["state"] for s in trial.statuses if s["tag"] == BUSY_TAG][-1] == "SUCCESS"  # the survey went on


def test_a_start_that_arrives_after_the_manager_gave_up_is_refused_by_its_age(bench: Bench) -> None:
    vehicle = bench.vehicle(bench.slow_vehicle_link, "vehicle-slow")
    try:
        trial = slow_trial(bench, delay=5.0)  # after start_s (1.5) and cancel_s (2.0): no answer in time
    finally:
        stop_process(vehicle)
    assert trial.reported == "UNKNOWN"
    assert "it may still run: cancel of id" in trial.reason and "did not confirm it dropped it" in trial.reason
    mine = [s for s in trial.statuses if s["tag"] == TAG]
    assert [s["state"] for s in mine] == ["FAILURE"], mine  # refused when it arrived; the cancel found it done
    assert mine[0]["reason"].startswith("refused: sent ") and "older than the deadline of 1.2 s" in mine[0]["reason"]
    assert trial.late_runs == []
    assert (bench.graph.home / "vehicle-slow.log").exists() and SLOW_TOPIC


def test_a_vehicle_restarted_while_the_start_waited_answers_the_cancel(bench: Bench) -> None:
    vehicle = bench.vehicle(bench.patient_link, "vehicle-before-restart")
    try:
        trial, vehicle = restarted_trial(bench, vehicle, patient=True)
    finally:
        stop_process(vehicle)
    assert trial.reported == "FAILURE", trial
    assert "within 8.0 s; the vehicle dropped it (cancelled before it began" in trial.reason
    assert trial.late_runs == [] and not [s for s in trial.statuses if s["tag"] == TAG and s["state"] == "RUNNING"]
