"""Error-driven dataset refinement (thesis 8 and 8.1): candidate training examples from what went wrong.

Train, look at the errors, add clarifying examples: ``mmf suggest-examples`` reads an evaluation report
(``report.json`` written by ``mmf evaluate``) or a session log (``session.jsonl`` written by the manager),
finds the batches with the most wrong plans or the lowest confidence, and writes candidate examples in the
spec's dataset template form:

- ``dataset.plans`` entries (copies of the spec's entry, by id) with new ``corrections``: the wrong plan the
  model really produced as ``previous``, and a clarification that corrects it. From a session log the
  clarification is what the operator typed; from a report it is drafted from the spec's own correction
  templates (``dataset.context_corrections`` with the entry's deciding memory sentences, or
  ``dataset.command_corrections`` with another wording of the request).
- a higher ``clarification_ratio`` for batches that were right but unsure, so more examples confirm the
  right plan (the builder alternates confirming and correcting clarification examples).
- command variations for ``dataset.requests.<group>.train``: the wordings that went wrong or were unsure.

A person reviews the file before copying anything into the spec; this module never writes the spec.
"""

from __future__ import annotations

import re
import statistics
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

from mmframework.errors import MmfError
from mmframework.fileio import check_input, parse_json, read_input_text
from mmframework.planner.plan import Plan

if TYPE_CHECKING:
    from mmframework.dataset.batches import Batch, PlanEntry
    from mmframework.spec.models import DatasetPlan, VehicleSpec

Tags = tuple[str, ...]
"""A plan's tags, in order (a dictionary key)."""
DEFAULT_OUT = Path("suggested-examples.yaml")
RATIO_STEP = 0.2
RATIO_CAP = 0.6


class SuggestError(MmfError):
    """A report or session log that cannot be read, or an output path that would overwrite the spec."""


@dataclass(frozen=True)
class Observation:
    """One planned command whose outcome is known wrong or doubtful.

    Attributes:
        command: The operator's command.
        predicted: The plan the model produced.
        expected: The right plan; None when nobody knows it (the operator gave up).
        cs: Confidence score of ``predicted`` in percent; None when not scored.
        prompt_type: Prompt kind the plan was made with.
        clarification: What the operator typed to correct ``predicted`` (session logs only).
        from_test_split: The command is a test variation of the spec (reports only): adding it to the
            training variations would leak it out of the test split.
    """

    command: str
    predicted: Tags
    expected: Tags | None
    cs: float | None = None
    prompt_type: str = "classic"
    clarification: str | None = None
    from_test_split: bool = False

    @property
    def wrong(self) -> bool:
        """The plan was not the right one (unknown right plans count as wrong)."""
        return self.expected is None or self.predicted != self.expected


@dataclass
class BatchFindings:
    """What the observations say about one dataset batch (one expected plan).

    Attributes:
        batch: The spec's batch of the expected plan.
        entry: The ``dataset.plans`` entry new corrections go to.
        observations: Observations whose expected plan is this batch's.
    """

    batch: Batch
    entry: PlanEntry
    observations: list[Observation] = field(default_factory=list)

    @property
    def errors(self) -> list[Observation]:
        return [o for o in self.observations if o.wrong]

    @property
    def unsure(self) -> list[Observation]:
        return [o for o in self.observations if not o.wrong]

    @property
    def mean_cs(self) -> float | None:
        scores = [o.cs for o in self.observations if o.cs is not None]
        return statistics.fmean(scores) if scores else None

    def rank(self) -> tuple[int, float, str]:
        """Most errors first, then lowest mean confidence, then batch id."""
        cs = self.mean_cs
        return (-len(self.errors), cs if cs is not None else 101.0, self.batch.id)


