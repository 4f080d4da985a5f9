"""The fitted decision on a development set, judged out of fold: fit on one half, decide the other.

``mmf calibrate --dev FILE`` fits the decision on the same cases a later ``mmf evaluate --test-file FILE``
would judge it on, which flatters the fit. This reads the ``report.json`` of one ``mmf evaluate`` run over
the development set (full confidence: every case has OC, SRC and the novelty similarity), splits the cases
in two folds by position (even and odd lines: each request group and out-of-domain kind falls in both),
fits the decision on each fold with ``confidence.fitting.fit_decision`` (what ``mmf calibrate`` runs) and
decides the other fold's cases with it through ``evaluation.decisions`` (what the report runs). It prints
the counts of ``summarise_decisions`` over all cases, each decided by the fit it was not part of, and the
two fits.

    mmf evaluate rami_poc --test-file DEV.jsonl --out DIR
    .venv/bin/python benchmarks/dev_crossfit_decision.py rami_poc DIR/report.json
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from pathlib import Path
from typing import Any

from mmframework.confidence.decision import thesis_policy
from mmframework.confidence.fitting import fit_decision
from mmframework.errors import MmfError
from mmframework.evaluation.calibrate import fit_examples
from mmframework.evaluation.decisions import summarise_decisions, with_decision
from mmframework.evaluation.metrics import ExampleResult
from mmframework.plugins import make_host
from mmframework.prompts import output_tags

_FIELDS = {f.name for f in dataclasses.fields(ExampleResult)}


def results_of(report: dict[str, Any]) -> list[ExampleResult]:
    """The report's examples as results (the derived keys of ``report_to_dict`` dropped)."""
    out = []
    for row in report["results"]:
        data = {k: v for k, v in row.items() if k in _FIELDS}
        data["decision_reasons"] = tuple(data.get("decision_reasons") or ())
        out.append(ExampleResult(**data))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("vehicle")
    parser.add_argument("report", type=Path, help="report.json of `mmf evaluate --test-file DEV.jsonl`")
    args = parser.parse_args()
    host = make_host()
    spec = host.load_vehicle(args.vehicle)
    tags = list(output_tags(host.vehicle_for(spec)))
    base = thesis_policy(spec)
    results = results_of(json.loads(args.report.read_text(encoding="utf-8")))
    folds = [results[0::2], results[1::2]]
    decided: list[ExampleResult] = []
    for k, fold in enumerate(folds):
        other = folds[1 - k]
        fit = fit_decision(fit_examples(other, tags, base.skip_tag), fitted_on=f"fold {1 - k} of {args.report}")
        policy = dataclasses.replace(
            base, scheme="fitted", threshold=fit.threshold, fitted=fit, novelty_limit=fit.novelty_limit
        )
        print(
            f"fit on fold {1 - k}: weights {[round(w, 3) for w in fit.weights]}, threshold {fit.threshold:.1f}, "
            f"novelty limit {fit.novelty_limit}, in-sample {fit.figures}"
        )
        decided += [with_decision(r, policy, tags) for r in fold]
    summary = summarise_decisions(decided, policy, tags)
    right = sum(r.correct for r in decided)
    print(f"out of fold, {len(decided)} cases: decisions {summary.counts}")
    print(f"confident errors {summary.confident_errors}/{summary.in_domain} ({summary.confident_error_rate:.3f})")
    print(f"out-of-domain decided execute {summary.out_of_domain_executed}/{summary.out_of_domain}")
    print(f"correct plans sent to clarification {summary.correct_to_clarification}/{right}")
    print(f"AUROC of the decision score {summary.auroc}")


if __name__ == "__main__":
    try:
        main()
    except MmfError as exc:  # e.g. a report of `--no-confidence`: no OC or SRC to fit on
        raise SystemExit(f"error: {exc}") from None
