"""Pydantic models of the YAML vehicle spec: the boundary between a vehicle's files and the framework.

Every field carries a description so that ``schemas/vehicle.schema.json`` documents itself.
Cross-references are checked after the sections load, with messages naming both ends.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, ValidationInfo, field_validator, model_validator

from .training_inputs import UNTRAINED

PromptType = Literal["classic", "clarification", "failure", "repeat"]


class StrictModel(BaseModel):
    """Base of every spec model: unknown keys are errors, objects are frozen once loaded."""

    model_config = ConfigDict(extra="forbid", frozen=True)


# --------------------------------------------------------------------------- vehicle


class VehicleInfo(StrictModel):
    name: str = Field(
        description="Vehicle name, also the plugin's vehicle id (letters, digits, _).",
        pattern=r"^[a-z][a-z0-9_]*$",
        max_length=64,
    )
    description: str = Field(description="One or two sentences on what the vehicle does.")


# --------------------------------------------------------------------------- model


class LoraSettings(StrictModel):
    r: int = Field(8, ge=1, le=1024, strict=True, description="LoRA rank (thesis 4.3.2: 8).")
    alpha: int = Field(16, ge=1, le=4096, strict=True, description="LoRA alpha; alpha/r scales the adapter update.")
    dropout: float = Field(0.1, ge=0.0, lt=1.0, description="Dropout on the LoRA path.")
    target_modules: list[str] | None = Field(
        None, description="Module names LoRA wraps; null lets the backend choose all its linear layers."
    )


class TrainingSettings(StrictModel):
    epochs: int = Field(10, ge=1, le=1000, strict=True, description="Maximum number of epochs.")
    batch_size: int = Field(8, ge=1, le=4096, strict=True, description="Examples per optimiser micro-batch.")
    gradient_accumulation: int = Field(2, ge=1, le=1024, strict=True, description="Micro-batches per optimiser step.")
    learning_rate: float = Field(5e-4, gt=0, le=1, allow_inf_nan=False, description="Peak learning rate after warm-up.")
    warmup_steps: int = Field(
        50, ge=0, le=1_000_000, strict=True, description="Linear warm-up steps, then linear decay to zero."
    )
    early_stopping_patience: int = Field(
        3, ge=1, le=1000, strict=True, description="Epochs the loss may stay flat before stopping."
    )
    early_stopping_threshold: float = Field(
        0.05,
        ge=0,
        le=1,
        allow_inf_nan=False,
        description="A loss change below this share of the previous loss counts as flat for early stopping.",
    )
    seed: int = Field(13, strict=True, description="Seed for initialisation and shuffling.")
    frozen_encoder_epochs: int | None = Field(
        None,
        ge=0,
        le=1000,
        strict=True,
        description="Leading epochs training the decoder on cached encoder outputs; null: backend default.",
    )
    context_oversampling: int | None = Field(
        None,
        ge=1,
        le=100,
        strict=True,
        description="Times context-dependent batches are seen per epoch; null: backend default.",
    )
    refit_with_validation: bool = Field(
        False,
        strict=True,
        description="Train on the training and validation examples together for exactly `epochs` epochs and keep "
        "the last, with no choice by validation: for a spec whose epoch count was chosen beforehand, by a run "
        "without it or on a development set (docs/training.md, Refit).",
    )
    group_by_length: bool = Field(
        False,
        strict=True,
        description="Batch prompts of similar length together (shuffled in pools of 50 batches), so that a batch "
        "pads less: a LoRA epoch of the minilm backend takes about a third less time.",
    )


class GenerationSettings(StrictModel):
    max_new_tokens: int = Field(32, ge=1, le=1024, strict=True, description="Longest plan, in output tokens.")


class ModelSpec(StrictModel):
    backend: str = Field("minilm-seq2seq", description="Registered model backend name.")
    base_model: str | None = Field(
        None, description="Local folder or Hugging Face id of the base model; null uses the backend default."
    )
    lora: LoraSettings = Field(default_factory=LoraSettings, description="LoRA adapter settings.")
    training: TrainingSettings = Field(default_factory=TrainingSettings, description="Training schedule.")
    generation: GenerationSettings = Field(default_factory=GenerationSettings, description="Decoding settings.")
    constrained_decoding: bool = Field(
        True, strict=True, description="Only declared tags separated by ', ' can be generated."
    )
    backend_options: dict[str, Any] = Field(
        default_factory=dict,
        description="Keyword options of the backend's constructor (minilm-seq2seq: decoder_layers, "
        "hide_command_tokens, ...; see docs/training.md). A built-in backend's options are checked at load.",
    )

    @field_validator("backend_options")
    @classmethod
    def _check_backend_options(cls, options: dict[str, Any], info: ValidationInfo) -> dict[str, Any]:
        from .backend_options import check_backend_options

        check_backend_options(str(info.data.get("backend", "")), options)
        return options


# --------------------------------------------------------------------------- operations


class OperationParameter(StrictModel):
    name: str = Field(description="Parameter name passed to the subtree's behaviours.")
    type: Literal["str", "int", "float", "bool"] = Field("str", description="Parameter type.")
    default: Any = Field(None, description="Value used when nothing else sets it.")
    description: str = Field("", description="What the parameter means.")


class Operation(StrictModel):
    tag: str = Field(
        description="Name tag the planner outputs, e.g. 'find yellow buoy'.", pattern=r"^[A-Za-z0-9][A-Za-z0-9 _\-]*$"
    )
    description: str = Field(description="What the operation does, for operators and docs.")
    subtree: Annotated[str | None, UNTRAINED] = Field(
        None, description="Behavior tree run for this tag; null for tags handled by the manager (skip)."
    )
    parameters: list[OperationParameter] = Field(default_factory=list, description="Optional parameters.")
    confirm: Annotated[bool, UNTRAINED] = Field(
        False,
        description="The manager asks the operator before running it, however confident the plan: "
        "a yes runs it, a no drops it (for operations hard to undo). Manager-only: editing it keeps the trained model.",
    )


# --------------------------------------------------------------------------- behavior trees


class BehaviourNode(StrictModel):
    type: Literal["behaviour"] = Field(description="A leaf that names a registered behaviour.")
    behaviour: str = Field(description="Registered behaviour name, e.g. 'rami.survey'.")
    name: str | None = Field(None, description="Node name shown in trees and events.")
    params: dict[str, Any] = Field(default_factory=dict, description="Keyword arguments for the behaviour.")


class SubtreeRef(StrictModel):
    type: Literal["subtree"] = Field(description="Inline another named subtree.")
    subtree: str = Field(description="Name of a subtree in behavior_trees.")
    name: str | None = Field(None, description="Node name shown in trees.")


class CompositeNode(StrictModel):
    type: Literal["sequence", "selector", "parallel"] = Field(
        description="Sequence (all succeed), selector (first success) or parallel."
    )
    name: str | None = Field(None, description="Node name shown in trees and events.")
    memory: bool = Field(True, strict=True, description="Sequence/selector: resume from the running child.")
    policy: Literal["success_on_all", "success_on_one"] = Field(
        "success_on_all", description="Parallel only: when the parallel succeeds."
    )
    children: list[TreeNode] = Field(min_length=1, description="Child nodes, ticked in order.")


class DecoratorNode(StrictModel):
    type: Literal[
        "retry",
        "timeout",
        "inverter",
        "success_is_failure",
        "failure_is_success",
        "running_is_failure",
        "one_shot",
        "repeat",
    ] = Field(description="Decorator kind.")
    name: str | None = Field(None, description="Node name shown in trees.")
    attempts: int = Field(
        3, ge=1, le=10_000, strict=True, description="retry: failures allowed; repeat: successes required."
    )
    duration: float = Field(
        10.0, gt=0, le=1e7, allow_inf_nan=False, description="timeout: seconds of mission time before failure."
    )
    child: TreeNode = Field(description="The decorated node.")


TreeNode = Annotated[BehaviourNode | SubtreeRef | CompositeNode | DecoratorNode, Field(discriminator="type")]
CompositeNode.model_rebuild()
DecoratorNode.model_rebuild()


# --------------------------------------------------------------------------- memory


class MemoryField(StrictModel):
    name: str = Field(
        description="Field name; also its blackboard key and its name in test files.", pattern=r"^[a-z][a-z0-9_]*$"
    )
    type: Literal["bool", "int", "str", "list"] = Field(description="Value type.")
    default: Any = Field(description="Value at mission start.")
    minimum: int | None = Field(None, strict=True, description="int only: smallest value.")
    maximum: int | None = Field(None, strict=True, description="int only: largest value.")
    choices: list[str] | None = Field(None, description="str: allowed values; list: allowed items.")
    render: str = Field(
        description="jinja2 template of the context sentence; 'value' is this field, "
        "every other field is available by name. Renders empty to add nothing."
    )
    description: str = Field("", description="What the field records.")

    @model_validator(mode="after")
    def _check_default(self) -> MemoryField:
        from .values import check_memory_value

        check_memory_value(self, self.default, where="default")
        return self


class KeywordFilters(StrictModel):
    enabled: bool = Field(True, strict=True, description="False puts the whole memory in every prompt (thesis 7.1).")
    fields: dict[str, list[str]] = Field(
        default_factory=dict,
        description="Memory field to the keywords that select it (whole words, case-insensitive). "
        "Fields with no entry are always in the context.",
    )


# --------------------------------------------------------------------------- prompts


class PromptTemplates(StrictModel):
    classic: str | None = Field(None, description="Template file for the classic prompt (eq. 4).")
    clarification: str | None = Field(None, description="Template file for the clarification prompt (eq. 5).")
    failure: str | None = Field(None, description="Template file for the failure prompt (eq. 6, 7).")
    repeat: str | None = Field(None, description="Template file for the repeat-mission prompt (6.5).")
    self_reflection: str | None = Field(None, description="Template file for the self-reflection prompt (4.4).")
    paraphrase: str | None = Field(None, description="Template file for the paraphrase prompt.")
    _spec_dir: Path | None = PrivateAttr(None)

    @model_validator(mode="after")
    def _remember_spec_dir(self, info: ValidationInfo) -> PromptTemplates:
        # Overrides are relative to the spec file; the loader passes its folder as validation context.
        context = info.context if isinstance(info.context, dict) else {}
        if context.get("spec_dir") is not None:
            self._spec_dir = Path(context["spec_dir"])
            for kind, rel in self.model_dump().items():
                if rel is not None:
                    self._contained(kind, rel)
        return self

    def _contained(self, kind: str, rel: str) -> Path:
        from .paths import contained_file

        assert self._spec_dir is not None
        return contained_file(self._spec_dir, rel, field=f"prompts.templates.{kind}")

    def override(self, kind: str) -> Path | None:
        """The override file of a prompt kind, resolved against the spec's folder; None when not overridden.

        Raises:
            SpecError: the file lies outside the spec's folder and plugin package.
        """
        rel: str | None = getattr(self, kind)
        if rel is None:
            return None
        return self._contained(kind, rel) if self._spec_dir is not None else Path(rel)


class PromptLabels(StrictModel):
    operations: str = Field("Available operations", description="Label of the operations field.")
    context: str = Field("Current knowledge", description="Label of the context field.")
    command: str = Field("Command", description="Label of the command field.")
    instruction: str = Field("Instruction", description="Label of the instruction field.")
    previous_response: str = Field("Previous response", description="Label of the previous-response field.")
    clarification: str = Field("Clarification", description="Label of the clarification field.")
    failure: str = Field("Failure context", description="Label of the failure-context field.")
    repeat: str = Field("Repeat mission", description="Label of the repeat-mission field.")
    task: str = Field("Task", description="Failure context: word before the failed tag, as in \"Task 'x' failed.\"")
    remaining: str = Field("Remaining tasks were", description="Failure context: label of the queued tags.")


class PromptSpec(StrictModel):
    instruction: str = Field(
        "Generate a comma separated tasks sequence from the available operations to satisfy the command",
        description="Instruction of the classic, failure and repeat prompts.",
    )
    clarification_instruction: str = Field(
        "Generate a comma separated tasks sequence from the available operations to satisfy the command, "
        "paying attention to the clarification",
        description="Instruction of the clarification prompt.",
    )
    empty_context: str = Field("nothing relevant", description="Context text when no field is selected.")
    labels: PromptLabels = Field(default_factory=PromptLabels, description="Field labels.")
    templates: PromptTemplates = Field(
        default_factory=PromptTemplates,
        description="Template overrides, paths relative to the spec file; null uses mmframework/templates/prompts/.",
    )


# --------------------------------------------------------------------------- dataset


class Correction(StrictModel):
    previous: list[str] = Field(description="A plausible wrong previous response (tags).")
    clarifications: list[str] = Field(min_length=1, description="Operator texts that correct it.")


class FailureCase(StrictModel):
    task: str = Field(description="The failed task tag.")
    events: list[str] = Field(min_length=1, description="Mission events, in time order.")
    remaining: list[str] = Field(default_factory=list, description="Tags left in the queue.")
    previous_response: list[str] = Field(default_factory=list, description="The plan that failed.")


def _one_empty_state() -> list[dict[str, Any]]:
    return [{}]


class DatasetPlan(StrictModel):
    id: str = Field(description="Batch id, unique in the dataset.", pattern=r"^[a-z0-9_]+$")
    request: str = Field(description="Name of the request group whose variations command this plan.")
    plan: list[str] = Field(min_length=1, description="Expected output tags, in order.")
    memory: list[dict[str, Any]] = Field(
        default_factory=_one_empty_state,
        description="Memory states under which this plan is expected: each a partial assignment; a list "
        "value means any of those values. Unnamed fields take any valid value.",
    )
    prompt_type: Literal["classic", "failure", "repeat"] = Field(
        "classic", description="Main prompt type of the batch; clarification examples are added by ratio."
    )
    failure: FailureCase | None = Field(None, description="failure batches: the failure context.")
    repeat: list[str] = Field(default_factory=list, description="repeat batches: operator answers.")
    repeat_previous: list[str] = Field(default_factory=list, description="repeat batches: the repeated plan.")
    corrections: list[Correction] = Field(
        default_factory=list, description="Wrong previous responses and texts correcting them."
    )
    context_dependent: bool | None = Field(
        None, strict=True, description="Whether the plan depends on memory; null derives it from the request group."
    )
    examples: int | None = Field(
        None, ge=1, le=10_000, strict=True, description="Examples in this batch; null uses examples_per_batch."
    )
    test_examples: int | None = Field(
        None,
        ge=1,
        le=10_000,
        strict=True,
        description="Examples in this batch's test set; null uses its examples times test_fraction (a larger "
        "training batch then keeps the test set it had).",
    )
    clarification_ratio: float | None = Field(None, ge=0, le=1, description="Override of the batch ratio.")


class RequestVariations(StrictModel):
    train: list[str] = Field(min_length=1, description="Training command variations.")
    test: list[str] = Field(min_length=1, description="Harder test command variations.")


class RequestMirror(StrictModel):
    """A symmetry of the requests: a phrasing of one request, words swapped, is a phrasing of another."""

    words: dict[str, str] = Field(
        min_length=1,
        description="Word to its mirror image, applied both ways and to whole words only (east: west, NE: NW).",
    )
    requests: dict[str, str] = Field(
        min_length=1,
        description="Request group to its mirror group, both ways: each gets the other's mirrored train variations.",
    )
    unless: list[str] = Field(
        default_factory=list,
        description="Words that pin a phrasing to one request (a landmark in one quadrant): never mirrored.",
    )


class NoiseSpec(StrictModel):
    """Noise the dataset builder adds to training commands, so that the model meets what operators type.

    A keyword of the keyword filter is never edited: a typo there would change which memory the prompt shows
    and teach a plan the prompt no longer supports (docs/training.md). Nor is a word of ``dataset.mirrors``
    (``NE``, ``east``): such words alone tell one request from another.
    """

    share: float = Field(
        0.3, ge=0, le=1, allow_inf_nan=False, description="Share of training plan examples whose command gets noise."
    )
    typos: float = Field(
        0.5, ge=0, le=1, allow_inf_nan=False, description="Chance that a noisy command gets one or two character typos."
    )
    casing: float = Field(
        0.3,
        ge=0,
        le=1,
        allow_inf_nan=False,
        description="Chance that a noisy command is lower-, upper- or title-cased.",
    )
    punctuation: float = Field(
        0.3, ge=0, le=1, allow_inf_nan=False, description="Chance that a noisy command loses or gains punctuation."
    )
    fillers: list[str] = Field(
        default_factory=lambda: ["please", "ok", "uh", "now", "so", "hey", "quickly", "thanks"],
        description="Words a noisy command may gain at its start or end; none may be a keyword-filter keyword.",
    )
    filler_chance: float = Field(
        0.3, ge=0, le=1, allow_inf_nan=False, description="Chance that a noisy command gains a filler."
    )
    protected_words: list[str] = Field(
        default_factory=list,
        description="Words a typo never touches, besides the keyword filter's keywords and the words of "
        "dataset.mirrors (compass words and the like decide the request).",
    )


class DatasetSpec(StrictModel):
    examples_per_batch: int = Field(
        100, ge=1, le=10_000, strict=True, description="Examples per output plan (thesis: 100)."
    )
    clarification_ratio: float = Field(0.3, ge=0, le=1, description="Share of clarification examples (70/30).")
    validation_fraction: float = Field(
        0.2, gt=0, lt=1, allow_inf_nan=False, description="Share of the shuffled set for validation."
    )
    test_fraction: float = Field(0.1, gt=0, le=1, description="Test set size relative to the training set.")
    self_reflection_per_batch: int = Field(
        20, ge=0, le=10_000, strict=True, description="Self-reflection examples per batch (not counted in the batch)."
    )
    seed: int = Field(13, strict=True, description="Seed of the dataset builder.")
    confirmations: list[str] = Field(
        default_factory=lambda: ["yes, that is correct", "confirmed", "yes, go ahead"],
        min_length=1,
        description="Operator texts that confirm a correct previous response.",
    )
    context_corrections: list[str] = Field(
        default_factory=lambda: [
            "no, remember: {{ knowledge }}",
            "that is wrong. {{ knowledge }}",
            "not quite, check the knowledge: {{ knowledge }}",
        ],
        min_length=1,
        description="jinja2 texts correcting a wrong previous response that has no explicit correction, when "
        "the plan depends on memory; 'knowledge' is the deciding context sentences.",
    )
    command_corrections: list[str] = Field(
        default_factory=lambda: [
            "no, I meant: {{ command }}",
            "wrong, my request was: {{ command }}",
            "that is not what I asked. {{ command }}",
        ],
        min_length=1,
        description="jinja2 texts correcting a wrong previous response that has no explicit correction, when "
        "the plan does not depend on memory; 'command' is another wording of the request.",
    )
    constraints: list[str] = Field(
        default_factory=list,
        description="jinja2 expressions over memory fields that every generated memory state satisfies.",
    )
    requests: dict[str, RequestVariations] = Field(description="Request group name to command variations.")
    mirrors: list[RequestMirror] = Field(
        default_factory=list,
        description="Symmetries of the requests, applied in order (a later one also mirrors the earlier ones' "
        "output): train variations only; a mirrored text that is a test variation is dropped.",
    )
    plans: list[DatasetPlan] = Field(min_length=1, description="One entry per expected output plan.")
    phrasings: dict[str, list[str]] = Field(
        default_factory=dict,
        description="More training phrasings per request group, kept apart from `requests` (writers' text filtered "
        "against every held-out command by `mmframework.dataset.phrasings`, see `data.phrasings`): each group's "
        "list joins its train variations, before mirrors.",
    )
    augmentation: NoiseSpec | None = Field(
        None,
        description="Noise added to a share of the training commands (typos, casing, punctuation, fillers), "
        "deterministic per dataset seed; the validation and test splits stay as written. Null adds none.",
    )


# --------------------------------------------------------------------------- confidence


class ConfidenceSpec(StrictModel):
    n_oc: int = Field(7, ge=1, le=100, strict=True, description="Command variants for Observed Consistency.")
    oc_temperature: float = Field(
        0.9, ge=0, le=10, allow_inf_nan=False, description="Paraphrase temperature for OC variants."
    )
    oc_plan_temperature: float = Field(
        1.0,
        ge=0,
        le=10,
        allow_inf_nan=False,
        description="Sampling temperature of the OC variants' plans; 0 plans them greedily like the thesis.",
    )
    n_src: int = Field(5, ge=1, le=100, strict=True, description="Command variants for Self-reflection Certainty.")
    src_temperature: float = Field(
        0.3, ge=0, le=10, allow_inf_nan=False, description="Paraphrase temperature for SRC variants."
    )
    beta: float = Field(0.8, ge=0, le=1, description="CS = beta*OC + (1-beta)*SRC.")
    threshold: float = Field(50.0, ge=0, le=100, description="CS below this (percent) asks for clarification.")
    decision: Literal["thesis", "fitted"] = Field(
        "thesis",
        description="How the manager decides to run a plan: 'thesis' holds CS against threshold; 'fitted' uses "
        "the logistic calibration of OC, SRC and novelty that `mmf calibrate` stored with the model, with its "
        "own threshold and novelty limit (docs/confidence.md).",
    )
    novelty_limit: float | Literal["fitted"] | None = Field(
        None,
        description="Under the thesis scheme, the similarity to the nearest training command below which a request "
        "is too unlike the training data to run without asking (docs/confidence.md): a number, or 'fitted' for the "
        "limit `mmf train` fits on the in-domain requests of the development sets (novelty_share of them ask) and "
        "stores with the model (`mmf calibrate VEHICLE --novelty-only` refits it); null decides nothing on "
        "novelty, as the thesis. The fitted scheme uses its own fitted limit instead.",
    )
    novelty_share: float = Field(
        0.02,
        ge=0,
        le=1,
        allow_inf_nan=False,
        description="With novelty_limit 'fitted': the share of the development sets' in-domain requests the limit "
        "may send to clarification.",
    )

    @field_validator("novelty_limit")
    @classmethod
    def _limit_in_range(cls, value: float | str | None) -> float | str | None:
        if isinstance(value, float) and not 0.0 <= value <= 1.0:
            msg = f"a similarity limit lies between 0 and 1, got {value}"
            raise ValueError(msg)
        return value

    fit_on: str | None = Field(
        None,
        description="Development cases the fitted decision is fitted on by `mmf calibrate` and, with decision "
        "'fitted', after `mmf train`: the name of a `data.dev_sets` set, or a JSONL file relative to the spec "
        "file; null fits on the validation split.",
    )
    paraphraser: str = Field("lexical", description="Registered paraphraser name.")
    synonyms: dict[str, list[str]] = Field(default_factory=dict, description="Word or phrase to alternatives.")
    fillers: list[str] = Field(
        default_factory=lambda: ["please", "now", "could you"],
        description="Words the lexical paraphraser may add or drop.",
    )
    word_dropout: float = Field(
        0.15,
        ge=0,
        le=1,
        description="Lexical paraphraser: chance, at temperature 1, that each droppable word of a command "
        "of 5 or more words is left out (keywords and negation words never are).",
    )
    protected_words: list[str] = Field(
        default_factory=list,
        description="Words the lexical paraphraser never drops, besides keyword-filter keywords and "
        "the built-in negation and quantity words.",
    )


# --------------------------------------------------------------------------- manager


class ManagerSpec(StrictModel):
    max_clarification_rounds: Annotated[int, UNTRAINED] = Field(
        3, ge=1, le=100, strict=True, description="Dialogue rounds before asking to rephrase."
    )
    max_replans: Annotated[int, UNTRAINED] = Field(
        2, ge=0, le=100, strict=True, description="Automatic re-plans after failures per command."
    )
    skip_tag: str = Field("skip", description="Tag that does nothing.")
    repeat_check: Annotated[bool, UNTRAINED] = Field(
        True, strict=True, description="Ask before repeating a completed task."
    )
    repeat_check_tags: Annotated[list[str] | None, UNTRAINED] = Field(
        None, description="Tags the repeat check watches; null watches every tag."
    )
    completed_field: Annotated[str | None, UNTRAINED] = Field(
        None, description="Memory field (list) that records completed tasks; null keeps them outside memory."
    )


# --------------------------------------------------------------------------- data files


class DevSetSpec(StrictModel):
    """A development set: a test file and the writers' text it is built from."""

    file: str = Field(description="The set's test file: JSONL in the external test-file format, relative to the spec.")
    sources: list[str] = Field(
        default_factory=list,
        description="Writers' text files (one command a line) or folders of '<request group>.txt' files, relative "
        "to the spec, that `mmframework.dataset.devsets` builds the file from, in order; empty: the file is kept "
        "as written and its commands only keep later sets from repeating them.",
    )
    request: str | None = Field(
        None, description="Request group every source asks for (e.g. out_of_domain); null: each file's name is one."
    )
    seed: int = Field(
        0, strict=True, description="Seed of the build: each source draws memory states from its own stream."
    )


