"""Time to build a vehicle's whole dataset (thesis 7.1 shape: about 2,000 plan examples for rami_poc).

    .venv/bin/python benchmarks/dataset_build.py [--vehicle rami_poc] [--runs 7] [--seed 13]

Each run builds train, validation, test and self-reflection records in memory, through the same
prompt builders the manager uses (no files are written). Prints the machine, the record counts and
the median, minimum and maximum wall-clock time over the runs; the first, warm-up run is not counted.
The target is a median under 2 seconds.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time


def machine() -> str:
    """CPU, cores, Python and load, so that figures from different machines are not compared blindly."""
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as handle:
            cpu = next((line.split(":", 1)[1].strip() for line in handle if line.startswith("model name")), cpu)
    except OSError:
        pass
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg()) if hasattr(os, "getloadavg") else "n/a"
    return (
        f"{cpu}; {os.cpu_count()} cores; Python {platform.python_version()} on {platform.system()}; load average {load}"
    )


def main() -> int:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--vehicle", default="rami_poc", help="vehicle name or spec file")
    parser.add_argument("--runs", type=int, default=7, help="timed runs (after one warm-up run)")
    parser.add_argument("--seed", type=int, default=None, help="dataset seed (default: the spec's)")
    args = parser.parse_args()

    from mmframework.dataset import build_dataset
    from mmframework.plugins import make_host

    host = make_host()
    spec = host.load_vehicle(args.vehicle)
    dataset = build_dataset(host.vehicle_for(spec), seed=args.seed)  # warm-up: imports, template compilation
    times = []
    for _ in range(args.runs):
        start = time.perf_counter()
        build_dataset(host.vehicle_for(spec), seed=args.seed)
        times.append(time.perf_counter() - start)
    stats = dataset.stats
    records = stats.train + stats.val + stats.test
    print(f"machine: {machine()}")
    print(f"vehicle: {spec.vehicle.name}, seed {stats.seed}, keyword filter {'on' if stats.filtering else 'off'}")
    print(
        f"records: {records} ({stats.plan_examples} plan examples, "
        f"{sum(stats.self_reflection.values())} self-reflection, {stats.extra} plugin, {stats.test} test)"
    )
    print(
        f"build time over {args.runs} runs: median {statistics.median(times):.3f} s, "
        f"min {min(times):.3f} s, max {max(times):.3f} s"
    )
    print(f"per record: {statistics.median(times) / records * 1e6:.0f} us")
    return 0 if statistics.median(times) < 2.0 else 1


if __name__ == "__main__":
    sys.exit(main())
