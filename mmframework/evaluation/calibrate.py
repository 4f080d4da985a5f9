"""``mmf calibrate``: fit the decision of a trained model on its validation split or a development set.

The planner plans and scores every fitting example as ``mmf evaluate`` does (constrained decoding, full
confidence, novelty); the plans that would run (not skip, no undeclared tag) fit the logistic of
``confidence.fitting``, and the fit is stored in the model folder as ``decision.json``.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from mmframework.confidence.fitting import DEFAULT_NOVEL_SHARE, DEFAULT_TARGET_ERROR, FitExample, fit_decision
from mmframework.evaluation.decisions import is_out_of_domain
from mmframework.evaluation.metrics import ExampleResult

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.confidence.decision import FittedDecision
    from mmframework.confidence.novelty import NoveltyIndex
    from mmframework.evaluation.runner import EvalItem, Progress
    from mmframework.planner.backend import PlannerModel


def fitting_items(
    vehicle: Vehicle, *, dev_file: Path | None = None, progress: Progress | None = None
) -> tuple[list[EvalItem], str]:
    """The development cases of ``dev_file``, else the validation split of the built dataset, and where from.

    Args:
        vehicle: The vehicle, its spec the one the model was trained from (training overrides applied).
        dev_file: A JSONL file of cases (``docs/test-file-format.md``); out-of-domain cases expect ``skip``.
        progress: Reading the development file and building its prompts: ``progress(stage, done, total)``.
    """
    from mmframework.evaluation.runner import items_from_cases, items_from_records

    if dev_file is not None:
        from mmframework.evaluation.cases import read_cases

        cases = read_cases(dev_file, vehicle, what="development file", progress=progress)
        return items_from_cases(vehicle, cases, progress=progress), str(dev_file)
    from mmframework.dataset import build_dataset

    data = build_dataset(vehicle)
    seed = vehicle.spec.dataset.seed
    return items_from_records(vehicle, data.val), f"validation split of the built dataset (seed {seed})"


def fit_examples(results: Sequence[ExampleResult], known_tags: Sequence[str], skip_tag: str) -> list[FitExample]:
    """The scored results whose plan would run: not only skip, every tag declared."""
    known = set(known_tags)
    examples = []
    for r in results:
        tags = r.plan.tags
        if r.oc is None or r.src is None or not tags or any(t not in known for t in tags):
            continue
        if all(t == skip_tag for t in tags):
            continue
        examples.append(FitExample(r.oc, r.src, 1.0 if r.similarity is None else r.similarity, r.correct))
    return examples


def calibrate_planner(
    vehicle: Vehicle,
    planner: PlannerModel,
    items: Sequence[EvalItem],
    *,
    novelty: NoveltyIndex,
    source: str,
    target_error: float = DEFAULT_TARGET_ERROR,
    novel_share: float = DEFAULT_NOVEL_SHARE,
    seed: int = 0,
    progress: Progress | None = None,
) -> FittedDecision:
    """Plan and score ``items``, then fit the decision on the plans that would run (not saved here)."""
    from mmframework.evaluation.runner import evaluate_items
    from mmframework.prompts import output_tags

    results = evaluate_items(
        vehicle,
        planner,
        items,
        confidence=True,
        unconstrained=False,
        seed=seed,
        progress=progress,
        novelty=novelty,
    )
    spec = vehicle.spec
    examples = fit_examples(results, output_tags(vehicle), vehicle.skip_tag)
    in_domain = [
        r.similarity for r in results if r.similarity is not None and not is_out_of_domain(r, spec.manager.skip_tag)
    ]
    return fit_decision(
        examples,
        fitted_on=source,
        in_domain_similarities=in_domain,
        target_error=target_error,
        novel_share=novel_share,
        beta=spec.confidence.beta,
    )


__all__ = ["calibrate_planner", "fit_examples", "fitting_items"]