class PhrasingSourcesSpec(StrictModel):
    """Writers' training phrasings: the folders they wrote, and the dataset file the filtered result goes to."""

    file: str = Field(
        description="The built dataset file (YAML with a `phrasings` mapping), relative to the spec; list it in "
        "`data.dataset` too so that it is merged."
    )
    sources: list[str] = Field(
        min_length=1,
        description="Writers' folders, relative to the spec, in order: `<request group>.txt` files and an `ood/` "
        "folder of requests the vehicle must refuse (any file names).",
    )
    out_of_domain: str = Field(
        "out_of_domain", description="The request group the `ood/` files ask for (its plan is the skip tag)."
    )
    requests: list[str] | None = Field(
        None,
        description="The request groups whose writers' phrasings are kept (e.g. only the refusals, "
        "[out_of_domain]); null keeps every group's.",
    )
    near_duplicate: float = Field(
        0.95,
        gt=0,
        le=1,
        allow_inf_nan=False,
        description="A phrasing whose embedding similarity to a held-out command (test variation, development or "
        "exam set) reaches this is dropped, as is one equal to any of them.",
    )


class DataFiles(StrictModel):
    """Files beside the spec that hold its data: the dataset's phrasings, the development and exam sets."""

    dataset: list[str] = Field(
        default_factory=list,
        max_length=200,
        description="YAML files of dataset keys (requests, mirrors, plans, ...), relative to the spec, merged "
        "into the dataset section in order: mappings are joined, lists appended; a name given twice is refused.",
    )
    dev_sets: dict[str, DevSetSpec] = Field(
        default_factory=dict,
        description="Development sets by name, in build order (a set never repeats an earlier set's command): "
        "commands written apart from the spec that choose models, data and thresholds.",
    )
    exam_sets: dict[str, DevSetSpec] = Field(
        default_factory=dict,
        description="Exam sets by name, built after the development sets and never repeating their commands: "
        "held-out commands written apart from the spec that report a model's figures once, at the end of a "
        "line of trials. Nothing chooses on them: `mmf calibrate` and `confidence.fit_on` take development "
        "sets only (`mmf evaluate --exam-set NAME`).",
    )
    phrasings: PhrasingSourcesSpec | None = Field(
        None,
        description="Writers' training phrasings and the dataset file `mmframework.dataset.phrasings` builds from "
        "them (`benchmarks/build_phrasings.py`).",
    )
    _spec_dir: Path | None = PrivateAttr(None)

    @model_validator(mode="after")
    def _check_files(self, info: ValidationInfo) -> DataFiles:
        # Paths are relative to the spec file; the loader passes its folder as validation context.
        from mmframework.errors import SpecError

        context = info.context if isinstance(info.context, dict) else {}
        if context.get("spec_dir") is not None:
            self._spec_dir = Path(context["spec_dir"])
            for section, name, held_out in self.held_out_sets():
                for i, source in enumerate(held_out.sources):
                    if not self.resolve(source, field=f"data.{section}.{name}.sources.{i}").exists():
                        raise SpecError(f"not found: {source}", field=f"data.{section}.{name}.sources.{i}")
                # inside the spec's folder or package, even before it is built
                file = self.resolve(held_out.file, field=f"data.{section}.{name}.file")
                if not held_out.sources and not file.is_file():
                    what = "development" if section == "dev_sets" else "exam"
                    raise SpecError(f"{what} set file not found: {held_out.file}", field=f"data.{section}.{name}.file")
            if self.phrasings is not None:
                self.resolve(self.phrasings.file, field="data.phrasings.file")
                for i, source in enumerate(self.phrasings.sources):
                    if not self.resolve(source, field=f"data.phrasings.sources.{i}").is_dir():
                        raise SpecError(f"not a folder: {source}", field=f"data.phrasings.sources.{i}")
        return self

    def held_out_sets(self) -> list[tuple[str, str, DevSetSpec]]:
        """Every development set, then every exam set, in build order: (section, name, recipe)."""
        return [("dev_sets", n, s) for n, s in self.dev_sets.items()] + [
            ("exam_sets", n, s) for n, s in self.exam_sets.items()
        ]

    def resolve(self, rel: str, *, field: str) -> Path:
        """A path the data section names, resolved against the spec's folder.

        Raises:
            SpecError: the path lies outside the spec's folder and plugin package.
        """
        from .paths import contained_file

        if self._spec_dir is None:
            return Path(rel)
        return contained_file(self._spec_dir, rel, field=field)

    def dev_set_file(self, name: str) -> Path:
        """The test file of a development set.

        Raises:
            KeyError: no set of that name.
            SpecError: the file lies outside the spec's folder and plugin package.
        """
        return self.resolve(self.dev_sets[name].file, field=f"data.dev_sets.{name}.file")

    def exam_set_file(self, name: str) -> Path:
        """The test file of an exam set.

        Raises:
            KeyError: no set of that name.
            SpecError: the file lies outside the spec's folder and plugin package.
        """
        return self.resolve(self.exam_sets[name].file, field=f"data.exam_sets.{name}.file")


