"""At-most-once goals over the live actionlib link: no goal runs after the manager cancelled it.

Runs trials of ``tests/link/action_trials.py`` against its own roscore and the SimpleActionServer vehicle of
the tests: busy (the goal waits behind another client's non-preemptible station hold and is cancelled), slow
(goals and cancels reach the server late through a relay; some refused within cancel_s, some after) and
restarted (SIGKILL while the goal waits, then a new server; half with a manager that waits for it). For each
trial it prints what the manager reported and counts the goal's beginnings after that report (the target
is 0), then writes every trial to a JSON file.

    .venv/bin/python benchmarks/ros_action_at_most_once.py [--busy 20] [--slow 20] [--restarted 12] [--out FILE]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "link"))

from action_trials import (  # noqa: E402  # noqa: E402
    CANCEL_S,
    SLOW_ACTION,
    START_S,
    ActionBench,
    ActionTrial,
    busy_trial,
    restarted_trial,
    slow_trial,
)
from at_most_once import slow_delays  # noqa: E402
from ros_graph import RosGraph, stop_process  # noqa: E402
from trial_outcome import show, summarise  # noqa: E402


def _server(trial: ActionTrial) -> str:
    return f"server {'/'.join(trial.row()['server']) or '-'}"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--busy", type=int, default=20)
    parser.add_argument("--slow", type=int, default=20)
    parser.add_argument("--restarted", type=int, default=12)
    parser.add_argument("--out", type=Path, default=Path("action_at_most_once_trials.json"))
    args = parser.parse_args()
    graph = RosGraph(Path(tempfile.mkdtemp(prefix="mmf-action-at-most-once-")))
    trials: list[ActionTrial] = []
    began = time.monotonic()
    try:
        graph.start_master()
        bench = ActionBench(graph)
        server = bench.server("server-busy")
        for _ in range(args.busy):
            trials.append(busy_trial(bench))
            show(trials[-1], _server(trials[-1]))
        stop_process(server)
        server = bench.server("server-slow", ns=SLOW_ACTION)
        for delay in slow_delays(args.slow, start_s=START_S, cancel_s=CANCEL_S):
            trials.append(slow_trial(bench, delay))
            show(trials[-1], _server(trials[-1]))
        stop_process(server)
        server = bench.server("server-restart")
        for k in range(args.restarted):
            trial, server = restarted_trial(bench, server, patient=k % 2 == 0)
            trials.append(trial)
            show(trial, _server(trial))
        stop_process(server)
    finally:
        graph.stop_all()
    code: int = summarise(trials, time.monotonic() - began, args.out, "goals begun")
    return code


if __name__ == "__main__":
    raise SystemExit(main())
