"""Commands about the planner model: train, plan, evaluate.

Heavy imports (torch through the backends, matplotlib) happen inside the command functions.
"""

from __future__ import annotations

import json
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from mmframework.errors import MmfError

from .app import app, echo, host
from .progress import StageProgress, TrainingProgress, duration

if TYPE_CHECKING:
    from mmframework.planner.backend import EpochMetrics
    from mmframework.training import TrainPlan


def epoch_table(history: Sequence[EpochMetrics] | Sequence[dict[str, Any]]) -> str:
    """The per-epoch table, like thesis Table 1, with the plans' own sequence accuracy added."""
    lines = [
        f"{'Epoch (Step)':<14}{'Training Loss':>15}{'Validation Loss':>17}{'Token Accuracy':>16}"
        f"{'Sequence Accuracy':>19}{'Plan Accuracy':>15}"
    ]
    for h in history:
        row = h if isinstance(h, dict) else h.__dict__
        label = f"{row['epoch']} ({row['steps']})"
        plans = _share(row.get("plan_accuracy"))  # absent from the history of older models
        lines.append(
            f"{label:<14}{row['train_loss']:>15.4f}{row['val_loss']:>17.4f}{row['token_accuracy']:>16.4f}"
            f"{row['sequence_accuracy']:>19.4f}{plans:>15}"
        )
    return "\n".join(lines)


def _share(value: float | None) -> str:
    return "-" if value is None else f"{value:.4f}"


@app.command("train")
def train_command(
    vehicle: Annotated[str, typer.Argument(help="Registered vehicle name or spec file.")],
    force: Annotated[bool, typer.Option("--force", help="Retrain even when a matching model exists.")] = False,
    resume: Annotated[bool, typer.Option("--resume", help="Continue an interrupted run from its last epoch.")] = False,
    dataset_seed: Annotated[int | None, typer.Option("--dataset-seed", help="Seed of the dataset builder.")] = None,
    epochs: Annotated[int | None, typer.Option("--epochs", min=1, help="Override model.training.epochs.")] = None,
    examples_per_batch: Annotated[
        int | None, typer.Option("--examples-per-batch", min=1, help="Override dataset.examples_per_batch.")
    ] = None,
    seed: Annotated[int | None, typer.Option("--seed", help="Override model.training.seed.")] = None,
) -> None:
    """Fine-tune the vehicle's planner; a no-op when a model of the same spec and dataset exists."""
    from mmframework.evaluation.plots import draw_training_curves
    from mmframework.training import TrainOutcome, TrainOverrides, format_params, train_vehicle

    h = host()
    spec = h.load_vehicle(vehicle)
    overrides = TrainOverrides(
        epochs=epochs, examples_per_batch=examples_per_batch, dataset_seed=dataset_seed, seed=seed
    )
    bar = TrainingProgress()

    def started(plan: TrainPlan) -> None:
        bar.close()  # a refit's usual run may have drawn a bar already
        s = plan.settings
        what = "resuming" if plan.resume else "training"
        echo(
            f"{what} {spec.vehicle.name} ({plan.backend}): {plan.train_examples} training / "
            f"{plan.val_examples} validation examples, {s.epochs} epochs, batch {s.batch_size} x "
            f"{s.gradient_accumulation}, lr {s.learning_rate:g}"
        )
        if plan.refit:
            echo(
                f"refit on training + validation examples, keeping epoch {plan.refit['kept_epoch']} "
                f"(chosen by validation in {plan.refit['chosen_by']})"
            )
        echo(f"model folder: {plan.adapter_dir}")

    curves: list[Path] = []

    def trained(run: TrainOutcome) -> None:
        if (drawn := draw_training_curves(run)) is not None:
            curves.append(drawn)

    try:
        outcome = train_vehicle(
            spec,
            h,
            force=force,
            resume=resume,
            progress=bar,
            overrides=overrides,
            on_start=started,
            on_trained=trained,
        )
    except KeyboardInterrupt:
        bar.close()
        flags = " ".join(f"--{k.replace('_', '-')} {v}" for k, v in overrides.as_dict().items())
        again = f"mmf train {vehicle} --resume" + (f" {flags}" if flags else "")
        print(f"\nno model was written; continue with `{again}`", file=sys.stderr)
        raise typer.Exit(130) from None
    bar.close()
    meta = outcome.metadata
    if not outcome.trained:
        echo(f"up to date: {outcome.adapter_dir} (use --force to retrain)")
    params = format_params(int(meta.get("trainable_parameters", 0)), int(meta.get("total_parameters", 0)))
    echo(f"trainable parameters: {params}")
    history = meta.get("history", [])
    if history:
        echo("")
        echo(epoch_table(history))
        echo("")
    echo(
        f"best epoch: {meta.get('best_epoch')}{' (stopped early)' if meta.get('stopped_early') else ''}; "
        f"time {duration(float(meta.get('seconds', 0.0)))}; peak RSS {float(meta.get('peak_rss_mb', 0.0)):.0f} MB"
    )
    refit = meta.get("refit")
    if refit:
        echo(
            f"refit: epoch {refit['kept_epoch']} kept, as chosen in {refit['chosen_by']} (validation "
            f"{_share(refit['validation_sequence_accuracy'])}, plans {_share(refit['validation_plan_accuracy'])}); "
            "the validation columns above score examples this model trained on"
        )
    if curves and outcome.trained:
        echo(f"training curves: {curves[-1]}")


