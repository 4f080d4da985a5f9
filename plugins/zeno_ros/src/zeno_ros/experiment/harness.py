"""``mmf experiment zeno_ros``: the performance experiments of thesis 6.6.1 on the Zeno simulator.

Three sets of sessions (training commands in the RAMI order; test commands in the RAMI order; other test
commands in a different order per session), each session played by a scripted operator through the SLM
mission manager and through the rule-based `mmf send` operator. ``quick`` trains (once, into the model
cache) and uses a small model with one session per set, for CI; the full run uses the model of
``mmf train zeno_ros``, training it first when the cache has none.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mmframework.fileio import replace_folder_atomic

from .report import ExperimentInputs, build_report, write_report
from .runner import VEHICLE, SessionResult, run_rule_based_session, run_slm_session
from .sessions import experiment_sessions, load_operators, load_tasks

if TYPE_CHECKING:
    from mmframework.planner.backend import PlannerModel
    from mmframework.plugins import PluginHost
    from mmframework.spec.models import VehicleSpec
    from mmframework.training import TrainOverrides

    from .sessions import Session, TaskList

QUICK_EPOCHS = 2
QUICK_EXAMPLES_PER_BATCH = 8
QUICK_SELF_REFLECTION_PER_BATCH = 2
DEFAULT_SESSIONS = 4
SESSIONS_FOLDER = "zeno_ros-sessions"

Progress = Callable[[str], None]


def quick_overrides() -> TrainOverrides:
    """The small model of ``--quick``: few epochs over few examples per pattern."""
    from mmframework.training import TrainOverrides

    return TrainOverrides(epochs=QUICK_EPOCHS, examples_per_batch=QUICK_EXAMPLES_PER_BATCH)


def quick_spec(spec: VehicleSpec) -> VehicleSpec:
    """``spec`` with few self-reflection examples per pattern (the bulk of a small dataset otherwise)."""
    dataset = spec.dataset.model_copy(update={"self_reflection_per_batch": QUICK_SELF_REFLECTION_PER_BATCH})
    return spec.model_copy(update={"dataset": dataset})


def model_info(spec: VehicleSpec, folder: Path, meta: Mapping[str, Any], *, trained_now: bool) -> dict[str, Any]:
    """What the report says about the model in ``folder``, from its metadata."""
    return {
        "folder": str(folder),
        "backend": meta.get("backend"),
        "overrides": dict(meta.get("overrides", {})),
        "examples": meta.get("examples"),
        "best_epoch": meta.get("best_epoch"),
        "refit": meta.get("refit"),
        "train_seconds": meta.get("seconds"),
        "trained_now": trained_now,
        "self_reflection_per_batch": spec.dataset.self_reflection_per_batch,
    }


def given_planner(
    spec: VehicleSpec, host: PluginHost, adapter: Path, progress: Progress
) -> tuple[PlannerModel, dict[str, Any], VehicleSpec, TrainOverrides]:
    """The model in ``adapter`` (``--adapter``), as ``prepare_planner`` returns it; its metadata gives the
    overrides it was trained with, so the test split is that of its own dataset (as `mmf evaluate --adapter`)."""
    from mmframework.training import load_planner, read_metadata, trained_overrides

    model = load_planner(host.vehicle_for(spec), adapter=adapter)  # a missing or broken folder is a one-line error
    meta = read_metadata(adapter) or {}
    progress(f"running the model in {adapter}")
    info = model_info(spec, adapter, meta, trained_now=False)
    return model, info, spec, trained_overrides(meta)


def prepare_planner(
    spec: VehicleSpec, host: PluginHost, *, quick: bool, progress: Progress
) -> tuple[PlannerModel, dict[str, Any], VehicleSpec, TrainOverrides]:
    """The trained planner (trained now when the cache has none), what the report says about it, and the
    spec and overrides it was trained with."""
    from mmframework.evaluation.plots import draw_training_curves
    from mmframework.training import TrainOverrides, load_planner, train_vehicle

    overrides = quick_overrides() if quick else TrainOverrides()
    spec = quick_spec(spec) if quick else spec

    def started(plan: Any) -> None:
        progress(f"training {VEHICLE} ({plan.train_examples} examples) into {plan.adapter_dir}")

    vehicle = host.vehicle_for(spec)
    outcome = train_vehicle(vehicle, overrides=overrides, on_start=started, on_trained=draw_training_curves)
    info = model_info(spec, outcome.adapter_dir, outcome.metadata, trained_now=outcome.trained)
    return load_planner(vehicle, adapter=outcome.adapter_dir), info, spec, overrides


def test_accuracy(
    spec: VehicleSpec, host: PluginHost, model: PlannerModel, overrides: TrainOverrides
) -> dict[str, Any]:
    """Sequence accuracy on the test split of the dataset the model was trained on (no confidence)."""
    from mmframework.evaluation import evaluate_planner, test_items
    from mmframework.training import apply_overrides

    vehicle = host.vehicle_for(spec)
    items, source = test_items(vehicle.with_spec(apply_overrides(spec, overrides)))
    report = evaluate_planner(vehicle, model, items, source=source, confidence=False, unconstrained=False)
    accuracy = report.sequence_accuracy.mean if report.sequence_accuracy is not None else 0.0
    return {
        "examples": report.count,
        "correct": report.perfect_matches,
        "sequence_accuracy": round(accuracy, 4),
        "invented_tags": report.invented.constrained,
        "source": source,
    }


def run_sessions(
    host: PluginHost,
    spec: VehicleSpec,
    model: PlannerModel,
    sessions: Sequence[Session],
    tasks: TaskList,
    logs: Path,
    progress: Progress = print,
    *,
    model_dir: Path | None = None,
) -> list[SessionResult]:
    """Every session through the SLM manager, then the rule-based one, on worlds seeded by session number.

    ``model_dir`` is the folder of ``model``: its novelty index and stored decision make the manager decide as
    the vehicle ships (None: the thesis's CS rule alone, for models without a folder).
    """
    results: list[SessionResult] = []
    for seed, session in enumerate(sessions):
        folder = logs / session.name
        slm = run_slm_session(host, spec, model, session, tasks, folder=folder / "slm", seed=seed, model_dir=model_dir)
        rule = run_rule_based_session(host, spec, session, tasks, folder=folder, seed=seed)
        results += [slm, rule]
        total = sum(s.feasible for s in slm.steps)
        progress(
            f"{session.name}: SLM {sum(s.success for s in slm.steps if s.feasible)}/{total} served in "
            f"{slm.seconds:.1f} s (peak RSS {slm.usage.rss_peak:.0f} MB), "
            f"rule-based {sum(s.success for s in rule.steps if s.feasible)}/{total}"
        )
    return results


def run_experiment(
    host: PluginHost,
    out: Path,
    *,
    quick: bool = False,
    sessions_per_set: int | None = None,
    adapter: Path | None = None,
    progress: Progress = print,
) -> Path:
    """Run the three sets through both managers and write the report to ``out``.

    Args:
        host: the plugin host.
        out: report folder (``zeno_ros-experiment.md``, ``.json``, ``.png``; session logs below it).
        quick: a small model and one session per set.
        sessions_per_set: sessions in each set (default 1 quick, 4 full; at most one per scripted operator).
        adapter: a trained model folder to run instead of the spec's (trained when the cache has none).
        progress: gets one line per step.

    Returns:
        The Markdown report.

    Raises:
        ExperimentError: bad arguments.
        MmfError: a model that does not load or train.
    """
    started = time.perf_counter()
    per_set = sessions_per_set if sessions_per_set is not None else 1 if quick else DEFAULT_SESSIONS
    tasks = load_tasks()
    sessions = experiment_sessions(load_operators(tasks=tasks), per_set)
    spec = host.load_vehicle(VEHICLE)
    if adapter is not None:
        model, info, trained_spec, overrides = given_planner(spec, host, adapter, progress)
    else:
        model, info, trained_spec, overrides = prepare_planner(spec, host, quick=quick, progress=progress)
    progress("evaluating the planner on the test split")
    accuracy = test_accuracy(trained_spec, host, model, overrides)
    progress(f"test sequence accuracy {accuracy['sequence_accuracy']:.4f}")
    # The logs replace the last run's only once the report is written: a failed run keeps the last ones, and
    # no old session log stays beside the new (the manager would keep each one, renamed).
    with replace_folder_atomic(out / SESSIONS_FOLDER) as logs:
        results = run_sessions(host, spec, model, sessions, tasks, logs, progress, model_dir=Path(info["folder"]))
        inputs = ExperimentInputs(info, accuracy, time.perf_counter() - started, quick, per_set)
        md, _, _ = write_report(build_report(results, inputs), out)
    return md
