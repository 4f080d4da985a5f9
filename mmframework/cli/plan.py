"""`mmf plan VEHICLE COMMAND`: one command planned and decided as a session would (no session is opened)."""

from __future__ import annotations

import json
import time
from dataclasses import replace
from pathlib import Path
from typing import Annotated, Any

import typer

from .app import app, echo, host
from .model import DecisionOption, with_scheme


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
    decision_scheme: DecisionOption = None,
) -> None:
    """Plan one command with the trained model and say what the manager would decide (execute, clarify, skip)."""
    from mmframework.confidence.decision import decide
    from mmframework.confidence.paraphrase import normalise_command
    from mmframework.memory import MissionMemory
    from mmframework.planning import ModelPlanner, PlanRequest
    from mmframework.text import check_text
    from mmframework.trained import load_trained

    command = check_text(command, "command")  # checked where it enters: before the spec, the memory, the model
    h = host()
    entry = h.vehicle(vehicle)
    entry = replace(entry, spec=with_scheme(entry.spec, decision_scheme))
    spec = entry.spec
    # The memory file is read before the model loads: a bad file fails in a moment, not after seconds.
    mission = MissionMemory.load(spec, memory) if memory is not None else MissionMemory.defaults(spec)
    # The session's bundle and planner: the stored novelty index (no dataset is built to plan), the same
    # prompt, decoding, scoring and decision as `mmf run` and `mmf serve`.
    trained = load_trained(entry, adapter=adapter)
    planner = ModelPlanner(entry, trained.model, seed=seed, novelty=trained.novelty)
    policy = trained.policy
    started = time.perf_counter()
    planned = planner.plan(mission, PlanRequest(command), score=confidence)
    elapsed = time.perf_counter() - started
    decision = decide(
        planned.tags, planned.unknown_tags, policy, oc=planned.oc, src=planned.src, similarity=planned.similarity
    )
    similarity = planned.similarity or 0.0  # the bundle always has a novelty index
    if as_json:
        data: dict[str, Any] = {
            "vehicle": spec.vehicle.name,
            "command": normalise_command(command),
            "plan": planned.text,
            "tags": list(planned.tags),
            "seconds": round(elapsed, 4),
            "similarity": similarity,
            "decision": decision.action,
            "reasons": [{"code": r.code, "text": r.text} for r in decision.reasons],
            "decision_score": decision.score,
            "decision_threshold": decision.threshold,
            "decision_scheme": decision.scheme,
        }
        if verbose:
            data["prompt"] = planned.prompt
        if planned.cs is not None:
            data |= {"oc": planned.oc, "src": planned.src, "cs": planned.cs}
            if verbose:
                data["confidence"] = planned.details
        echo(json.dumps(data, sort_keys=True))
        return
    if verbose:
        echo(planned.prompt)
        echo("")
    echo(f"plan: {planned.text}")
    why = f" ({decision.explain()})" if decision.reasons else ""
    echo(f"decision: {decision.action}{why}")
    echo(f"similarity to the training commands: {similarity:.3f}")
    if planned.cs is not None:
        echo(
            f"OC {planned.oc:.1f}  SRC {planned.src:.1f}  CS {planned.cs:.1f}  "
            f"({decision.scheme} score {decision.score or 0.0:.1f}, threshold {decision.threshold:g})"
        )
        if verbose:
            d = planned.details
            for variant, plan in zip(d["oc_variants"], d["oc_plans"], strict=True):
                echo(f"  OC  {variant!r} -> {plan}")
            for variant, answer in zip(d["src_variants"], d["src_answers"], strict=True):
                echo(f"  SRC {variant!r} -> {answer}")
