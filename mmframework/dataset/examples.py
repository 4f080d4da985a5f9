"""Examples of one batch: commands from the variations, memory states, and the prompt-type mix.

Inside a batch the first ``clarification_ratio`` share of examples are clarification prompts, the rest
use the entry's main type (classic, failure or repeat). Clarification examples alternate between
confirming the right plan (``dataset.confirmations``) and correcting a wrong one: the entry's
``corrections`` when it has any, else a sibling plan (same request, other memory) corrected with the
deciding context sentences, else another request's plan corrected by restating the command.

Clarification examples come from the batch's classic entries. The manager asks for a clarification only
after a classic prompt, and a clarification prompt carries no failure context or repeat answer: built on
a failure or repeat entry, a correction restating the command ("no, I meant: map the buoy area") would
teach that entry's plan (plan B, or skip) for a command whose classic plan is another. A batch without
classic entries only confirms.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Literal

from mmframework.catalogue import as_vehicle
from mmframework.memory import MissionMemory, join_context
from mmframework.prompts import (
    Clarification,
    FailureContext,
    RepeatAnswer,
    available_operations,
    prompt_context,
    render_prompt,
    self_reflection_prompt,
)
from mmframework.prompts.inputs import plan_text
from mmframework.spec.mirrors import training_variations
from mmframework.templating import render_string

from .batches import Batch, PlanEntry, share
from .noise import CommandNoise
from .records import SELF_REFLECTION, Record
from .states import StateSampler, freeze_state

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.spec.models import VehicleSpec

Split = Literal["train", "test"]
Plan = tuple[str, ...]

# Answers of the self-reflection examples, cycled: as many right as wrong plans, and half as many
# "not sure" plans that overlap the right one (a step missing, repeated, swapped or added).
REFLECTION_ANSWERS = ("1.0", "1.0", "0.0", "0.0", "0.5")


class CommandDeck:
    """Draws command variations evenly: every variation once, in shuffled order, then again.

    With ``noise``, a drawn variation passes through it (training decks of a spec with ``dataset.augmentation``).
    """

    def __init__(
        self, variations: Sequence[str], rng: random.Random, noise: Callable[[str], str] | None = None
    ) -> None:
        self._variations = list(variations)
        self._rng = rng
        self._queue: list[str] = []
        self._noise = noise

    def draw(self, *, avoid: str | None = None) -> str:
        """The next variation; one other than ``avoid`` when there is another."""
        if not self._queue:
            self._queue = list(self._variations)
            self._rng.shuffle(self._queue)
        choice = self._queue.pop()
        if choice == avoid and len(self._variations) > 1:
            return self.draw(avoid=avoid)
        return choice if self._noise is None else self._noise(choice)


@dataclass(frozen=True)
class _Situation:
    """What one example is built from: the spec entry, its assignment, the memory and the command."""

    entry: PlanEntry
    assignment: dict[str, Any]
    memory: MissionMemory
    command: str


class ExampleMaker:
    """Builds the records of every batch of one spec, through ``build_prompt`` as the manager does."""

    def __init__(self, vehicle: Vehicle | VehicleSpec, batches: Sequence[Batch], *, filtering: bool | None) -> None:
        self.vehicle = as_vehicle(vehicle)
        spec = self.spec = self.vehicle.spec
        self.batches = list(batches)
        self.filtering = filtering
        self.sampler = StateSampler(spec)
        self._memories: dict[tuple[Any, ...], MissionMemory] = {}
        self._all_plans = {b.plan for b in self.batches}
        self._exclusions: dict[str, list[dict[str, Any]]] = {}
        # One snapshot: a plugin may re-read its operations file at every call; the dataset uses one list.
        self.operations = available_operations(self.vehicle)
        self.train_variations = training_variations(spec)
        enabled = spec.keyword_filters.enabled
        self.keywords = sorted({k for ks in spec.keyword_filters.fields.values() for k in ks}) if enabled else []

    # ------------------------------------------------------------------ plan batches

    def batch_records(self, batch: Batch, split: Split, rng: random.Random) -> list[Record]:
        """The ``size`` (train) or ``test_size`` (test) examples of ``batch``."""
        count = batch.size if split == "train" else batch.test_size
        clarifications = share(count, batch.clarification_ratio)
        decks = self._decks(batch, split, rng)
        classic = [e for e in batch.entries if e.plan.prompt_type == "classic"]
        clarified = classic or list(batch.entries)
        records = []
        for i in range(count):
            clarify = i < clarifications
            entries = clarified if clarify else batch.entries
            # Clarifications alternate confirm / correct by i, so they step through the entries by pairs:
            # each classic entry gets both kinds.
            index = i // 2 if clarify else i
            situation = self._situation(entries[index % len(entries)], decks, rng)
            if clarify:
                confirm = i % 2 == 0 or not classic
                records.append(self._clarification(batch, situation, decks, rng, confirm=confirm))
            else:
                records.append(self._main(batch, situation, rng))
        return records

    def _decks(self, batch: Batch, split: Split, rng: random.Random) -> dict[str, CommandDeck]:
        requests = sorted({e.plan.request for e in batch.entries})
        if split == "train":
            return {r: CommandDeck(self.train_variations[r], rng, self._noise(rng)) for r in requests}
        return {r: CommandDeck(self.spec.dataset.requests[r].test, rng) for r in requests}

    def _noise(self, rng: random.Random) -> CommandNoise | None:
        """A noise stream of its own for one training deck (None without ``dataset.augmentation``).

        Its seed is one draw of the batch's stream, taken only when noise is declared, so a spec without it
        builds the records it always built.
        """
        settings = self.spec.dataset.augmentation
        if settings is None:
            return None
        keywords = self.keywords if self.filtering is not False else []
        mirrored = {w for mirror in self.spec.dataset.mirrors for pair in mirror.words.items() for w in pair}
        protected = sorted({*keywords, *mirrored, *settings.protected_words})
        return CommandNoise(settings, protected, random.Random(rng.getrandbits(64)))

    def _situation(self, entry: PlanEntry, decks: dict[str, CommandDeck], rng: random.Random) -> _Situation:
        k, state = self.draw_state(entry, rng)
        return _Situation(entry, entry.plan.memory[k], self._memory(state), decks[entry.plan.request].draw())

    def draw_state(self, entry: PlanEntry, rng: random.Random) -> tuple[int, dict[str, Any]]:
        """One of ``entry``'s assignments (its index) and a full memory state drawn for it, as an example gets.

        Sibling plans' special cases are excluded, so ``entry``'s plan is the right one in that state.
        """
        k = rng.randrange(len(entry.plan.memory))
        excluded = self._excluded(entry, k)
        state = self.sampler.sample(rng, entry.plan.memory[k], excluded=excluded, where=f"{entry.where}.memory.{k}")
        return k, state

    def _excluded(self, entry: PlanEntry, k: int) -> list[dict[str, Any]]:
        """The sibling assignments whose states ``entry.plan.memory[k]`` must not take (computed once)."""
        key = f"{entry.where}.memory.{k}"
        excluded = self._exclusions.get(key)
        if excluded is None:
            # A sibling's broader assignment does not take states from this, more special, one.
            assignment = entry.plan.memory[k]
            excluded = self._exclusions[key] = [
                other
                for sibling in entry.siblings
                for other in sibling.memory
                if not self.sampler.narrower(assignment, other)
            ]
        return excluded

    def _memory(self, state: dict[str, Any]) -> MissionMemory:
        key = freeze_state(list(state.values()))
        memory = self._memories.get(key)
        if memory is None:
            # Shared between records: nothing writes to these memories, and records keep copies of the values.
            memory = self._memories[key] = MissionMemory(self.spec, state)
        return memory

    def _main(self, batch: Batch, s: _Situation, rng: random.Random) -> Record:
        plan = s.entry.plan
        if plan.prompt_type == "failure" and plan.failure is not None:
            failure = FailureContext(plan.failure.task, plan.failure.events, plan.failure.remaining)
            prompt = self._prompt(s, kind="failure", failure=failure)
            previous = tuple(plan.failure.previous_response) or None
            return self._record(batch, s, prompt, "failure", previous_response=previous, failure=failure)
        if plan.prompt_type == "repeat":
            answer = RepeatAnswer(plan.repeat_previous, rng.choice(plan.repeat))
            prompt = self._prompt(s, kind="repeat", repeat=answer)
            return self._record(
                batch, s, prompt, "repeat", previous_response=answer.previous_response, repeat=answer.text
            )
        return self._record(batch, s, self._prompt(s), "classic")

    def _clarification(
        self, batch: Batch, s: _Situation, decks: dict[str, CommandDeck], rng: random.Random, *, confirm: bool
    ) -> Record:
        if confirm:
            clarification = Clarification(batch.plan, rng.choice(self.spec.dataset.confirmations))
        else:
            clarification = self._correction(s, decks, rng)
        prompt = self._prompt(s, kind="clarification", clarification=clarification)
        return self._record(
            batch,
            s,
            prompt,
            "clarification",
            previous_response=clarification.previous_response,
            clarification=clarification.text,
        )

    def _correction(self, s: _Situation, decks: dict[str, CommandDeck], rng: random.Random) -> Clarification:
        plan = s.entry.plan
        settings = self.spec.dataset
        if plan.corrections:
            chosen = rng.choice(plan.corrections)
            return Clarification(chosen.previous, rng.choice(chosen.clarifications))
        if s.entry.siblings:
            wrong: Plan = tuple(rng.choice(s.entry.siblings).plan)
            knowledge = [s.memory.sentence(f.name) for f in self.spec.memory if f.name in s.assignment]
            knowledge = [k for k in knowledge if k]
            if knowledge:
                text = render_string(
                    rng.choice(settings.context_corrections),
                    {"knowledge": join_context(knowledge)},
                    where="dataset.context_corrections",
                )
                return Clarification(wrong, text)
        else:
            wrong = self._other_plan(s.entry, rng) or tuple(plan.plan)
        command = decks[plan.request].draw(avoid=s.command)
        text = render_string(
            rng.choice(settings.command_corrections), {"command": command}, where="dataset.command_corrections"
        )
        return Clarification(wrong, text)

    def _other_plan(self, entry: PlanEntry, rng: random.Random) -> Plan | None:
        """A plan of another request: clearly wrong for this one."""
        own = {tuple(entry.plan.plan), *(tuple(p.plan) for p in entry.siblings)}
        others = sorted(self._all_plans - own)
        return rng.choice(others) if others else None

    # ------------------------------------------------------------------ self-reflection

    def reflection_records(self, batch: Batch, rng: random.Random) -> list[Record]:
        """``self_reflection_per_batch`` prompts asking whether a plan is right, with the answer as target."""
        decks = self._decks(batch, "train", rng)
        records = []
        for j in range(self.spec.dataset.self_reflection_per_batch):
            s = self._situation(batch.entries[j % len(batch.entries)], decks, rng)
            base = self._main(batch, s, rng)
            answer, plan = self._judged_plan(
                batch, s.entry, REFLECTION_ANSWERS[j % len(REFLECTION_ANSWERS)], rng, prefer_sibling=j % 2 == 0
            )
            records.append(
                Record(
                    prompt=self_reflection_prompt(base.prompt, plan, spec=self.spec),
                    target=answer,
                    prompt_type=SELF_REFLECTION,
                    batch_id=batch.id,
                    command=s.command,
                    memory=base.memory,
                    context_dependent=s.entry.context_dependent,
                    previous_response=base.previous_response,
                    failure=base.failure,
                    repeat=base.repeat,
                    reflected_plan=plan,
                )
            )
        return records

    def _judged_plan(
        self, batch: Batch, entry: PlanEntry, answer: str, rng: random.Random, *, prefer_sibling: bool
    ) -> tuple[str, Plan]:
        if answer == "0.5":
            overlap = self._overlapping_plan(batch.plan, rng)
            if overlap is not None:
                return answer, overlap
            answer = "0.0"
        if answer == "0.0":
            siblings = sorted({tuple(p.plan) for p in entry.siblings})
            wrong = rng.choice(siblings) if siblings and prefer_sibling else self._other_plan(entry, rng)
            if wrong is None and siblings:
                wrong = rng.choice(siblings)
            if wrong is None:
                # A spec with a single plan: any other single operation is wrong (and shares no step, unlike
                # the "not sure" plans); with a single operation, a repeated step is all there is.
                others = [t for t in self.operations if t not in batch.plan]
                wrong = (rng.choice(others),) if others else (*batch.plan, batch.plan[-1])
            return answer, wrong
        return answer, batch.plan

    def _overlapping_plan(self, plan: Plan, rng: random.Random) -> Plan | None:
        """A plan sharing steps with ``plan`` but not it, and not any batch's plan (those are just wrong)."""
        tags = [t for t in self.operations if t != self.spec.manager.skip_tag]
        kinds: list[list[Plan]] = [
            [plan[:i] + plan[i + 1 :] for i in range(len(plan))] if len(plan) > 1 else [],
            [(*plan[: i + 1], plan[i], *plan[i + 1 :]) for i in range(len(plan))],
            [(*plan[:i], plan[i + 1], plan[i], *plan[i + 2 :]) for i in range(len(plan) - 1) if plan[i] != plan[i + 1]],
            [c for t in tags if t not in plan for c in ((t, *plan), (*plan, t))],
        ]
        kinds = [[c for c in cands if c and c != plan and c not in self._all_plans] for cands in kinds]
        kinds = [cands for cands in kinds if cands]
        if not kinds:
            return None
        return rng.choice(rng.choice(kinds))

    # ------------------------------------------------------------------ helpers

    def _prompt(
        self,
        s: _Situation,
        *,
        kind: Literal["classic", "clarification", "failure", "repeat"] = "classic",
        clarification: Clarification | None = None,
        failure: FailureContext | None = None,
        repeat: RepeatAnswer | None = None,
    ) -> str:
        context = prompt_context(self.vehicle, s.memory, s.command, filtering=self.filtering)
        return render_prompt(
            self.spec,
            self.operations,
            context,
            s.command,
            kind=kind,
            clarification=clarification,
            failure=failure,
            repeat=repeat,
        )

    def _record(
        self,
        batch: Batch,
        s: _Situation,
        prompt: str,
        prompt_type: Literal["classic", "clarification", "failure", "repeat"],
        *,
        previous_response: Plan | None = None,
        clarification: str | None = None,
        failure: FailureContext | None = None,
        repeat: str | None = None,
    ) -> Record:
        return Record(
            prompt=prompt,
            target=plan_text(batch.plan),
            prompt_type=prompt_type,
            batch_id=batch.id,
            command=s.command,
            memory=s.memory.as_dict(),
            context_dependent=s.entry.context_dependent,
            previous_response=previous_response,
            clarification=clarification,
            failure=failure,
            repeat=repeat,
        )
