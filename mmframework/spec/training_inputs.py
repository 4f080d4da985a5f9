"""What trains a vehicle's model: the spec less the fields marked ``UNTRAINED`` and the fields at their defaults.

The model store hashes this (``mmframework.store.spec_hash``), as Rasa keys a model on what trains it and
not on the rest of the domain. A field says itself that it never reaches the dataset or the training, where
it is declared (``Annotated[..., UNTRAINED]`` in ``spec.models``), so a new manager or confidence setting
needs no list kept elsewhere. A field left at its default is not hashed: adding a field with a default
keeps every model trained before it.
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel


class Untrained:
    """Marks a spec field whose value never reaches the dataset or the training (``Annotated`` metadata)."""

    def __repr__(self) -> str:
        return "UNTRAINED"


UNTRAINED = Untrained()


def training_inputs(model: BaseModel) -> dict[str, Any]:
    """The fields of ``model`` that train, recursively, without untrained fields or fields at their defaults."""
    out: dict[str, Any] = {}
    for name, info in type(model).model_fields.items():
        if any(isinstance(mark, Untrained) for mark in info.metadata):
            continue
        trained = _trained_value(getattr(model, name))
        # Compared after the untrained fields are gone: a section edited only there is at its default.
        if not info.is_required() and trained == _trained_value(info.get_default(call_default_factory=True)):
            continue
        out[name] = trained
    return out


def _trained_value(value: Any) -> Any:
    if isinstance(value, BaseModel):
        return training_inputs(value)
    if isinstance(value, list | tuple):
        return [_trained_value(v) for v in value]
    if isinstance(value, dict):
        return {str(k): _trained_value(v) for k, v in value.items()}
    return value


__all__ = ["UNTRAINED", "Untrained", "training_inputs"]
