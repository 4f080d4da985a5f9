"""Planner-process cost of a saved model: peak RSS, load time, latencies (fresh process).

.venv/bin/python benchmarks/planner_inference.py /tmp/planner_bench_model [--threads N]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mmframework.planner.backend import OneOf, TagSequence
from mmframework.planner.training_loop import peak_rss_mb
from tests.planner import synthetic as syn


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("model", type=Path)
    parser.add_argument("--threads", type=int, default=0)
    args = parser.parse_args()
    import torch

    if args.threads:
        torch.set_num_threads(args.threads)
    import json

    from mmframework.plugins import make_host

    start = time.perf_counter()
    backend = json.loads((args.model / "planner.json").read_text())["backend"]
    model = make_host().model_backends().get(backend)().load(args.model)
    load_s = time.perf_counter() - start
    test = syn.examples(3, hard=True, seed=11)
    reflect = syn.reflection_examples(5, seed=12)
    tags, answers = TagSequence(syn.TAGS), OneOf(("1.0", "0.5", "0.0"))
    model.generate([test[0].prompt], constraint=tags)  # warm-up
    one: list[float] = []
    for ex in test:
        s = time.perf_counter()
        model.generate([ex.prompt], constraint=tags)
        one.append((time.perf_counter() - s) * 1000)
    both: list[float] = []
    for i in range(15):
        s = time.perf_counter()
        model.generate([ex.prompt for ex in test[i : i + 7]], constraint=tags, temperature=0.9, seed=i)
        model.generate([ex.prompt for ex in reflect], constraint=answers)
        both.append((time.perf_counter() - s) * 1000)
    print(f"load {load_s:.2f} s | peak RSS {peak_rss_mb():.0f} MB | threads {torch.get_num_threads()}")
    print(f"greedy constrained b1: p50 {statistics.median(one):.1f} ms, p90 {sorted(one)[int(0.9 * len(one))]:.1f} ms")
    print(f"7 sampled plans + 5 reflections: p50 {statistics.median(both):.1f} ms, max {max(both):.1f} ms")


if __name__ == "__main__":
    main()
