"""Trials of the at-most-once start against a real roscore: a busy, a slow and a restarted vehicle side.

Each trial sends one mission with `mmf send zeno_ros --ros` to a vehicle side that cannot begin it in time,
notes when and how the manager reported it, and then watches the vehicle's statuses (``status_recorder.py``, an
observer of its own) until the vehicle is idle again. A trial breaks the rule when the mission RUNNING or
SUCCESS status comes after the manager reported FAILURE or UNKNOWN. ``tests/link/test_at_most_once.py`` runs
one of each kind; ``benchmarks/ros_at_most_once.py`` runs 50 and more.

The link file is Zeno's with shorter timeouts, so a trial takes seconds: the manager gives up after
``START_S`` and waits ``CANCEL_S`` for the vehicle's answer; the vehicle refuses starts older than
``DEADLINE_S``.
"""

from __future__ import annotations

import json
import random
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import yaml
from manager_output import ManagerOutput
from ros_graph import MMF, RosGraph, stop_process
from trial_outcome import TrialOutcome, read_outcome

from mmframework.plugins import make_host

HERE = Path(__file__).resolve().parent
ZENO_LINK = Path(make_host().spec_path("zeno_ros")).parent / "ros_link.yaml"
START_S, CANCEL_S, DEADLINE_S, LINK_LOST_S = 1.5, 2.0, 1.2, 1.5
SPEED = "10"  # simulated seconds per wall second: the NE survey (204 s) keeps the vehicle busy about 20 s
BUSY_TAG, TAG = "NE quadrant survey", "go to SE goal"
BUSY_TAGS = ("NE quadrant survey", "NW quadrant survey")
"""The busy missions in turn, so that each begins with a transit (a survey where the vehicle already is is short)."""
START_TOPIC, START_TYPE, SLOW_TOPIC = "/zeno/simm", "zeno_msgs/SetInfoMissionManager", "/zeno/simm_slow"

Kind = Literal["busy", "slow", "restarted"]


def write_link(
    folder: Path,
    name: str,
    *,
    start_topic: str | None = None,
    start_s: float = START_S,
    deadline_s: float = DEADLINE_S,
    link_lost_s: float = LINK_LOST_S,
) -> Path:
    """Zeno's link file with the trials' timeouts (and another start topic for the vehicle behind a relay)."""
    data = yaml.safe_load(ZENO_LINK.read_text())
    data["messages"] = str(ZENO_LINK.parent / data["messages"])
    data["start"]["table"] = str(ZENO_LINK.parent / data["start"]["table"])
    data["start"]["deadline_s"] = deadline_s
    data["timeouts"] = {"start_s": start_s, "cancel_s": CANCEL_S, "link_lost_s": link_lost_s}
    if start_topic is not None:
        data["start"]["topic"] = start_topic
    path = folder / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@dataclass
class Trial(TrialOutcome):
    """One trial: what the manager reported, and what the vehicle did after."""

    statuses: list[dict[str, Any]] = field(default_factory=list)

    @property
    def late_runs(self) -> list[dict[str, Any]]:
        """The mission's RUNNING or SUCCESS statuses after the manager reported it failed or unknown."""
        if self.reported == "SUCCESS":
            return []
        return [
            s
            for s in self.statuses
            if s["tag"] == TAG and s["state"] in ("RUNNING", "SUCCESS") and s["t"] > self.reported_at
        ]


class Bench:
    """A roscore, the status observer and the link files of the trials; vehicle sides are started per kind."""

    def __init__(self, graph: RosGraph) -> None:
        self.graph = graph
        home = graph.home
        self.link = write_link(home, "trial_link.yaml")
        self.slow_vehicle_link = write_link(home, "slow_vehicle_link.yaml", start_topic=SLOW_TOPIC)
        # A manager that waits long enough for a restarted vehicle side to be back when it gives up.
        self.patient_link = write_link(home, "patient_link.yaml", start_s=8.0, deadline_s=7.0, link_lost_s=10.0)
        self.statuses = home / "statuses.jsonl"
        self.statuses.touch()
        self.recorder = graph.spawn(
            [sys.executable, str(HERE / "status_recorder.py"), str(self.link), str(self.statuses)], "recorder.log"
        )
        self._wait_log("recorder.log", "recording")
        self._busy_id = 900_000_000
        self.busy_tag = BUSY_TAG

    def _wait_log(self, log: str, text: str, timeout: float = 60) -> None:
        deadline = time.monotonic() + timeout
        while text not in (self.graph.home / log).read_text():
            if time.monotonic() > deadline:
                raise AssertionError(f"{log}: no {text!r}: {(self.graph.home / log).read_text()}")
            time.sleep(0.05)
        time.sleep(0.3)  # its subscriptions register with the master

    def read_statuses(self) -> list[dict[str, Any]]:
        return [json.loads(line) for line in self.statuses.read_text().splitlines() if line.strip()]

    def wait_status(self, tag: str, states: set[str], after: float, timeout: float = 60) -> dict[str, Any]:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            for row in self.read_statuses():
                if row["tag"] == tag and row["state"] in states and row["t"] >= after:
                    return row
            time.sleep(0.05)
        raise AssertionError(f"no {states} status for {tag!r} within {timeout} s: {self.read_statuses()[-5:]}")

    def vehicle(self, link: Path, name: str) -> subprocess.Popen[str]:
        return self.graph.start_vehicle("--speed", SPEED, "--link", str(link), name=name)

    def make_busy(self) -> float:
        """Start a long survey from another (short-lived) publisher; returns once the vehicle runs it."""
        self._busy_id += 1
        self.busy_tag = BUSY_TAGS[self._busy_id % len(BUSY_TAGS)]
        asked = time.time()
        subprocess.run(
            [sys.executable, str(HERE / "publish_start.py"), str(self.link), self.busy_tag, str(self._busy_id)],
            env=self.graph.env,
            check=True,
            capture_output=True,
            timeout=180,
        )
        self.wait_status(self.busy_tag, {"RUNNING"}, asked)
        return asked

    def send(self, link: Path) -> subprocess.Popen[str]:
        """`mmf send zeno_ros --ros --link LINK TAG`, its output piped."""
        return subprocess.Popen(
            [*MMF, "send", "zeno_ros", "--ros", "--link", str(link), TAG],
            env=self.graph.env,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            start_new_session=True,
        )

    def run_manager(self, trial: Trial, log: str, link: Path | None = None) -> None:
        """Run the manager to its end and note when it sent the mission and what it reported."""
        read_outcome(self.send(link or self.link), trial, self.graph.home / log)

    def settle(self, trial: Trial, since: float) -> None:
        """Wait until the vehicle is idle again (the survey ended) and a late start would have shown."""
        self.wait_status(self.busy_tag, {"SUCCESS", "FAILURE", "ABORTED"}, since, timeout=180)
        time.sleep(1.0)
        trial.statuses = [s for s in self.read_statuses() if s["t"] >= since]

    def close(self) -> None:
        stop_process(self.recorder)


