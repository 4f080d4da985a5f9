"""From a vehicle spec to a trained planner in the model store: settings, overrides, metadata.

Where a model lives and how it is found and loaded is ``mmframework.store``; its names are re-exported
here for callers of the training API. Torch is imported only by the backend, when ``train_vehicle`` runs it.
"""

from __future__ import annotations

import importlib.metadata
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mmframework.confidence.decision import NOVELTY_LIMIT_FILE
from mmframework.errors import MmfError
from mmframework.fileio import hold_lock, write_json_atomic
from mmframework.planner.backend import (
    DEFAULT_ANSWER_OPTIONS,
    ModelBackend,
    ProgressCallback,
    TrainExample,
    TrainResult,
    TrainSettings,
)
from mmframework.prompts import output_tags
from mmframework.store import (
    CACHE_ENV,
    METADATA_FILE,
    adapter_dir,
    cache_root,
    find_adapter,
    load_planner,
    read_metadata,
    spec_hash,
)

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle
    from mmframework.confidence.decision import NoveltyLimit
    from mmframework.confidence.novelty import NoveltyIndex
    from mmframework.dataset import Dataset, Record
    from mmframework.spec.models import VehicleSpec

VERSIONED_PACKAGES = ("torch", "transformers", "peft", "mmframework")


@dataclass(frozen=True)
class TrainOverrides:
    """Command-line overrides of the spec; they change the spec hash, so they train their own model.

    Attributes:
        epochs: Replaces ``model.training.epochs``.
        examples_per_batch: Replaces ``dataset.examples_per_batch`` (small models for tests and CI); a plan's own
            ``examples`` is scaled by the same factor.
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
    dataset: dict[str, Any] = _given(examples_per_batch=overrides.examples_per_batch, seed=overrides.dataset_seed)
    if training:
        spec = with_training(spec, **training)
    if overrides.examples_per_batch is not None:
        # Plans with their own batch size shrink (or grow) alike, so a small test model keeps the spec's
        # proportions: a skip batch of 300 beside batches of 6 would teach it to skip everything.
        factor = overrides.examples_per_batch / spec.dataset.examples_per_batch
        dataset["plans"] = [
            p if p.examples is None else p.model_copy(update={"examples": max(1, round(p.examples * factor))})
            for p in spec.dataset.plans
        ]
    if dataset:
        spec = spec.model_copy(update={"dataset": spec.dataset.model_copy(update=dataset)})
    return spec


def with_training(spec: VehicleSpec, **fields: Any) -> VehicleSpec:
    """A copy of ``spec`` with these ``model.training`` fields replaced (the spec models are frozen)."""
    training = spec.model.training.model_copy(update=fields)
    return spec.model_copy(update={"model": spec.model.model_copy(update={"training": training})})


def _given(**values: int | None) -> dict[str, int]:
    return {name: value for name, value in values.items() if value is not None}


def train_settings(vehicle: Vehicle) -> TrainSettings:
    """``TrainSettings`` from the spec's ``model`` section; the output tags are the vehicle's.

    ``frozen_encoder_epochs`` and ``context_oversampling`` keep the backend defaults when the
    spec leaves them null.
    """
    model = vehicle.spec.model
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
        group_by_length=training.group_by_length,
        max_new_tokens=model.generation.max_new_tokens,
        constrained_decoding=model.constrained_decoding,
        output_tags=output_tags(vehicle),
        answer_options=DEFAULT_ANSWER_OPTIONS,
        **optional,
    )


def to_train_examples(records: Sequence[Record], spec: VehicleSpec | None = None) -> list[TrainExample]:
    """Dataset records as backend examples; with ``spec``, each labelled with its command's request group.

    Clarification records keep no label: their correction may name another request than the command.
    """
    request_of = {plan.id: plan.request for plan in spec.dataset.plans} if spec is not None else {}
    return [
        TrainExample(
            r.prompt,
            r.target,
            r.batch_id,
            r.prompt_type,
            None if r.prompt_type == "clarification" else request_of.get(r.batch_id),
        )
        for r in records
    ]


def package_versions() -> dict[str, str]:
    """Installed versions of the packages a trained model depends on ("-" when missing)."""
    versions = {}
    for name in VERSIONED_PACKAGES:
        try:
            versions[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            versions[name] = "-"
    return versions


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
    """

    adapter_dir: Path
    trained: bool
    metadata: Mapping[str, Any]
    result: TrainResult | None = None


