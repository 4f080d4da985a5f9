"""From a vehicle spec to a trained planner: settings, the adapter cache, metadata, loading.

A trained model lives in ``<cache root>/<vehicle>-<hash12>/`` where the hash covers the spec
(canonical JSON of its ``model_dump``) and the dataset (``dataset_hash``), so editing either trains
a new model and an unchanged pair is never trained twice. The cache root is ``$MMF_CACHE_DIR`` or
``~/.cache/mmframework/adapters``. ``metadata.json`` is written last: a folder without it is an
interrupted run, never mistaken for a trained model.

Torch is imported only by the backend, when ``train_vehicle`` or ``load_planner`` actually runs it.
"""

from __future__ import annotations

import hashlib
import importlib.metadata
import json
import os
import random
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mmframework.confidence.scorer import output_tags
from mmframework.errors import MmfError
from mmframework.fileio import write_json_atomic
from mmframework.planner.backend import (
    DEFAULT_ANSWER_OPTIONS,
    ModelBackend,
    PlannerModel,
    ProgressCallback,
    TrainExample,
    TrainResult,
    TrainSettings,
)
from mmframework.planner.errors import ModelNotFoundError

if TYPE_CHECKING:
    from mmframework.dataset import Dataset, Record
    from mmframework.plugins import PluginHost
    from mmframework.spec.models import VehicleSpec

METADATA_FILE = "metadata.json"
CURVES_FILE = "training_curves.png"
CACHE_ENV = "MMF_CACHE_DIR"
VERSIONED_PACKAGES = ("torch", "transformers", "peft", "mmframework")


@dataclass(frozen=True)
class TrainOverrides:
    """Command-line overrides of the spec; they change the spec hash, so they train their own model.

    Attributes:
        epochs: Replaces ``model.training.epochs``.
        examples_per_batch: Replaces ``dataset.examples_per_batch`` (small models for tests and CI).
        dataset_seed: Seed of the dataset builder instead of ``dataset.seed``.
        seed: Training seed (initialisation and shuffling) instead of ``model.training.seed``: another
            draw of the same schedule, to measure the spread of a figure.
    """

    epochs: int | None = None
    examples_per_batch: int | None = None
    dataset_seed: int | None = None
    seed: int | None = None

    def as_dict(self) -> dict[str, int]:
        """The overrides that are set."""
        return {k: v for k, v in asdict(self).items() if v is not None}


def apply_overrides(spec: VehicleSpec, overrides: TrainOverrides) -> VehicleSpec:
    """A copy of ``spec`` with the overrides applied (the spec models are frozen)."""
    training = _given(epochs=overrides.epochs, seed=overrides.seed)
    dataset = _given(examples_per_batch=overrides.examples_per_batch, seed=overrides.dataset_seed)
    if training:
        spec = with_training(spec, **training)
    if dataset:
        spec = spec.model_copy(update={"dataset": spec.dataset.model_copy(update=dataset)})
    return spec


def with_training(spec: VehicleSpec, **fields: Any) -> VehicleSpec:
    """A copy of ``spec`` with these ``model.training`` fields replaced (the spec models are frozen)."""
    training = spec.model.training.model_copy(update=fields)
    return spec.model_copy(update={"model": spec.model.model_copy(update={"training": training})})


def _given(**values: int | None) -> dict[str, int]:
    return {name: value for name, value in values.items() if value is not None}


def train_settings(spec: VehicleSpec, host: PluginHost) -> TrainSettings:
    """``TrainSettings`` from the spec's ``model`` section.

    ``frozen_encoder_epochs`` and ``context_oversampling`` keep the backend defaults when the
    spec leaves them null.
    """
    model = spec.model
    training = model.training
    optional = {
        name: getattr(training, name)
        for name in ("frozen_encoder_epochs", "context_oversampling")
        if getattr(training, name, None) is not None
    }
    return TrainSettings(
        base_model=model.base_model,
        lora_r=model.lora.r,
        lora_alpha=model.lora.alpha,
        lora_dropout=model.lora.dropout,
        target_modules=tuple(model.lora.target_modules or ()),
        epochs=training.epochs,
        batch_size=training.batch_size,
        gradient_accumulation=training.gradient_accumulation,
        learning_rate=training.learning_rate,
        warmup_steps=training.warmup_steps,
        early_stopping_patience=training.early_stopping_patience,
        early_stopping_threshold=training.early_stopping_threshold,
        seed=training.seed,
        max_new_tokens=model.generation.max_new_tokens,
        constrained_decoding=model.constrained_decoding,
        output_tags=output_tags(spec, host),
        answer_options=DEFAULT_ANSWER_OPTIONS,
        **optional,
    )


