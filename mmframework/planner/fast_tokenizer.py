"""The encoder's tokenizer at run time: the ``tokenizers`` library itself, without transformers.

transformers' fast BERT tokenizer is this same Rust tokenizer behind a Python layer that takes seconds
to import. ``FastTokenizer`` sets truncation and padding as that layer does for
``tokenizer(texts, padding=True, truncation=True, max_length=N, return_tensors="pt")`` and returns the
same tensors (``tests/planner/test_fast_tokenizer.py`` compares them on every prompt of both vehicles).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any, Protocol

import torch

TOKENIZER_FILE = "tokenizer.json"


class TextTokenizer(Protocol):
    """The call of a transformers tokenizer that the planner makes (``FastTokenizer`` makes it too)."""

    def __call__(
        self,
        texts: list[str],
        *,
        padding: bool,
        truncation: bool,
        max_length: int,
        return_tensors: str,
        return_offsets_mapping: bool = False,
    ) -> Mapping[str, Any]:
        """``input_ids``, ``attention_mask`` (and ``offset_mapping``) of ``texts``, padded to the longest."""
        ...


class FastTokenizer:
    """A saved ``tokenizer.json`` (a tokenizer folder as transformers writes it), called as transformers calls it.

    Args:
        folder: The tokenizer folder.

    Raises:
        ValueError: The tokenizer has no padding token.
    """

    def __init__(self, folder: Path) -> None:
        from tokenizers import Tokenizer

        self._tokenizer = Tokenizer.from_file(str(folder / TOKENIZER_FILE))
        self._tokenizer.no_truncation()
        self._tokenizer.no_padding()
        pad_token = _pad_token(folder)
        pad_id = self._tokenizer.token_to_id(pad_token)
        if pad_id is None:
            msg = f"{folder / TOKENIZER_FILE}: no padding token {pad_token!r} in the vocabulary"
            raise ValueError(msg)
        self._pad = {"pad_id": pad_id, "pad_token": pad_token, "pad_type_id": 0, "direction": "right"}
        self._max_length: int | None = None

    def __call__(
        self,
        texts: list[str],
        *,
        padding: bool,
        truncation: bool,
        max_length: int,
        return_tensors: str,
        return_offsets_mapping: bool = False,
    ) -> dict[str, torch.Tensor]:
        """The tensors transformers returns for this call (longest-first truncation, right padding)."""
        if not (padding and truncation and return_tensors == "pt"):
            raise ValueError("FastTokenizer pads, truncates and returns torch tensors only")
        if self._max_length != max_length:
            self._tokenizer.enable_truncation(max_length, stride=0, strategy="longest_first", direction="right")
            self._tokenizer.enable_padding(**self._pad)
            self._max_length = max_length
        encodings = self._tokenizer.encode_batch(list(texts), add_special_tokens=True)
        out = {
            "input_ids": torch.tensor([e.ids for e in encodings], dtype=torch.long),
            "token_type_ids": torch.tensor([e.type_ids for e in encodings], dtype=torch.long),
            "attention_mask": torch.tensor([e.attention_mask for e in encodings], dtype=torch.long),
        }
        if return_offsets_mapping:
            out["offset_mapping"] = torch.tensor([e.offsets for e in encodings], dtype=torch.long)
        return out

    def decode(self, ids: torch.Tensor | list[int]) -> str:
        """The text of token ids, special tokens kept (as transformers decodes a BERT tokenizer's ids)."""
        values = ids.tolist() if isinstance(ids, torch.Tensor) else list(ids)
        return str(self._tokenizer.decode(values, skip_special_tokens=False))


def _pad_token(folder: Path) -> str:
    """The padding token named by ``tokenizer_config.json`` (BERT's ``[PAD]`` when it names none)."""
    import json

    config_path = folder / "tokenizer_config.json"
    config: dict[str, Any] = json.loads(config_path.read_text()) if config_path.is_file() else {}
    token = config.get("pad_token", "[PAD]")
    if isinstance(token, dict):  # older files store an AddedToken
        token = token.get("content", "[PAD]")
    return str(token)


__all__ = ["TOKENIZER_FILE", "FastTokenizer", "TextTokenizer"]