@dataclass(frozen=True)
class Suggestions:
    """Candidate examples for one vehicle.

    Attributes:
        vehicle: Vehicle name.
        source: Where the observations came from.
        findings: Batches to improve, worst first.
        unplanned: Commands with no known right plan (the operator was asked to rephrase).
        new_plans: Right plans that no ``dataset.plans`` entry expects, with the commands that wanted them.
        threshold: Confidence below which a right plan counts as unsure.
    """

    vehicle: str
    source: str
    findings: list[BatchFindings]
    unplanned: list[Observation]
    new_plans: dict[Tags, list[Observation]]
    threshold: float


# --------------------------------------------------------------------------- reading observations


def read_report(path: Path) -> dict[str, Any]:
    """A ``report.json`` (or the folder ``mmf evaluate --out`` wrote it to)."""
    file = path / "report.json" if path.is_dir() else path
    if not file.exists() and not file.is_symlink():
        raise SuggestError(f"{file}: no evaluation report (run `mmf evaluate VEHICLE --out DIR` first)")
    text = read_input_text(file, "evaluation report", error=SuggestError)
    data = parse_json(text, str(file), "evaluation report", error=SuggestError)
    if not isinstance(data, dict) or not isinstance(data.get("results"), list):
        raise SuggestError(f"{file}: not an evaluation report (expected an object with a 'results' list)")
    return data


def observations_from_report(report: Mapping[str, Any], spec: VehicleSpec, threshold: float) -> list[Observation]:
    """Wrong plans, and right plans scored below ``threshold``, of an evaluation report."""
    test_commands = {c for group in spec.dataset.requests.values() for c in group.test}
    out = []
    for i, result in enumerate(report["results"]):
        try:
            predicted, target = _tags(result["predicted"]), _tags(result["target"])
            command, cs = str(result["command"]), result.get("cs")
        except (KeyError, TypeError):
            raise SuggestError(f"report result {i} lacks command, predicted or target") from None
        if predicted == target and (cs is None or cs >= threshold):
            continue
        out.append(
            Observation(
                command,
                predicted,
                target,
                None if cs is None else float(cs),
                str(result.get("prompt_type", "classic")),
                from_test_split=command in test_commands,
            )
        )
    return out


def read_session(path: Path) -> list[dict[str, Any]]:
    """The events of a session log (``session.jsonl``, or the session folder holding it)."""
    from mmframework.manager.session_log import read_session_log

    file = path / "session.jsonl" if path.is_dir() else path
    if not file.exists() and not file.is_symlink():
        raise SuggestError(f"{file}: no session log (`mmf run VEHICLE` writes sessions/VEHICLE/session.jsonl)")
    check_input(file, "session log", error=SuggestError)
    return read_session_log(file)


def observations_from_session(events: Iterable[Mapping[str, Any]], threshold: float) -> list[Observation]:
    """Plans the operator corrected, confirmed while unsure, or never got right, from manager events.

    A command's dialogue is its ``plan`` events (classic, then clarification) and ``clarify`` events; the
    last plan before the dialogue ends is the accepted one, unless a ``rephrase`` event says none was.
    """
    from mmframework.manager.operator import is_affirmative

    out: list[Observation] = []
    for command, steps in _dialogues(events):
        plans = [s for s in steps if s.get("kind") == "plan" and s.get("prompt_kind") in ("classic", "clarification")]
        if not plans:
            continue
        gave_up = any(s.get("kind") == "rephrase" for s in steps)
        accepted: Tags | None = None if gave_up else _tags(plans[-1].get("tags", []))
        for step in steps:
            if step.get("kind") != "clarify":
                continue
            asked, answer, cs = _tags(step.get("plan", [])), str(step.get("answer", "")), step.get("cs")
            score = None if cs is None else float(cs)
            if is_affirmative(answer):
                if accepted == asked:
                    out.append(Observation(command, asked, asked, score))
            else:
                out.append(Observation(command, asked, accepted, score, clarification=answer))
        accepted_cs = plans[-1].get("cs")
        clarified = any(s.get("kind") == "clarify" for s in steps)
        if accepted is not None and not clarified and accepted_cs is not None and float(accepted_cs) < threshold:
            out.append(Observation(command, accepted, accepted, float(accepted_cs)))
    return out


