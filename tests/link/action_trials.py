"""Trials of the at-most-once start over actionlib: busy, slow and restarted SimpleActionServers.

Each trial sends one goal (``survey area``) with `mmf send examples/ros_links/actionlib_auv/vehicle.yaml --ros`
to an action server (``action_vehicle.py``) that cannot begin it in time, notes when and how the manager
reported it, and then reads the server's journal: a trial breaks the rule when that goal *began* after the
manager reported FAILURE or UNKNOWN (give-up is an actionlib cancel). ``tests/link/test_ros_action.py`` runs a
few; ``benchmarks/ros_action_at_most_once.py`` runs 50 and more.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from manager_output import ManagerOutput
from ros_graph import MMF, RosGraph, stop_process
from trial_outcome import TrialOutcome, read_outcome

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
EXAMPLE = ROOT / "examples" / "ros_links" / "actionlib_auv"
START_S, CANCEL_S, DEADLINE_S, LINK_LOST_S = 1.5, 2.0, 1.2, 1.5
ACTION, KIND = "/auv/mission", "auv_msgs/Mission"
SLOW_ACTION = "/auv_slow/mission"
BUSY_TAG, TAG, GOAL = "hold station", "survey area", "survey"
STEP_S = 0.2


def write_link(folder: Path, name: str, **timeouts: float) -> Path:
    """The example's link file with the trials' timeouts (absolute paths, so it works from ``folder``)."""
    data = yaml.safe_load((EXAMPLE / "ros_link.yaml").read_text())
    data["messages"] = str(EXAMPLE / data["messages"])
    data["action"]["table"] = str(EXAMPLE / data["action"]["table"])
    data["action"]["deadline_s"] = timeouts.pop("deadline_s", DEADLINE_S)
    data["timeouts"] = {"start_s": START_S, "cancel_s": CANCEL_S, "link_lost_s": LINK_LOST_S, **timeouts}
    path = folder / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@dataclass
class ActionTrial(TrialOutcome):
    """One trial: what the manager reported, and what the server did with the goal."""

    journal: list[dict[str, Any]] = field(default_factory=list)

    @property
    def late_runs(self) -> list[dict[str, Any]]:
        """The goal's beginnings after the manager reported it failed or unknown."""
        if self.reported == "SUCCESS":
            return []
        return [j for j in self.journal if j["name"] == GOAL and j["event"] == "began" and j["t"] > self.reported_at]

    def row(self) -> dict[str, Any]:
        return {**super().row(), "server": [j["event"] for j in self.journal if j["name"] == GOAL]}


class ActionBench:
    """A roscore and the trials' link files; servers are started per kind and write one journal."""

    def __init__(self, graph: RosGraph) -> None:
        self.graph = graph
        self.link = write_link(graph.home, "action_link.yaml")
        self.patient_link = write_link(graph.home, "action_patient.yaml", start_s=8.0, deadline_s=7.0, link_lost_s=10.0)
        self.journal = graph.home / "journal.jsonl"
        self.journal.touch()
        self.release = graph.home / "release-hold"  # a station hold lasts until this file exists
        self._count = 0

    def read_journal(self) -> list[dict[str, Any]]:
        return [json.loads(line) for line in self.journal.read_text().splitlines() if line.strip()]

    def wait_journal(self, name: str, events: set[str], after: float, timeout: float = 60) -> dict[str, Any]:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            for row in self.read_journal():
                if row["name"] == name and row["event"] in events and row["t"] >= after:
                    return row
            time.sleep(0.05)
        raise AssertionError(f"no {events} for {name!r} within {timeout} s: {self.read_journal()[-5:]}")

    def server(self, name: str, ns: str | None = None, link: Path | None = None) -> subprocess.Popen[str]:
        """``action_vehicle.py`` on the trial link; returns once it serves."""
        self._count += 1
        log = f"{name}-{self._count}.log"
        args = [sys.executable, str(HERE / "action_vehicle.py"), str(link or self.link), str(self.journal)]
        args += ["--step-s", str(STEP_S), "--release", str(self.release), *(["--ns", ns] if ns else [])]
        proc = self.graph.spawn(args, log)
        deadline = time.monotonic() + 120
        while "serving" not in (self.graph.home / log).read_text():
            if proc.poll() is not None or time.monotonic() > deadline:
                raise AssertionError(f"the action server did not start: {(self.graph.home / log).read_text()}")
            time.sleep(0.05)
        time.sleep(0.3)
        return proc

    def make_busy(self) -> float:
        """Another client's non-preemptible station hold; returns once the server runs it (until ``release()``)."""
        self.release.unlink(missing_ok=True)
        asked = time.time()
        subprocess.run(
            [sys.executable, str(HERE / "send_goal.py"), str(self.link), BUSY_TAG],
            env=self.graph.env,
            check=True,
            capture_output=True,
            timeout=180,
        )
        self.wait_journal("hold", {"began"}, asked)
        return asked

    def release_hold(self) -> None:
        """End the station hold."""
        self.release.touch()

    def send(self, link: Path | None = None) -> subprocess.Popen[str]:
        spec = EXAMPLE / "vehicle.yaml"
        return subprocess.Popen(
            [*MMF, "send", str(spec), "--ros", "--link", str(link or self.link), TAG],
            env=self.graph.env,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            start_new_session=True,
        )

    def run_manager(self, trial: ActionTrial, link: Path | None = None) -> None:
        read_outcome(self.send(link), trial, self.graph.home / f"manager-{trial.kind}-{self._count}.log")


