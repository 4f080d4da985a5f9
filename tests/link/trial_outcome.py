"""What both at-most-once trial kits record of a trial: when the manager sent the mission and what it reported.

``at_most_once.py`` (topic link, the Zeno simulator) and ``action_trials.py`` (actionlib) add what their
vehicle side did with the mission, from which each tells a late run.
"""

from __future__ import annotations

import collections
import json
import subprocess
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from manager_output import ManagerOutput
from ros_graph import stop_process


@dataclass
class TrialOutcome:
    """One trial as the manager saw it; ``late_runs`` is the vehicle side's, in the subclass."""

    kind: str
    variant: str
    reported: str = ""
    reason: str = ""
    sent_at: float = 0.0
    reported_at: float = 0.0

    @property
    def late_runs(self) -> list[dict[str, Any]]:
        """The mission's runs after the manager reported it failed or unknown."""
        raise NotImplementedError

    def row(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "variant": self.variant,
            "reported": self.reported,
            "reason": self.reason,
            "report_after_s": round(self.reported_at - self.sent_at, 3),
            "late_runs": len(self.late_runs),
        }


def read_outcome(proc: subprocess.Popen[str], trial: TrialOutcome, log: Path) -> None:
    """Run ``proc`` to its end; note when it sent the mission and when and how it reported it."""
    output = ManagerOutput(proc)
    try:
        trial.sent_at = output.wait_for("== ")
        trial.reported_at, trial.reported, trial.reason = output.report()
        proc.wait(60)
    finally:
        stop_process(proc)  # nothing to do when it ended by itself
        output.finish(log)


def show(trial: TrialOutcome, vehicle_side: str = "") -> None:
    """One line of a trial for the benchmarks' log; ``vehicle_side`` says what the vehicle did, when known."""
    row = trial.row()
    side = f"{vehicle_side}, " if vehicle_side else ""
    print(
        f"{row['kind']:<10} {row['variant']:<40} -> {row['reported']:<8} after {row['report_after_s']:5.2f} s, "
        f"{side}late runs {row['late_runs']}",
        flush=True,
    )


def summarise(trials: Sequence[TrialOutcome], seconds: float, out: Path, late_what: str) -> int:
    """Print the late runs and the outcomes per kind, write every trial to ``out``; 1 when any ran late."""
    late = sum(len(t.late_runs) for t in trials)
    outcomes = collections.Counter((t.kind, t.reported) for t in trials)
    print(f"\n{len(trials)} trials in {seconds:.0f} s; {late_what} after a FAILURE/UNKNOWN report: {late}")
    for (kind, reported), count in sorted(outcomes.items()):
        print(f"  {kind:<10} {reported:<8} {count}")
    out.write_text(json.dumps([t.row() for t in trials], indent=2) + "\n")
    print(f"trials written to {out}")
    return 1 if late else 0
