"""The ``minilm-seq2seq`` network: LoRA MiniLM encoder, memory slots and a small cross-attention decoder.

Kept apart from the backend (loading, tokenizing, generation, training glue) in ``minilm_seq2seq``.
"""

from __future__ import annotations

import math
from typing import Any

import torch
import torch.nn.functional as F
from torch import nn

from mmframework.planner import gemm
from mmframework.planner.bert_encoder import BertEncoder

REQUEST_LOGIT_SCALE = 10.0  # cosine-style logits: unit-length summaries times this


KVCache = list[tuple[torch.Tensor, torch.Tensor]]


def _heads(x: torch.Tensor, heads: int) -> torch.Tensor:
    batch, length, width = x.shape
    return x.view(batch, length, heads, width // heads).transpose(1, 2)


def _merge(x: torch.Tensor) -> torch.Tensor:
    batch, heads, length, dim = x.shape
    return x.transpose(1, 2).reshape(batch, length, heads * dim)


class DecoderLayer(nn.Module):
    """Pre-norm decoder layer with an incremental self-attention cache.

    Hand-written instead of ``nn.TransformerDecoderLayer`` so that generation reuses
    the keys/values of earlier steps and projects the encoder memory only once.
    """

    def __init__(self, width: int, heads: int, ff: int, dropout: float) -> None:
        super().__init__()
        self.heads = heads
        self.self_qkv = nn.Linear(width, 3 * width)
        self.self_out = nn.Linear(width, width)
        self.cross_q = nn.Linear(width, width)
        self.cross_kv = nn.Linear(width, 2 * width)
        self.cross_out = nn.Linear(width, width)
        self.ff = nn.Sequential(nn.Linear(width, ff), nn.GELU(), nn.Dropout(dropout), nn.Linear(ff, width))
        self.norms = nn.ModuleList(nn.LayerNorm(width) for _ in range(3))
        self.drop = nn.Dropout(dropout)
        self.p = dropout
        self.fast_products = False  # the run-time load turns it on (``PlannerNet.use_fast_products``)

    def memory_kv(self, memory: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Cross-attention keys and values of the encoder states."""
        k, v = self._project(self.cross_kv, memory).chunk(2, dim=-1)
        return _heads(k, self.heads), _heads(v, self.heads)

    def forward(
        self,
        x: torch.Tensor,
        memory_kv: tuple[torch.Tensor, torch.Tensor],
        memory_mask: torch.Tensor,
        cache: tuple[torch.Tensor, torch.Tensor] | None = None,
    ) -> tuple[torch.Tensor, tuple[torch.Tensor, torch.Tensor]]:
        """One layer; with ``cache`` ``x`` holds only the newest positions."""
        p = self.p if self.training else 0.0
        q, k, v = (_heads(t, self.heads) for t in self._project(self.self_qkv, self.norms[0](x)).chunk(3, -1))
        if cache is not None:
            k, v = torch.cat([cache[0], k], dim=2), torch.cat([cache[1], v], dim=2)
        causal = cache is None and x.shape[1] > 1
        att = F.scaled_dot_product_attention(q, k, v, dropout_p=p, is_causal=causal)
        x = x + self.drop(self._project(self.self_out, _merge(att)))
        q = _heads(self._project(self.cross_q, self.norms[1](x)), self.heads)
        att = F.scaled_dot_product_attention(q, memory_kv[0], memory_kv[1], attn_mask=memory_mask, dropout_p=p)
        x = x + self.drop(self._project(self.cross_out, _merge(att)))
        x = x + self.drop(self._feed_forward(self.norms[2](x)))
        return x, (k, v)

    def _project(self, layer: nn.Module, x: torch.Tensor) -> torch.Tensor:
        """``layer(x)``; with ``fast_products`` through ``gemm.linear`` (oneDNN from a few rows, at run time)."""
        if self.fast_products:
            return gemm.linear(x, layer.weight, layer.bias)  # type: ignore[arg-type]  # an nn.Linear's tensors
        out: torch.Tensor = layer(x)
        return out

    def _feed_forward(self, x: torch.Tensor) -> torch.Tensor:
        """``self.ff(x)``, its two products through ``_project``."""
        if not self.fast_products:
            out: torch.Tensor = self.ff(x)
            return out
        up, act, drop, down = self.ff
        return self._project(down, drop(act(self._project(up, x))))


class PlannerNet(nn.Module):
    """LoRA MiniLM encoder + small cross-attention decoder.

    The encoder is split at ``split``: layers below it are frozen (no LoRA), so
    their outputs can be cached once per training run and only the adapted top
    layers run forward and backward.

    Args:
        encoder: The peft-wrapped BERT encoder (training), or the merged ``BertEncoder`` (run time).
        vocab_size: Output vocabulary size.
        layers: Decoder layers.
        heads: Attention heads per decoder layer.
        ff: Feed-forward width.
        dropout: Decoder dropout.
        max_len: Longest output (including BOS).
        hidden: Encoder width (decoder width too).
        split: Number of lower encoder layers without LoRA.
        requests: Request groups the request slot chooses among (0: no slot).
        hide_command_tokens: With the slots, the decoder does not attend to the
            command's own token states (see ``with_summary``).
    """

    def __init__(
        self,
        encoder: nn.Module,
        vocab_size: int,
        *,
        layers: int,
        heads: int,
        ff: int,
        dropout: float,
        max_len: int,
        hidden: int,
        split: int,
        requests: int = 0,
        hide_command_tokens: bool = False,
        request_forcing: bool = False,
    ) -> None:
        super().__init__()
        self.encoder = encoder
        self.split = split
        self.hide_command_tokens = hide_command_tokens
        self.request_forcing = request_forcing
        self.request_head = nn.Linear(hidden, requests) if requests else None
        self.request_embed = nn.Parameter(torch.randn(requests, hidden) * 0.3) if requests else None
        self.embed = nn.Embedding(vocab_size, hidden)
        self.pos = nn.Embedding(max_len, hidden)
        self.layers = nn.ModuleList(DecoderLayer(hidden, heads, ff, dropout) for _ in range(layers))
        self.norm = nn.LayerNorm(hidden)
        self.max_len = max_len
        nn.init.normal_(self.embed.weight, std=hidden**-0.5)
        nn.init.normal_(self.pos.weight, std=0.02)

    def use_fast_products(self) -> None:
        """Run the decoder's products through ``gemm.linear`` (the run-time load; training keeps torch's own)."""
        for layer in self._decoder_layers():
            layer.fast_products = True

    def _bert(self) -> Any:
        """The BERT model: the encoder itself at run time, inside peft's wrapper in training."""
        if isinstance(self.encoder, BertEncoder):
            return self.encoder
        return self.encoder.base_model.model  # type: ignore[union-attr]

    @staticmethod
    def _additive(attention_mask: torch.Tensor, dtype: torch.dtype) -> torch.Tensor:
        return (1.0 - attention_mask[:, None, None, :].to(dtype)) * torch.finfo(dtype).min

    def encode_lower(self, input_ids: torch.Tensor, attention_mask: torch.Tensor) -> torch.Tensor:
        """Hidden states after the frozen lower layers."""
        bert = self._bert()
        h: torch.Tensor = bert.embeddings(input_ids=input_ids)
        mask = self._additive(attention_mask, h.dtype)
        for layer in bert.encoder.layer[: self.split]:
            h = layer(h, attention_mask=mask)
        return h

    def encode_upper(self, lower: torch.Tensor, attention_mask: torch.Tensor) -> torch.Tensor:
        """Final encoder states from the output of ``encode_lower``."""
        mask = self._additive(attention_mask, lower.dtype)
        h = lower
        for layer in self._bert().encoder.layer[self.split :]:
            h = layer(h, attention_mask=mask)
        return h

    def encode(self, input_ids: torch.Tensor, attention_mask: torch.Tensor) -> torch.Tensor:
        """Token states of the encoder, ``(batch, length, hidden)``."""
        return self.encode_upper(self.encode_lower(input_ids, attention_mask), attention_mask)

    def _embed(self, ids: torch.Tensor, start: int) -> torch.Tensor:
        positions = torch.arange(start, start + ids.shape[1], device=ids.device)
        scale = math.sqrt(self.embed.embedding_dim)
        out: torch.Tensor = self.embed(ids) * scale + self.pos(positions)
        return out

    def _logits(self, h: torch.Tensor) -> torch.Tensor:
        logits: torch.Tensor = self.norm(h) @ self.embed.weight.T  # tied output layer
        return logits

    def memory_kv(self, memory: torch.Tensor) -> list[tuple[torch.Tensor, torch.Tensor]]:
        """Per-layer cross-attention keys/values (computed once per generation)."""
        return [layer.memory_kv(memory) for layer in self._decoder_layers()]

    def _decoder_layers(self) -> list[DecoderLayer]:
        return [layer for layer in self.layers if isinstance(layer, DecoderLayer)]

    @staticmethod
    def command_summary(memory: torch.Tensor, summary_mask: torch.Tensor) -> torch.Tensor:
        """Mean of the command's token states, ``(batch, 1, hidden)``.

        Mean pooling is how all-MiniLM-L6-v2 was trained to embed sentences; frozen,
        that embedding of the command alone separates sibling requests ("find the gate
        buoys" / "cross the gate") that cross-attention over single tokens confuses.
        """
        weights = summary_mask.to(memory.dtype).unsqueeze(-1)
        return (memory * weights).sum(dim=1, keepdim=True) / weights.sum(dim=1, keepdim=True).clamp(min=1.0)

    def request_logits(self, summary: torch.Tensor) -> torch.Tensor:
        """Scores of the request groups for a command summary, ``(batch, requests)``.

        A linear read-out of the normalised sentence embedding: a logistic regression
        on frozen MiniLM embeddings names the request of unseen paraphrases far more
        reliably than the decoder learns to (docs/training.md).
        """
        assert self.request_head is not None
        logits: torch.Tensor = self.request_head(F.normalize(summary.squeeze(1), dim=-1) * REQUEST_LOGIT_SCALE)
        return logits

    def with_summary(
        self,
        memory: torch.Tensor,
        attention_mask: torch.Tensor,
        summary_mask: torch.Tensor | None,
        request_labels: torch.Tensor | None = None,
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """Prepend the summary slot (the pooled command) and, when trained with one, the request slot.

        The request slot is the request embeddings weighted by the request head's
        probabilities: the decoder reads which request was made from one vector and
        learns from the context tokens what that request means in this memory state.
        With ``hide_command_tokens`` the command reaches the decoder only through the
        slots: attending to its single tokens let the decoder memorise the training
        phrasings and misread unseen paraphrases (docs/training.md). A prompt
        without a command line keeps all its tokens. With ``request_forcing``, training
        examples with a known request (``request_labels`` not -100) get that request's
        embedding, so the decoder learns to trust the slot as it trusts its inputs.
        """
        memory, attention_mask, _ = self._with_slots(memory, attention_mask, summary_mask, request_labels)
        return memory, attention_mask

    def _with_slots(
        self,
        memory: torch.Tensor,
        attention_mask: torch.Tensor,
        summary_mask: torch.Tensor | None,
        request_labels: torch.Tensor | None,
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor | None]:
        """``with_summary``, plus the request head's logits (None without a request slot)."""
        if summary_mask is None:
            return memory, attention_mask, None
        summary = self.command_summary(memory, summary_mask)
        slots = [summary]
        logits = None
        if self.request_head is not None and self.request_embed is not None:
            logits = self.request_logits(summary)
            probs = logits.softmax(dim=-1)
            if self.request_forcing and request_labels is not None:
                known = request_labels != -100
                forced = F.one_hot(request_labels.clamp(min=0), probs.shape[-1]).to(probs.dtype)
                probs = torch.where(known.unsqueeze(-1), forced, probs)
            slots.append((probs @ self.request_embed).unsqueeze(1))
        if self.hide_command_tokens:
            has_command = (summary_mask.sum(dim=1) < attention_mask.sum(dim=1)).unsqueeze(1)
            attention_mask = attention_mask * ~(summary_mask.bool() & has_command)
        ones = torch.ones_like(attention_mask[:, :1]).expand(-1, len(slots))
        return torch.cat([*slots, memory], dim=1), torch.cat([ones, attention_mask], dim=1), logits

    def decode(
        self, memory: torch.Tensor, attention_mask: torch.Tensor, decoder_input_ids: torch.Tensor
    ) -> torch.Tensor:
        """Next-token logits for every decoder position (teacher forcing)."""
        mask = attention_mask[:, None, None, :].bool()
        h = self._embed(decoder_input_ids, 0)
        for layer, kv in zip(self._decoder_layers(), self.memory_kv(memory), strict=True):
            h, _ = layer(h, kv, mask)
        return self._logits(h)

    def step(
        self,
        token: torch.Tensor,
        position: int,
        memory_kv: list[tuple[torch.Tensor, torch.Tensor]],
        memory_mask: torch.Tensor,
        cache: KVCache | None,
    ) -> tuple[torch.Tensor, KVCache]:
        """Logits of the next token given the newest ``token`` ``(batch, 1)``."""
        h = self._embed(token, position)
        new: KVCache = []
        for i, layer in enumerate(self._decoder_layers()):
            h, kv = layer(h, memory_kv[i], memory_mask, cache[i] if cache else None)
            new.append(kv)
        return self._logits(h)[:, -1, :], new

    def forward(
        self,
        decoder_input_ids: torch.Tensor,
        labels: torch.Tensor,
        attention_mask: torch.Tensor,
        input_ids: torch.Tensor | None = None,
        lower: torch.Tensor | None = None,
        memory: torch.Tensor | None = None,
        summary_mask: torch.Tensor | None = None,
        request_labels: torch.Tensor | None = None,
    ) -> torch.Tensor:
        """Teacher-forced cross-entropy, plus the request head's in training.

        Exactly one of ``memory`` (cached encoder output), ``lower`` (cached output
        of the frozen layers) or ``input_ids`` is used, in that order. ``summary_mask``
        marks the command tokens pooled into the summary slot (``None``: no slot).
        ``request_labels`` (-100: unknown) train the request head; the side loss is
        left out in eval mode, so validation loss stays the plan's alone.
        """
        if memory is None:
            if lower is None:
                assert input_ids is not None
                lower = self.encode_lower(input_ids, attention_mask)
            memory = self.encode_upper(lower, attention_mask)
        labels_in_use = request_labels if self.training else None
        memory, attention_mask, head = self._with_slots(memory, attention_mask, summary_mask, labels_in_use)
        logits = self.decode(memory, attention_mask, decoder_input_ids)
        loss = F.cross_entropy(logits.reshape(-1, logits.shape[-1]), labels.reshape(-1))
        if head is not None and labels_in_use is not None and bool((labels_in_use != -100).any()):
            loss = loss + F.cross_entropy(head, labels_in_use, ignore_index=-100)
        return loss
