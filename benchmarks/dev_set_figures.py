"""The issue-26 figures of one or more `mmf evaluate` reports, e.g. of a development set.

For each ``report.json``: in-domain sequence accuracy (cases whose expected plan is not ``skip``),
out-of-domain requests planned as a mission (expected ``skip``, another plan predicted) and, when the report
holds the manager's decisions, confident errors, out-of-domain requests decided ``execute``, correct plans
sent to clarification and the AUROC of the decision score.

    mmf evaluate rami_poc --test-file DEV.jsonl --out DIR
    .venv/bin/python benchmarks/dev_set_figures.py DIR/report.json [...]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

SKIP = "skip"


def figures(report: dict[str, Any]) -> list[str]:
    """The report's figures, one line each."""
    results = report["results"]
    ind = [r for r in results if r["target"] != SKIP]
    ood = [r for r in results if r["target"] == SKIP]
    lines = [f"cases {len(results)}: in-domain {len(ind)}, out-of-domain {len(ood)}"]
    if ind:
        right = sum(r["correct"] for r in ind)
        lines.append(f"in-domain sequence accuracy {right}/{len(ind)} = {right / len(ind):.3f}")
    if ood:
        mission = sum(r["predicted"] != SKIP for r in ood)
        lines.append(f"out-of-domain planned as a mission {mission}/{len(ood)} = {mission / len(ood):.3f}")
    decisions = report.get("decisions")
    if decisions:
        lines.append(f"decisions {decisions['counts']} (policy {decisions['policy']})")
        lines.append(f"confident errors {decisions['confident_errors']}/{decisions['in_domain']}")
        if decisions["out_of_domain"]:
            lines.append(
                f"out-of-domain decided execute {decisions['out_of_domain_executed']}/{decisions['out_of_domain']}"
            )
        right = sum(r["correct"] for r in results)
        lines.append(f"correct plans sent to clarification {decisions['correct_to_clarification']}/{right}")
        auroc = decisions.get("auroc")
        lines.append(f"AUROC of the decision score {'n/a' if auroc is None else f'{auroc:.3f}'}")
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("reports", nargs="+", type=Path, help="report.json files of `mmf evaluate`")
    for path in parser.parse_args().reports:
        print(f"== {path}")
        for line in figures(json.loads(path.read_text(encoding="utf-8"))):
            print(line)


if __name__ == "__main__":
    main()