UNTRAINED_SECTIONS = ("confidence",)
"""Spec sections that only shape planning, never the dataset or the model: tuning them keeps the model."""


LATER_OPTIONAL_FIELDS = (
    ("dataset", "mirrors"),
    ("model", "training", "command_paraphrases"),
    ("model", "training", "refit_with_validation"),
    ("model", "training", "memory_variants"),
)
"""Fields added to the spec later: left empty (or 0), they are not hashed, so older models keep their folder."""

COMMAND_PARAPHRASE_TEMPERATURE = 1.0
"""The lexical paraphraser's temperature for training paraphrases: the hottest that keeps every keyword."""


def spec_hash(spec: VehicleSpec) -> str:
    """sha256 of the spec's canonical JSON (sorted keys, no spaces), without ``UNTRAINED_SECTIONS``.

    With ``command_paraphrases`` the confidence section words the training commands, so it is hashed too.
    """
    untrained = set() if spec.model.training.command_paraphrases else set(UNTRAINED_SECTIONS)
    data = spec.model_dump(mode="json", exclude=untrained)
    drop_manager_only_fields(data)
    # An empty field added after models were trained must not orphan them.
    for *parents, name in LATER_OPTIONAL_FIELDS:
        section = data
        for key in parents:
            section = section[key]
        if not section[name]:
            del section[name]
    text = json.dumps(data, sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def drop_manager_only_fields(data: dict[str, Any]) -> None:
    """Remove fields that only steer the manager's decision from a spec dump, so they never change the hash."""
    for operation in data.get("operations", []):
        operation.pop("confirm", None)
    for name in ("decision", "fit_on"):
        data.get("confidence", {}).pop(name, None)


def cache_root() -> Path:
    """``$MMF_CACHE_DIR`` or ``~/.cache/mmframework/adapters``."""
    env = os.environ.get(CACHE_ENV)
    return Path(env).expanduser() if env else Path.home() / ".cache" / "mmframework" / "adapters"


def adapter_dir(spec: VehicleSpec, data_hash: str, root: Path | None = None) -> Path:
    """``<root>/<vehicle>-<hash12>``, the hash covering the spec hash and the dataset hash."""
    key = hashlib.sha256(f"{spec_hash(spec)}:{data_hash}".encode()).hexdigest()[:12]
    return (root or cache_root()) / f"{spec.vehicle.name}-{key}"


def to_train_examples(
    records: Sequence[Record],
    spec: VehicleSpec | None = None,
    *,
    paraphrased: bool = False,
    host: PluginHost | None = None,
) -> list[TrainExample]:
    """Dataset records as backend examples; with ``spec``, each labelled with its command's request group.

    Clarification records keep no label: their correction may name another request than the command.
    With ``paraphrased`` (training examples), plan examples also carry prompts with the command reworded
    (the spec's ``command_paraphrases``, ``command_variants``) and classic ones the prompt in other memory
    states (``memory_variants``, rendered with ``host``'s operations and context hook).
    """
    request_of = {plan.id: plan.request for plan in spec.dataset.plans} if spec is not None else {}
    makers: list[Callable[[Record], tuple[str, ...]]] = []
    if spec is not None and paraphrased:
        training = spec.model.training
        if training.command_paraphrases:
            makers.append(command_variants(spec, training.command_paraphrases))
        if training.memory_variants:
            makers.append(memory_variants(spec, host, training.memory_variants))
    return [
        TrainExample(
            r.prompt,
            r.target,
            r.batch_id,
            r.prompt_type,
            None if r.prompt_type == "clarification" else request_of.get(r.batch_id),
            _variants(r, makers),
        )
        for r in records
    ]


def _variants(record: Record, makers: Sequence[Callable[[Record], tuple[str, ...]]]) -> tuple[str, ...]:
    if record.prompt_type == "self_reflection":
        return ()
    return tuple(prompt for make in makers for prompt in make(record))


def memory_variants(spec: VehicleSpec, host: PluginHost | None, count: int) -> Callable[[Record], tuple[str, ...]]:
    """A function giving a classic record's prompt in up to ``count`` other memory states its plan allows.

    Each record draws its states from its own seeded stream, so the variants do not depend on record order.
    """
    from mmframework.dataset.batches import plan_batches
    from mmframework.dataset.examples import ExampleMaker

    maker = ExampleMaker(spec, plan_batches(spec), host=host, filtering=spec.keyword_filters.enabled)
    seed = spec.model.training.seed

    def variants(record: Record) -> tuple[str, ...]:
        return maker.memory_variants(record, count, random.Random(f"{seed}:memory:{record.batch_id}:{record.prompt}"))

    return variants


def command_variants(spec: VehicleSpec, count: int) -> Callable[[Record], tuple[str, ...]]:
    """A function giving a record's prompt with its command swapped for up to ``count`` lexical paraphrases.

    The paraphraser keeps every keyword-filter keyword, so the context the prompt shows stays right. Its
    word dropout is off: it may leave out the word that decides the plan ("plan B", "top left"), which
    Observed Consistency wants to see and training must not learn. A record whose command does not occur
    exactly once in its prompt gets none (a template may quote it).
    """
    from mmframework.confidence.paraphrase import LexicalParaphraser

    wording = spec.confidence.model_copy(update={"word_dropout": 0.0})
    paraphraser = LexicalParaphraser(spec.model_copy(update={"confidence": wording}))
    seed = spec.model.training.seed
    reworded: dict[str, list[str]] = {}

    def variants(record: Record) -> tuple[str, ...]:
        command = record.command
        if not command or record.prompt.count(command) != 1:
            return ()
        if command not in reworded:
            drawn = paraphraser.paraphrase(command, count, temperature=COMMAND_PARAPHRASE_TEMPERATURE, seed=seed)
            reworded[command] = [v for v in dict.fromkeys(drawn) if v.lower() != command.lower()]
        return tuple(record.prompt.replace(command, v) for v in reworded[command])

    return variants


def package_versions() -> dict[str, str]:
    """Installed versions of the packages a trained model depends on ("-" when missing)."""
    versions = {}
    for name in VERSIONED_PACKAGES:
        try:
            versions[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            versions[name] = "-"
    return versions


def read_metadata(directory: Path) -> dict[str, Any] | None:
    """The ``metadata.json`` of an adapter folder, or None when absent or unreadable."""
    try:
        data = json.loads((directory / METADATA_FILE).read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError):
        return None
    return data if isinstance(data, dict) else None


def trained_overrides(meta: Mapping[str, Any] | None) -> TrainOverrides:
    """The command-line overrides a model was trained with, from its metadata (none when absent)."""
    return TrainOverrides(**(meta or {}).get("overrides", {}))


def format_params(trainable: int, total: int) -> str:
    """Parameter counts as the thesis writes them: ``5.9 M of 248 M (2.38%)``."""

    def short(n: int) -> str:
        if n >= 1_000_000:
            return f"{n / 1e6:.1f} M" if n < 10_000_000 else f"{n / 1e6:.0f} M"
        if n >= 1_000:
            return f"{n / 1e3:.1f} k"
        return str(n)

    share = 100.0 * trainable / total if total else 0.0
    return f"{short(trainable)} of {short(total)} ({share:.2f}%)"


@dataclass(frozen=True)
class TrainOutcome:
    """What ``train_vehicle`` did.

    Attributes:
        adapter_dir: The model folder.
        trained: False when a matching model already existed and nothing was trained.
        metadata: Content of ``metadata.json``.
        result: The backend's result; None when nothing was trained.
        curves: The training-curves PNG, when written.
    """

    adapter_dir: Path
    trained: bool
    metadata: Mapping[str, Any]
    result: TrainResult | None = None
    curves: Path | None = None


@dataclass(frozen=True)
class TrainPlan:
    """What is about to be trained (given to ``on_start`` before the first step)."""

    adapter_dir: Path
    settings: TrainSettings
    train_examples: int
    val_examples: int
    backend: str
    resume: bool
    refit: dict[str, Any] = field(default_factory=dict)  # refit_metadata's record; empty for a usual run


def backend_for(spec: VehicleSpec, host: PluginHost) -> ModelBackend:
    """The registered backend named by ``model.backend``."""
    factory = host.model_backends().get(spec.model.backend)
    options = spec.model.backend_options
    try:
        backend: ModelBackend = factory(**options)
    except TypeError as exc:  # an unknown or mistyped keyword
        msg = f"model.backend_options: {spec.model.backend} does not take {sorted(options)}: {exc}"
        raise MmfError(msg) from None
    return backend


def train_vehicle(
    spec: VehicleSpec,
    host: PluginHost,
    *,
    force: bool = False,
    resume: bool = False,
    progress: ProgressCallback | None = None,
    overrides: TrainOverrides | None = None,
    root: Path | None = None,
    dataset: Dataset | None = None,
    on_start: Callable[[TrainPlan], None] | None = None,
) -> TrainOutcome:
    """Build the dataset and fine-tune the spec's backend, unless a matching model is cached.

    With ``refit_with_validation`` the spec without it is trained first (or found cached); its best epoch by
    validation is the epoch the refit, trained on the training and validation examples, keeps.

    Args:
        spec: Vehicle spec (before overrides).
        host: Plugin host (backends, extra operations and examples).
        force: Train even when a matching model exists.
        resume: Continue an interrupted run of the same spec and dataset.
        progress: Per-step callback ``(step, total, loss, eta_seconds)``.
        overrides: Command-line overrides (epochs, examples per batch, dataset seed, training seed).
        root: Cache root; default ``cache_root()``.
        dataset: A prebuilt dataset of the overridden spec (skips building it).
        on_start: Called when training is about to start (for a refit: before each of its two runs).

    Returns:
        Where the model is, whether it was trained now, and its metadata.

    Raises:
        KeyboardInterrupt: Propagated; the backend leaves no half-written model folder and
            ``resume=True`` continues from the last finished epoch.
    """
    from mmframework.dataset import build_dataset, dataset_hash

    overrides = overrides or TrainOverrides()
    effective = apply_overrides(spec, overrides)
    data = dataset or build_dataset(effective, host=host)
    digest = dataset_hash(data)
    target = adapter_dir(effective, digest, root)
    existing = read_metadata(target)
    if existing is not None and not force:
        return TrainOutcome(target, False, existing)
    settings = train_settings(effective, host)
    records = data.train
    refit: dict[str, Any] = {}
    if effective.model.training.refit_with_validation:
        chosen = train_vehicle(
            with_training(spec, refit_with_validation=False),  # the usual run, which chooses the epoch
            host,
            force=force,
            resume=resume,
            progress=progress,
            overrides=overrides,
            root=root,
            dataset=data,
            on_start=on_start,
        )
        refit = refit_metadata(chosen.adapter_dir, chosen.metadata)
        settings = replace(settings, keep_epoch=refit["kept_epoch"])
        records = (*data.train, *data.val)
    backend = backend_for(effective, host)
    train = to_train_examples(records, effective, paraphrased=True, host=host)
    val = to_train_examples(data.val, effective)
    if on_start is not None:
        on_start(TrainPlan(target, settings, len(train), len(val), effective.model.backend, resume, refit))
    started = time.time()
    result = backend.train(train, val, settings, target, progress=progress, resume=resume)
    metadata = {
        "vehicle": spec.vehicle.name,
        "backend": effective.model.backend,
        "spec_hash": spec_hash(effective),
        "source_spec_hash": spec_hash(spec),
        "overrides": overrides.as_dict(),
        "dataset_hash": digest,
        "dataset_seed": effective.dataset.seed,
        "examples": {"train": len(train), "val": len(val), "test": len(data.test)},
        "seed": settings.seed,
        "settings": {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(settings).items()},
        "history": [asdict(h) for h in result.history],
        "best_epoch": result.best_epoch,
        "stopped_early": result.stopped_early,
        "trainable_parameters": result.trainable_parameters,
        "total_parameters": result.total_parameters,
        "seconds": result.seconds,
        "peak_rss_mb": result.peak_rss_mb,
        "versions": package_versions(),
        "created": started,
    }
    if refit:
        metadata["refit"] = refit
    from mmframework.confidence.novelty import write_novelty_index

    write_novelty_index(target, data.train)  # before the metadata, which marks the folder complete
    write_json_atomic(target / METADATA_FILE, metadata)
    curves = None
    if result.history:
        from mmframework.evaluation.plots import plot_training_curves

        curves = plot_training_curves(result.history, target / CURVES_FILE, title=f"{spec.vehicle.name} training")
    return TrainOutcome(target, True, metadata, result, curves)


def refit_metadata(chosen_dir: Path, chosen: Mapping[str, Any]) -> dict[str, Any]:
    """What a refit records of the run that chose its epoch: the folder, the epoch and its validation figures."""
    kept = int(chosen["best_epoch"])
    scores: Mapping[str, Any] = next((h for h in chosen.get("history", []) if h["epoch"] == kept), {})
    return {
        "chosen_by": chosen_dir.name,
        "kept_epoch": kept,
        "validation_sequence_accuracy": scores.get("sequence_accuracy"),
        "validation_plan_accuracy": scores.get("plan_accuracy"),
    }


def find_adapter(spec: VehicleSpec, root: Path | None = None) -> Path | None:
    """The newest trained model of this exact spec, else the newest trained from it with overrides."""
    folder = root or cache_root()
    if not folder.is_dir():
        return None
    wanted = spec_hash(spec)
    exact: list[tuple[float, Path]] = []
    derived: list[tuple[float, Path]] = []
    for candidate in folder.glob(f"{spec.vehicle.name}-*"):
        meta = read_metadata(candidate)
        if meta is None or meta.get("vehicle") != spec.vehicle.name:
            continue
        created = float(meta.get("created", 0.0))
        if meta.get("spec_hash") == wanted:
            exact.append((created, candidate))
        elif meta.get("source_spec_hash") == wanted:
            derived.append((created, candidate))
    for found in (exact, derived):
        if found:
            return max(found)[1]
    return None


def load_planner(
    spec: VehicleSpec, host: PluginHost, *, adapter: Path | None = None, root: Path | None = None
) -> PlannerModel:
    """Load the trained planner of ``spec`` (or the model folder ``adapter``).

    Raises:
        MmfError: When no trained model matches: ``run `mmf train VEHICLE```.
    """
    directory = adapter or find_adapter(spec, root)
    meta = read_metadata(directory) if directory is not None else None
    if directory is None or meta is None:
        where = adapter if adapter is not None else root or cache_root()
        msg = (
            f"no trained model for {spec.vehicle.name!r} in {where}: run `mmf train {spec.vehicle.name}` "
            f"(or set {CACHE_ENV})"
        )
        raise MmfError(msg)
    backend_name = str(meta.get("backend", spec.model.backend))
    backend: ModelBackend = host.model_backends().get(backend_name)()
    try:
        return backend.load(directory)
    except MmfError:
        raise
    except (ModelNotFoundError, OSError, KeyError, ValueError, RuntimeError) as exc:
        msg = f"cannot load the model in {directory}: {type(exc).__name__}: {exc}"
        raise MmfError(msg) from None


__all__ = [
    "CACHE_ENV",
    "METADATA_FILE",
    "TrainOutcome",
    "TrainOverrides",
    "TrainPlan",
    "adapter_dir",
    "apply_overrides",
    "backend_for",
    "cache_root",
    "find_adapter",
    "format_params",
    "load_planner",
    "output_tags",
    "package_versions",
    "read_metadata",
    "refit_metadata",
    "spec_hash",
    "to_train_examples",
    "train_settings",
    "train_vehicle",
    "trained_overrides",
    "with_training",
]
