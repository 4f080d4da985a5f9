"""The spec -> TrainSettings adapter, the adapter cache and loading (with the lookup backend)."""

from __future__ import annotations

from pathlib import Path

import pytest

from mmframework.dataset import build_dataset
from mmframework.errors import MmfError
from mmframework.plugins import PluginHost, make_host
from mmframework.spec.models import RequestMirror, VehicleSpec
from mmframework.testing.lookup import LookupPlanner
from mmframework.training import (
    TrainOverrides,
    TrainPlan,
    adapter_dir,
    apply_overrides,
    cache_root,
    find_adapter,
    format_params,
    load_planner,
    spec_hash,
    to_train_examples,
    train_settings,
    train_vehicle,
    with_training,
)


def test_train_settings_follow_the_spec(toy_spec: VehicleSpec, host: PluginHost) -> None:
    settings = train_settings(host.vehicle_for(toy_spec))
    training = toy_spec.model.training
    assert (settings.epochs, settings.batch_size, settings.learning_rate) == (
        training.epochs,
        training.batch_size,
        training.learning_rate,
    )
    assert settings.output_tags == tuple(toy_spec.tags)
    assert settings.answer_options == ("1.0", "0.5", "0.0")
    assert settings.lora_r == toy_spec.model.lora.r and settings.target_modules == ()
    assert settings.max_new_tokens == toy_spec.model.generation.max_new_tokens


def test_overrides_change_the_hash(toy_spec: VehicleSpec) -> None:
    small = apply_overrides(toy_spec, TrainOverrides(epochs=1, examples_per_batch=4, dataset_seed=3))
    assert (small.model.training.epochs, small.dataset.examples_per_batch, small.dataset.seed) == (1, 4, 3)
    assert spec_hash(small) != spec_hash(toy_spec)
    reseeded = apply_overrides(toy_spec, TrainOverrides(seed=toy_spec.model.training.seed + 1))
    assert reseeded.model.training.seed == toy_spec.model.training.seed + 1
    assert reseeded.model.training.epochs == toy_spec.model.training.epochs
    assert spec_hash(reseeded) not in {spec_hash(toy_spec), spec_hash(small)}
    assert spec_hash(toy_spec) == spec_hash(toy_spec.model_copy())


def test_a_smaller_batch_override_shrinks_plans_with_their_own_size_alike() -> None:
    # rami_poc: batches of 100, clear memory 15 and skip 300; a test model of 6 per batch keeps the proportions.
    spec = make_host().load_vehicle("rami_poc")
    sizes = {p.id: p.examples for p in spec.dataset.plans if p.examples is not None}
    small = apply_overrides(spec, TrainOverrides(examples_per_batch=6))
    scaled = {p.id: p.examples for p in small.dataset.plans if p.examples is not None}
    assert scaled == {k: max(1, round(v * 6 / spec.dataset.examples_per_batch)) for k, v in sizes.items()}
    assert max(scaled.values()) == 18 and min(scaled.values()) == 1


def test_manager_only_fields_keep_the_model(toy_spec: VehicleSpec) -> None:
    # `confirm` and `confidence.decision` steer the manager, not training: a cached model stays valid.
    first = toy_spec.operations[0].model_copy(update={"confirm": True})
    asking = toy_spec.model_copy(update={"operations": [first, *toy_spec.operations[1:]]})
    fitted = toy_spec.model_copy(update={"confidence": toy_spec.confidence.model_copy(update={"decision": "fitted"})})
    assert spec_hash(asking) == spec_hash(toy_spec) == spec_hash(fitted)


def test_what_never_trains_keeps_the_hash() -> None:
    # Behavior trees, an operation's subtree, the manager's settings but skip_tag, confidence: none trains.
    spec = make_host().load_vehicle("rami_poc")
    first = next(op for op in spec.operations if op.subtree is not None)
    edited = spec.model_dump(mode="json")
    edited["behavior_trees"][first.subtree]["name"] = "edited tree"
    edited["manager"].update(max_replans=0, repeat_check=False)
    edited["confidence"].update(threshold=71.0, n_oc=3)
    assert spec_hash(VehicleSpec.model_validate(edited)) == spec_hash(spec)
    skip_renamed = spec.model_dump(mode="json")
    skip_renamed["manager"]["skip_tag"] = first.tag  # the dataset's skip plans use it
    assert spec_hash(VehicleSpec.model_validate(skip_renamed)) != spec_hash(spec)


