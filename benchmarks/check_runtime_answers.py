"""Check that the run-time planner answers as the trained model does: every test plan, OC, SRC, CS, loss, similarity.

    .venv/bin/python benchmarks/check_runtime_answers.py VEHICLE [--adapter DIR] [--report report.json]

Evaluates the model's test split (as ``mmf evaluate`` does: plans, free plans, confidence, novelty) twice:
with the planner as ``mmf`` loads it for a vehicle (``minilm_planner.load_minilm_planner``: its own BERT
encoder, LoRA merged by hand, the ``tokenizers`` tokenizer) and with the reference, peft's model merged at
load (``minilm_seq2seq.load_reference_planner``, the load path before issue 38), whose similarities come
from transformers' encoder. Lists every example whose plans or scores differ, the largest move of the losses and
similarities (oneDNN's products sum in another order than torch's default: last bits), and the AUROC of CS.
``--report`` also compares the run-time answers with a saved ``report.json`` (``mmf evaluate --out``), e.g.
one written before a change. Exits 1 when a plan, a CS or (against a report) a decision differs, a loss
or similarity moves by more than 1e-4, or the AUROC of CS moves by more than 0.01. Run it on every newly
trained default model: that the answers hold is these models', not a law.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
FIELDS = ("predicted", "constrained_plan", "unconstrained_plan", "oc", "src", "cs", "decision", "loss", "similarity")
ANSWERS = ("predicted", "cs", "decision")  # what must not change
ROUNDING = {"loss": 1e-4, "similarity": 1e-4}  # continuous figures: summed up as their largest move; fail above these
AUROC_TOLERANCE = 0.01


def reference_similarities(vectors: Any, commands: list[str]) -> list[float]:
    """Each command's nearest-neighbour similarity embedded by transformers' BertModel (the pre-issue-38 path)."""
    import numpy as np
    import torch
    from transformers import AutoTokenizer

    from mmframework.confidence.paraphrase import normalise_command
    from mmframework.planner.minilm_seq2seq import default_encoder_path, load_encoder

    folder = default_encoder_path()
    tokenizer = AutoTokenizer.from_pretrained(str(folder), local_files_only=True)
    encoder = load_encoder(folder)
    encoder.eval()  # type: ignore[no-untyped-call]  # transformers' BertModel.eval is untyped
    out = []
    with torch.inference_mode():
        for start in range(0, len(commands), 64):
            batch = [normalise_command(c) for c in commands[start : start + 64]]
            enc = tokenizer(batch, padding=True, truncation=True, max_length=128, return_tensors="pt")
            hidden = encoder(**enc).last_hidden_state
            mask = enc["attention_mask"].unsqueeze(-1).to(hidden.dtype)
            pooled = (hidden * mask).sum(1) / mask.sum(1).clamp(min=1.0)
            out.append(torch.nn.functional.normalize(pooled, dim=-1).numpy().astype(np.float32))
    nearest = (np.concatenate(out) @ vectors.T.astype(np.float32)).max(axis=1)
    return [float(min(1.0, max(-1.0, s))) for s in nearest]


def evaluate(vehicle: Any, planner: Any, items: Any, novelty: Any, policy: Any = None) -> dict[str, Any]:
    """``report_to_dict`` of ``mmf evaluate``'s report for ``planner`` (decisions too, with ``policy``)."""
    from mmframework.evaluation import evaluate_planner
    from mmframework.evaluation.report import report_to_dict

    report = evaluate_planner(vehicle, planner, items, source="check", novelty=novelty, policy=policy)
    return report_to_dict(report)


