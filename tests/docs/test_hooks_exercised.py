"""Every hook has a test: a local plugin implements it, and the framework really calls it.

The meta-test at the end parses ``hookspecs.py`` and fails when a hook has no implementation anywhere in the
test trees (datasette's "every hook has a test"). The others load ``probe_plugins/mmf_probe.py`` through
``--plugins-dir`` into a fresh host and drive the framework code path that calls each hook.
"""

from __future__ import annotations

import ast
import json
import re
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest

from mmframework.cli import main
from mmframework.plugins import PluginHost, make_host

ROOT = Path(__file__).resolve().parents[2]
PROBE_DIR = Path(__file__).resolve().parent / "probe_plugins"
TEST_TREES = [ROOT / "tests", *ROOT.glob("plugins/*/tests"), *ROOT.glob("examples/*/tests")]


def hook_names() -> list[str]:
    """Hook names, from the ``@hookspec`` functions of ``mmframework/hookspecs.py``."""
    tree = ast.parse((ROOT / "mmframework" / "hookspecs.py").read_text(encoding="utf-8"))
    names = []
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            decorators = [d.func if isinstance(d, ast.Call) else d for d in node.decorator_list]
            if any(isinstance(d, ast.Name) and d.id == "hookspec" for d in decorators):
                names.append(node.name)
    return names


@pytest.fixture
def host() -> PluginHost:
    return make_host(PROBE_DIR, entry_points=False)


def probe(host: PluginHost) -> ModuleType:
    plugin = host.pm.get_plugin("mmf_probe")
    assert isinstance(plugin, ModuleType), [f.error for f in host.failures]
    return plugin


def calls(host: PluginHost, hook: str) -> list[Any]:
    recorded: dict[str, list[Any]] = probe(host).CALLS
    return recorded.get(hook, [])


def test_every_hook_is_implemented_by_some_test_plugin() -> None:
    untested = []
    sources = [p.read_text(encoding="utf-8") for tree in TEST_TREES for p in tree.rglob("*.py")]
    for name in hook_names():
        pattern = re.compile(rf"^\s*def {name}\(", re.MULTILINE)
        if not any(pattern.search(text) for text in sources):
            untested.append(name)
    assert not untested, f"hooks no test plugin implements: {', '.join(untested)}"


def test_the_probe_implements_every_hook(host: PluginHost) -> None:
    assert host.hooks_of("mmf_probe") == sorted(hook_names())


