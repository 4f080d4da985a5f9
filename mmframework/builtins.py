"""Built-in features, loaded as a plugin exactly like third-party ones.

Factories import their modules only when called, so loading the plugin never imports torch.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import mmframework
from mmframework.hookspecs import RegisterBackend, RegisterBehaviour, RegisterParaphraser

if TYPE_CHECKING:
    from mmframework.confidence.paraphrase import Paraphraser
    from mmframework.planner.backend import ModelBackend, PlannerModel
    from mmframework.spec.models import VehicleSpec


# model.backend_options reach the built-in minilm backend as keywords; spec/backend_options.MiniLMOptions
# checks them when the spec loads, so `mmf validate` reports a bad option without importing torch.
def _minilm_seq2seq(**options: Any) -> ModelBackend:
    from mmframework.planner.minilm_seq2seq import MiniLMSeq2SeqBackend

    return MiniLMSeq2SeqBackend(**options)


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
def mmf_register_model_backends(register: RegisterBackend) -> None:
    register("minilm-seq2seq", _minilm_seq2seq)
    register("hf-seq2seq", _hf_seq2seq)


@mmframework.hookimpl
def mmf_register_paraphrasers(register: RegisterParaphraser) -> None:
    register("lexical", _lexical)
    register("model", _model)


@mmframework.hookimpl
def mmf_register_behaviours(register: RegisterBehaviour) -> None:
    from mmframework.bt.leaves import register_core_behaviours

    register_core_behaviours(register)
