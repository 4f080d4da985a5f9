"""The plugin host: discovery order, broken plugins, name collisions, misspelled hooks."""

from __future__ import annotations

from pathlib import Path

import pytest

from mmframework.cli import main
from mmframework.errors import MmfError, PluginError
from mmframework.plugins import make_host

VALID = Path(__file__).parent / "spec" / "valid_base.yaml"


def _write(folder: Path, name: str, body: str) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"{name}.py").write_text("import mmframework\n" + body, encoding="utf-8")


def test_bundled_plugins_load_through_entry_points() -> None:
    host = make_host()
    names = host.plugin_names()
    assert names[0] == "builtins"
    assert {"rami_poc", "zeno_ros"} <= set(names)
    assert host.vehicles().owners["rami_poc"] == "rami_poc"
    assert host.version_of("rami_poc") == "0.1.0"
    assert host.failures == []


def test_plugins_dir_loads_local_plugins_after_entry_points(tmp_path: Path) -> None:
    _write(
        tmp_path,
        "local_vehicle",
        f"""
@mmframework.hookimpl
def mmf_register_vehicles(register):
    register("local_demo", {str(VALID)!r})
""",
    )
    host = make_host(tmp_path)
    assert host.plugin_names()[-1] == "local_vehicle"
    assert host.load_vehicle("local_demo").vehicle.name == "demo"


def test_env_var_names_the_plugins_dir(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    _write(tmp_path, "env_plugin", "")
    monkeypatch.setenv("MMF_PLUGINS_DIR", str(tmp_path))
    assert "env_plugin" in make_host().plugin_names()


def test_broken_plugin_is_reported_by_name_and_others_still_work(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    _write(tmp_path, "broken_one", "raise RuntimeError('boom at import')\n")
    host = make_host(tmp_path)
    assert [f.name for f in host.failures] == ["broken_one"]
    assert "boom at import" in host.failures[0].error
    assert "rami_poc" in host.vehicles().items
    assert main(["--plugins-dir", str(tmp_path), "plugins"]) == 0
    out = capsys.readouterr().out
    assert "broken_one" in out and "FAILED" in out and "rami_poc" in out


def test_duplicate_vehicle_names_name_both_plugins(tmp_path: Path) -> None:
    _write(
        tmp_path,
        "copycat",
        f"""
@mmframework.hookimpl
def mmf_register_vehicles(register):
    register("rami_poc", {str(VALID)!r})
""",
    )
    host = make_host(tmp_path)
    with pytest.raises(PluginError, match="'rami_poc' is registered by both 'rami_poc' and 'copycat'"):
        host.vehicles()


def test_misspelled_hookimpl_fails_loudly(tmp_path: Path) -> None:
    _write(
        tmp_path,
        "typo_plugin",
        """
@mmframework.hookimpl
def register_vehicle(register):
    pass
""",
    )
    with pytest.raises(PluginError, match="register_vehicle"):
        make_host(tmp_path)


def test_each_host_is_fresh(tmp_path: Path) -> None:
    _write(tmp_path, "only_here", "")
    assert "only_here" in make_host(tmp_path).plugin_names()
    assert "only_here" not in make_host().plugin_names()


def test_unknown_vehicle_lists_known_ones() -> None:
    with pytest.raises(MmfError, match=r"unknown vehicle 'nope' \(known: .*rami_poc"):
        make_host().load_vehicle("nope")