def _dialogues(events: Iterable[Mapping[str, Any]]) -> list[tuple[str, list[Mapping[str, Any]]]]:
    """Each command's events up to its first task, skip, repeat question or the next command."""
    out: list[tuple[str, list[Mapping[str, Any]]]] = []
    open_steps: list[Mapping[str, Any]] | None = None
    for event in events:
        kind = event.get("kind")
        if kind == "command":
            open_steps = []
            out.append((str(event.get("text", "")), open_steps))
        elif kind in ("task_start", "skip", "repeat", "stop"):
            open_steps = None
        elif open_steps is not None:
            open_steps.append(event)
    return out


def _tags(value: Any) -> Tags:
    if isinstance(value, str):
        return Plan.parse(value).tags
    return tuple(str(t) for t in value)


# --------------------------------------------------------------------------- grouping


def suggest_examples(
    spec: VehicleSpec,
    observations: Sequence[Observation],
    *,
    source: str,
    threshold: float | None = None,
    top: int = 5,
) -> Suggestions:
    """Group observations by the batch of their right plan and keep the ``top`` worst batches."""
    from mmframework.dataset.batches import plan_batches

    batches = {b.plan: b for b in plan_batches(spec)}
    findings: dict[str, BatchFindings] = {}
    unplanned: list[Observation] = []
    new_plans: dict[Tags, list[Observation]] = {}
    for obs in observations:
        if obs.expected is None:
            unplanned.append(obs)
            continue
        batch = batches.get(obs.expected)
        if batch is None:
            new_plans.setdefault(obs.expected, []).append(obs)
            continue
        found = findings.get(batch.id)
        if found is None:
            found = findings[batch.id] = BatchFindings(batch, _entry_for(spec, batch, obs))
        found.observations.append(obs)
    ranked = sorted(findings.values(), key=BatchFindings.rank)[:top]
    return Suggestions(
        spec.vehicle.name,
        source,
        ranked,
        unplanned,
        new_plans,
        spec.confidence.threshold if threshold is None else threshold,
    )


def _entry_for(spec: VehicleSpec, batch: Batch, obs: Observation) -> PlanEntry:
    """The batch's entry of the observed request group and prompt type, else its first classic entry."""
    group = request_group(spec, obs.command)
    ranked = sorted(
        batch.entries,
        key=lambda e: (e.plan.request != group, e.plan.prompt_type != obs.prompt_type, e.plan.prompt_type != "classic"),
    )
    return ranked[0]


def request_group(spec: VehicleSpec, command: str) -> str | None:
    """The request group whose train or test variations contain ``command``."""
    for name, group in spec.dataset.requests.items():
        if command in group.train or command in group.test:
            return name
    return None


# --------------------------------------------------------------------------- drafting


def draft_clarification(spec: VehicleSpec, entry: PlanEntry, wrong: Tags, command: str) -> str:
    """A correction in the spec's own words: the deciding memory sentences, or another wording."""
    from mmframework.memory import MissionMemory, join_context
    from mmframework.templating import render_string

    settings = spec.dataset
    assignment = entry.plan.memory[0] if entry.plan.memory else {}
    if entry.context_dependent and assignment:
        state = {
            k: (v[0] if isinstance(v, list) and spec.memory_field(k).type != "list" else v)
            for k, v in assignment.items()
        }
        memory = MissionMemory(spec, state)
        knowledge = [s for s in (memory.sentence(name) for name in assignment) if s]
        if knowledge:
            template = settings.context_corrections[0]
            return render_string(template, {"knowledge": join_context(knowledge)}, where="dataset.context_corrections")
    wordings = [c for c in settings.requests[entry.plan.request].train if c != command]
    other = wordings[0] if wordings else command
    return render_string(settings.command_corrections[0], {"command": other}, where="dataset.command_corrections")


