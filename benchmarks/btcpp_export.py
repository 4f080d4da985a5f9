"""How long exporting every Zeno tree as BehaviorTree.CPP v4 XML takes (`mmf tree zeno_ros --format btcpp`).

Each repetition takes the loaded spec and the missions file's operations and writes the whole file: a tree
per task tag and subtree, the leaves' ports read from their factories, the TreeNodesModel. With
``--checker`` it also times the real BT.CPP creating every tree of the file (``make setup-btcpp``); with
``--cli`` the whole command in a fresh process (start-up, plugins, spec, export, writing). Run:

    .venv/bin/python benchmarks/btcpp_export.py [--repeat 20] [--target 1.0] [--checker] [--cli]

Exits with code 1 when the median export (and, with ``--cli``, the median command) is slower than ``--target``.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from mmframework.btcpp import export_btcpp
from mmframework.plugins import make_host


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=20)
    parser.add_argument("--target", type=float, default=1.0, help="most seconds the median export may take")
    parser.add_argument("--checker", action="store_true", help="also time BT.CPP creating every exported tree")
    parser.add_argument("--cli", action="store_true", help="also time `mmf tree zeno_ros --format btcpp -o FILE`")
    args = parser.parse_args()
    host = make_host()
    started = time.perf_counter()
    spec = host.load_vehicle("zeno_ros")
    operations = [*spec.operations, *host.vehicle_for(spec).extra_operations()]
    loading = time.perf_counter() - started
    times: list[float] = []
    text = ""
    for _ in range(args.repeat):
        started = time.perf_counter()
        text = export_btcpp(spec, host, operations)
        times.append(time.perf_counter() - started)
    median = statistics.median(times)
    trees = text.count("<BehaviorTree ")
    print(f"zeno_ros: {trees} BehaviorTrees, {len(text):,} characters")
    print(f"spec and missions loaded in {loading * 1000:.1f} ms (once)")
    print(f"export: median {median * 1000:.2f} ms, max {max(times) * 1000:.2f} ms over {args.repeat} runs")
    if args.checker:
        from mmframework.testing.btcpp import checker_missing_reason, checker_path, run_checker

        checker = checker_path()
        if checker is None:
            print(checker_missing_reason())
            return 1
        with tempfile.TemporaryDirectory() as folder:
            xml = Path(folder) / "zeno_ros.xml"
            xml.write_text(text, encoding="utf-8")
            started = time.perf_counter()
            created = run_checker(checker, xml).count("\n")
            print(f"BT.CPP created {created} trees in {(time.perf_counter() - started) * 1000:.1f} ms (one process)")
    slowest = median
    if args.cli:
        with tempfile.TemporaryDirectory() as folder:
            command = [
                sys.executable,
                "-m",
                "mmframework",
                "tree",
                "zeno_ros",
                "--format",
                "btcpp",
                "-o",
                f"{folder}/z.xml",
            ]
            runs: list[float] = []
            for _ in range(5):
                started = time.perf_counter()
                subprocess.run(command, check=True, capture_output=True)
                runs.append(time.perf_counter() - started)
        slowest = max(slowest, statistics.median(runs))
        print(f"mmf tree zeno_ros --format btcpp -o FILE: median {statistics.median(runs):.2f} s over 5 processes")
    return 0 if slowest <= args.target else 1


if __name__ == "__main__":
    sys.exit(main())
