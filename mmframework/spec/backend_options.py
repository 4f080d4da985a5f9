"""Typed options of the built-in model backends, checked when the spec loads.

``model.backend_options`` stays a mapping in the spec, because a plugin's backend takes keywords of its
own. For a built-in backend the mapping is validated against its model here, so a misspelled or mistyped
option fails at ``mmf validate`` with its line instead of at ``mmf train``. The spec keeps the mapping as
written (not the model's dump with its defaults), so the spec hash, and with it the cached models, stays
the same.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError


class MiniLMOptions(BaseModel):
    """Options of the ``minilm-seq2seq`` backend (``MiniLMSeq2SeqBackend``)."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)

    decoder_layers: int = Field(2, ge=1, description="Transformer decoder layers.")
    decoder_heads: int = Field(6, ge=1, description="Decoder attention heads (must divide the encoder width, 384).")
    decoder_ff: int = Field(1024, ge=1, description="Feed-forward width of the decoder.")
    decoder_dropout: float = Field(0.1, ge=0.0, lt=1.0, description="Dropout inside the decoder.")
    lora_top_layers: int | None = Field(
        3,
        ge=1,
        description="Adapt only this many top encoder layers (null: all). The lower layers' outputs are then "
        "cached once, which roughly halves the cost of a LoRA step on CPU.",
    )
    summary_token: bool = Field(
        True, description="Give the decoder the mean-pooled command embedding as an extra memory slot."
    )
    request_slot: bool = Field(
        True,
        description="With the summary slot, also learn which request group the command is (a side task on the "
        "examples' request labels) and give the decoder that choice as one more slot.",
    )
    hide_command_tokens: bool = Field(
        False, description="With the summary slot, the command reaches the decoder only through the slots."
    )
    request_forcing: bool = Field(
        False,
        description="With the request slot, training examples with a known request get that request's "
        "embedding in the slot instead of the head's mixture.",
    )


BUILTIN_BACKEND_OPTIONS: dict[str, type[BaseModel]] = {"minilm-seq2seq": MiniLMOptions}
"""The built-in backends whose options are typed, by registered name."""


def check_backend_options(backend: str, options: Mapping[str, Any]) -> None:
    """Validate ``options`` for ``backend`` when it is a built-in with typed options.

    Raises:
        ValueError: One line naming the option and what is wrong with it.
    """
    model = BUILTIN_BACKEND_OPTIONS.get(backend)
    if model is None:
        return
    try:
        model.model_validate(dict(options))
    except ValidationError as exc:
        error = exc.errors()[0]
        name = ".".join(str(part) for part in error["loc"])
        if error["type"] == "extra_forbidden":
            known = ", ".join(model.model_fields)
            msg = f"{backend} takes no option {name!r} (known: {known})"
        else:
            msg = f"{name}: {error['msg']} (got {error['input']!r})"
        raise ValueError(msg) from None
