"""The embedded default backend, trained for a few steps on a tiny dataset."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import pytest

from mmframework.planner.backend import OneOf, PlannerModel, TagSequence, TrainResult, TrainSettings
from mmframework.planner.errors import ModelNotFoundError
from tests.planner import synthetic as syn

torch = pytest.importorskip("torch")

from mmframework.planner.minilm_seq2seq import MiniLMSeq2SeqBackend  # noqa: E402

CASES = tuple(c for c in syn.CASES if c.request in {"gate", "surface", "survey"})
TRAIN = syn.examples(8, hard=False, seed=1, cases=CASES)
VAL = syn.examples(2, hard=False, seed=2, cases=CASES)
SETTINGS = TrainSettings(
    epochs=3,
    frozen_encoder_epochs=2,
    context_oversampling=1,
    learning_rate=2e-3,
    warmup_steps=2,
    early_stopping_patience=0,
    output_tags=syn.TAGS,
    seed=42,  # the seed these figures were written with
)


@pytest.fixture(scope="module")
def trained(tmp_path_factory: pytest.TempPathFactory) -> tuple[TrainResult, Path, list[tuple[int, int]]]:
    out = tmp_path_factory.mktemp("minilm") / "model"
    calls: list[tuple[int, int]] = []
    result = MiniLMSeq2SeqBackend().train(
        TRAIN, VAL, SETTINGS, out, progress=lambda s, t, loss, eta: calls.append((s, t))
    )
    return result, out, calls


def test_loss_falls_and_progress_is_reported(
    trained: tuple[TrainResult, Path, list[tuple[int, int]]],
) -> None:
    result, out, calls = trained
    losses = [h.train_loss for h in result.history]
    assert len(losses) == 3 and losses[-1] < losses[0]
    assert result.trainable_parameters < result.total_parameters
    assert calls and calls[-1][0] == calls[-1][1] == result.history[-1].steps
    assert (out / "adapter.safetensors").is_file() and (out / "decoder.safetensors").is_file()
    assert not list(out.parent.glob("*.partial")) and not list(out.parent.glob(".*tmp*"))
    assert not list(out.rglob("*.bin")) and not list(out.rglob("*.pt"))


def test_constrained_decoding_emits_only_declared_tags(
    trained: tuple[TrainResult, Path, list[tuple[int, int]]],
) -> None:
    model = MiniLMSeq2SeqBackend().load(trained[1])
    assert isinstance(model, PlannerModel)
    prompts = [ex.prompt for ex in VAL] + ["Command: blorp zork quux", ""]
    tags = ("pass through", "surface", "find yellow buoy")
    for temperature in (0.0, 1.5):
        outs = model.generate(prompts, constraint=TagSequence(tags), temperature=temperature, seed=0)
        assert len(outs) == len(prompts)
        for out in outs:
            assert out and all(tag in tags for tag in out.split(", ")), out
    answers = model.generate(prompts[:3], constraint=OneOf(["1.0", "0.5", "0.0"]))
    assert all(a in {"1.0", "0.5", "0.0"} for a in answers)
    assert model.generate(prompts[:2], constraint=OneOf(["0.5"])) == ["0.5", "0.5"]
    free = model.generate(prompts[:2], constraint=None)
    assert all(isinstance(f, str) for f in free)


def test_save_load_roundtrip_gives_identical_generations(
    trained: tuple[TrainResult, Path, list[tuple[int, int]]], tmp_path: Path
) -> None:
    backend = MiniLMSeq2SeqBackend()
    first = backend.load(trained[1])
    first.save(tmp_path / "copy")
    second = backend.load(tmp_path / "copy")
    prompts = [ex.prompt for ex in VAL]
    for constraint in (TagSequence(syn.TAGS), None):
        assert first.generate(prompts, constraint=constraint) == second.generate(prompts, constraint=constraint)
    sample = {"constraint": TagSequence(syn.TAGS), "temperature": 1.0, "seed": 7}
    assert first.generate(prompts, **sample) == second.generate(prompts, **sample)  # type: ignore[arg-type]


def test_a_kept_epoch_ends_the_run_there_on_the_full_schedule(
    trained: tuple[TrainResult, Path, list[tuple[int, int]]], tmp_path: Path
) -> None:
    calls: list[tuple[int, int]] = []
    kept = MiniLMSeq2SeqBackend().train(
        TRAIN,
        VAL,
        dataclasses.replace(SETTINGS, keep_epoch=2),
        tmp_path / "kept",
        progress=lambda s, t, loss, eta: calls.append((s, t)),
    )
    full = trained[0].history
    assert [h.epoch for h in kept.history] == [1, 2] and kept.best_epoch == 2 and not kept.stopped_early
    # The learning rate still decays over all 3 epochs: epoch 2 trains exactly as in the 3-epoch run.
    assert [h.train_loss for h in kept.history] == [h.train_loss for h in full[:2]]
    assert calls[-1] == (full[1].steps, full[1].steps)
    assert (tmp_path / "kept" / "adapter.safetensors").is_file() and not (tmp_path / "kept.partial").exists()


RESUME_SETTINGS = dataclasses.replace(SETTINGS, epochs=2, frozen_encoder_epochs=1)


def interrupt_after_first_epoch(out: Path) -> None:
    """Train ``RESUME_SETTINGS`` into ``out`` and stop it with Ctrl-C once the first epoch is done."""
    first_epoch_steps = math.ceil(math.ceil(len(TRAIN) / 8) / 2)

    def interrupt(step: int, total: int, loss: float, eta: float) -> None:
        if step > first_epoch_steps:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        MiniLMSeq2SeqBackend().train(TRAIN, VAL, RESUME_SETTINGS, out, progress=interrupt)


def test_interrupt_leaves_no_model_and_resume_finishes(tmp_path: Path) -> None:
    out = tmp_path / "model"
    interrupt_after_first_epoch(out)
    assert not out.exists()
    assert (tmp_path / "model.partial" / "last" / "state.json").is_file()
    result = MiniLMSeq2SeqBackend().train(TRAIN, VAL, RESUME_SETTINGS, out, resume=True)
    assert [h.epoch for h in result.history] == [1, 2]
    assert out.is_dir() and not (tmp_path / "model.partial").exists()


def test_a_resumed_run_ends_with_the_weights_of_an_uninterrupted_one(tmp_path: Path) -> None:
    from safetensors.torch import load_file

    backend = MiniLMSeq2SeqBackend()
    straight = backend.train(TRAIN, VAL, RESUME_SETTINGS, tmp_path / "straight")
    interrupt_after_first_epoch(tmp_path / "resumed")
    resumed = backend.train(TRAIN, VAL, RESUME_SETTINGS, tmp_path / "resumed", resume=True)
    assert [h.train_loss for h in resumed.history] == [h.train_loss for h in straight.history]
    for name in ("adapter.safetensors", "decoder.safetensors"):
        a, b = load_file(str(tmp_path / "straight" / name)), load_file(str(tmp_path / "resumed" / name))
        assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a), name


def test_missing_model_folder_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(ModelNotFoundError, match=r"planner\.json"):
        MiniLMSeq2SeqBackend().load(tmp_path)
    settings = dataclasses.replace(SETTINGS, base_model=str(tmp_path / "nope"))
    with pytest.raises(ModelNotFoundError, match="nope"):
        MiniLMSeq2SeqBackend().train(TRAIN, VAL, settings, tmp_path / "m")


def test_validation_caches_give_the_same_memory_and_plans(
    trained: tuple[TrainResult, Path, list[tuple[int, int]]],
) -> None:
    from mmframework.planner.minilm_seq2seq import _MiniLMJob

    model = MiniLMSeq2SeqBackend().load(trained[1])
    prompts = [ex.prompt for ex in VAL]
    direct_memory, direct_mask = model.encode(prompts)
    direct_plans = model.generate(prompts, constraint=TagSequence(syn.TAGS))
    job = _MiniLMJob(model)
    assert job.cache_encoder(VAL)
    for cached in (False, True):
        memory, mask = job._encode_cached(prompts, cached=cached)
        assert torch.equal(mask, direct_mask)
        real = mask.bool()  # padded positions are never attended to
        assert torch.allclose(memory[real], direct_memory[real], atol=1e-5)
        assert job.planner(cached=cached).generate(prompts, constraint=TagSequence(syn.TAGS)) == direct_plans


def test_summary_slot_pools_exactly_the_command_tokens(
    trained: tuple[TrainResult, Path, list[tuple[int, int]]],
) -> None:
    model = MiniLMSeq2SeqBackend().load(trained[1])
    assert model.summary_token
    prompts = ["Current knowledge: 1 yellow buoy found\nCommand: cross the gate now\nPlan:", "no command line"]
    enc = model.tokenize(prompts)
    pooled = [model.tokenizer.decode(enc["input_ids"][i][enc["summary_mask"][i].bool()]) for i in range(len(prompts))]
    assert pooled[0] == "cross the gate now"
    assert pooled[1] == "[CLS] no command line [SEP]"  # no command: every real token
    memory, mask = model.encode(prompts)
    assert memory.shape[1] == enc["input_ids"].shape[1] + 2 and bool(mask[:, :2].all())  # summary, request


def test_request_head_learns_the_request_groups_of_its_training_commands(
    trained: tuple[TrainResult, Path, list[tuple[int, int]]],
) -> None:
    model = MiniLMSeq2SeqBackend().load(trained[1])
    assert model.config["requests"] == sorted({c.request for c in CASES})
    labelled = [ex for ex in TRAIN if ex.request is not None]
    assert labelled and all(ex.prompt_type == "classic" for ex in labelled)
    enc = model.tokenize([ex.prompt for ex in labelled])
    with torch.no_grad():
        states = model.net.encode(enc["input_ids"], enc["attention_mask"])
        guesses = model.net.request_logits(model.net.command_summary(states, enc["summary_mask"])).argmax(-1)
    names = [model.config["requests"][i] for i in guesses.tolist()]
    hits = sum(name == ex.request for name, ex in zip(names, labelled, strict=True))
    assert hits / len(labelled) >= 0.8, (hits, len(labelled))


def test_score_is_the_teacher_forced_loss_and_prefers_the_trained_target(
    trained: tuple[TrainResult, Path, list[tuple[int, int]]],
) -> None:
    model = MiniLMSeq2SeqBackend().load(trained[1])
    examples = [ex for ex in TRAIN if ex.target != "surface"][:4]
    prompts = [ex.prompt for ex in examples]
    right = model.score(prompts, [ex.target for ex in examples])
    wrong = model.score(prompts, ["surface"] * len(examples))
    assert len(right) == len(examples) and all(r >= 0.0 for r in right)
    assert sum(right) < sum(wrong)
    # one example alone scores the same as inside a padded batch
    assert model.score(prompts[:1], [examples[0].target])[0] == pytest.approx(right[0], rel=1e-4, abs=1e-5)


def test_hidden_command_tokens_reach_the_decoder_only_through_the_slots(
    trained: tuple[TrainResult, Path, list[tuple[int, int]]],
) -> None:
    model = MiniLMSeq2SeqBackend().load(trained[1])
    prompts = ["Current knowledge: 1 yellow buoy found\nCommand: cross the gate now\nPlan:", "no command line"]
    enc = model.tokenize(prompts)
    visible_memory, visible = model.encode(prompts)
    model.net.hide_command_tokens = True
    hidden_memory, hidden = model.encode(prompts)
    assert torch.equal(hidden_memory, visible_memory)  # same states, fewer of them attended to
    command = enc["summary_mask"][0].bool()
    assert bool(visible[0, 2:][command].all()) and not bool(hidden[0, 2:][command].any())
    assert torch.equal(hidden[0, 2:][~command], visible[0, 2:][~command])  # the context stays visible
    assert torch.equal(hidden[1], visible[1])  # no command line: nothing is hidden
    assert bool(hidden[:, :2].all())


def test_request_forcing_gives_labelled_training_examples_their_own_request(
    trained: tuple[TrainResult, Path, list[tuple[int, int]]],
) -> None:
    model = MiniLMSeq2SeqBackend().load(trained[1])
    net = model.net
    assert net.request_embed is not None
    prompts = ["Current knowledge: 1 yellow buoy found\nCommand: cross the gate now\nPlan:", "Command: surface\nPlan:"]
    enc = model.tokenize(prompts)
    with torch.no_grad():
        states = net.encode(enc["input_ids"], enc["attention_mask"])
        chosen = net.request_logits(net.command_summary(states, enc["summary_mask"])).argmax(-1)
        other = (int(chosen[0]) + 1) % net.request_embed.shape[0]  # a request the head did not choose
        labels = torch.tensor([other, -100])
        free, _ = net.with_summary(states, enc["attention_mask"], enc["summary_mask"], labels)
        net.request_forcing = True
        forced, _ = net.with_summary(states, enc["attention_mask"], enc["summary_mask"], labels)
    assert torch.allclose(forced[0, 1], net.request_embed[other])
    assert not torch.allclose(free[0, 1], net.request_embed[other], atol=1e-3)
    assert torch.equal(forced[1], free[1])  # no label: the head's own choice


def test_validation_scores_plans_apart_from_self_reflection_answers(
    trained: tuple[TrainResult, Path, list[tuple[int, int]]],
) -> None:
    from accelerate import Accelerator

    from mmframework.planner.backend import TrainExample
    from mmframework.planner.minilm_seq2seq import _MiniLMJob
    from mmframework.planner.training_loop import evaluate

    model = MiniLMSeq2SeqBackend().load(trained[1])
    plans = list(VAL)
    answers = [TrainExample(f"{ex.prompt}\nCertainty?", "1.0", ex.batch_id, "reflection") for ex in VAL]
    planned = model.generate([ex.prompt for ex in plans], constraint=TagSequence(syn.TAGS))
    answered = model.generate([ex.prompt for ex in answers], constraint=OneOf(SETTINGS.answer_options))
    plans_right = sum(out == ex.target for out, ex in zip(planned, plans, strict=True))
    answers_right = sum(out == "1.0" for out in answered)
    scores = evaluate(_MiniLMJob(model), Accelerator(cpu=True), [*plans, *answers], SETTINGS)
    assert scores.plan_accuracy == pytest.approx(plans_right / len(plans))
    assert scores.sequence_accuracy == pytest.approx((plans_right + answers_right) / (2 * len(plans)))
    assert evaluate(_MiniLMJob(model), Accelerator(cpu=True), answers, SETTINGS).plan_accuracy is None
    assert all(h.plan_accuracy is not None and 0 <= h.plan_accuracy <= 1 for h in trained[0].history)


def test_the_run_time_planner_computes_the_peft_models_numbers(
    trained: tuple[TrainResult, Path, list[tuple[int, int]]],
) -> None:
    """The run-time load (own BERT, LoRA merged by hand, tokenizers) against peft's merged model, bit for bit."""
    from mmframework.planner.gemm import default_gemm
    from mmframework.planner.minilm_seq2seq import load_reference_planner

    reference = load_reference_planner(trained[1])
    runtime = MiniLMSeq2SeqBackend().load(trained[1])
    assert type(runtime.net.encoder).__name__ == "BertEncoder" and type(reference.net.encoder).__name__ != "BertEncoder"
    prompts = [ex.prompt for ex in VAL] + ["Command: surface", "Current knowledge: 2 buoys found\nCommand: x" * 40]
    with default_gemm():  # torch's own products: the same numbers as transformers' layers
        for batch in (prompts, prompts[:1], prompts[-2:]):
            expected, expected_mask = reference.encode(batch)
            got, got_mask = runtime.encode(batch)
            assert torch.equal(got_mask, expected_mask) and torch.equal(got, expected)
        for constraint in (TagSequence(syn.TAGS), OneOf(["1.0", "0.5", "0.0"]), None):
            assert runtime.generate(prompts, constraint=constraint) == reference.generate(
                prompts, constraint=constraint
            )
        sampled = {"constraint": TagSequence(syn.TAGS), "temperature": 1.0, "seed": 3}
        assert runtime.generate(prompts, **sampled) == reference.generate(prompts, **sampled)  # type: ignore[arg-type]
        targets = [ex.target for ex in VAL] + ["surface", "survey"]
        assert runtime.score(prompts, targets) == reference.score(prompts, targets)
    # oneDNN's products, as a vehicle runs them (encoder and decoder): the same numbers to fp32 rounding
    got, _ = runtime.encode(prompts)
    torch.testing.assert_close(got, reference.encode(prompts)[0], rtol=1e-4, atol=1e-4)
    assert all(layer.fast_products for layer in runtime.net.layers)
    assert runtime.score(prompts, targets) == pytest.approx(reference.score(prompts, targets), rel=1e-4, abs=1e-6)