@dataclass(frozen=True)
class TrainPlan:
    """What is about to be trained (given to ``on_start`` before the first step)."""

    adapter_dir: Path
    settings: TrainSettings
    train_examples: int
    val_examples: int
    backend: str
    resume: bool
    refit: dict[str, Any] = field(default_factory=dict)  # the refit's kept epoch and validation count; empty otherwise


def backend_for(vehicle: Vehicle) -> ModelBackend:
    """The registered backend named by ``model.backend``, built with ``model.backend_options``."""
    from mmframework.spec.backend_options import check_backend_options

    spec = vehicle.spec
    factory = vehicle.model_backend(spec.model.backend)
    options = spec.model.backend_options
    try:
        check_backend_options(spec.model.backend, options)  # a spec built in code skipped the load's check
        backend: ModelBackend = factory(**options)
    except (TypeError, ValueError) as exc:  # an unknown or mistyped keyword
        msg = f"model.backend_options: {spec.model.backend} does not take {sorted(options)}: {exc}"
        raise MmfError(msg) from None
    return backend


def train_vehicle(
    vehicle: Vehicle,
    *,
    force: bool = False,
    resume: bool = False,
    progress: ProgressCallback | None = None,
    overrides: TrainOverrides | None = None,
    root: Path | None = None,
    dataset: Dataset | None = None,
    on_start: Callable[[TrainPlan], None] | None = None,
    on_trained: Callable[[TrainOutcome], object] | None = None,
) -> TrainOutcome:
    """Build the dataset and fine-tune the spec's backend, unless a matching model is cached.

    With ``refit_with_validation`` the training and validation examples train together for the spec's
    ``epochs``, and the last epoch is kept.

    Args:
        vehicle: The vehicle (its spec before overrides; its plugins give backends, extra operations and examples).
        force: Train even when a matching model exists.
        resume: Continue an interrupted run of the same spec and dataset.
        progress: Per-step callback ``(step, total, loss, eta_seconds)``.
        overrides: Command-line overrides (epochs, examples per batch, dataset seed, training seed).
        root: Cache root; default ``cache_root()``.
        dataset: A prebuilt dataset of the overridden spec (skips building it).
        on_start: Called when training is about to start.
        on_trained: Called with the outcome once the model is written;
            ``mmf train`` draws the training curves here (``evaluation.plots.draw_training_curves``).

    Returns:
        Where the model is, whether it was trained now, and its metadata.

    Raises:
        KeyboardInterrupt: Propagated; the backend leaves no half-written model folder and
            ``resume=True`` continues from the last finished epoch.
        InUseError: Another process trains into the same model folder.
    """
    from mmframework.dataset import build_dataset, dataset_hash

    spec = vehicle.spec
    overrides = overrides or TrainOverrides()
    effective = apply_overrides(spec, overrides)
    trained_vehicle = vehicle.with_spec(effective)
    data = dataset or build_dataset(trained_vehicle)
    digest = dataset_hash(data)
    target = adapter_dir(effective, digest, root)
    # A second `mmf train` into the same model folder stops here instead of writing beside the first.
    with hold_lock(target.with_name(f".{target.name}.lock"), f"model folder {target}"):
        existing = read_metadata(target)
        if existing is not None and not force:
            model_novelty(vehicle, target)  # a model trained before novelty existed gets its index now
            if effective.confidence.novelty_limit == "fitted" and not (target / NOVELTY_LIMIT_FILE).is_file():
                fit_stored_novelty_limit(trained_vehicle, target)
            return TrainOutcome(target, False, existing)
        settings = train_settings(trained_vehicle)
        records: Sequence[Record] = data.train
        refit: dict[str, Any] = {}
        validation = data.val
        if effective.model.training.refit_with_validation:
            # All the labelled data trains; nothing is left to choose an epoch by, so the last one is kept.
            settings = replace(settings, keep_epoch=settings.epochs)
            records, validation = (*data.train, *data.val), ()
            refit = {"kept_epoch": settings.epochs, "validation_examples": len(data.val)}
        backend = backend_for(trained_vehicle)
        train = to_train_examples(records, effective)
        val = to_train_examples(validation, effective)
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

        write_novelty_index(target, records)  # before the metadata, which marks the folder complete
        if effective.confidence.novelty_limit == "fitted":
            fit_stored_novelty_limit(trained_vehicle, target)
        write_json_atomic(target / METADATA_FILE, metadata)
        outcome = TrainOutcome(target, True, metadata, result)
        if on_trained is not None:
            on_trained(outcome)
        return outcome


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
    "fit_stored_novelty_limit",
    "format_params",
    "load_planner",
    "package_versions",
    "read_metadata",
    "spec_hash",
    "to_train_examples",
    "train_settings",
    "train_vehicle",
    "trained_overrides",
    "with_training",
]


