"""Cross-field bounds: values each valid alone that together would crash or hang a later command."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from mmframework.errors import SpecError

if TYPE_CHECKING:
    from .models import VehicleSpec

MAX_DATASET_EXAMPLES = 1_000_000
"""Most training examples a dataset may plan (the bundled vehicles plan about 3,000 and 5,000)."""

MAX_INT_DOMAIN = 100_000
"""Most values an int memory field may range over: the dataset builder enumerates them."""


def check_bounds(spec: VehicleSpec) -> None:
    """Raise SpecError (with a dotted field path) for the first inconsistent combination of values."""
    for i, field in enumerate(spec.memory):
        if field.minimum is not None and field.maximum is not None:
            if field.minimum > field.maximum:
                raise SpecError(
                    f"minimum {field.minimum} is above maximum {field.maximum}", field=f"memory.{i}.minimum"
                )
            if field.maximum - field.minimum + 1 > MAX_INT_DOMAIN:
                raise SpecError(
                    f"range of {field.maximum - field.minimum + 1} values (at most {MAX_INT_DOMAIN})",
                    field=f"memory.{i}.maximum",
                    hint="the dataset builder draws from every value of the range",
                )
    for i, text in enumerate(spec.dataset.confirmations):
        if not text.strip():
            raise SpecError("empty confirmation text", field=f"dataset.confirmations.{i}")
    _check_dataset_size(spec)


def _share(count: int, fraction: float) -> int:
    # The dataset builder's rounding (dataset.batches.share): half up.
    return math.floor(count * fraction + 0.5 + 1e-9)


def _check_dataset_size(spec: VehicleSpec) -> None:
    settings = spec.dataset
    sizes: dict[tuple[str, ...], int] = {}
    for plan in settings.plans:
        size = plan.examples or settings.examples_per_batch
        sizes[tuple(plan.plan)] = max(size, sizes.get(tuple(plan.plan), 0))
    # Plugins may add examples (build_extra_examples); these bounds count the spec's own.
    planned = sum(sizes.values()) + settings.self_reflection_per_batch * len(sizes)
    if planned > MAX_DATASET_EXAMPLES:
        raise SpecError(
            f"the dataset would have {planned:,} training examples (at most {MAX_DATASET_EXAMPLES:,})",
            field="dataset.examples_per_batch",
            hint="lower examples_per_batch, the plans' examples or self_reflection_per_batch",
        )
    n_val = _share(planned, settings.validation_fraction)
    if n_val < 1:
        raise SpecError(
            f"{settings.validation_fraction} of {planned} examples leaves the validation set empty",
            field="dataset.validation_fraction",
        )
    if planned - n_val < 1:
        raise SpecError(
            f"{settings.validation_fraction} of {planned} examples leaves the training set empty",
            field="dataset.validation_fraction",
        )
