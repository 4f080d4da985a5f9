"""Every name a spec gives the plugins resolves at load time, with the spec's file, line and field."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from mmframework.errors import SpecError
from mmframework.plugins import make_host

BASE = Path(__file__).resolve().parents[1] / "spec" / "valid_base.yaml"


def _load(tmp_path: Path, extra: str = "", replace: tuple[str, str] = ("", "")) -> None:
    path = tmp_path / "vehicle.yaml"
    text = BASE.read_text(encoding="utf-8")
    if replace[0]:
        assert replace[0] in text
        text = text.replace(*replace)
    path.write_text(text + extra, encoding="utf-8")
    make_host(entry_points=False).load_vehicle(str(path))


@pytest.mark.parametrize(
    ("extra", "replace", "message"),
    [
        ("", ("core.succeed", "rami.teleport"), r":14: behavior_trees\.go\.children\.0\.behaviour: unknown behaviour"),
        (
            "",
            ("{type: behaviour, behaviour: core.succeed}", "{type: behaviour, behaviour: core.wait, params: {x: 1}}"),
            r"children\.0\.params\.x: unknown parameter 'x' of behaviour 'core\.wait'",
        ),
        ("model:\n  backend: nope\n", ("", ""), r":40: model\.backend: unknown model backend 'nope'"),
        (
            "model:\n  backend_options: {decoder_layrs: 3}\n",
            ("", ""),
            r"model\.backend_options: minilm-seq2seq takes no option 'decoder_layrs'",
        ),
        (
            "model:\n  backend_options: {decoder_layers: '3'}\n",
            ("", ""),
            r"model\.backend_options: decoder_layers: Input should be a valid integer \(got '3'\)",
        ),
        (
            "model:\n  backend: hf-seq2seq\n  backend_options: {decoder_layers: 3}\n",
            ("", ""),
            r"unknown option 'decoder_layers' of backend 'hf-seq2seq' \(known: none registered\)",
        ),
        ("confidence:\n  paraphraser: magic\n", ("", ""), r":40: confidence\.paraphraser: unknown paraphraser 'magic'"),
        ("manager:\n  skip_tag: nothing\n", ("", ""), r":40: manager\.skip_tag: skip tag 'nothing' is not"),
        ("manager:\n  repeat_check_tags: [go, fly]\n", ("", ""), r":40: manager\.repeat_check_tags\.1: unknown tag"),
    ],
)
def test_unresolved_names_fail_at_load(tmp_path: Path, extra: str, replace: tuple[str, str], message: str) -> None:
    where = r"vehicle\.yaml" if message.startswith(":") else r"vehicle\.yaml:\d+: .*"
    with pytest.raises(SpecError, match=where + message):
        _load(tmp_path, extra, replace)


def test_resolved_names_load(tmp_path: Path) -> None:
    _load(tmp_path, "model:\n  backend_options: {decoder_layers: 3, lora_top_layers: null}\n")


def test_a_registered_spec_may_not_claim_another_plugins_vehicle_name(tmp_path: Path) -> None:
    spec = tmp_path / "vehicle.yaml"
    spec.write_text(BASE.read_text().replace("name: demo", "name: rami_poc", 1), encoding="utf-8")
    plugins = tmp_path / "plugins"
    plugins.mkdir()
    (plugins / "impostor.py").write_text(
        "import mmframework\n\n\n@mmframework.hookimpl\ndef mmf_register_vehicles(register):\n"
        f"    register('impostor', {str(spec)!r})\n"
    )
    host = make_host(plugins)
    with pytest.raises(SpecError, match=r"vehicle\.name: vehicle name 'rami_poc' is taken by the installed vehicle"):
        host.load_vehicle("impostor")
    host.load_vehicle(str(spec))  # the same file given by path is a variant of rami_poc, as a refit spec is


def test_plan_tags_resolve_against_a_plugins_operations_source(tmp_path: Path) -> None:
    zeno = Path(__file__).resolve().parents[2] / "plugins" / "zeno_ros" / "src" / "zeno_ros"
    shutil.copy(zeno / "vehicle.yaml", tmp_path / "vehicle.yaml")
    shutil.copytree(zeno / "data", tmp_path / "data")
    plans = tmp_path / "data" / "plans.yaml"
    text = plans.read_text(encoding="utf-8")
    assert "    plan: [NE quadrant survey]\n" in text
    plans.write_text(text.replace("    plan: [NE quadrant survey]\n", "    plan: [NE quadrant survy]\n", 1))
    spec = tmp_path / "vehicle.yaml"
    with pytest.raises(
        SpecError,
        match=r"data/plans\.yaml:\d+: dataset\.plans\.0\.plan\.0: unknown tag 'NE quadrant survy'.*zeno_ros\.missions",
    ):
        make_host().load_vehicle(str(spec))
