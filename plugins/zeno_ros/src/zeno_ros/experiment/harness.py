"""``mmf experiment zeno_ros``: the performance experiments of thesis 6.6.1 on the Zeno simulator.

Three sets of sessions (training commands in the RAMI order; test commands in the RAMI order; other test
commands in a different order per session), each session played by a scripted operator through the SLM
mission manager and through the rule-based `mmf send` operator. ``quick`` trains (once, into the model
cache) and uses a small model with one session per set, for CI; the full run uses the model of
``mmf train zeno_ros``, training it first when the cache has none.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .errors import ExperimentError
from .report import ExperimentInputs, build_report, write_report
from .runner import VEHICLE, SessionResult, run_rule_based_session, run_slm_session
from .sessions import experiment_sessions, load_operators, load_tasks

if TYPE_CHECKING:
    from mmframework.planner.backend import PlannerModel
    from mmframework.plugins import PluginHost
    from mmframework.spec.models import VehicleSpec
    from mmframework.training import TrainOverrides

QUICK_EPOCHS = 3
QUICK_EXAMPLES_PER_BATCH = 12
DEFAULT_SESSIONS = 4
SESSIONS_FOLDER = "zeno_ros-sessions"

Progress = Callable[[str], None]


def quick_overrides() -> TrainOverrides:
    """The small model of ``--quick``: few epochs over few examples per pattern."""
    from mmframework.training import TrainOverrides

    return TrainOverrides(epochs=QUICK_EPOCHS, examples_per_batch=QUICK_EXAMPLES_PER_BATCH)


def prepare_planner(
    spec: VehicleSpec, host: PluginHost, *, quick: bool, progress: Progress
) -> tuple[PlannerModel, dict[str, Any], TrainOverrides]:
    """The trained planner (trained now when the cache has none) and what the report says about it."""
    from mmframework.training import TrainOverrides, load_planner, train_vehicle

    overrides = quick_overrides() if quick else TrainOverrides()

    def started(plan: Any) -> None:
        progress(f"training {VEHICLE} ({plan.train_examples} examples) into {plan.adapter_dir}")

    outcome = train_vehicle(spec, host, overrides=overrides, on_start=started)
    meta = outcome.metadata
    info = {
        "folder": str(outcome.adapter_dir),
        "backend": meta.get("backend"),
        "overrides": dict(meta.get("overrides", {})),
        "examples": meta.get("examples"),
        "best_epoch": meta.get("best_epoch"),
        "train_seconds": meta.get("seconds"),
        "trained_now": outcome.trained,
    }
    return load_planner(spec, host, adapter=outcome.adapter_dir), info, overrides


def test_accuracy(
    spec: VehicleSpec, host: PluginHost, model: PlannerModel, overrides: TrainOverrides
) -> dict[str, Any]:
    """Sequence accuracy on the test split of the dataset the model was trained on (no confidence)."""
    from mmframework.evaluation import evaluate_planner, test_items
    from mmframework.training import apply_overrides

    items, source = test_items(apply_overrides(spec, overrides), host)
    report = evaluate_planner(spec, model, items, host=host, source=source, confidence=False, unconstrained=False)
    accuracy = report.sequence_accuracy.mean if report.sequence_accuracy is not None else 0.0
    return {
        "examples": report.count,
        "correct": report.perfect_matches,
        "sequence_accuracy": round(accuracy, 4),
        "invented_tags": report.invented.constrained,
        "source": source,
    }


def run_experiment(
    host: PluginHost,
    out: Path,
    *,
    quick: bool = False,
    sessions_per_set: int | None = None,
    progress: Progress = print,
) -> Path:
    """Run the three sets through both managers and write the report to ``out``.

    Args:
        host: the plugin host.
        out: report folder (``zeno_ros-experiment.md``, ``.json``, ``.png``; session logs below it).
        quick: a small model and one session per set.
        sessions_per_set: sessions in each set (default 1 quick, 4 full; at most one per scripted operator).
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
    if spec.vehicle.name != VEHICLE:
        msg = f"the experiment harness is for {VEHICLE}, not {spec.vehicle.name}"
        raise ExperimentError(msg)
    model, info, overrides = prepare_planner(spec, host, quick=quick, progress=progress)
    progress("evaluating the planner on the test split")
    accuracy = test_accuracy(spec, host, model, overrides)
    progress(f"test sequence accuracy {accuracy['sequence_accuracy']:.4f}")
    results: list[SessionResult] = []
    logs = out / SESSIONS_FOLDER
    for seed, session in enumerate(sessions):
        folder = logs / session.name
        slm = run_slm_session(host, spec, model, session, tasks, folder=folder / "slm", seed=seed)
        rule = run_rule_based_session(host, spec, session, tasks, folder=folder, seed=seed)
        results += [slm, rule]
        served = sum(s.success for s in slm.steps if s.feasible)
        total = sum(s.feasible for s in slm.steps)
        progress(
            f"{session.name}: SLM {served}/{total} served in {slm.seconds:.1f} s "
            f"(peak RSS {slm.usage.rss_peak:.0f} MB), "
            f"rule-based {sum(s.success for s in rule.steps if s.feasible)}/{total}"
        )
    inputs = ExperimentInputs(info, accuracy, time.perf_counter() - started, quick, per_set)
    md, _, _ = write_report(build_report(results, inputs), out)
    return md
