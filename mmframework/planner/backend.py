"""Backend-neutral planner types: constraints, settings, results and protocols.

This module is deliberately torch-free so that the CLI and the spec adapter can
import it cheaply.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol, TypeAlias, runtime_checkable

from pydantic import BaseModel

from mmframework.spec.models import GenerationSettings, LoraSettings, ModelSpec, TrainingSettings

TAG_SEPARATOR = ", "
"""Separator between tags in a plan string."""

DEFAULT_ANSWER_OPTIONS: tuple[str, ...] = ("1.0", "0.5", "0.0")
"""Answers of self-reflection prompts."""


def _spec_default(section: type[BaseModel], name: str) -> Any:
    """The default of a spec field, so that backend settings and the spec cannot drift apart."""
    return section.model_fields[name].default


@dataclass(frozen=True)
class TagSequence:
    """Output must be one or more of ``tags`` joined by ``", "``.

    Attributes:
        tags: The declared task tags the planner may emit.
        max_repeat: How many times in a row one tag may appear (``None``: no limit).
    """

    tags: tuple[str, ...]
    max_repeat: int | None

    def __init__(self, tags: Sequence[str], max_repeat: int | None = None) -> None:
        object.__setattr__(self, "tags", tuple(tags))
        object.__setattr__(self, "max_repeat", max_repeat)


@dataclass(frozen=True)
class OneOf:
    """Output must be exactly one of ``options`` (e.g. ``"1.0"``, ``"0.5"``, ``"0.0"``).

    Attributes:
        options: The allowed complete outputs.
    """

    options: tuple[str, ...]

    def __init__(self, options: Sequence[str]) -> None:
        object.__setattr__(self, "options", tuple(options))


OutputConstraint: TypeAlias = TagSequence | OneOf
"""A decoding constraint; ``None`` where a signature allows it means free decoding."""


@dataclass(frozen=True)
class TrainExample:
    """One supervised prompt/target pair.

    Attributes:
        prompt: Full prompt text, one field per line.
        target: Expected output: a plan (``"find yellow buoy, pass through"``) or an
            answer (``"1.0"``).
        batch_id: Identifier of the dataset batch (examples sharing one output).
        prompt_type: ``"classic"``, ``"clarification"``, ``"failure"``, ``"repeat"``,
            ``"reflection"``, ...; free text, used for reporting and sampling.
        request: The request group (spec ``dataset.requests``) the prompt's command is a
            variation of; ``None`` when unknown or when the command is not the whole request
            (a clarification may correct it). Backends may learn it as a side task.
    """

    prompt: str
    target: str
    batch_id: str
    prompt_type: str
    request: str | None = None


@dataclass(frozen=True)
class TrainSettings:
    """Training hyper-parameters shared by all backends.

    The defaults are the spec's (``model.lora``, ``model.training``, ``model.generation``), so a
    ``TrainSettings()`` trains like a spec that leaves those sections out; ``train_settings`` in
    ``mmframework.training`` builds one from a spec. ``frozen_encoder_epochs`` and
    ``context_oversampling`` default to the backends' choice, which the spec leaves null.

    Attributes:
        base_model: Local folder or hub id of the base model; ``None`` means the
            backend's default.
        lora_r: LoRA rank.
        lora_alpha: LoRA scaling numerator.
        lora_dropout: Dropout on the LoRA branch.
        target_modules: Module names LoRA adapts; empty means the backend's default.
        epochs: Maximum number of epochs.
        batch_size: Examples per forward pass.
        gradient_accumulation: Forward passes per optimiser step.
        learning_rate: Peak learning rate after warm-up.
        warmup_steps: Optimiser steps of linear warm-up; then linear decay to zero.
        early_stopping_patience: Consecutive flat epochs that stop training.
        early_stopping_threshold: Loss change, as a share of the previous epoch's loss, below
            which an epoch is flat (``schedule.should_stop_early``).
        seed: Seed for shuffling, dropout and initialisation.
        max_new_tokens: Generation length limit (output tokens).
        constrained_decoding: Validate with constrained decoding; saved as the
            model's default.
        output_tags: Declared task tags (the vocabulary of plans).
        answer_options: Allowed answers of self-reflection prompts.
        frozen_encoder_epochs: Leading epochs trained on cached outputs of the frozen
            encoder (only backends that support it; others ignore it).
        context_oversampling: How many times examples of context-dependent batches
            are repeated per epoch (1 = no oversampling).
        keep_epoch: Stop after this epoch and save it (or the last, when early stopping
            ends the run sooner) instead of the best epoch by validation: a refit, whose
            validation examples are in ``train``. The learning-rate schedule still spans
            ``epochs``. None: the best by validation.
        group_by_length: Batch examples of similar prompt length together (see
            ``training_loop.epoch_batches``).
    """

    base_model: str | None = _spec_default(ModelSpec, "base_model")
    lora_r: int = _spec_default(LoraSettings, "r")
    lora_alpha: int = _spec_default(LoraSettings, "alpha")
    lora_dropout: float = _spec_default(LoraSettings, "dropout")
    target_modules: tuple[str, ...] = ()
    epochs: int = _spec_default(TrainingSettings, "epochs")
    batch_size: int = _spec_default(TrainingSettings, "batch_size")
    gradient_accumulation: int = _spec_default(TrainingSettings, "gradient_accumulation")
    learning_rate: float = _spec_default(TrainingSettings, "learning_rate")
    warmup_steps: int = _spec_default(TrainingSettings, "warmup_steps")
    early_stopping_patience: int = _spec_default(TrainingSettings, "early_stopping_patience")
    early_stopping_threshold: float = _spec_default(TrainingSettings, "early_stopping_threshold")
    seed: int = _spec_default(TrainingSettings, "seed")
    max_new_tokens: int = _spec_default(GenerationSettings, "max_new_tokens")
    constrained_decoding: bool = _spec_default(ModelSpec, "constrained_decoding")
    output_tags: tuple[str, ...] = ()
    answer_options: tuple[str, ...] = DEFAULT_ANSWER_OPTIONS
    frozen_encoder_epochs: int = 4
    context_oversampling: int = 2
    keep_epoch: int | None = None
    group_by_length: bool = _spec_default(TrainingSettings, "group_by_length")

    @property
    def last_epoch(self) -> int:
        """The epoch a run ends at, early stopping aside: ``keep_epoch`` when it comes first, else ``epochs``."""
        return min(self.epochs, self.keep_epoch or self.epochs)


@dataclass(frozen=True)
class EpochMetrics:
    """Metrics of one finished epoch.

    Attributes:
        epoch: 1-based epoch number.
        train_loss: Mean training loss over the epoch.
        val_loss: Mean validation loss (teacher forcing).
        token_accuracy: Mean per-example share of generated tokens matching the
            target at the same position (greedy decoding).
        sequence_accuracy: Share of validation examples generated exactly.
        seconds: Wall time of the epoch including validation.
        steps: Optimiser steps done so far (cumulative).
        plan_accuracy: Sequence accuracy of the validation plans alone, without the
            self-reflection answers (whose targets are a judgement, not a plan); ``None``
            in the history of models trained before it was measured.
    """

    epoch: int
    train_loss: float
    val_loss: float
    token_accuracy: float
    sequence_accuracy: float
    seconds: float
    steps: int
    plan_accuracy: float | None = None


@dataclass(frozen=True)
class TrainResult:
    """Outcome of ``ModelBackend.train``.

    Attributes:
        output_dir: Folder holding the saved best model.
        history: Metrics per finished epoch, in order.
        best_epoch: Epoch whose weights were saved (highest sequence accuracy).
        trainable_parameters: Parameters updated by training.
        total_parameters: All parameters of the model.
        seconds: Wall time of the whole call.
        peak_rss_mb: Peak resident memory of the process in MiB.
        stopped_early: Whether early stopping ended training.
    """

    output_dir: Path
    history: tuple[EpochMetrics, ...]
    best_epoch: int
    trainable_parameters: int
    total_parameters: int
    seconds: float
    peak_rss_mb: float
    stopped_early: bool = False
    extra: dict[str, float] = field(default_factory=dict)


ProgressCallback: TypeAlias = Callable[[int, int, float, float], None]
"""Called after each optimiser step with ``(step, total_steps, loss, eta_seconds)``."""


@runtime_checkable
class PlannerModel(Protocol):
    """A loaded planner that turns prompts into plans or answers."""

    def generate(
        self,
        prompts: Sequence[str],
        *,
        constraint: OutputConstraint | None,
        temperature: float = 0.0,
        seed: int | None = None,
    ) -> list[str]:
        """Generate one output per prompt in a single batch.

        Args:
            prompts: Prompts to answer together.
            constraint: Allowed outputs, or ``None`` for free decoding.
            temperature: 0 for greedy decoding, otherwise sampling temperature.
            seed: Seed for sampling; ignored when greedy.

        Returns:
            One output string per prompt.
        """
        ...

    def save(self, directory: Path) -> None:
        """Write the model to ``directory`` (safetensors weights + JSON config)."""
        ...


@runtime_checkable
class ModelBackend(Protocol):
    """A way to fine-tune and load planner models."""

    name: str

    def train(
        self,
        train: Sequence[TrainExample],
        val: Sequence[TrainExample],
        settings: TrainSettings,
        out_dir: Path,
        progress: ProgressCallback | None = None,
        resume: bool = False,
    ) -> TrainResult:
        """Fine-tune and save the best epoch to ``out_dir``.

        Args:
            train: Training examples.
            val: Validation examples (per-epoch metrics, best-epoch choice).
            settings: Hyper-parameters.
            out_dir: Final model folder; written atomically at the end.
            progress: Optional per-step callback.
            resume: Continue from the last finished epoch of an interrupted run.

        Returns:
            The training history and statistics.
        """
        ...

    def load(self, directory: Path) -> PlannerModel:
        """Load a model saved by ``train`` or ``PlannerModel.save``."""
        ...