def differences(
    label: str, ours: list[dict[str, Any]], theirs: list[dict[str, Any]], fields: tuple[str, ...] = FIELDS
) -> tuple[int, int]:
    """Print each example whose plans, scores or decision differ, and how far the losses and similarities moved.

    Returns (examples differing at all, in a plan, CS or decision, or in a loss or similarity beyond ``ROUNDING``).
    Losses and similarities move in the last bits when the two sides' matrix products sum in another order
    (oneDNN against torch's default): those are summed up as their largest difference, not listed.
    """
    if len(ours) != len(theirs):
        print(f"{label}: {len(ours)} results against {len(theirs)}")
        return len(ours), len(ours)
    any_field = answers = 0
    moved: dict[str, float] = {}
    for i, (a, b) in enumerate(zip(ours, theirs, strict=True)):
        changed = [f for f in fields if a.get(f) != b.get(f)]
        if a.get("command") != b.get("command"):
            changed.insert(0, "command")
        if not changed:
            continue
        any_field += 1
        listed = [f for f in changed if f not in ROUNDING]
        beyond = False
        for f in set(changed) & set(ROUNDING):
            move = abs((a.get(f) or 0.0) - (b.get(f) or 0.0))
            moved[f] = max(moved.get(f, 0.0), move)
            beyond |= move > ROUNDING[f]
        answers += beyond or any(f in ANSWERS or f == "command" for f in changed)
        if listed:
            shown = ", ".join(f"{f} {b.get(f)!r} -> {a.get(f)!r}" for f in listed)
            print(f"{label} #{i} {a.get('command', '')[:60]!r}: {shown}")
    for f, most in sorted(moved.items()):
        print(f"{label}: {f} moved by at most {most:.2g}")
    return any_field, answers


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("vehicle", help="vehicle name or spec file")
    parser.add_argument("--adapter", type=Path, help="model folder (default: the vehicle's cached model)")
    parser.add_argument("--report", type=Path, help="a saved report.json to compare the run-time answers with")
    args = parser.parse_args()

    from mmframework.confidence.decision import policy_for
    from mmframework.evaluation import test_items
    from mmframework.planner.minilm_seq2seq import load_reference_planner
    from mmframework.plugins import make_host
    from mmframework.store import find_adapter, load_planner
    from mmframework.training import apply_overrides, model_novelty, read_metadata, trained_overrides

    vehicle = make_host().vehicle(args.vehicle)
    spec = vehicle.spec
    folder = args.adapter or find_adapter(spec)
    if folder is None:
        print(f"no trained model of {spec.vehicle.name}: run `mmf train {spec.vehicle.name}`", file=sys.stderr)
        return 1
    items, _ = test_items(vehicle.with_spec(apply_overrides(spec, trained_overrides(read_metadata(folder)))))
    novelty = model_novelty(vehicle, folder)
    runtime = evaluate(vehicle, load_planner(vehicle, adapter=folder), items, novelty, policy_for(spec, folder))
    reference = evaluate(vehicle, load_reference_planner(folder), items, None)  # decided without its similarities
    commands = [r["command"] for r in reference["results"]]
    for result, similarity in zip(reference["results"], reference_similarities(novelty.vectors, commands), strict=True):
        result["similarity"] = similarity

    print(f"{spec.vehicle.name}: {folder}, {len(items)} test examples")
    failed = False
    no_decision = tuple(f for f in FIELDS if f != "decision")
    compared = [("reference", reference, no_decision)]
    if args.report is not None:  # a report of `mmf evaluate`: decided as the run time decides
        compared.append((str(args.report), json.loads(args.report.read_text()), FIELDS))
    for label, other, fields in compared:
        any_field, answers = differences(label, runtime["results"], other["results"], fields)
        ours, theirs = runtime["calibration"]["auroc"]["cs"], other["calibration"]["auroc"]["cs"]
        moved = abs((ours or 0.0) - (theirs or 0.0))
        print(
            f"against {label}: {any_field} examples differ in any figure, {answers} in a plan, CS or decision; "
            f"AUROC of CS {theirs} -> {ours} (moved {moved:.4f})"
        )
        failed |= answers > 0 or moved > AUROC_TOLERANCE
    print("FAILED" if failed else "same answers")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    raise SystemExit(main())
