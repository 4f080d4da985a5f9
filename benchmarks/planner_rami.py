"""Train the vehicle's default planner on its real dataset and evaluate it with confidence.

Run alone (other torch processes on the 2 cores distort every number):

    .venv/bin/python benchmarks/planner_rami.py [--vehicle rami_poc] [--epochs N] [--out DIR]

The same as ``mmf train rami_poc`` then ``mmf evaluate rami_poc`` (the model lands in the usual
cache, so a later ``mmf plan rami_poc`` reuses it), plus one summary table: train time and peak
RSS, test accuracy overall / context-dependent / context-free, invented tags with the constraint
on and off, AUROC of CS/OC/SRC, the CS gap between correct and incorrect plans, and the threshold
suggested for a 5 % accepted-plan error.
"""

from __future__ import annotations

import argparse
import resource
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vehicle", default="rami_poc")
    parser.add_argument("--epochs", type=int, help="override model.training.epochs")
    parser.add_argument("--examples-per-batch", type=int, help="override dataset.examples_per_batch")
    parser.add_argument("--no-confidence", action="store_true", help="skip OC/SRC/CS")
    parser.add_argument("--force", action="store_true", help="retrain even when a model is cached")
    parser.add_argument("--target-error", type=float, default=0.05)
    parser.add_argument("--out", type=Path, help="report folder (default reports/<vehicle>-bench)")
    args = parser.parse_args()

    from mmframework.cli.model import ProgressBar, epoch_table
    from mmframework.evaluation import evaluate_planner, test_items, write_report
    from mmframework.plugins import make_host
    from mmframework.training import TrainOverrides, apply_overrides, format_params, load_planner, train_vehicle

    host = make_host()
    spec = host.load_vehicle(args.vehicle)
    overrides = TrainOverrides(epochs=args.epochs, examples_per_batch=args.examples_per_batch)
    bar = ProgressBar()
    outcome = train_vehicle(spec, host, force=args.force, progress=bar, overrides=overrides)
    bar.close()
    meta = outcome.metadata
    print(f"model: {outcome.adapter_dir} ({'trained now' if outcome.trained else 'cached'})")
    print(epoch_table(meta["history"]))
    planner = load_planner(spec, host, adapter=outcome.adapter_dir)
    items, source = test_items(apply_overrides(spec, overrides), host)
    started = time.perf_counter()
    report = evaluate_planner(
        spec,
        planner,
        items,
        host=host,
        source=source,
        confidence=not args.no_confidence,
        target_error=args.target_error,
    )
    eval_seconds = time.perf_counter() - started
    written = write_report(report, args.out or ROOT / "reports" / f"{spec.vehicle.name}-bench")
    ctx, free = report.context["context_dependent"], report.context["context_free"]
    rows = [
        ("train time", f"{meta['seconds']:.0f} s ({len(meta['history'])} epochs, best {meta['best_epoch']})"),
        ("trainable parameters", format_params(meta["trainable_parameters"], meta["total_parameters"])),
        ("peak RSS (train)", f"{meta['peak_rss_mb']:.0f} MB"),
        ("test examples", f"{report.count} ({source})"),
        ("test sequence accuracy", f"{report.accuracy:.3f}"),
        ("  context-dependent", f"{ctx.accuracy or 0:.3f} ({ctx.correct}/{ctx.count})"),
        ("  context-free", f"{free.accuracy or 0:.3f} ({free.correct}/{free.count})"),
        ("invented tags", f"constrained {report.invented.constrained}, unconstrained {report.invented.unconstrained}"),
    ]
    cal = report.calibration
    if cal is not None:

        def auc(name: str) -> str:
            value = cal.auroc[name]
            return "n/a" if value is None else f"{value:.3f}"

        rows += [
            ("AUROC CS / OC / SRC", f"{auc('cs')} / {auc('oc')} / {auc('src')}"),
            ("CS gap (correct - incorrect)", "n/a" if cal.cs_gap is None else f"{cal.cs_gap:.1f} points"),
            ("ECE of CS", f"{cal.ece['cs']:.3f}"),
        ]
        if cal.at_threshold is not None:
            rows.append(
                (
                    f"at threshold {cal.threshold:g}",
                    f"{cal.at_threshold.clarification_rate:.1%} clarified, "
                    f"{cal.at_threshold.accepted_error_rate:.1%} of accepted wrong",
                )
            )
        if cal.suggested is not None:
            rows.append(
                (
                    f"suggested threshold ({args.target_error:.0%} error)",
                    "clarify all"
                    if cal.suggested.asks_always
                    else f"{cal.suggested.threshold:.1f} ({cal.suggested.clarification_rate:.1%} clarified)",
                )
            )
    rows += [
        ("evaluation time", f"{eval_seconds:.0f} s"),
        ("peak RSS (process)", f"{resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB"),
        ("report", str(written.markdown)),
    ]
    width = max(len(k) for k, _ in rows)
    for key, value in rows:
        print(f"{key:<{width}}  {value}")
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    raise SystemExit(main())