def fit_stored_novelty_limit(
    vehicle: Vehicle,
    folder: Path,
    *,
    files: Sequence[Path] | None = None,
    share: float | None = None,
) -> NoveltyLimit:
    """Fit the thesis scheme's novelty limit of the model in ``folder`` and store it there (``novelty_limit.json``).

    Args:
        vehicle: The vehicle (the development sets may name tags of its plugin's operations).
        folder: The model folder, with its novelty index.
        files: Development set files; default every set of ``data.dev_sets``.
        share: Share of their in-domain requests the limit may send to clarification; default
            ``confidence.novelty_share``.

    Raises:
        MmfError: No development set, or no in-domain request in them.
    """
    from mmframework.confidence.fitting import fit_novelty_limit
    from mmframework.dataset import read_test_file
    from mmframework.dataset.devsets import dev_set_file

    spec = vehicle.spec
    chosen = list(files) if files is not None else [dev_set_file(spec, name) for name in spec.data.dev_sets]
    if not chosen:
        msg = f"{spec.vehicle.name} names no development set to fit the novelty limit on (data.dev_sets)"
        raise MmfError(msg)
    cases = [(c.command, c.expected) for file in chosen for c in read_test_file(file, vehicle)]
    fitted = fit_novelty_limit(
        cases,
        model_novelty(vehicle, folder),
        spec.manager.skip_tag,
        spec.confidence.novelty_share if share is None else share,
        fitted_on=[str(f) for f in chosen],
    )
    if fitted is None:
        msg = f"no in-domain request to fit the novelty limit on in {', '.join(map(str, chosen))}"
        raise MmfError(msg)
    fitted.save(folder)
    return fitted


def model_novelty(vehicle: Vehicle, folder: Path) -> NoveltyIndex:
    """The novelty index of the model in ``folder``; a model trained before novelty existed gets it now.

    Its training split is rebuilt as the model was trained (the overrides in its metadata), so the index is
    the one training would have stored.
    """
    from mmframework.confidence.novelty import novelty_index_for
    from mmframework.dataset import build_dataset

    def training_records() -> list[Record]:
        trained = apply_overrides(vehicle.spec, trained_overrides(read_metadata(folder)))
        data = build_dataset(vehicle.with_spec(trained))
        refit = trained.model.training.refit_with_validation
        return [*data.train, *data.val] if refit else list(data.train)

    return novelty_index_for(folder, training_records)