def _load(vehicle: str, adapter: Path | None) -> tuple[Any, Any, Any]:
    from mmframework.store import load_planner

    h = host()
    spec = h.load_vehicle(vehicle)
    return h, spec, load_planner(spec, h, adapter=adapter)


@app.command("plan")
def plan_command(
    vehicle: Annotated[str, typer.Argument(help="Registered vehicle name or spec file.")],
    command: Annotated[str, typer.Argument(help="The operator's command.")],
    memory: Annotated[Path | None, typer.Option("--memory", help="Mission memory JSON (field -> value).")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
    verbose: Annotated[bool, typer.Option("--verbose", help="Also print the prompt.")] = False,
    confidence: Annotated[bool, typer.Option("--confidence", help="Also compute OC, SRC and CS.")] = False,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the paraphrases and of the sampled OC plans.")] = 0,
    adapter: Annotated[Path | None, typer.Option("--adapter", help="Model folder instead of the cache.")] = None,
) -> None:
    """Plan one command with the trained model (and, with --confidence, say whether to ask back)."""
    from mmframework.confidence.scorer import plan_command as make_plan
    from mmframework.memory import MissionMemory
    from mmframework.training import load_planner

    h = host()
    spec = h.load_vehicle(vehicle)
    # The memory file is read before the model loads: a bad file fails in a moment, not after seconds.
    mission = MissionMemory.load(spec, memory) if memory is not None else MissionMemory.defaults(spec)
    planner = load_planner(spec, h, adapter=adapter)
    started = time.perf_counter()
    result = make_plan(spec, planner, mission, command, host=h, confidence=confidence, seed=seed)
    elapsed = time.perf_counter() - started
    if as_json:
        data: dict[str, Any] = {
            "vehicle": spec.vehicle.name,
            "command": result.command,
            "plan": result.plan,
            "tags": [t for t in result.plan.split(", ") if t],
            "seconds": round(elapsed, 4),
        }
        if verbose:
            data["prompt"] = result.prompt
        if result.confidence is not None:
            c = result.confidence
            data |= {
                "oc": c.oc,
                "src": c.src,
                "cs": c.cs,
                "threshold": c.threshold,
                "needs_clarification": c.needs_clarification,
            }
            if verbose:
                data["confidence"] = c.as_dict()
        echo(json.dumps(data, sort_keys=True))
        return
    if verbose:
        echo(result.prompt)
        echo("")
    echo(f"plan: {result.plan}")
    if result.confidence is not None:
        c = result.confidence
        verdict = "needs clarification" if c.needs_clarification else "accepted"
        echo(f"OC {c.oc:.1f}  SRC {c.src:.1f}  CS {c.cs:.1f}  (threshold {c.threshold:g}: {verdict})")
        if verbose:
            for variant, plan in zip(c.oc_variants, c.oc_plans, strict=True):
                echo(f"  OC  {variant!r} -> {plan}")
            for variant, answer in zip(c.src_variants, c.src_answers, strict=True):
                echo(f"  SRC {variant!r} -> {answer}")


@app.command("evaluate")
def evaluate_command(
    vehicle: Annotated[str, typer.Argument(help="Registered vehicle name or spec file.")],
    test_file: Annotated[Path | None, typer.Option("--test-file", help="External JSONL test cases.")] = None,
    out: Annotated[Path | None, typer.Option("--out", help="Report folder (default reports/<vehicle>/).")] = None,
    no_confidence: Annotated[bool, typer.Option("--no-confidence", help="Skip OC/SRC/CS (much faster).")] = False,
    unconstrained: Annotated[
        bool, typer.Option("--unconstrained", help="Report free decoding (the constrained run is the comparison).")
    ] = False,
    target_error: Annotated[
        float, typer.Option("--target-error", min=0.0, max=1.0, help="Accepted-plan error for the suggested threshold.")
    ] = 0.05,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the paraphrases and of the sampled OC plans.")] = 0,
    adapter: Annotated[Path | None, typer.Option("--adapter", help="Model folder instead of the cache.")] = None,
) -> None:
    """Evaluate the trained model: the thesis's detailed metrics report plus confidence calibration."""
    from mmframework.evaluation import evaluate_planner, render_markdown, test_items, write_report
    from mmframework.training import apply_overrides, find_adapter, read_metadata, trained_overrides

    if test_file is not None:
        from mmframework.errors import DatasetError
        from mmframework.fileio import check_input

        check_input(test_file, "test file", error=DatasetError)  # before the model loads
    h, spec, planner = _load(vehicle, adapter)
    folder = adapter or find_adapter(spec)
    meta = read_metadata(folder) if folder is not None else None
    overrides = trained_overrides(meta)
    data_spec = apply_overrides(spec, overrides)  # the test split of the dataset the model was trained on
    items, source = test_items(data_spec, h, test_file=test_file)
    if not items:
        raise MmfError("no test examples to evaluate")

    progress = StageProgress()

    report = evaluate_planner(
        spec,
        planner,
        items,
        host=h,
        source=source,
        confidence=not no_confidence,
        constrained=False if unconstrained else None,
        target_error=target_error,
        seed=seed,
        progress=progress,
    )
    written = write_report(report, out or Path("reports") / spec.vehicle.name)
    echo(render_markdown(report))
    echo(f"wrote {written.json}, {written.markdown}, " + ", ".join(str(p) for p in written.figures))
