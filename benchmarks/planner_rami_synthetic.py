"""Benchmark the default planner backend on a RAMI-like synthetic dataset.

Run alone (other torch processes on the 2 cores distort every number):

    .venv/bin/python benchmarks/planner_rami_synthetic.py [--epochs N] [--frozen N] ...

Prints one table: train time, peak RSS, val / hard-test sequence accuracy (overall,
context-dependent, context-free), invented tags with the constraint off, latency.
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from mmframework.planner.backend import OneOf, TagSequence, TrainExample, TrainSettings
from mmframework.planner.minilm_seq2seq import MiniLMSeq2SeqBackend
from mmframework.planner.training_loop import peak_rss_mb
from tests.planner import synthetic as syn


def accuracy(model: object, data: list[TrainExample], constrained: bool) -> dict[str, float]:
    """Sequence accuracy overall / context-dependent / context-free, invented tags."""
    from mmframework.planner.minilm_seq2seq import MiniLMPlanner

    assert isinstance(model, MiniLMPlanner)
    right: list[bool] = []
    invented = 0
    for start in range(0, len(data), 32):
        chunk = data[start : start + 32]
        constraint = TagSequence(syn.TAGS) if constrained else None
        outs = model.generate([ex.prompt for ex in chunk], constraint=constraint)
        for ex, out in zip(chunk, outs, strict=True):
            right.append(out == ex.target)
            invented += any(tag not in syn.TAGS for tag in out.split(", "))
    ctx = [r for r, ex in zip(right, data, strict=True) if syn.is_context_dependent(ex)]
    free = [r for r, ex in zip(right, data, strict=True) if not syn.is_context_dependent(ex)]
    return {
        "all": sum(right) / len(right),
        "ctx": sum(ctx) / max(1, len(ctx)),
        "free": sum(free) / max(1, len(free)),
        "invented": invented,
    }


def errors(model: object, data: list[TrainExample], limit: int = 12) -> list[str]:
    from mmframework.planner.minilm_seq2seq import MiniLMPlanner

    assert isinstance(model, MiniLMPlanner)
    out: list[str] = []
    for ex in data:
        got = model.generate([ex.prompt], constraint=TagSequence(syn.TAGS))[0]
        if got != ex.target:
            ctx = ex.prompt.splitlines()[1]
            cmd = ex.prompt.splitlines()[2]
            out.append(f"  {cmd} | {ctx} | want '{ex.target}' got '{got}'")
            if len(out) >= limit:
                break
    return out


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--per-case", type=int, default=85)
    parser.add_argument("--reflections", type=int, default=150)
    parser.add_argument("--epochs", type=int, default=TrainSettings.epochs)
    parser.add_argument("--frozen", type=int, default=TrainSettings.frozen_encoder_epochs)
    parser.add_argument("--oversample", type=int, default=TrainSettings.context_oversampling)
    parser.add_argument("--lr", type=float, default=TrainSettings.learning_rate)
    parser.add_argument("--layers", type=int, default=2)
    parser.add_argument("--out", default="/tmp/planner_bench_model")
    parser.add_argument("--top-layers", type=int, default=3, help="LoRA on this many top layers; 0 = all")
    parser.add_argument("--threads", type=int, default=0, help="torch threads (0 = torch default)")
    parser.add_argument("--show-errors", action="store_true")
    args = parser.parse_args()
    if args.threads:
        import torch

        torch.set_num_threads(args.threads)

    data = syn.examples(args.per_case, hard=False, seed=0) + syn.reflection_examples(args.reflections, 1)
    random.Random(0).shuffle(data)
    cut = int(0.8 * len(data))
    train, val = data[:cut], data[cut:]
    test = syn.examples(10, hard=True, seed=99)
    settings = TrainSettings(
        epochs=args.epochs,
        frozen_encoder_epochs=args.frozen,
        context_oversampling=args.oversample,
        learning_rate=args.lr,
        output_tags=syn.TAGS,
        seed=42,  # the seed of the recorded figures
    )
    backend = MiniLMSeq2SeqBackend(decoder_layers=args.layers, lora_top_layers=args.top_layers or None)

    def progress(step: int, total: int, loss: float, eta: float) -> None:
        if step % 50 == 0 or step == total:
            print(f"step {step}/{total} loss {loss:.4f} eta {eta:.0f}s", file=sys.stderr, flush=True)

    result = backend.train(train, val, settings, Path(args.out), progress=progress)
    print(f"{'epoch':>5} {'train':>7} {'val':>7} {'tok':>6} {'seq':>6} {'sec':>6}")
    for h in result.history:
        print(
            f"{h.epoch:>5} {h.train_loss:7.4f} {h.val_loss:7.4f} {h.token_accuracy:6.3f} "
            f"{h.sequence_accuracy:6.3f} {h.seconds:6.1f}"
        )
    model = backend.load(Path(args.out))
    plan_val = [ex for ex in val if ex.prompt_type != "reflection"]
    v = accuracy(model, plan_val, True)
    t = accuracy(model, test, True)
    free = accuracy(model, test, False)
    reflect = [ex for ex in val if ex.prompt_type == "reflection"]
    r_ok = sum(
        o == ex.target
        for ex, o in zip(
            reflect,
            model.generate([e.prompt for e in reflect], constraint=OneOf(("1.0", "0.5", "0.0"))),
            strict=True,
        )
    ) / max(1, len(reflect))

    one = [ex.prompt for ex in test[:40]]
    lat1 = []
    for p in one:
        s = time.perf_counter()
        model.generate([p], constraint=TagSequence(syn.TAGS))
        lat1.append((time.perf_counter() - s) * 1000)
    seven = [test[i].prompt for i in range(7)]
    five = [ex.prompt for ex in reflect[:5]]
    lat7, latc = [], []
    for i in range(10):
        s = time.perf_counter()
        model.generate(seven, constraint=TagSequence(syn.TAGS), temperature=0.9, seed=i)
        lat7.append((time.perf_counter() - s) * 1000)
        model.generate(five, constraint=OneOf(("1.0", "0.5", "0.0")))
        latc.append((time.perf_counter() - s) * 1000)

    rows = [
        ("train examples / val / hard test", f"{len(train)} / {len(val)} / {len(test)}"),
        ("epochs run (best)", f"{len(result.history)} ({result.best_epoch})"),
        ("train time", f"{result.seconds:.0f} s"),
        ("peak RSS (train+eval process)", f"{peak_rss_mb():.0f} MB"),
        ("trainable / total params", f"{result.trainable_parameters:,} / {result.total_parameters:,}"),
        ("val seq acc (plans) all / ctx / free", f"{v['all']:.3f} / {v['ctx']:.3f} / {v['free']:.3f}"),
        ("val reflection acc", f"{r_ok:.3f}"),
        ("hard test seq acc all / ctx / free", f"{t['all']:.3f} / {t['ctx']:.3f} / {t['free']:.3f}"),
        ("hard test unconstrained acc", f"{free['all']:.3f}"),
        ("invented tags constrained / free", f"{t['invented']} / {free['invented']}"),
        ("greedy constrained latency b1 p50 / p90", f"{statistics.median(lat1):.1f} / {sorted(lat1)[35]:.1f} ms"),
        ("7 sampled plans in one batch p50", f"{statistics.median(lat7):.1f} ms"),
        ("7 plans + 5 reflections p50", f"{statistics.median(latc):.1f} ms"),
    ]
    width = max(len(k) for k, _ in rows)
    for k, val_ in rows:
        print(f"{k:<{width}}  {val_}")
    if args.show_errors:
        print("hard-test errors:")
        print("\n".join(errors(model, test)))


if __name__ == "__main__":
    main()
