"""The MiniLM (BERT) encoder at run time, in plain torch: no transformers or peft import.

Inference only (no dropout, no gradients). Each layer runs the same torch operations, in the same order,
as ``transformers``' ``BertLayer`` with its ``sdpa`` attention in eval mode; with torch's default matrix
product (``gemm.default_gemm``) the hidden states are the same numbers (``tests/planner/test_bert_encoder.py``
compares them bit for bit), and with oneDNN's, which the run time uses where it is faster (``gemm``), they agree
to fp32 rounding. The module and
parameter names are those of ``BertModel``, so its safetensors load as they are. LoRA is folded into
the weights once, at load, as peft's ``merge_adapter`` does it (``merge_lora``).

Importing transformers and peft costs a vehicle's manager seconds before its first command and a
few hundred MB; this module needs neither.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import torch
import torch.nn.functional as F
from torch import nn

from mmframework.planner import gemm


@dataclass(frozen=True)
class BertShape:
    """The sizes of a BERT encoder, read from its ``config.json``."""

    vocab_size: int
    hidden_size: int
    num_hidden_layers: int
    num_attention_heads: int
    intermediate_size: int
    max_position_embeddings: int
    type_vocab_size: int
    layer_norm_eps: float

    @classmethod
    def read(cls, folder: Path) -> BertShape:
        """The shape in ``folder/config.json``.

        Raises:
            ValueError: The config is no absolute-position BERT with the exact GELU (what this encoder runs).
        """
        config = json.loads((folder / "config.json").read_text())
        act = config.get("hidden_act", "gelu")
        position = config.get("position_embedding_type", "absolute")
        if act != "gelu" or position != "absolute":
            msg = f"{folder}/config.json: hidden_act {act!r}, position_embedding_type {position!r}"
            msg += " (this encoder runs gelu and absolute positions)"
            raise ValueError(msg)
        return cls(**{name: config[name] for name in cls.__dataclass_fields__})


def _placeholder(*size: int) -> nn.Parameter:
    """An unfilled weight of the right shape; ``build_bert`` puts the loaded tensor in its place.

    ``torch.empty`` only reserves the memory (no page is touched), and nothing is drawn at random:
    ``nn.Linear`` and ``nn.Embedding`` would initialise every weight first, the meta device would
    import torch's compiler (seconds) to do it.
    """
    return nn.Parameter(torch.empty(*size), requires_grad=False)


class _Linear(nn.Module):
    """``nn.Linear``'s forward without its initialisation; its product is ``gemm.linear``'s (oneDNN where faster)."""

    def __init__(self, width_in: int, width_out: int) -> None:
        super().__init__()
        self.weight = _placeholder(width_out, width_in)
        self.bias = _placeholder(width_out)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return gemm.linear(x, self.weight, self.bias)


class _LayerNorm(nn.Module):
    """``nn.LayerNorm``'s forward (``F.layer_norm``) without its initialisation."""

    def __init__(self, width: int, eps: float) -> None:
        super().__init__()
        self.width = (width,)
        self.eps = eps
        self.weight = _placeholder(width)
        self.bias = _placeholder(width)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return F.layer_norm(x, self.width, self.weight, self.bias, self.eps)


class _Embedding(nn.Module):
    """``nn.Embedding``'s forward (``F.embedding``) without its initialisation."""

    def __init__(self, rows: int, width: int) -> None:
        super().__init__()
        self.weight = _placeholder(rows, width)

    def forward(self, ids: torch.Tensor) -> torch.Tensor:
        return F.embedding(ids, self.weight)


class BertEmbeddings(nn.Module):
    """Word, position and token-type embeddings, summed and normalised."""

    def __init__(self, shape: BertShape) -> None:
        super().__init__()
        self.word_embeddings = _Embedding(shape.vocab_size, shape.hidden_size)
        self.position_embeddings = _Embedding(shape.max_position_embeddings, shape.hidden_size)
        self.token_type_embeddings = _Embedding(shape.type_vocab_size, shape.hidden_size)
        self.LayerNorm = _LayerNorm(shape.hidden_size, shape.layer_norm_eps)

    def forward(self, input_ids: torch.Tensor) -> torch.Tensor:
        """Embeddings of ``input_ids`` ``(batch, length)``; token type 0 throughout, as in one-sentence input."""
        length = input_ids.shape[1]
        positions = torch.arange(length, device=input_ids.device).unsqueeze(0)
        types = torch.zeros_like(positions).expand(input_ids.shape[0], length)
        h = self.word_embeddings(input_ids) + self.token_type_embeddings(types)
        h = h + self.position_embeddings(positions)
        out: torch.Tensor = self.LayerNorm(h)
        return out


class _Projection(nn.Module):
    """A linear layer followed by the residual sum and its layer norm (``BertSelfOutput``, ``BertOutput``)."""

    def __init__(self, width_in: int, width_out: int, eps: float) -> None:
        super().__init__()
        self.dense = _Linear(width_in, width_out)
        self.LayerNorm = _LayerNorm(width_out, eps)

    def forward(self, h: torch.Tensor, residual: torch.Tensor) -> torch.Tensor:
        out: torch.Tensor = self.LayerNorm(self.dense(h) + residual)
        return out