@dataclass
class _EntryDraft:
    """A ``dataset.plans`` entry as the spec has it, plus what the suggestions add."""

    entry: DatasetPlan
    corrections: dict[Tags, list[str]] = field(default_factory=dict)
    ratio: float | None = None

    def add(self, previous: Tags, text: str) -> bool:
        known = {tuple(c.previous): c.clarifications for c in self.entry.corrections}
        texts = self.corrections.setdefault(previous, [])
        if text in texts or text in known.get(previous, []):
            return False
        texts.append(text)
        return True

    def as_dict(self) -> dict[str, Any]:
        data = self.entry.model_dump(mode="json", exclude_defaults=True)
        merged: dict[Tags, list[str]] = {tuple(c.previous): list(c.clarifications) for c in self.entry.corrections}
        for previous, texts in self.corrections.items():
            merged.setdefault(previous, []).extend(texts)
        if merged:
            data["corrections"] = [{"previous": list(p), "clarifications": t} for p, t in merged.items()]
        if self.ratio is not None:
            data["clarification_ratio"] = self.ratio
        return data


# --------------------------------------------------------------------------- writing


def render_suggestions(spec: VehicleSpec, suggestions: Suggestions, *, per_batch: int = 5) -> str:
    """The candidate examples as a commented YAML document in the spec's dataset form."""
    lines = [
        f"# Candidate training examples for {suggestions.vehicle}, from {suggestions.source}.",
        "# Review every entry before copying it into the spec's dataset section, or into the data files it names",
        "# under data.dataset; the clarifications are drafts.",
        "# dataset.plans: each entry is the spec's entry of that id with the suggested additions (marked below);",
        "#   replace the spec's entry with it. dataset.requests: append the variations to the group's train list.",
        f"# Batches with the most wrong plans, then the lowest confidence, first (unsure: right but CS below "
        f"{suggestions.threshold:g}).",
    ]
    if not suggestions.findings and not suggestions.new_plans and not suggestions.unplanned:
        lines += ["# Nothing to suggest: no wrong or unsure plans.", "dataset: {}"]
        return "\n".join(lines) + "\n"
    variations: dict[str, list[tuple[str, str]]] = {}
    plan_blocks: list[str] = []
    for found in suggestions.findings:
        plan_blocks.append(_finding_block(spec, found, variations, per_batch))
    for plan, observed in suggestions.new_plans.items():
        plan_blocks.append(_new_plan_block(spec, plan, observed, variations))
    lines.append("dataset:")
    if variations:
        lines.append("  requests:")
        for group, wordings in variations.items():
            lines += [f"    {group}:", "      train:"]
            for wording, note in wordings:
                lines.append(f"        - {_scalar(wording)}" + (f"  # {note}" if note else ""))
            if group not in spec.dataset.requests:
                lines += [
                    "      test:",
                    f"        - {_scalar(wordings[0][0])}  # TODO: a harder wording for the test split",
                ]
    if plan_blocks:
        lines.append("  plans:")
        lines += plan_blocks
    if suggestions.unplanned:
        lines += ["", "# Commands the manager never planned right (the operator was asked to rephrase). Decide their"]
        lines.append("# plan, then add the command to that plan's request group:")
        for obs in suggestions.unplanned:
            lines.append(f"#   {obs.command!r}: last plan {', '.join(obs.predicted) or '(nothing)'}")
    return "\n".join(lines) + "\n"