def test_the_lora_merge_is_pefts_and_changes_only_the_adapted_layers(
    trained: tuple[TrainResult, Path, list[tuple[int, int]]],
) -> None:
    from mmframework.planner.minilm_seq2seq import load_reference_planner

    reference = load_reference_planner(trained[1]).net.encoder.base_model.model.state_dict()  # type: ignore[union-attr]
    runtime = MiniLMSeq2SeqBackend().load(trained[1])
    merged = runtime.net.encoder.state_dict()
    merged_names = {k.replace(".base_layer", "") for k in reference if "lora" not in k}
    assert set(merged) == merged_names
    for name, tensor in reference.items():
        if "lora" not in name:
            assert torch.equal(merged[name.replace(".base_layer", "")], tensor), name
    from mmframework.planner.minilm_planner import base_weights, default_encoder_path

    base = base_weights(default_encoder_path())
    changed = {k for k in merged if not torch.equal(merged[k], base[k])}
    split = runtime.net.split
    assert changed and all(int(k.split(".")[2]) >= split for k in changed)  # LoRA sits in the top layers only
    # the unadapted tensors are the mapped base weights themselves, shared with the novelty encoder
    words = "embeddings.word_embeddings.weight"
    assert merged[words].data_ptr() == base[words].data_ptr()


def test_loading_a_planner_imports_neither_transformers_nor_peft(
    trained: tuple[TrainResult, Path, list[tuple[int, int]]],
) -> None:
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from mmframework.planner.minilm_seq2seq import MiniLMSeq2SeqBackend\n"
        f"model = MiniLMSeq2SeqBackend().load({str(trained[1])!r})\n"
        "from mmframework.planner.backend import TagSequence\n"
        f"print(model.generate(['Command: surface'], constraint=TagSequence({syn.TAGS!r})))\n"
        "from mmframework.confidence.novelty import embed_commands\n"
        "print(embed_commands(['surface now']).shape)\n"
        "print(sorted(m for m in ('transformers', 'peft', 'accelerate') if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.splitlines()[-2:] == ["(1, 384)", "[]"], out