def busy_trial(bench: Bench, vehicle_log: str = "vehicle-busy.log") -> Trial:
    """The vehicle runs a long survey for someone else; the manager's start waits behind it and is cancelled."""
    trial = Trial("busy", "cancel while queued")
    since = bench.make_busy()
    bench.run_manager(trial, f"manager-busy-{bench._busy_id}.log")
    bench.settle(trial, since)
    return trial


def slow_trial(bench: Bench, delay: float) -> Trial:
    """Every start reaches the vehicle ``delay`` s late (a relay holds it): after the manager gave up."""
    variant = "answer within cancel_s" if delay < START_S + CANCEL_S else "answer after cancel_s"
    trial = Trial("slow", f"{variant} (delay {delay:.1f} s)")
    relay = bench.graph.spawn(
        [
            sys.executable,
            str(HERE / "slow_relay.py"),
            str(bench.link),
            "--pair",
            START_TOPIC,
            SLOW_TOPIC,
            START_TYPE,
            str(delay),
        ],
        "relay.log",
    )
    try:
        bench._wait_log("relay.log", "relaying")
        since = time.time()
        bench.run_manager(trial, f"manager-slow-{delay:.1f}.log")
        time.sleep(delay + 1.0)  # the held start (and the cancel behind it) reach the vehicle
        trial.statuses = [s for s in bench.read_statuses() if s["t"] >= since]
    finally:
        stop_process(relay)
        bench.graph.started.remove(relay)
    return trial


def restarted_trial(
    bench: Bench, vehicle: subprocess.Popen[str], *, patient: bool
) -> tuple[Trial, subprocess.Popen[str]]:
    """The vehicle is busy, the manager's start waits, the vehicle is killed (SIGKILL) and started again.

    ``patient``: the manager waits 8 s for the start (10 s for a heartbeat), so the restarted side is up when
    the manager gives up and answers the cancel for an id it never saw (FAILURE); otherwise the manager
    reports UNKNOWN when the heartbeat stops.
    Returns the trial and the restarted vehicle side.
    """
    trial = Trial("restarted", "restarted before give-up" if patient else "link lost during restart")
    link = bench.patient_link if patient else bench.link
    since = bench.make_busy()
    output = ManagerOutput(bench.send(link))
    try:
        trial.sent_at = output.wait_for("== ")
        time.sleep(0.3)  # the start waits behind the survey
        stop_process(vehicle, signal.SIGKILL)
        bench.graph.started.remove(vehicle)
        vehicle = bench.vehicle(link, f"vehicle-restarted-{bench._busy_id}")
        trial.reported_at, trial.reported, trial.reason = output.report()
        output.proc.wait(60)
    finally:
        stop_process(output.proc)
        output.finish(bench.graph.home / f"manager-restarted-{bench._busy_id}.log")
    time.sleep(2.0)  # the restarted side would have run a start it got
    trial.statuses = [s for s in bench.read_statuses() if s["t"] >= since]
    return trial, vehicle


def slow_delays(count: int, seed: int = 0, *, start_s: float = START_S, cancel_s: float = CANCEL_S) -> list[float]:
    """Delays past the manager's give-up: half answered within cancel_s (FAILURE), half after (UNKNOWN)."""
    rng = random.Random(seed)
    early = [round(rng.uniform(start_s + 0.2, start_s + cancel_s - 0.3), 2) for _ in range((count + 1) // 2)]
    late = [round(rng.uniform(start_s + cancel_s + 0.3, start_s + cancel_s + 1.5), 2) for _ in range(count // 2)]
    return [d for pair in zip(early, [*late, None], strict=False) for d in pair if d is not None]
