"""Real end-to-end training of the default backend (minutes; ``-m slow``)."""

from __future__ import annotations

from pathlib import Path

import pytest

from mmframework.planner.backend import TagSequence, TrainSettings
from tests.planner import synthetic as syn

pytest.importorskip("torch")

from mmframework.planner.minilm_seq2seq import MiniLMSeq2SeqBackend

# three plans of one request: only the context tells them apart
CASES = tuple(c for c in syn.CASES if c.request == "gate")


@pytest.mark.slow
def test_default_backend_learns_context_dependent_plans(tmp_path: Path) -> None:
    train = syn.examples(40, hard=False, seed=5, cases=CASES)
    val = syn.examples(6, hard=False, seed=6, cases=CASES)
    # unseen phrasings; classic prompts only (synthetic clarifications swap the command)
    test = [ex for ex in syn.examples(10, hard=True, seed=7, cases=CASES) if ex.prompt_type == "classic"]
    settings = TrainSettings(epochs=5, frozen_encoder_epochs=3, output_tags=syn.TAGS, warmup_steps=10, seed=42)
    result = MiniLMSeq2SeqBackend().train(train, val, settings, tmp_path / "model")
    assert result.history[-1].train_loss < result.history[0].train_loss
    model = MiniLMSeq2SeqBackend().load(tmp_path / "model")
    outs = model.generate([ex.prompt for ex in test], constraint=TagSequence(syn.TAGS))
    accuracy = sum(o == ex.target for o, ex in zip(outs, test, strict=True)) / len(test)
    assert accuracy >= 0.6  # chance is 1/3; measured 0.7 including clarifications