def test_register_vehicles_makes_the_vehicle_loadable(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--plugins-dir", str(PROBE_DIR), "validate", "probe_vehicle"]) == 0
    assert "probe_vehicle: 2 operations, 1 subtrees" in capsys.readouterr().out


def test_register_behaviours_leaf_runs_in_the_executor(host: PluginHost) -> None:
    from mmframework.bt.executor import Executor
    from mmframework.memory import MissionMemory

    spec = host.load_vehicle("probe_vehicle")
    world = host.vehicle_for(spec).make_world(None, 0)
    executor = Executor(host.vehicle_for(spec), world, MissionMemory(spec))
    result = executor.run_task("ping", {})
    assert result.status == "SUCCESS"
    assert world.pings == 1 and executor.memory["pinged"] is True
    assert calls(host, "register_behaviours") == [()]


def test_register_model_backends_backend_trains(host: PluginHost, tmp_path: Path) -> None:
    from mmframework.training import train_vehicle

    outcome = train_vehicle(host.vehicle("probe_vehicle"), root=tmp_path)
    assert outcome.trained and calls(host, "backend.train") == [()]
    assert outcome.adapter_dir.parent == tmp_path


def test_register_paraphrasers_paraphraser_is_made_for_the_spec(host: PluginHost) -> None:
    from mmframework.confidence.paraphrase import make_paraphraser

    paraphraser = make_paraphraser(host.vehicle_for(host.load_vehicle("probe_vehicle")), None)
    assert paraphraser.paraphrase("send a ping", 2, temperature=0.9, seed=1) == ["send a ping"] * 2
    assert calls(host, "paraphraser.made") == [("probe_vehicle",)]


def test_render_memory_context_replaces_the_keyword_filter(host: PluginHost) -> None:
    from mmframework.memory import MissionMemory
    from mmframework.prompts import build_prompt

    spec = host.load_vehicle("probe_vehicle")
    hello = build_prompt(host.vehicle_for(spec), MissionMemory.defaults(spec), "hello, ping it")
    plain = build_prompt(host.vehicle_for(spec), MissionMemory.defaults(spec), "ping it")
    assert "The probe says hello" in hello and "Not pinged yet" not in hello
    assert "Not pinged yet" in plain  # None from the hook: the keyword filter decides
    assert calls(host, "render_memory_context") == [("hello, ping it",), ("ping it",)]


def test_extra_operations_reach_the_prompt_and_the_output_vocabulary(host: PluginHost) -> None:
    from mmframework.prompts import available_operations, output_tags

    spec = host.load_vehicle("probe_vehicle")
    assert available_operations(host.vehicle_for(spec))[-1] == "probe extra"
    assert "probe extra" in output_tags(host.vehicle_for(spec))


def test_build_extra_examples_join_the_training_set(host: PluginHost) -> None:
    from mmframework.dataset import build_dataset

    data = build_dataset(host.vehicle_for(host.load_vehicle("probe_vehicle")), seed=5)
    extra = [r for r in (*data.train, *data.val) if r.command == "ping twice"]
    assert len(extra) == 1 and extra[0].target == "ping, ping"
    assert calls(host, "build_extra_examples") == [(5,)]


def test_make_world_gives_the_manager_its_world(host: PluginHost, tmp_path: Path) -> None:
    from mmframework.manager.session import open_manager

    manager = open_manager(host, "probe_vehicle", session_dir=tmp_path, planner=_StubPlanner(), seed=3)
    try:
        assert type(manager.executor.world).__name__ == "ProbeWorld"
    finally:
        manager.close()
    assert calls(host, "make_world") == [(None, 3)]


def test_observe_manager_event_sees_every_step(host: PluginHost, tmp_path: Path) -> None:
    from mmframework.manager.session import open_manager

    manager = open_manager(host, "probe_vehicle", session_dir=tmp_path, planner=_StubPlanner())
    try:
        outcome = manager.handle("send a ping")
    finally:
        manager.close()
    assert outcome.status == "done"
    kinds = [kind for (kind,) in calls(host, "observe_manager_event")]
    assert kinds == ["command", "plan", "task_start", "task_result"]
    logged = [json.loads(line)["kind"] for line in (tmp_path / "session.jsonl").read_text().splitlines()]
    assert logged == kinds


def test_ingest_logs_answers_mmf_ingest_bag(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bag = tmp_path / "run.bag"
    bag.write_bytes(b"")
    code = main(["--plugins-dir", str(PROBE_DIR), "ingest-bag", str(bag), "--vehicle", "probe_vehicle", "--json"])
    assert code == 0
    data = json.loads(capsys.readouterr().out)
    assert data["path"] == str(bag) and data["notes"] == ["read by the probe plugin"]


def test_run_experiment_returns_the_report(host: PluginHost, tmp_path: Path) -> None:
    report = host.run_experiment("probe_vehicle", tmp_path, quick=True, sessions=2)
    assert report == tmp_path / "probe-report.md" and report.read_text().startswith("# probe")
    host.run_experiment("probe_vehicle", tmp_path, quick=False, adapter=tmp_path / "model")
    assert calls(host, "run_experiment") == [
        ("probe_vehicle", True, 2, None),
        ("probe_vehicle", False, None, tmp_path / "model"),
    ]


def test_describe_scene_is_the_map_send_plots(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from mmframework.scene import Marker

    host = make_host(PROBE_DIR, entry_points=False)
    spec = host.load_vehicle("probe_vehicle")
    world = host.vehicle_for(spec).make_world(None, 0)
    world.pings = 2
    scene = host.vehicle_for(spec).describe_scene(world)
    assert scene is not None and scene.title == "2 pings"
    assert isinstance(scene.shapes[0], Marker) and scene.shapes[0].at == (2.0, 0.0)
    png = tmp_path / "map.png"
    assert main(["--plugins-dir", str(PROBE_DIR), "send", "probe_vehicle", "ping", "--plot", str(png)]) == 0
    assert png.read_bytes().startswith(b"\x89PNG") and f"map written to {png}" in capsys.readouterr().out
    assert ("probe_vehicle",) in calls(host, "describe_scene")


class _StubPlanner:
    """Plans every command as ``ping``, confidently."""

    def plan(self, memory: Any, request: Any, *, score: bool) -> Any:
        from mmframework.planner.plan import Plan
        from mmframework.planning import PlanOutcome

        return PlanOutcome("prompt", Plan(("ping",)), cs=90.0)

    def known_tags(self) -> list[str]:
        return ["ping", "skip"]