class _SelfAttention(nn.Module):
    def __init__(self, shape: BertShape) -> None:
        super().__init__()
        self.heads = shape.num_attention_heads
        self.head_size = shape.hidden_size // shape.num_attention_heads
        self.scaling = self.head_size**-0.5
        self.query = _Linear(shape.hidden_size, shape.hidden_size)
        self.key = _Linear(shape.hidden_size, shape.hidden_size)
        self.value = _Linear(shape.hidden_size, shape.hidden_size)

    def forward(self, h: torch.Tensor, mask: torch.Tensor | None) -> torch.Tensor:
        batch, length = h.shape[:2]
        split = (batch, length, -1, self.head_size)
        q = self.query(h).view(*split).transpose(1, 2)
        k = self.key(h).view(*split).transpose(1, 2)
        v = self.value(h).view(*split).transpose(1, 2)
        att = F.scaled_dot_product_attention(q, k, v, attn_mask=mask, dropout_p=0.0, scale=self.scaling)
        att = att.reshape(batch, -1, length, self.head_size).transpose(1, 2).contiguous()
        return att.reshape(batch, length, -1).contiguous()


class _Attention(nn.Module):
    def __init__(self, shape: BertShape) -> None:
        super().__init__()
        self.self = _SelfAttention(shape)
        self.output = _Projection(shape.hidden_size, shape.hidden_size, shape.layer_norm_eps)


class _Intermediate(nn.Module):
    def __init__(self, shape: BertShape) -> None:
        super().__init__()
        self.dense = _Linear(shape.hidden_size, shape.intermediate_size)


class BertLayer(nn.Module):
    """One encoder layer: self-attention, then the feed-forward block, each with its residual norm."""

    def __init__(self, shape: BertShape) -> None:
        super().__init__()
        self.attention = _Attention(shape)
        self.intermediate = _Intermediate(shape)
        self.output = _Projection(shape.intermediate_size, shape.hidden_size, shape.layer_norm_eps)

    def forward(self, h: torch.Tensor, attention_mask: torch.Tensor | None = None) -> torch.Tensor:
        """``h`` ``(batch, length, hidden)`` through the layer; ``attention_mask`` is additive or boolean."""
        attended: torch.Tensor = self.attention.output(self.attention.self(h, attention_mask), h)
        out: torch.Tensor = self.output(F.gelu(self.intermediate.dense(attended)), attended)
        return out


class _Layers(nn.Module):
    def __init__(self, shape: BertShape) -> None:
        super().__init__()
        self.layer = nn.ModuleList(BertLayer(shape) for _ in range(shape.num_hidden_layers))


class BertEncoder(nn.Module):
    """Embeddings and encoder layers of a BERT model, without pooler (``BertModel``'s names)."""

    def __init__(self, shape: BertShape) -> None:
        super().__init__()
        self.shape = shape
        self.embeddings = BertEmbeddings(shape)
        self.encoder = _Layers(shape)

    def forward(self, input_ids: torch.Tensor, attention_mask: torch.Tensor) -> torch.Tensor:
        """Last hidden states ``(batch, length, hidden)``, as ``BertModel(...).last_hidden_state``.

        ``transformers`` hands ``sdpa`` a boolean mask of every query-key pair, or none when no token
        is padding; the same here, so the attention takes the same kernel.
        """
        h = self.embeddings(input_ids)
        mask = None
        if not bool(attention_mask.all()):
            keys = attention_mask.bool()[:, None, None, :]
            mask = keys.expand(-1, 1, input_ids.shape[1], -1)
        for layer in self.encoder.layer:
            h = layer(h, attention_mask=mask)
        out: torch.Tensor = h
        return out


def build_bert(shape: BertShape, weights: Mapping[str, torch.Tensor]) -> BertEncoder:
    """A ``BertEncoder`` holding ``weights`` themselves (no copy: memory-mapped tensors stay mapped).

    Raises:
        ValueError: A weight is missing or left over.
    """
    model = BertEncoder(shape)
    missing, unexpected = model.load_state_dict(dict(weights), strict=False, assign=True)
    if missing or unexpected:
        msg = f"encoder weights do not fit a BERT encoder (missing {missing[:3]}, unexpected {unexpected[:3]})"
        raise ValueError(msg)
    model.eval()
    model.requires_grad_(False)
    return model


def bert_weights(state: Mapping[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    """The encoder's tensors of a BERT checkpoint, named as ``BertEncoder`` names them (no pooler, no buffers)."""
    return {
        k.removeprefix("bert."): v for k, v in state.items() if "pooler" not in k and not k.endswith("position_ids")
    }


def merge_lora(
    weights: Mapping[str, torch.Tensor], adapter: Mapping[str, torch.Tensor], scaling: float
) -> dict[str, torch.Tensor]:
    """``weights`` with each LoRA pair of ``adapter`` folded in: ``W + (B @ A) * scaling``.

    The same operations as peft's ``merge_adapter`` (``get_delta_weight``, then an in-place add), so
    the merged weights are the numbers the trained model ran with after peft merged them. The weights
    a pair adapts are copied first; the others stay the tensors given (shared, memory-mapped).

    Args:
        weights: Encoder weights named as ``BertEncoder`` names them.
        adapter: peft's saved LoRA tensors (``base_model.model.<module>.lora_A.weight`` and ``lora_B``).
        scaling: ``lora_alpha / r``.

    Raises:
        ValueError: A pair names no weight of the encoder, or lacks its other half.
    """
    merged = dict(weights)
    pairs: dict[str, dict[str, torch.Tensor]] = {}
    for key, tensor in adapter.items():
        module, _, part = key.removeprefix("base_model.model.").rpartition(".lora_")
        pairs.setdefault(module, {})[part] = tensor
    for module, pair in sorted(pairs.items()):
        target = f"{module}.weight"
        if target not in merged or set(pair) != {"A.weight", "B.weight"}:
            msg = f"LoRA tensors of {module!r} fit no weight of the encoder (parts {sorted(pair)})"
            raise ValueError(msg)
        delta = (pair["B.weight"] @ pair["A.weight"]) * scaling
        weight = merged[target].clone()
        weight += delta
        merged[target] = weight
    return merged


__all__ = ["BertEncoder", "BertLayer", "BertShape", "bert_weights", "build_bert", "merge_lora"]
