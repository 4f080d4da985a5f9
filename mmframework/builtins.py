"""Built-in features, loaded as a plugin exactly like third-party ones.

Factories import their modules only when called, so loading the plugin never imports torch.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import mmframework
from mmframework.hookspecs import RegisterBackend, RegisterBehaviour, RegisterParaphraser

if TYPE_CHECKING:
    from mmframework.confidence.paraphrase import Paraphraser
    from mmframework.planner.backend import ModelBackend, PlannerModel
    from mmframework.spec.models import VehicleSpec


# The factories spell out their backend's options, so `mmf validate` can check model.backend_options
# without importing torch; tests/spec/test_plugin_names.py checks they match the backend's constructor.
def _minilm_seq2seq(
    *,
    decoder_layers: int = 2,
    decoder_heads: int = 6,
    decoder_ff: int = 1024,
    decoder_dropout: float = 0.1,
    lora_top_layers: int | None = 3,
    summary_token: bool = True,
    request_slot: bool = True,
    hide_command_tokens: bool = False,
    request_forcing: bool = False,
) -> ModelBackend:
    from mmframework.planner.minilm_seq2seq import MiniLMSeq2SeqBackend

    return MiniLMSeq2SeqBackend(
        decoder_layers=decoder_layers,
        decoder_heads=decoder_heads,
        decoder_ff=decoder_ff,
        decoder_dropout=decoder_dropout,
        lora_top_layers=lora_top_layers,
        summary_token=summary_token,
        request_slot=request_slot,
        hide_command_tokens=hide_command_tokens,
        request_forcing=request_forcing,
    )


def _hf_seq2seq() -> ModelBackend:
    from mmframework.planner import hf_seq2seq

    backend: ModelBackend = hf_seq2seq.HfSeq2SeqBackend()
    return backend


def _lexical(spec: VehicleSpec, planner: PlannerModel | None = None) -> Paraphraser:
    from mmframework.confidence.paraphrase import LexicalParaphraser

    return LexicalParaphraser.for_spec(spec)


def _model(spec: VehicleSpec, planner: PlannerModel | None = None) -> Paraphraser:
    from mmframework.confidence.paraphrase import ModelParaphraser
    from mmframework.errors import MmfError

    if planner is None:
        raise MmfError("the 'model' paraphraser needs a loaded planner")
    return ModelParaphraser(spec, planner)


@mmframework.hookimpl
def register_model_backends(register: RegisterBackend) -> None:
    register("minilm-seq2seq", _minilm_seq2seq)
    register("hf-seq2seq", _hf_seq2seq)


@mmframework.hookimpl
def register_paraphrasers(register: RegisterParaphraser) -> None:
    register("lexical", _lexical)
    register("model", _model)


@mmframework.hookimpl
def register_behaviours(register: RegisterBehaviour) -> None:
    from mmframework.bt.leaves import register_core_behaviours

    register_core_behaviours(register)
