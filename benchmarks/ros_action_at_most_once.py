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
import collections
import json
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


def _show(trial: ActionTrial) -> None:
    row = trial.row()
    print(
        f"{row['kind']:<10} {row['variant']:<40} -> {row['reported']:<8} after {row['report_after_s']:5.2f} s, "
        f"server {'/'.join(row['server']) or '-'}, late runs {row['late_runs']}",
        flush=True,
    )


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
            _show(trials[-1])
        stop_process(server)
        server = bench.server("server-slow", ns=SLOW_ACTION)
        for delay in slow_delays(args.slow, start_s=START_S, cancel_s=CANCEL_S):
            trials.append(slow_trial(bench, delay))
            _show(trials[-1])
        stop_process(server)
        server = bench.server("server-restart")
        for k in range(args.restarted):
            trial, server = restarted_trial(bench, server, patient=k % 2 == 0)
            trials.append(trial)
            _show(trial)
        stop_process(server)
    finally:
        graph.stop_all()
    late = sum(len(t.late_runs) for t in trials)
    outcomes = collections.Counter((t.kind, t.reported) for t in trials)
    took = time.monotonic() - began
    print(f"\n{len(trials)} trials in {took:.0f} s; goals begun after a FAILURE/UNKNOWN report: {late}")
    for (kind, reported), count in sorted(outcomes.items()):
        print(f"  {kind:<10} {reported:<8} {count}")
    args.out.write_text(json.dumps([t.row() for t in trials], indent=2) + "\n")
    print(f"trials written to {args.out}")
    return 1 if late else 0


if __name__ == "__main__":
    raise SystemExit(main())