# --------------------------------------------------------------------------- the spec

_BTCPP_ENTRY_SCHEMA: dict[str, Any] = {
    "type": "object",
    "title": "BtcppSubtree",
    "description": "A subtree given as a BehaviorTree.CPP v4 XML file; the loader reads it into tree nodes.",
    "properties": {
        "btcpp": {"type": "string", "description": "The XML file, relative to the spec, inside its folder or package."},
        "id": {
            "type": "string",
            "description": "ID of the <BehaviorTree> to take; default the file's main_tree_to_execute or only tree.",
        },
    },
    "required": ["btcpp"],
    "additionalProperties": False,
}


def _allow_btcpp_entries(schema: dict[str, Any]) -> None:
    # The loader replaces a {btcpp: ...} entry by the tree it names before validation, so the model sees tree
    # nodes only; the schema, which validates the YAML as written, accepts both.
    schema["additionalProperties"] = {"anyOf": [schema["additionalProperties"], _BTCPP_ENTRY_SCHEMA]}


class VehicleSpec(StrictModel):
    """The whole vehicle spec, one YAML file."""

    vehicle: VehicleInfo = Field(description="Name and description.")
    model: ModelSpec = Field(default_factory=ModelSpec, description="Planner model and training.")
    operations: list[Operation] = Field(min_length=1, description="Operations the planner may choose.")
    operations_source: str | None = Field(
        None, description="Plugin hook that supplies extra operations at every call (e.g. a missions file)."
    )
    behavior_trees: Annotated[dict[str, TreeNode], UNTRAINED] = Field(
        default_factory=dict,
        description="Named subtrees: a tree node, or {btcpp: FILE, id: ID} for a <BehaviorTree> of a BehaviorTree.CPP "
        "v4 XML file beside the spec, read into the same nodes (docs/btcpp.md).",
        json_schema_extra=_allow_btcpp_entries,
    )
    memory: list[MemoryField] = Field(default_factory=list, description="Mission memory fields.")
    keyword_filters: KeywordFilters = Field(default_factory=KeywordFilters, description="Context filter.")
    prompts: PromptSpec = Field(default_factory=PromptSpec, description="Prompt texts and templates.")
    dataset: DatasetSpec = Field(description="Dataset templates.")
    confidence: Annotated[ConfidenceSpec, UNTRAINED] = Field(
        default_factory=ConfidenceSpec, description="Confidence scoring."
    )
    manager: ManagerSpec = Field(default_factory=ManagerSpec, description="Manager behaviour.")
    data: Annotated[DataFiles, UNTRAINED] = Field(
        default_factory=DataFiles, description="Data files beside the spec: dataset phrasings, development sets."
    )

    @model_validator(mode="after")
    def _check_references(self) -> VehicleSpec:
        from .references import check_references

        check_references(self)
        return self

    @property
    def tags(self) -> list[str]:
        """Declared operation tags, in spec order."""
        return [op.tag for op in self.operations]

    def operation(self, tag: str) -> Operation:
        """The operation with this tag."""
        for op in self.operations:
            if op.tag == tag:
                return op
        msg = f"unknown operation tag {tag!r}"
        raise KeyError(msg)

    def memory_field(self, name: str) -> MemoryField:
        """The memory field with this name."""
        for field in self.memory:
            if field.name == name:
                return field
        msg = f"unknown memory field {name!r}"
        raise KeyError(msg)
