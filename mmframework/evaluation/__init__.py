"""Evaluation of a trained planner: the thesis's detailed metrics report plus confidence calibration.

``metrics`` and ``report`` are pure (no torch); ``runner`` drives a planner; ``plots`` writes PNGs.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mmframework.evaluation.report import EvaluationReport, build_report, render_markdown, report_to_dict
from mmframework.evaluation.runner import EvalItem, Progress, evaluate_items, items_from_cases, items_from_records
from mmframework.fileio import write_text_atomic

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.confidence.decision import DecisionPolicy
    from mmframework.confidence.novelty import NoveltyIndex
    from mmframework.planner.backend import PlannerModel

REPORT_JSON = "report.json"
REPORT_MD = "report.md"
SUMMARY_PNG = "confidence.png"
BATCHES_PNG = "batches.png"
CALIBRATION_PNG = "calibration.png"


def test_items(
    vehicle: Vehicle,
    *,
    test_file: Path | None = None,
    dataset_seed: int | None = None,
    progress: Progress | None = None,
) -> tuple[list[EvalItem], str]:
    """The examples to evaluate and a description of where they came from.

    Args:
        vehicle: The vehicle, its spec with any training overrides applied.
        test_file: An external JSONL test file (``evaluation.cases.read_cases``); None uses the built dataset's
            test split.
        dataset_seed: Dataset seed; None uses ``spec.dataset.seed``.
        progress: Reading the test file and building its prompts: ``progress(stage, done, total)``.
    """
    if test_file is not None:
        from mmframework.evaluation.cases import read_cases

        cases = read_cases(test_file, vehicle, progress=progress)
        return items_from_cases(vehicle, cases, progress=progress), str(test_file)
    from mmframework.dataset import build_dataset

    data = build_dataset(vehicle, seed=dataset_seed)
    seed = vehicle.spec.dataset.seed if dataset_seed is None else dataset_seed
    return items_from_records(vehicle, data.test), f"test split of the built dataset (seed {seed})"


def evaluate_planner(
    vehicle: Vehicle,
    planner: PlannerModel,
    items: list[EvalItem],
    *,
    source: str,
    confidence: bool = True,
    unconstrained: bool = True,
    constrained: bool | None = None,
    target_error: float = 0.05,
    seed: int = 0,
    progress: Progress | None = None,
    policy: DecisionPolicy | None = None,
    novelty: NoveltyIndex | None = None,
) -> EvaluationReport:
    """Run the planner over ``items`` and build the report (see ``evaluate_items`` for the options).

    With ``policy`` every plan is decided as the manager would (``report.decisions``); with ``novelty``
    every command's similarity to the training commands is measured first.
    """
    from mmframework.prompts import output_tags

    spec = vehicle.spec
    results = evaluate_items(
        vehicle,
        planner,
        items,
        confidence=confidence,
        unconstrained=unconstrained,
        constrained=constrained,
        seed=seed,
        progress=progress,
        novelty=novelty,
    )
    enabled = spec.model.constrained_decoding if constrained is None else constrained
    settings: dict[str, Any] = {"decoding": "constrained" if enabled else "unconstrained", "seed": seed}
    if confidence:
        c = spec.confidence
        settings |= {
            "paraphraser": c.paraphraser,
            "n_oc": c.n_oc,
            "n_src": c.n_src,
            "beta": c.beta,
            "threshold": c.threshold,
        }
    return build_report(
        spec.vehicle.name,
        source,
        results,
        output_tags(vehicle),
        threshold=spec.confidence.threshold,
        target_error=target_error,
        settings=settings,
        policy=policy,
    )


@dataclass(frozen=True)
class WrittenReport:
    """Files written by ``write_report``."""

    json: Path
    markdown: Path
    figures: tuple[Path, ...]


def write_report(report: EvaluationReport, out: Path) -> WrittenReport:
    """Write ``report.json``, ``report.md`` and the PNG figures to ``out``."""
    from mmframework.evaluation import plots

    out.mkdir(parents=True, exist_ok=True)
    json_path = out / REPORT_JSON
    write_text_atomic(json_path, json.dumps(report_to_dict(report), indent=2, sort_keys=True) + "\n")
    md_path = out / REPORT_MD
    write_text_atomic(md_path, render_markdown(report))
    figures = [plots.plot_batches(report, out / BATCHES_PNG)]
    if report.calibration is not None:
        title = f"{report.vehicle}: {report.accuracy:.1%} correct"
        figures.append(plots.plot_confidence_summary(report.calibration, out / SUMMARY_PNG, title=title))
        figures.append(plots.plot_calibration(report.calibration, out / CALIBRATION_PNG))
    return WrittenReport(json_path, md_path, tuple(figures))


__all__ = [
    "EvalItem",
    "EvaluationReport",
    "WrittenReport",
    "build_report",
    "evaluate_items",
    "evaluate_planner",
    "items_from_cases",
    "items_from_records",
    "render_markdown",
    "report_to_dict",
    "test_items",
    "write_report",
]
