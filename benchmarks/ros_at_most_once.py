"""At-most-once starts over the live ROS 1 topic link: no mission runs after the manager reported it failed.

Runs trials of ``tests/link/at_most_once.py`` against its own roscore: a busy vehicle (the manager's start
waits behind a long survey and is cancelled), a slow one (starts reach it after the manager gave up, some
answered within cancel_s, some after), and a restarted one (SIGKILL while the start waits, then a new vehicle
side; half with a manager that waits for it, half where the link is lost first). For each trial it prints what
the manager reported and counts the mission's RUNNING or SUCCESS statuses seen after that report (the
target is 0), then writes every trial to a JSON file.

    .venv/bin/python benchmarks/ros_at_most_once.py [--busy 20] [--slow 20] [--restarted 12] [--out FILE]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "link"))

from at_most_once import Bench, Trial, busy_trial, restarted_trial, slow_delays, slow_trial  # noqa: E402
from ros_graph import RosGraph, stop_process  # noqa: E402
from trial_outcome import show, summarise  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--busy", type=int, default=20)
    parser.add_argument("--slow", type=int, default=20)
    parser.add_argument("--restarted", type=int, default=12)
    parser.add_argument("--out", type=Path, default=Path("at_most_once_trials.json"))
    args = parser.parse_args()
    graph = RosGraph(Path(tempfile.mkdtemp(prefix="mmf-at-most-once-")))
    trials: list[Trial] = []
    began = time.monotonic()
    try:
        graph.start_master()
        bench = Bench(graph)
        vehicle = bench.vehicle(bench.link, "vehicle-busy")
        for _ in range(args.busy):
            trials.append(busy_trial(bench))
            show(trials[-1])
        stop_process(vehicle)
        vehicle = bench.vehicle(bench.slow_vehicle_link, "vehicle-slow")
        for delay in slow_delays(args.slow):
            trials.append(slow_trial(bench, delay))
            show(trials[-1])
        stop_process(vehicle)
        vehicle = bench.vehicle(bench.link, "vehicle-restart-0")
        for k in range(args.restarted):
            trial, vehicle = restarted_trial(bench, vehicle, patient=k % 2 == 0)
            trials.append(trial)
            show(trial)
        stop_process(vehicle)
        bench.close()
    finally:
        graph.stop_all()
    code: int = summarise(trials, time.monotonic() - began, args.out, "missions run")
    return code


if __name__ == "__main__":
    raise SystemExit(main())
