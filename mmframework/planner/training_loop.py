"""The accelerate-based fine-tuning loop shared by the planner backends.

Imported lazily (pulls in torch and accelerate). Each backend supplies a
``TrainJob``; the loop owns scheduling, validation, best-epoch selection, early
stopping, epoch checkpoints and the atomic write of the final model.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import random
import resource
import shutil
import time
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any, NamedTuple, Protocol

import torch
from accelerate import Accelerator
from safetensors.torch import load_file, save_file

from mmframework.fileio import write_folder_atomic
from mmframework.planner.backend import (
    EpochMetrics,
    OneOf,
    OutputConstraint,
    PlannerModel,
    ProgressCallback,
    TagSequence,
    TrainExample,
    TrainResult,
    TrainSettings,
)
from mmframework.planner.schedule import EtaEstimator, best_epoch_index, linear_warmup_decay, should_stop_early
from mmframework.planner.text_prep import context_dependent_batches, token_accuracy

Batch = dict[str, torch.Tensor]


class TrainJob(Protocol):
    """What a backend provides to the loop."""

    module: torch.nn.Module

    def collate(self, examples: Sequence[TrainExample], *, cached: bool) -> Batch:
        """Tensors for one batch; ``cached`` uses frozen-encoder outputs."""
        ...

    def cache_encoder(self, examples: Sequence[TrainExample]) -> bool:
        """Precompute frozen-encoder outputs; False when unsupported."""
        ...

    def planner(self, *, cached: bool = False) -> PlannerModel:
        """A planner view of the current weights (for validation); ``cached`` as in ``collate``."""
        ...

    def save(self, directory: Path) -> None:
        """Write the complete model for ``ModelBackend.load``."""
        ...


def peak_rss_mb() -> float:
    """Peak resident set size of this process in MiB (Linux reports KiB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def constraint_for(target: str, settings: TrainSettings) -> OutputConstraint | None:
    """Validation constraint of an example: answers use ``OneOf``, plans the tags."""
    if not settings.constrained_decoding:
        return None
    if target in settings.answer_options:
        return OneOf(settings.answer_options)
    return TagSequence(settings.output_tags) if settings.output_tags else None


@contextlib.contextmanager
def eval_mode(module: torch.nn.Module) -> Iterator[None]:
    """``module`` in eval mode (no dropout) for the block, then back in the mode it was in."""
    was_training = module.training
    module.eval()
    try:
        yield
    finally:
        module.train(was_training)


def mean_target_loss(logits: torch.Tensor, labels: torch.Tensor) -> list[float]:
    """Cross-entropy of each target row, averaged over its label tokens (-100 marks padding)."""
    token_loss = torch.nn.functional.cross_entropy(logits.transpose(1, 2), labels, ignore_index=-100, reduction="none")
    counts = (labels != -100).sum(dim=1).clamp(min=1)
    return (token_loss.sum(dim=1) / counts).tolist()


def _trainable_state(module: torch.nn.Module) -> dict[str, torch.Tensor]:
    return {n: p.detach().cpu().contiguous() for n, p in module.named_parameters() if p.requires_grad}


def _optimizer_tensors(opt: torch.optim.Optimizer) -> tuple[dict[str, torch.Tensor], Any]:
    sd = opt.state_dict()
    tensors = {
        f"{idx}.{key}": (val if torch.is_tensor(val) else torch.tensor(val)).cpu().contiguous()
        for idx, st in sd["state"].items()
        for key, val in st.items()
    }
    return tensors, sd["param_groups"]


def _load_optimizer(opt: torch.optim.Optimizer, tensors: dict[str, torch.Tensor], groups: Any) -> None:
    state: dict[int, dict[str, torch.Tensor]] = {}
    for name, val in tensors.items():
        idx, key = name.split(".", 1)
        state.setdefault(int(idx), {})[key] = val
    opt.load_state_dict({"state": state, "param_groups": groups})


LENGTH_POOL_BATCHES = 50
"""With ``group_by_length``, batches are cut from pools of this many batches sorted by prompt length."""


def _epoch_order(n: int, weights: Sequence[int], seed: int, epoch: int, rank: int, world: int) -> list[int]:
    order = [i for i in range(n) for _ in range(weights[i])]
    random.Random(seed * 1000 + epoch).shuffle(order)
    return order[rank::world]


def epoch_batches(order: Sequence[int], batch_size: int, lengths: Sequence[int] | None = None) -> list[list[int]]:
    """The epoch's shuffled ``order`` cut into batches; with ``lengths``, of similar length.

    A batch is padded to its longest prompt, and a Zeno prompt runs from about 140 to 380 tokens, so random
    batches are about half padding. Grouping sorts each pool of ``LENGTH_POOL_BATCHES`` consecutive batches of
    the shuffled order by length (as transformers' ``group_by_length`` does): the pools keep the epoch random,
    and a batch is then about 95% prompt.
    """
    if lengths is not None:
        pool = batch_size * LENGTH_POOL_BATCHES
        order = [
            i
            for start in range(0, len(order), pool)
            for i in sorted(order[start : start + pool], key=lambda i: -lengths[i])
        ]
    return [list(order[i : i + batch_size]) for i in range(0, len(order), batch_size)]


class ValidationScores(NamedTuple):
    """What one pass over the validation examples measured."""

    loss: float
    token_accuracy: float
    sequence_accuracy: float
    plan_accuracy: float | None


def evaluate(
    job: TrainJob,
    accelerator: Accelerator,
    val: Sequence[TrainExample],
    settings: TrainSettings,
    batch_size: int = 32,
    *,
    cached: bool = False,
) -> ValidationScores:
    """Validation loss (teacher forcing), token accuracy and sequence accuracy, overall and of the plans.

    Args:
        job: The backend job.
        accelerator: Device placement.
        val: Validation examples.
        settings: Decides the constraint used for greedy generation.
        batch_size: Examples per forward pass.
        cached: Read frozen-encoder outputs (``job.cache_encoder(val)`` was called).

    Returns:
        The scores; zeros without examples (``plan_accuracy`` is ``None`` without plans).
    """
    if not val:
        return ValidationScores(0.0, 0.0, 0.0, None)
    job.module.eval()
    losses: list[float] = []
    counts = GenerationCounts()
    planner = job.planner(cached=cached)
    with torch.no_grad():
        for start in range(0, len(val), batch_size):
            chunk = val[start : start + batch_size]
            batch = {k: v.to(accelerator.device) for k, v in job.collate(chunk, cached=cached).items()}
            losses.append(float(job.module(**batch)) * len(chunk))
            counts = count_generated(planner, chunk, settings, counts)
    job.module.train()
    return ValidationScores(
        sum(losses) / len(val),
        counts.token_accuracy / len(val),
        counts.exact / len(val),
        counts.plans_exact / counts.plans if counts.plans else None,
    )


class GenerationCounts(NamedTuple):
    """Greedy generations of some validation examples: summed token accuracy, exact matches, of the plans too."""

    token_accuracy: float = 0.0
    exact: int = 0
    plans: int = 0
    plans_exact: int = 0


def count_generated(
    planner: PlannerModel, chunk: Sequence[TrainExample], settings: TrainSettings, counts: GenerationCounts
) -> GenerationCounts:
    """``counts`` plus ``chunk`` generated greedily, one call per validation constraint, against its targets.

    Added one example at a time onto the running total, so the token-accuracy sum rounds as it always did.
    """
    groups: dict[OutputConstraint | None, list[int]] = {}
    for i, ex in enumerate(chunk):
        groups.setdefault(constraint_for(ex.target, settings), []).append(i)
    tok_acc, exact, plans, plans_exact = counts
    for constraint, idxs in groups.items():
        outs = planner.generate([chunk[i].prompt for i in idxs], constraint=constraint)
        for i, out in zip(idxs, outs, strict=True):
            tok_acc += token_accuracy(out, chunk[i].target)
            exact += out == chunk[i].target
            if chunk[i].target not in settings.answer_options:
                plans += 1
                plans_exact += out == chunk[i].target
    return GenerationCounts(tok_acc, exact, plans, plans_exact)


def run_training(
    job: TrainJob,
    train: Sequence[TrainExample],
    val: Sequence[TrainExample],
    settings: TrainSettings,
    out_dir: Path,
    progress: ProgressCallback | None,
    resume: bool,
) -> TrainResult:
    """Fine-tune ``job.module`` and atomically save the best epoch to ``out_dir``.

    Work in progress lives in ``<out_dir>.partial/`` (``last/``: the last finished
    epoch with optimiser state; ``best/``: the best model so far). Both are
    replaced atomically, so an interrupt never leaves a half-written folder.

    Args:
        job: Backend-specific model, collation and saving.
        train: Training examples.
        val: Validation examples.
        settings: Hyper-parameters.
        out_dir: Destination of the final model.
        progress: Per-step callback ``(step, total, loss, eta_seconds)``.
        resume: Continue from ``<out_dir>.partial/last`` when it exists.

    Returns:
        History and statistics of the run.
    """
    if not train:
        raise ValueError("no training examples")
    started = time.perf_counter()
    out_dir = Path(out_dir)
    work = out_dir.with_name(out_dir.name + ".partial")
    accelerator = Accelerator(cpu=not torch.cuda.is_available())
    torch.manual_seed(settings.seed)
    module = job.module
    params = [p for p in module.parameters() if p.requires_grad]
    raw_opt = torch.optim.AdamW(params, lr=settings.learning_rate, weight_decay=0.01)
    module, opt = accelerator.prepare(module, raw_opt)

    # Self-reflection examples share batch ids and commands with plan examples but have
    # answer targets; they must neither mark a batch context-dependent nor be boosted.
    plans = [ex for ex in train if ex.target not in settings.answer_options]
    boost = context_dependent_batches(plans) if settings.context_oversampling > 1 else set()
    weights = [
        settings.context_oversampling if ex.batch_id in boost and ex.target not in settings.answer_options else 1
        for ex in train
    ]
    per_epoch = math.ceil(sum(weights) / accelerator.num_processes)
    batches_per_epoch = math.ceil(per_epoch / settings.batch_size)
    accum = max(1, settings.gradient_accumulation)
    steps_per_epoch = math.ceil(batches_per_epoch / accum)
    total_steps = steps_per_epoch * settings.epochs  # the schedule's length, also when a refit stops earlier
    last_epoch = settings.last_epoch
    planned_steps = steps_per_epoch * last_epoch

    history: list[EpochMetrics] = []
    step = 0
    first_epoch = 1
    stopped = False
    last_dir = work / "last"
    if resume and (last_dir / "state.json").exists():
        state = json.loads((last_dir / "state.json").read_text())
        module.load_state_dict(load_file(str(last_dir / "trainable.safetensors")), strict=False)
        _load_optimizer(raw_opt, load_file(str(last_dir / "optimizer.safetensors")), state["param_groups"])
        history = [EpochMetrics(**h) for h in state["history"]]
        step = int(state["step"])
        first_epoch = len(history) + 1
        stopped = bool(state.get("stopped", False))
    elif work.exists():
        shutil.rmtree(work)
    start_step = step  # the scheduler counts from 0 at construction, also on resume
    scheduler = torch.optim.lr_scheduler.LambdaLR(
        raw_opt, lambda s: linear_warmup_decay(s + start_step, settings.warmup_steps, total_steps)
    )

    lengths = [len(ex.prompt) for ex in train] if settings.group_by_length else None  # characters track tokens
    cached_ok = False
    if settings.frozen_encoder_epochs >= first_epoch:
        cached_ok = job.cache_encoder([*train, *val])
    cheap_epochs = max(0, min(settings.frozen_encoder_epochs, last_epoch) - first_epoch + 1) if cached_ok else 0
    epochs_left = last_epoch - first_epoch + 1
    eta = EtaEstimator(
        steps_per_epoch * cheap_epochs,
        steps_per_epoch * (epochs_left - cheap_epochs),
        steps_per_epoch=steps_per_epoch,
        validation_share=len(val) / len(train),
    )
    for epoch in range(first_epoch, last_epoch + 1):
        if stopped:
            break
        t0 = time.perf_counter()
        torch.manual_seed(settings.seed + epoch)
        cached = cached_ok and epoch <= settings.frozen_encoder_epochs
        order = _epoch_order(
            len(train),
            weights,
            settings.seed,
            epoch,
            accelerator.process_index,
            accelerator.num_processes,
        )
        module.train()
        loss_sum, loss_n = 0.0, 0
        chunks = epoch_batches(order, settings.batch_size, lengths)
        for i, idxs in enumerate(chunks):
            examples = [train[j] for j in idxs]
            batch = {k: v.to(accelerator.device) for k, v in job.collate(examples, cached=cached).items()}
            group = min(accum, len(chunks) - (i // accum) * accum)
            loss = module(**batch)
            accelerator.backward(loss / group)
            loss_sum += float(loss.detach()) * len(idxs)
            loss_n += len(idxs)
            if (i + 1) % accum == 0 or i + 1 == len(chunks):
                accelerator.clip_grad_norm_(params, 1.0)
                opt.step()
                scheduler.step()
                opt.zero_grad()
                step += 1
                eta.step_done(cheap=cached)
                if progress is not None:
                    progress(step, planned_steps, float(loss.detach()), eta.remaining())
        scores = evaluate(job, accelerator, val, settings, cached=cached)
        metrics = EpochMetrics(
            epoch=epoch,
            train_loss=loss_sum / max(1, loss_n),
            val_loss=scores.loss,
            token_accuracy=scores.token_accuracy,
            sequence_accuracy=scores.sequence_accuracy,
            seconds=time.perf_counter() - t0,
            steps=step,
            plan_accuracy=scores.plan_accuracy,
        )
        history.append(metrics)
        if _kept_index(history, settings) == len(history) - 1:
            write_folder_atomic(work / "best", job.save)
        stopped = should_stop_early(
            [h.train_loss for h in history],
            settings.early_stopping_patience,
            settings.early_stopping_threshold,
        )
        _write_checkpoint(last_dir, module, raw_opt, history, step, stopped)
        eta.epoch_done(cheap=cached)

    best = _kept_index(history, settings)
    if not (work / "best").exists():
        write_folder_atomic(work / "best", job.save)
    if out_dir.exists():
        shutil.rmtree(out_dir)
    os.replace(work / "best", out_dir)
    shutil.rmtree(work, ignore_errors=True)
    total = sum(p.numel() for p in job.module.parameters())
    return TrainResult(
        output_dir=out_dir,
        history=tuple(history),
        best_epoch=history[best].epoch,
        trainable_parameters=sum(p.numel() for p in params),
        total_parameters=total,
        seconds=time.perf_counter() - started,
        peak_rss_mb=peak_rss_mb(),
        stopped_early=stopped and len(history) < last_epoch,
    )


def _kept_index(history: Sequence[EpochMetrics], settings: TrainSettings) -> int:
    # A refit keeps its last epoch: its validation examples are training examples, so they cannot choose.
    if settings.keep_epoch is not None:
        return len(history) - 1
    return best_epoch_index([h.sequence_accuracy for h in history], [h.val_loss for h in history])


def _write_checkpoint(
    directory: Path,
    module: torch.nn.Module,
    opt: torch.optim.Optimizer,
    history: Sequence[EpochMetrics],
    step: int,
    stopped: bool,
) -> None:
    tensors, groups = _optimizer_tensors(opt)

    def write(tmp: Path) -> None:
        save_file(_trainable_state(module), str(tmp / "trainable.safetensors"))
        save_file(tensors, str(tmp / "optimizer.safetensors"))
        state = {
            "history": [h.__dict__ for h in history],
            "step": step,
            "stopped": stopped,
            "param_groups": groups,
        }
        (tmp / "state.json").write_text(json.dumps(state))

    write_folder_atomic(directory, write)