def test_a_field_at_its_default_is_not_hashed(toy_spec: VehicleSpec) -> None:
    # Written out at its default, a field hashes as if absent: a field added later keeps older models.
    explicit = toy_spec.model_dump(mode="json")
    explicit["model"]["training"]["group_by_length"] = False
    explicit["dataset"]["mirrors"] = []
    assert spec_hash(VehicleSpec.model_validate(explicit)) == spec_hash(toy_spec)
    mirror = RequestMirror(words={"go": "come"}, requests={"gate": "up"})
    mirrored = toy_spec.model_copy(update={"dataset": toy_spec.dataset.model_copy(update={"mirrors": [mirror]})})
    assert spec_hash(mirrored) != spec_hash(toy_spec)
    assert spec_hash(with_training(toy_spec, group_by_length=True)) != spec_hash(toy_spec)


def test_cache_root_and_folder_name(toy_spec: VehicleSpec, monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setenv("MMF_CACHE_DIR", str(tmp_path))
    assert cache_root() == tmp_path
    folder = adapter_dir(toy_spec, "abc")
    assert folder.parent == tmp_path and folder.name.startswith("toy_gate-") and len(folder.name) == 9 + 12
    assert adapter_dir(toy_spec, "abd") != folder
    monkeypatch.delenv("MMF_CACHE_DIR")
    assert cache_root() == Path.home() / ".cache" / "mmframework" / "adapters"


def test_format_params() -> None:
    assert format_params(5_900_000, 248_000_000) == "5.9 M of 248 M (2.38%)"
    assert format_params(1_500, 0) == "1.5 k of 0 (0.00%)"


def test_train_is_a_noop_when_the_model_exists(toy_spec: VehicleSpec, host: PluginHost, tmp_path: Path) -> None:
    first = train_vehicle(host.vehicle_for(toy_spec), root=tmp_path)
    assert first.trained and (first.adapter_dir / "metadata.json").is_file()
    assert first.metadata["dataset_hash"] and first.metadata["spec_hash"] == spec_hash(toy_spec)
    again = train_vehicle(host.vehicle_for(toy_spec), root=tmp_path)
    assert not again.trained and again.adapter_dir == first.adapter_dir
    forced = train_vehicle(host.vehicle_for(toy_spec), root=tmp_path, force=True)
    assert forced.trained


def test_load_planner_finds_exact_then_overridden_models(
    toy_spec: VehicleSpec, host: PluginHost, tmp_path: Path
) -> None:
    with pytest.raises(MmfError, match=r"no trained model for 'toy_gate'.*run `mmf train toy_gate`"):
        load_planner(host.vehicle_for(toy_spec), root=tmp_path)
    small = train_vehicle(host.vehicle_for(toy_spec), root=tmp_path, overrides=TrainOverrides(epochs=1))
    assert find_adapter(toy_spec, tmp_path) == small.adapter_dir
    exact = train_vehicle(host.vehicle_for(toy_spec), root=tmp_path)
    assert find_adapter(toy_spec, tmp_path) == exact.adapter_dir
    assert isinstance(load_planner(host.vehicle_for(toy_spec), root=tmp_path), LookupPlanner)


def test_folder_without_metadata_is_not_a_model(toy_spec: VehicleSpec, host: PluginHost, tmp_path: Path) -> None:
    outcome = train_vehicle(host.vehicle_for(toy_spec), root=tmp_path)
    (outcome.adapter_dir / "metadata.json").unlink()
    assert find_adapter(toy_spec, tmp_path) is None
    assert train_vehicle(host.vehicle_for(toy_spec), root=tmp_path).trained


def test_tuning_confidence_keeps_the_model_but_training_settings_do_not(
    toy_spec: VehicleSpec, host: PluginHost, tmp_path: Path
) -> None:
    first = train_vehicle(host.vehicle_for(toy_spec), root=tmp_path)
    tuned = toy_spec.model_copy(
        update={"confidence": toy_spec.confidence.model_copy(update={"threshold": 80.0, "oc_temperature": 1.3})}
    )
    assert spec_hash(tuned) == spec_hash(toy_spec)
    again = train_vehicle(host.vehicle_for(tuned), root=tmp_path)
    assert not again.trained and again.adapter_dir == first.adapter_dir
    retuned = with_training(toy_spec, learning_rate=1e-3)
    assert spec_hash(retuned) != spec_hash(toy_spec)


def test_examples_carry_the_request_of_their_batch_except_clarifications(
    toy_spec: VehicleSpec, host: PluginHost
) -> None:
    from mmframework.dataset import build_dataset
    from mmframework.training import to_train_examples

    data = build_dataset(host.vehicle_for(toy_spec))
    request_of = {plan.id: plan.request for plan in toy_spec.dataset.plans}
    examples = to_train_examples(data.train, toy_spec)
    kinds = {ex.prompt_type for ex in examples}
    assert {"classic", "clarification"} <= kinds
    for ex in examples:
        expected = None if ex.prompt_type == "clarification" else request_of.get(ex.batch_id)
        assert ex.request == expected, ex
    assert any(ex.request is not None for ex in examples)
    assert all(ex.request is None for ex in to_train_examples(data.train))  # no spec, no labels


def test_backend_options_reach_the_backend_and_unknown_ones_are_a_clear_error(
    toy_spec: VehicleSpec, host: PluginHost
) -> None:
    from mmframework.training import backend_for

    options = {"hide_command_tokens": True, "decoder_layers": 3}
    model = toy_spec.model.model_copy(update={"backend": "minilm-seq2seq", "backend_options": options})
    backend = backend_for(host.vehicle_for(toy_spec.model_copy(update={"model": model})))
    assert backend.hide_command_tokens and backend.decoder["layers"] == 3  # type: ignore[attr-defined]
    assert spec_hash(toy_spec.model_copy(update={"model": model})) != spec_hash(
        toy_spec.model_copy(update={"model": model.model_copy(update={"backend_options": {}})})
    )
    wrong = toy_spec.model.model_copy(update={"backend_options": {"decoder_floors": 3}})
    with pytest.raises(MmfError, match=r"model\.backend_options: lookup does not take \['decoder_floors'\]"):
        backend_for(host.vehicle_for(toy_spec.model_copy(update={"model": wrong})))


def with_refit(spec: VehicleSpec) -> VehicleSpec:
    return with_training(spec, refit_with_validation=True)


def test_refit_trains_once_on_validation_too_and_keeps_the_last_epoch(
    toy_spec: VehicleSpec, host: PluginHost, tmp_path: Path
) -> None:
    refit_spec = with_refit(toy_spec)
    assert spec_hash(toy_spec) != spec_hash(refit_spec)
    plans: list[TrainPlan] = []
    refit = train_vehicle(host.vehicle_for(refit_spec), root=tmp_path, on_start=plans.append)
    assert refit.trained and len(plans) == 1  # one run: no usual run chooses an epoch first
    epochs = refit_spec.model.training.epochs
    assert plans[0].settings.keep_epoch == epochs == refit.metadata["best_epoch"]
    data = build_dataset(host.vehicle_for(toy_spec))
    assert refit.metadata["refit"] == {"kept_epoch": epochs, "validation_examples": len(data.val)}
    # Nothing is held out to validate on: the validation examples train.
    assert refit.metadata["examples"] == {"train": len(data.train) + len(data.val), "val": 0, "test": len(data.test)}
    # The lookup model memorises what it trains on: the refit has seen the validation prompts.
    usual = train_vehicle(host.vehicle_for(toy_spec), root=tmp_path)
    answers = train_settings(host.vehicle_for(toy_spec)).answer_options  # the lookup model does not memorise these
    val_prompts = {ex.prompt for ex in to_train_examples(data.val, toy_spec) if ex.target not in answers}
    assert val_prompts <= set(load_planner(host.vehicle_for(refit_spec), root=tmp_path).plans)  # type: ignore[attr-defined]
    assert not val_prompts <= set(load_planner(host.vehicle_for(toy_spec), root=tmp_path).plans)  # type: ignore[attr-defined]
    assert usual.adapter_dir != refit.adapter_dir
    assert not train_vehicle(host.vehicle_for(refit_spec), root=tmp_path).trained
