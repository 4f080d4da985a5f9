"""Commands about the planner model: train, evaluate, calibrate (`mmf plan` is in plan.py).

Heavy imports (torch through the backends, matplotlib) happen inside the command functions.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from mmframework.errors import MmfError

from .app import app, echo, host
from .progress import StageProgress, TrainingProgress, duration

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.planner.backend import EpochMetrics
    from mmframework.trained import TrainedModel
    from mmframework.training import TrainPlan


def epoch_table(history: Sequence[EpochMetrics] | Sequence[dict[str, Any]], *, validated: bool = True) -> str:
    """The per-epoch table, like thesis Table 1, with the plans' own sequence accuracy added.

    A run without validation examples (a refit) has no validation figures: its columns show a dash.
    """
    lines = [
        f"{'Epoch (Step)':<14}{'Training Loss':>15}{'Validation Loss':>17}{'Token Accuracy':>16}"
        f"{'Sequence Accuracy':>19}{'Plan Accuracy':>15}"
    ]
    for h in history:
        row = h if isinstance(h, dict) else h.__dict__
        label = f"{row['epoch']} ({row['steps']})"
        plans = _share(row.get("plan_accuracy") if validated else None)  # absent from older models' histories
        val_loss, tokens, sequences = (
            (f"{row[k]:.4f}" if validated else "-") for k in ("val_loss", "token_accuracy", "sequence_accuracy")
        )
        lines.append(f"{label:<14}{row['train_loss']:>15.4f}{val_loss:>17}{tokens:>16}{sequences:>19}{plans:>15}")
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
    """Fine-tune the vehicle's planner (and fit its decision when the spec asks); a no-op when it is cached."""
    from mmframework.confidence.decision import DECISION_FILE
    from mmframework.evaluation.plots import draw_training_curves
    from mmframework.training import TrainOutcome, TrainOverrides, format_params, train_vehicle

    loaded = host().vehicle(vehicle)
    spec = loaded.spec
    overrides = TrainOverrides(
        epochs=epochs, examples_per_batch=examples_per_batch, dataset_seed=dataset_seed, seed=seed
    )
    bar = TrainingProgress()

    def started(plan: TrainPlan) -> None:
        s = plan.settings
        what = "resuming" if plan.resume else "training"
        echo(
            f"{what} {spec.vehicle.name} ({plan.backend}): {plan.train_examples} training / "
            f"{plan.val_examples} validation examples, {s.epochs} epochs, batch {s.batch_size} x "
            f"{s.gradient_accumulation}, lr {s.learning_rate:g}"
        )
        if plan.refit:
            echo(
                f"refit: the {plan.refit['validation_examples']} validation examples train too; "
                f"epoch {plan.refit['kept_epoch']} (the last) is kept"
            )
        echo(f"model folder: {plan.adapter_dir}")

    curves: list[Path] = []

    def trained(run: TrainOutcome) -> None:
        if (drawn := draw_training_curves(run)) is not None:
            curves.append(drawn)

    try:
        outcome = train_vehicle(
            loaded,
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
    refit = bool(meta.get("refit"))
    history = meta.get("history", [])
    if history:
        echo("")
        echo(epoch_table(history, validated=not refit))
        echo("")
    kept = "kept epoch" if refit else "best epoch"
    echo(
        f"{kept}: {meta.get('best_epoch')}{' (stopped early)' if meta.get('stopped_early') else ''}; "
        f"time {duration(float(meta.get('seconds', 0.0)))}; peak RSS {float(meta.get('peak_rss_mb', 0.0)):.0f} MB"
    )
    if refit:
        echo("refit: trained on the validation examples too, so no validation figures")
    if curves and outcome.trained:
        echo(f"training curves: {curves[-1]}")
    if spec.confidence.novelty_limit == "fitted" and outcome.trained:
        from mmframework.confidence.decision import NoveltyLimit

        stored = NoveltyLimit.load(outcome.adapter_dir)
        if stored is not None:
            echo("")
            echo("confidence.novelty_limit is 'fitted': fitted on the development sets")
            _say_novelty_limit(stored)
    if spec.confidence.decision == "fitted" and not (outcome.adapter_dir / DECISION_FILE).is_file():
        echo("")
        echo("confidence.decision is 'fitted': fitting the decision (mmf calibrate)")
        _fit_and_report(loaded, _load_offline(loaded, outcome.adapter_dir), _spec_dev_set(loaded))


def _load_offline(vehicle: Vehicle, adapter: Path | None) -> TrainedModel:
    """The trained model as one bundle, for the offline commands: a model trained before novelty existed gets
    its novelty index rebuilt from its training split (``model_novelty``)."""
    from mmframework.trained import load_trained
    from mmframework.training import model_novelty

    return load_trained(vehicle, adapter=adapter, novelty=lambda folder: model_novelty(vehicle, folder))


def _model_folder(spec: Any, adapter: Path | None) -> Path:
    """The folder of the model ``adapter`` names, else the store's model of ``spec``."""
    from mmframework.store import find_adapter

    folder = adapter or find_adapter(spec)
    if folder is None:
        raise MmfError(f"no trained model for {spec.vehicle.name!r}: run `mmf train {spec.vehicle.name}`")
    return folder


def with_scheme(spec: Any, scheme: str | None) -> Any:
    """``spec`` with ``confidence.decision`` replaced by the command line's ``--decision``."""
    if scheme is None:
        return spec
    if scheme not in ("thesis", "fitted"):
        raise MmfError(f"--decision: expected 'thesis' or 'fitted', got {scheme!r}")
    return spec.model_copy(update={"confidence": spec.confidence.model_copy(update={"decision": scheme})})


DevSetOption = Annotated[
    str | None, typer.Option("--dev-set", help="A development set the spec names (data.dev_sets), by name.")
]


ExamSetOption = Annotated[
    str | None,
    typer.Option("--exam-set", help="An exam set the spec names (data.exam_sets), by name: report once, never choose."),
]


def _named_dev_set(vehicle: str, name: str) -> Path:
    """The file of the development set ``name`` of ``vehicle``'s spec, found before any model loads."""
    from mmframework.dataset.devsets import dev_set_file

    return dev_set_file(host().load_vehicle(vehicle), name)


def _named_exam_set(vehicle: str, name: str) -> Path:
    """The file of the exam set ``name`` of ``vehicle``'s spec, found before any model loads."""
    from mmframework.dataset.devsets import exam_set_file

    return exam_set_file(host().load_vehicle(vehicle), name)


DecisionOption = Annotated[
    str | None,
    typer.Option(
        "--decision",
        help="Decision scheme instead of the spec's confidence.decision: 'thesis' (CS against the threshold) "
        "or 'fitted' (the model's `mmf calibrate` fit).",
    ),
]


@app.command("evaluate")
def evaluate_command(
    vehicle: Annotated[str, typer.Argument(help="Registered vehicle name or spec file.")],
    test_file: Annotated[Path | None, typer.Option("--test-file", help="External JSONL test cases.")] = None,
    dev_set: DevSetOption = None,
    exam_set: ExamSetOption = None,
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
    decision_scheme: DecisionOption = None,
) -> None:
    """Evaluate the trained model: the thesis's detailed metrics report, confidence calibration and decisions."""
    from mmframework.errors import DatasetError
    from mmframework.fileio import check_line_count

    if sum(x is not None for x in (test_file, dev_set, exam_set)) > 1:
        raise MmfError("give one of --test-file, --dev-set and --exam-set")
    if test_file is not None:  # a file too large is refused at once, before the spec, the model or numpy load
        check_line_count(test_file, "test file", error=DatasetError)
    from mmframework.evaluation import evaluate_planner, render_markdown, test_items, write_report
    from mmframework.evaluation.cases import read_cases
    from mmframework.evaluation.runner import items_from_cases
    from mmframework.training import apply_overrides, read_metadata, trained_overrides

    if dev_set is not None:
        test_file = _named_dev_set(vehicle, dev_set)
    if exam_set is not None:
        test_file = _named_exam_set(vehicle, exam_set)
    progress = StageProgress()
    loaded = host().vehicle(vehicle)
    spec = with_scheme(loaded.spec, decision_scheme)
    schemed = loaded.with_spec(spec)
    # The cases are read (with their bar) before the model loads: a bad line fails in a moment, not after it.
    cases = read_cases(test_file, schemed, progress=progress) if test_file is not None else None
    trained = _load_offline(schemed, adapter)
    policy = trained.policy
    # Without confidence the novelty of a request matters only to a decision with a novelty limit.
    needs_novelty = not no_confidence or policy.novelty_limit is not None
    meta = read_metadata(trained.folder)
    overrides = trained_overrides(meta)
    # the test split of the dataset the model was trained on
    data_vehicle = loaded.with_spec(apply_overrides(spec, overrides))
    if cases is not None and test_file is not None:
        items, source = items_from_cases(data_vehicle, cases, progress=progress), str(test_file)
    else:
        items, source = test_items(data_vehicle)
    if not items:
        raise MmfError("no test examples to evaluate")

    report = evaluate_planner(
        schemed,
        trained.model,
        items,
        source=source,
        confidence=not no_confidence,
        constrained=False if unconstrained else None,
        target_error=target_error,
        seed=seed,
        progress=progress,
        policy=policy,
        novelty=trained.novelty if needs_novelty else None,
    )
    written = write_report(report, out or Path("reports") / spec.vehicle.name)
    echo(render_markdown(report))
    echo(f"wrote {written.json}, {written.markdown}, " + ", ".join(str(p) for p in written.figures))


@app.command("calibrate")
def calibrate_command(
    vehicle: Annotated[str, typer.Argument(help="Registered vehicle name or spec file.")],
    dev: Annotated[
        Path | None,
        typer.Option(
            "--dev",
            help="Development cases (JSONL; out-of-domain ones expect skip); default the spec's "
            "confidence.fit_on, else the validation split.",
        ),
    ] = None,
    dev_set: DevSetOption = None,
    target_error: Annotated[
        float,
        typer.Option("--target-error", min=0.0, max=1.0, help="Largest share of wrong plans among executed ones."),
    ] = 0.01,
    novel_share: Annotated[
        float | None,
        typer.Option(
            "--novel-share",
            min=0.0,
            max=1.0,
            help="Share of in-domain requests the novelty limit may send to clarification (default 0.02; with "
            "--novelty-only the spec's confidence.novelty_share).",
        ),
    ] = None,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the paraphrases and of the sampled OC plans.")] = 0,
    adapter: Annotated[Path | None, typer.Option("--adapter", help="Model folder instead of the cache.")] = None,
    novelty_only: Annotated[
        bool,
        typer.Option(
            "--novelty-only",
            help="Only fit the novelty limit of the thesis scheme on the development cases (no planning) and store "
            "it with the model, for `confidence.novelty_limit: fitted`.",
        ),
    ] = False,
) -> None:
    """Fit the decision (logistic of OC, SRC and novelty, threshold, novelty limit) and store it with the model.

    `confidence.decision: fitted` in the spec (or `--decision fitted` on plan and evaluate) then uses it.
    With `--novelty-only`, fit and store the novelty limit that `confidence.novelty_limit: fitted` uses.
    """
    if dev is not None and dev_set is not None:
        raise MmfError("give --dev or --dev-set, not both")
    if dev_set is not None:
        dev = _named_dev_set(vehicle, dev_set)
    if dev is not None:
        from mmframework.errors import DatasetError
        from mmframework.fileio import check_line_count

        check_line_count(dev, "development file", error=DatasetError)  # before the model loads
    if novelty_only:
        _fit_novelty_and_report(vehicle, adapter, dev, novel_share)
        return
    loaded = host().vehicle(vehicle)
    trained = _load_offline(loaded, adapter)
    dev = dev or _spec_dev_set(loaded)
    share = 0.02 if novel_share is None else novel_share
    _fit_and_report(loaded, trained, dev, target_error=target_error, novel_share=share, seed=seed)


def _fit_novelty_and_report(vehicle: str, adapter: Path | None, dev: Path | None, novel_share: float | None) -> None:
    """Fit the novelty limit on ``dev`` (default: every development set of the spec), store it and say what it does."""
    from mmframework.training import fit_stored_novelty_limit

    loaded = host().vehicle(vehicle)
    folder = _model_folder(loaded.spec, adapter)
    fitted = fit_stored_novelty_limit(loaded, folder, files=None if dev is None else [dev], share=novel_share)
    _say_novelty_limit(fitted)
    from mmframework.confidence.decision import NOVELTY_LIMIT_FILE  # not at import: `mmf --help` skips the spec

    echo(f"wrote {folder / NOVELTY_LIMIT_FILE}; `confidence.novelty_limit: fitted` uses it")


def _say_novelty_limit(fitted: Any) -> None:
    f = fitted.figures
    share = f"{fitted.share:.1%} of {f['in_domain']} in-domain development requests"
    echo(f"novelty limit {fitted.limit:.3f} (share {share})")
    echo(
        f"asks: {f['in_domain_asked']} of {f['in_domain']} in-domain, "
        f"{f['out_of_domain_asked']} of {f['out_of_domain']} out-of-domain requests"
    )


def _spec_dev_set(vehicle: Vehicle) -> Path | None:
    """The spec's ``confidence.fit_on``: a development set's name, else a file relative to the spec file.

    None fits on the validation split.
    """
    spec = vehicle.spec
    fit_on = spec.confidence.fit_on
    if fit_on is None:
        return None
    if fit_on in spec.data.dev_sets:
        from mmframework.dataset.devsets import dev_set_file

        return dev_set_file(spec, fit_on)
    assert vehicle.path is not None  # a host's vehicle: loaded from its spec file
    path = vehicle.path.parent / fit_on
    if not path.exists():
        known = ", ".join(spec.data.dev_sets) or "none"
        raise MmfError(
            f"confidence.fit_on {fit_on!r} is neither a development set (known: {known}) nor a file ({path})"
        )
    return path


def _fit_and_report(
    vehicle: Vehicle,
    trained: TrainedModel,
    dev: Path | None,
    *,
    target_error: float = 0.01,
    novel_share: float = 0.02,
    seed: int = 0,
) -> None:
    """Fit the decision of the ``trained`` model, write ``decision.json`` in its folder and print what it does."""
    from mmframework.evaluation.calibrate import calibrate_planner, fitting_items
    from mmframework.training import apply_overrides, read_metadata, trained_overrides

    spec, planner, folder, novelty = trained.spec, trained.model, trained.folder, trained.novelty
    data_spec = apply_overrides(spec, trained_overrides(read_metadata(folder)))
    progress = StageProgress()
    items, source = fitting_items(vehicle.with_spec(data_spec), dev_file=dev, progress=progress)
    if not items:
        raise MmfError(f"no examples to fit the decision on in {source}")

    fitted = calibrate_planner(
        vehicle.with_spec(spec),
        planner,
        items,
        novelty=novelty,
        source=source,
        target_error=target_error,
        novel_share=novel_share,
        seed=seed,
        progress=progress,
    )
    path = fitted.save(folder)
    f = fitted.figures
    names = ("bias", "oc", "src", "similarity")
    weights = ", ".join(f"{n} {w:+.3f}" for n, w in zip(names, fitted.weights, strict=True))
    limit = "none" if fitted.novelty_limit is None else f"{fitted.novelty_limit:.3f}"
    echo(f"fitted on {fitted.examples} plans that would run, of {len(items)} cases in {source}")
    echo(f"weights: {weights}")
    echo(f"threshold {fitted.threshold:.1f} (target error {fitted.target_error:.1%}), novelty limit {limit}")
    echo(
        f"on its own data: {f['executed']} executed, {f['executed_wrong']} of them wrong, "
        f"{f['right_sent_to_clarification']} right plans sent to clarification"
    )
    echo(
        f"AUROC fitted {_auroc(f['auroc_fitted'])}, CS {_auroc(f['auroc_cs'])}, "
        f"similarity {_auroc(f['auroc_similarity'])}"
    )
    echo(f"wrote {path}; `confidence.decision: fitted` (or --decision fitted) uses it")


def _auroc(value: float | None) -> str:
    return "n/a" if value is None else f"{value:.3f}"