def _finding_block(
    spec: VehicleSpec, found: BatchFindings, variations: dict[str, list[tuple[str, str]]], per_batch: int
) -> str:
    draft = _EntryDraft(found.entry.plan)
    errors, unsure = found.errors, found.unsure
    wrong_plans: dict[Tags, int] = {}
    for obs in errors:
        wrong_plans[obs.predicted] = wrong_plans.get(obs.predicted, 0) + 1
    added = 0
    for obs in sorted(errors, key=lambda o: -wrong_plans[o.predicted]):
        if added >= per_batch:
            break
        text = obs.clarification or draft_clarification(spec, found.entry, obs.predicted, obs.command)
        added += draft.add(obs.predicted, text)
    current = found.batch.clarification_ratio
    if unsure and current < RATIO_CAP:
        draft.ratio = round(min(RATIO_CAP, current + RATIO_STEP), 2)
    group = found.entry.plan.request
    existing = set(spec.dataset.requests[group].train)
    for obs in [*errors, *unsure]:
        listed = {w for w, _ in variations.get(group, [])}
        if obs.command in existing or obs.command in listed or len(listed) >= per_batch:
            continue
        note = "test variation: reword it, or the test split no longer tests it" if obs.from_test_split else ""
        variations.setdefault(group, []).append((obs.command, note))
    cs = found.mean_cs
    header = f"    # batch {found.batch.id}: {len(errors)} wrong, {len(unsure)} right but unsure" + (
        f", mean CS {cs:.1f}" if cs is not None else ""
    )
    notes = []
    if wrong_plans:
        notes.append(
            "wrong answers: " + "; ".join(f"{', '.join(p) or '(nothing)'} x{n}" for p, n in wrong_plans.items())
        )
    if draft.corrections:
        notes.append("added: corrections for " + "; ".join(", ".join(p) or "(nothing)" for p in draft.corrections))
    if draft.ratio is not None:
        notes.append(f"added: clarification_ratio {current:g} -> {draft.ratio:g} (more confirming examples)")
    body = _dump_entry(draft.as_dict())
    return "\n".join([header, *(f"    # {n}" for n in notes), body])


def _new_plan_block(
    spec: VehicleSpec, plan: Tags, observed: list[Observation], variations: dict[str, list[tuple[str, str]]]
) -> str:
    slug = re.sub(r"[^a-z0-9]+", "_", "_".join(plan).lower()).strip("_")[:40] or "plan"
    group = request_group(spec, observed[0].command) or f"new_{slug}"
    if group not in spec.dataset.requests:
        for obs in observed:
            if obs.command not in {w for w, _ in variations.get(group, [])}:
                variations.setdefault(group, []).append((obs.command, ""))
    entry: dict[str, Any] = {"id": f"new_{slug}", "request": group, "plan": list(plan)}
    corrections = [
        {"previous": list(o.predicted), "clarifications": [o.clarification]} for o in observed if o.clarification
    ]
    if corrections:
        entry["corrections"] = corrections
    header = [
        f"    # new plan (no dataset.plans entry expects it), wanted by {len(observed)} command(s).",
        "    # TODO: add the memory states under which it is right (memory: [...]) before adding it.",
    ]
    return "\n".join([*header, _dump_entry(entry)])


def _dump_entry(data: dict[str, Any]) -> str:
    text = yaml.safe_dump([data], sort_keys=False, default_flow_style=None, width=110, allow_unicode=True)
    return "\n".join("    " + line for line in text.rstrip("\n").splitlines())


def _scalar(text: str) -> str:
    # A one-item block list never ends in the "..." document marker that a bare plain scalar gets.
    dumped: str = yaml.safe_dump([text], default_flow_style=False, width=1000, allow_unicode=True)
    return dumped.removeprefix("- ").rstrip("\n")


def write_suggestions(text: str, out: Path, spec_path: Path | None) -> Path:
    """Write the suggestions to ``out``; refuse a path that is the spec itself."""
    from mmframework.fileio import write_text_atomic

    if spec_path is not None and out.resolve() == spec_path.resolve():
        raise SuggestError(f"{out} is the vehicle spec: suggestions are reviewed first, write them elsewhere")
    write_text_atomic(out, text)
    return out


__all__ = [
    "DEFAULT_OUT",
    "BatchFindings",
    "Observation",
    "SuggestError",
    "Suggestions",
    "draft_clarification",
    "observations_from_report",
    "observations_from_session",
    "read_report",
    "read_session",
    "render_suggestions",
    "request_group",
    "suggest_examples",
    "write_suggestions",
]
