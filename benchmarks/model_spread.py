"""How a vehicle's test-set and experiment figures spread over trained models of near-equal validation.

For each model folder (default: every cached folder of the vehicle) it prints the validation figures the
model was chosen by (its metadata), then runs `mmf evaluate VEHICLE --no-confidence --adapter DIR` and
`mmf experiment VEHICLE --adapter DIR` and prints the test sequence accuracy, the SLM and rule-based
tasks served and the SLM's failures; with ``--dev FILE`` also the sequence accuracy on that test file
(`mmf evaluate --test-file FILE`), such as Zeno's hard development set. The table says how much of a
one-task difference in the experiment is the draw of the model rather than its configuration; it chooses
nothing.

    .venv/bin/python benchmarks/model_spread.py [--vehicle zeno_ros] [--dev FILE] [DIR ...]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

from mmframework.training import cache_root, read_metadata, refit_metadata


def run_mmf(*args: str) -> None:
    """One `mmf` command of this environment; its output is dropped unless it fails."""
    mmf = Path(sys.executable).with_name("mmf")
    done = subprocess.run([str(mmf), *args], capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise SystemExit(f"mmf {' '.join(args)} failed:\n{done.stdout}{done.stderr}")


def evaluate(vehicle: str, folder: Path, out: Path, test_file: Path | None = None) -> tuple[int, int]:
    """Plans right and cases of `mmf evaluate` on the test split, or on ``test_file`` when given."""
    cases = ["--test-file", str(test_file)] if test_file is not None else []
    run_mmf("evaluate", vehicle, "--no-confidence", *cases, "--adapter", str(folder), "--out", str(out))
    report = json.loads((out / "report.json").read_text(encoding="utf-8"))
    return report["perfect_matches"], report["count"]


def measure(vehicle: str, folder: Path, scratch: Path, dev: Path | None) -> dict[str, Any]:
    """The test, experiment and (with ``dev``) development-set figures of the model in ``folder``."""
    test = evaluate(vehicle, folder, scratch / "eval")
    run_mmf("experiment", vehicle, "--adapter", str(folder), "--out", str(scratch / "experiment"))
    experiment = json.loads((scratch / "experiment" / f"{vehicle}-experiment.json").read_text(encoding="utf-8"))
    overall = experiment["success_overall"]
    return {
        "test": test,
        "dev": evaluate(vehicle, folder, scratch / "dev", dev) if dev else None,
        "slm": overall["slm"]["served"],
        "rule_based": overall["rule_based"]["served"],
        "tasks": overall["slm"]["tasks"],
        "failures": [
            f"{f['session']}: {f['command']!r} as {', '.join(f['plan']) or 'nothing'}" for f in experiment["failures"]
        ],
    }


def share(value: float | None) -> str:
    return "-" if value is None else f"{value:.4f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="*", type=Path, help="model folders (default: every cached one)")
    parser.add_argument("--vehicle", default="zeno_ros")
    parser.add_argument("--dev", type=Path, help="a test file to score too (a dev column)")
    args = parser.parse_args()
    folders = args.folders or sorted(p for p in cache_root().glob(f"{args.vehicle}-*") if read_metadata(p))
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores; vehicle {args.vehicle}")
    dev_head = (" dev |", "---|") if args.dev else ("", "")
    print(f"| model | epoch | val | val plans |{dev_head[0]} test | SLM | rule-based | SLM failures |")
    print(f"|---|---|---|---|{dev_head[1]}---|---|---|---|")
    for folder in folders:
        meta = read_metadata(folder) or {}
        # A usual run's chosen epoch and its validation figures, in the record a refit keeps of its chooser.
        chosen = meta.get("refit") or refit_metadata(folder, meta)
        epoch, sequence, plans = (
            chosen["kept_epoch"],
            chosen["validation_sequence_accuracy"],
            chosen["validation_plan_accuracy"],
        )
        with tempfile.TemporaryDirectory() as scratch:
            got = measure(args.vehicle, folder, Path(scratch), args.dev)
        right, count = got["test"]
        dev = f" {got['dev'][0]}/{got['dev'][1]} |" if got["dev"] else ""
        refit = " (refit)" if meta.get("refit") else ""
        failures = "; ".join(got["failures"]) or "-"
        print(
            f"| {folder.name}{refit} | {epoch} | {share(sequence)} | {share(plans)} |{dev} {right}/{count} "
            f"| {got['slm']}/{got['tasks']} | {got['rule_based']}/{got['tasks']} | {failures} |",
            flush=True,
        )


if __name__ == "__main__":
    main()