def busy_trial(bench: ActionBench) -> ActionTrial:
    """The server holds station for another client (not preemptible); the manager's goal waits and is cancelled."""
    trial = ActionTrial("busy", "cancel while pending")
    since = bench.make_busy()
    bench.run_manager(trial)
    bench.release_hold()
    bench.wait_journal("hold", {"done"}, since, timeout=120)
    time.sleep(1.0)  # the server turns to the cancelled goal
    trial.journal = [j for j in bench.read_journal() if j["t"] >= since]
    return trial


def slow_trial(bench: ActionBench, delay: float) -> ActionTrial:
    """Goals and cancels reach the server ``delay`` s late (a relay), statuses and results come back at once."""
    variant = "answer within cancel_s" if delay < START_S + CANCEL_S else "answer after cancel_s"
    trial = ActionTrial("slow", f"{variant} (delay {delay:.1f} s)")
    pairs = [
        (f"{ACTION}/goal", f"{SLOW_ACTION}/goal", f"{KIND}ActionGoal", delay),
        (f"{ACTION}/cancel", f"{SLOW_ACTION}/cancel", "actionlib_msgs/GoalID", delay),
        (f"{SLOW_ACTION}/status", f"{ACTION}/status", "actionlib_msgs/GoalStatusArray", 0.0),
        (f"{SLOW_ACTION}/result", f"{ACTION}/result", f"{KIND}ActionResult", 0.0),
        (f"{SLOW_ACTION}/feedback", f"{ACTION}/feedback", f"{KIND}ActionFeedback", 0.0),
    ]
    args = [sys.executable, str(HERE / "slow_relay.py"), str(bench.link)]
    for pair in pairs:
        args += ["--pair", *map(str, pair)]
    relay = bench.graph.spawn(args, "action-relay.log")
    try:
        deadline = time.monotonic() + 60
        while "relaying" not in (bench.graph.home / "action-relay.log").read_text():
            assert time.monotonic() < deadline, (bench.graph.home / "action-relay.log").read_text()
            time.sleep(0.05)
        time.sleep(0.5)
        since = time.time()
        bench.run_manager(trial)
        time.sleep(delay + 1.0)  # the held goal and cancel reach the server
        trial.journal = [j for j in bench.read_journal() if j["t"] >= since]
    finally:
        stop_process(relay)
        bench.graph.started.remove(relay)
    return trial


def restarted_trial(
    bench: ActionBench, server: subprocess.Popen[str], *, patient: bool
) -> tuple[ActionTrial, subprocess.Popen[str]]:
    """The server holds station, the manager's goal waits, the server is killed (SIGKILL) and started again."""
    trial = ActionTrial("restarted", "restarted before give-up" if patient else "link lost during restart")
    link = bench.patient_link if patient else bench.link
    since = bench.make_busy()
    output = ManagerOutput(bench.send(link))
    try:
        trial.sent_at = output.wait_for("== ")
        time.sleep(0.3)  # the goal is pending behind the hold
        stop_process(server, signal.SIGKILL)
        bench.graph.started.remove(server)
        server = bench.server("server-restarted", link=link)
        trial.reported_at, trial.reported, trial.reason = output.report()
        output.proc.wait(60)
    finally:
        stop_process(output.proc)
        output.finish(bench.graph.home / f"manager-restarted-{bench._count}.log")
    time.sleep(2.0)  # the restarted server would have run a goal it got
    trial.journal = [j for j in bench.read_journal() if j["t"] >= since]
    return trial, server
