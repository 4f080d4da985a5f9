"""``hf-seq2seq`` with a tiny T5 and a locally trained tokenizer (no downloads)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from mmframework.planner.backend import OneOf, TagSequence, TrainSettings
from mmframework.planner.errors import ModelNotFoundError
from tests.planner import synthetic as syn

pytest.importorskip("torch")

from mmframework.planner.hf_seq2seq import HfSeq2SeqBackend

CASES = tuple(c for c in syn.CASES if c.request in {"gate", "surface"})
TRAIN = syn.examples(8, hard=False, seed=1, cases=CASES) + syn.reflection_examples(8, seed=3)
VAL = syn.examples(2, hard=False, seed=2, cases=CASES)
SETTINGS = TrainSettings(
    epochs=2,
    learning_rate=5e-3,
    warmup_steps=1,
    early_stopping_patience=0,
    output_tags=syn.TAGS,
    max_new_tokens=16,
    seed=42,  # the seed these figures were written with
)


def _tiny_t5(folder: Path) -> Path:
    from tokenizers import Tokenizer, decoders, models, pre_tokenizers, processors, trainers
    from transformers import PreTrainedTokenizerFast, T5Config, T5ForConditionalGeneration

    raw = Tokenizer(models.WordPiece(unk_token="<unk>"))
    raw.pre_tokenizer = pre_tokenizers.Whitespace()
    raw.decoder = decoders.WordPiece()
    texts = [ex.prompt for ex in TRAIN] + list(syn.TAGS) + ["1.0 0.5 0.0"]
    raw.train_from_iterator(texts, trainers.WordPieceTrainer(vocab_size=400, special_tokens=["<pad>", "</s>", "<unk>"]))
    raw.post_processor = processors.TemplateProcessing(single="$A </s>", special_tokens=[("</s>", 1)])
    tokenizer = PreTrainedTokenizerFast(  # type: ignore[no-untyped-call]
        tokenizer_object=raw, pad_token="<pad>", eos_token="</s>", unk_token="<unk>"
    )
    config = T5Config(  # type: ignore[call-arg]
        vocab_size=raw.get_vocab_size(),
        d_model=32,
        d_ff=64,
        d_kv=16,
        num_layers=2,
        num_heads=2,
        pad_token_id=0,
        eos_token_id=1,
        decoder_start_token_id=0,
    )
    T5ForConditionalGeneration(config).save_pretrained(folder)
    tokenizer.save_pretrained(folder)
    return folder


def test_tiny_t5_trains_and_generates_constrained(tmp_path: Path) -> None:
    base = _tiny_t5(tmp_path / "tiny-t5")
    settings = dataclasses.replace(SETTINGS, base_model=str(base))
    backend = HfSeq2SeqBackend()
    result = backend.train(TRAIN, VAL, settings, tmp_path / "model")
    assert result.history[-1].train_loss < result.history[0].train_loss
    assert 0 < result.trainable_parameters < result.total_parameters
    assert (tmp_path / "model" / "adapter" / "adapter_model.safetensors").is_file()
    model = backend.load(tmp_path / "model")
    prompts = [ex.prompt for ex in VAL]
    tags = TagSequence(syn.TAGS)
    for temperature in (0.0, 1.0):
        for out in model.generate(prompts, constraint=tags, temperature=temperature, seed=1):
            assert out and all(tag in syn.TAGS for tag in out.split(", ")), out
    answers = model.generate(prompts[:3], constraint=OneOf(["1.0", "0.5", "0.0"]))
    assert all(a in {"1.0", "0.5", "0.0"} for a in answers)
    model.save(tmp_path / "copy")
    again = backend.load(tmp_path / "copy")
    assert again.generate(prompts, constraint=tags) == model.generate(prompts, constraint=tags)
    assert len(model.generate(prompts[:2], constraint=None)) == 2
    # score(): the per-target loss of the evaluation report, the same as the model's own loss of one example
    targets = [ex.target for ex in VAL]
    losses = model.score(prompts, targets)
    assert len(losses) == len(prompts) and all(loss > 0 for loss in losses) and model.score([], []) == []
    model.model.eval()  # no dropout, as inside score()
    alone = model.model(**model.tokenize(prompts[:1]), labels=model.labels(targets[:1])).loss
    assert losses[0] == pytest.approx(float(alone), rel=1e-4)


def test_missing_weights_error_names_every_place(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("HF_HUB_CACHE", str(tmp_path / "hub-cache"))
    monkeypatch.setenv("HF_HUB_OFFLINE", "1")
    settings = dataclasses.replace(SETTINGS, base_model="google/flan-t5-base")
    with pytest.raises(ModelNotFoundError) as info:
        HfSeq2SeqBackend().train(TRAIN, VAL, settings, tmp_path / "model")
    message = str(info.value)
    assert "\n" not in message
    assert "google/flan-t5-base" in message and str(tmp_path / "hub-cache") in message
    assert "HF_HOME" in message and "~/.cache/huggingface/hub" in message
    assert str(Path("google/flan-t5-base").resolve()) in message
