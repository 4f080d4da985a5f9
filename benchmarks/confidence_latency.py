"""Latency of one plan with full confidence (1 plan + 7 OC plans + 5 SRC answers, 3 generate calls) and novelty.

Run alone (other torch processes on the 2 cores distort every number):

    .venv/bin/python benchmarks/confidence_latency.py [--vehicle rami_poc] [--requests 40]

Uses the vehicle's trained model when one is cached; otherwise trains a small one of the toy test
vehicle with the embedded default backend (``--epochs``, ``--examples-per-batch``) into a temporary
cache. Prints median and p95 latency of the plan alone, with confidence, and with confidence, the
novelty signal (the command's MiniLM embedding against the training commands) and the manager's decision,
plus generate calls per request and peak RSS. The target of issue 26 is a median of at most 300 ms for the
last row.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TOY_SPEC = ROOT / "tests" / "confidence" / "toy_vehicle.yaml"


def percentile(values: list[float], share: float) -> float:
    """Nearest-rank percentile."""
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, max(0, round(share * len(ordered) + 0.5) - 1))]


class CountingPlanner:
    """Wraps a planner and counts ``generate`` calls."""

    def __init__(self, inner: object) -> None:
        self.inner = inner
        self.calls = 0

    def generate(self, prompts, *, constraint, temperature=0.0, seed=None):  # type: ignore[no-untyped-def]
        self.calls += 1
        return self.inner.generate(prompts, constraint=constraint, temperature=temperature, seed=seed)  # type: ignore[attr-defined]

    def save(self, directory: Path) -> None:
        self.inner.save(directory)  # type: ignore[attr-defined]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vehicle", help="vehicle name or spec file (default: the toy test vehicle)")
    parser.add_argument("--requests", type=int, default=40, help="timed requests")
    parser.add_argument("--epochs", type=int, default=1, help="epochs when a model must be trained")
    parser.add_argument("--examples-per-batch", type=int, default=16, help="examples when a model must be trained")
    parser.add_argument("--threads", type=int, default=2, help="torch threads")
    parser.add_argument("--adapter", type=Path, help="a backend model folder to load directly (no metadata needed)")
    args = parser.parse_args()

    import torch

    torch.set_num_threads(args.threads)
    from mmframework.confidence.decision import decide, thesis_policy
    from mmframework.confidence.scorer import plan_command
    from mmframework.memory import MissionMemory
    from mmframework.plugins import make_host
    from mmframework.prompts import output_tags
    from mmframework.training import (
        TrainOverrides,
        backend_for,
        find_adapter,
        load_planner,
        model_novelty,
        train_vehicle,
    )

    host = make_host()
    if args.vehicle:
        spec = host.load_vehicle(args.vehicle)
    else:
        text = TOY_SPEC.read_text().replace("backend: lookup", "backend: minilm-seq2seq")
        spec_file = Path(tempfile.mkdtemp()) / "toy_vehicle.yaml"
        spec_file.write_text(text)
        spec = host.load_vehicle(str(spec_file))
    if args.adapter is None and find_adapter(spec) is None:
        os.environ.setdefault("MMF_CACHE_DIR", tempfile.mkdtemp(prefix="mmf-bench-"))
        if find_adapter(spec) is None:
            print(f"training a small {spec.model.backend} model of {spec.vehicle.name} ...", file=sys.stderr)
            train_vehicle(
                spec, host, overrides=TrainOverrides(epochs=args.epochs, examples_per_batch=args.examples_per_batch)
            )
    inner = backend_for(spec, host).load(args.adapter) if args.adapter else load_planner(host.vehicle_for(spec))
    folder = args.adapter or find_adapter(spec)
    novelty = model_novelty(spec, host, folder)  # computed and cached once when the folder lacks it
    policy = thesis_policy(spec)
    known = set(output_tags(host.vehicle_for(spec)))
    planner = CountingPlanner(inner)
    from mmframework.dataset import build_dataset

    records = [r for r in build_dataset(host.vehicle_for(spec)).test if r.prompt_type == "classic"]
    if not records:
        print("no classic test records", file=sys.stderr)
        return 1
    requests = [records[i % len(records)] for i in range(args.requests)]
    # warm-up: first calls allocate buffers and load kernels
    for r in requests[:3]:
        plan_command(host.vehicle_for(spec), planner, MissionMemory(spec, dict(r.memory)), r.command)
        novelty.similarity([r.command])
    rows = {}
    modes = (("plan only", False, False), ("plan + confidence", True, False), ("+ novelty, decision", True, True))
    for label, confidence, with_novelty in modes:
        times = []
        planner.calls = 0
        for i, r in enumerate(requests):
            memory = MissionMemory(spec, dict(r.memory))
            started = time.perf_counter()
            scored = plan_command(host.vehicle_for(spec), planner, memory, r.command, confidence=confidence, seed=i)
            if with_novelty and scored.confidence is not None:
                similarity = novelty.similarity([scored.command])[0]
                tags = [t for t in scored.plan.split(", ") if t]
                c = scored.confidence
                decide(tags, [t for t in tags if t not in known], policy, oc=c.oc, src=c.src, similarity=similarity)
            times.append(1000 * (time.perf_counter() - started))
        rows[label] = (statistics.median(times), percentile(times, 0.95), planner.calls / len(requests))
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(
        f"vehicle {spec.vehicle.name}, backend {spec.model.backend}, {args.requests} requests, "
        f"{torch.get_num_threads()} torch threads"
    )
    print(f"training commands in the novelty index: {len(novelty.vectors)}")
    print(f"{'':<22}{'median ms':>10}{'p95 ms':>10}{'generate calls':>16}")
    for label, (median, p95, calls) in rows.items():
        print(f"{label:<22}{median:>10.1f}{p95:>10.1f}{calls:>16.1f}")
    print(f"peak RSS {rss:.0f} MB")
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    raise SystemExit(main())
