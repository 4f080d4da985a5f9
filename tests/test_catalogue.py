"""The vehicle catalogue: one ``Vehicle`` per loaded vehicle, its operations merged once, its hooks on its plugin."""

from __future__ import annotations

import ast
import shutil
import textwrap
from pathlib import Path

import pytest

from mmframework.catalogue import Vehicle
from mmframework.cli import main
from mmframework.plugins import make_host

ROOT = Path(__file__).resolve().parents[1]
PROBE_SPEC = ROOT / "tests" / "docs" / "probe_vehicle.yaml"

# Two vehicle plugins, each with its own vehicle; both answer every per-vehicle hook and record each call.
_PLUGIN = """
from pathlib import Path

import mmframework
from mmframework.spec.models import Operation

CALLS = []
NAME = "{name}"


@mmframework.hookimpl
def mmf_register_vehicles(register):
    register(NAME, Path(__file__).with_name(NAME + ".yaml"))


@mmframework.hookimpl
def mmf_make_world(spec, scenario, seed):
    CALLS.append(("mmf_make_world", spec.vehicle.name))
    return NAME + " world"


@mmframework.hookimpl
def mmf_describe_scene(spec, world):
    CALLS.append(("mmf_describe_scene", spec.vehicle.name))


@mmframework.hookimpl
def mmf_extra_operations(spec):
    CALLS.append(("mmf_extra_operations", spec.vehicle.name))
    return [
        Operation(tag="ping", description="the spec has it already", subtree="ping"),
        Operation(tag=NAME + " extra", description="only " + NAME + " has it", subtree="ping"),
    ]


@mmframework.hookimpl
def mmf_render_memory_context(spec, memory, command):
    CALLS.append(("mmf_render_memory_context", spec.vehicle.name))


@mmframework.hookimpl
def mmf_run_experiment(vehicle, out, quick, sessions, adapter):
    CALLS.append(("mmf_run_experiment", vehicle))
    return out / NAME


@mmframework.hookimpl
def mmf_ingest_logs(path, vehicle):
    CALLS.append(("mmf_ingest_logs", vehicle))
    return NAME
"""


@pytest.fixture
def plugins_dir(tmp_path: Path) -> Path:
    folder = tmp_path / "plugins"
    folder.mkdir()
    for name in ("alpha", "beta"):
        (folder / f"{name}_plugin.py").write_text(_PLUGIN.format(name=name), encoding="utf-8")
        spec = PROBE_SPEC.read_text(encoding="utf-8").replace("name: probe_vehicle", f"name: {name}")
        # The probe's backend and paraphraser are the probe plugin's: here the built-ins'.
        spec = spec.replace("backend: probe-lookup", "backend: minilm-seq2seq")
        spec = spec.replace("paraphraser: probe-echo", "paraphraser: lexical")
        spec = spec.replace("behaviour: probe.ping", "behaviour: core.succeed")
        (folder / f"{name}.yaml").write_text(spec, encoding="utf-8")
    return folder


def test_per_vehicle_hooks_reach_only_the_plugin_that_registered_the_vehicle(plugins_dir: Path, tmp_path: Path) -> None:
    host = make_host(plugins_dir, entry_points=False)
    alpha, beta = host.pm.get_plugin("alpha_plugin"), host.pm.get_plugin("beta_plugin")
    vehicle = host.vehicle("alpha")
    assert vehicle.owner == "alpha_plugin"
    assert vehicle.make_world(None, 0) == "alpha world"
    vehicle.describe_scene("alpha world")  # type: ignore[arg-type]
    vehicle.render_memory_context(None, "go")  # type: ignore[arg-type]
    assert vehicle.tags() == ("ping", "skip", "alpha extra")
    assert host.run_experiment("alpha", tmp_path, quick=True) == tmp_path / "alpha"
    assert host.ingest_logs(tmp_path / "run.bag", "alpha") == "alpha"
    assert beta.CALLS == []
    assert {hook for hook, _ in alpha.CALLS} == {
        "mmf_make_world",
        "mmf_describe_scene",
        "mmf_extra_operations",
        "mmf_render_memory_context",
        "mmf_run_experiment",
        "mmf_ingest_logs",
    }
    assert {name for _, name in alpha.CALLS} == {"alpha"}


def test_a_spec_no_plugin_registered_gets_the_hooks_of_plugins_without_a_vehicle(
    plugins_dir: Path, tmp_path: Path
) -> None:
    # A spec file under a name no plugin holds belongs to no vehicle plugin: neither alpha nor beta answers.
    stray = tmp_path / "stray.yaml"
    stray.write_text((plugins_dir / "alpha.yaml").read_text().replace("name: alpha", "name: stray"))
    host = make_host(plugins_dir, entry_points=False)
    vehicle = host.vehicle(str(stray))
    assert vehicle.owner is None
    assert vehicle.make_world(None, 0) is None and vehicle.tags() == ("ping", "skip")
    # A spec file with a registered vehicle's name is a variant of that vehicle: its plugin answers.
    variant = tmp_path / "variant.yaml"
    shutil.copy(plugins_dir / "beta.yaml", variant)
    assert host.vehicle(str(variant)).make_world(None, 0) == "beta world"
    assert host.pm.get_plugin("alpha_plugin").CALLS == []


def test_the_operations_are_merged_once_and_asked_of_the_plugin_at_every_call(plugins_dir: Path) -> None:
    host = make_host(plugins_dir, entry_points=False)
    vehicle = host.vehicle("beta")
    calls = host.pm.get_plugin("beta_plugin").CALLS
    before = len(calls)
    tags = [op.tag for op in vehicle.operations()]
    assert tags == ["ping", "skip", "beta extra"]  # the plugin's "ping" duplicates the spec's: kept once
    vehicle.operations()
    assert len(calls) == before + 2  # live: a plugin reading a missions file sees every call
    constraint = vehicle.constraint(True)
    assert constraint is not None and constraint.tags == vehicle.tags()  # type: ignore[union-attr]
    assert vehicle.skip_tag == "skip"


def test_a_bare_spec_is_a_vehicle_without_plugins() -> None:
    from mmframework.spec import load_spec

    vehicle = Vehicle.of(load_spec(PROBE_SPEC))
    assert not vehicle.has_plugins and vehicle.owner is None
    assert vehicle.tags() == ("ping", "skip") and vehicle.make_world(None, 0) is None


def test_mmf_tree_lists_a_tag_given_twice_once(plugins_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--plugins-dir", str(plugins_dir), "tree", "alpha"]) == 0
    assert "# ping (runs: ping, alpha extra)" in capsys.readouterr().out


# ----------------------------------------------------------------------------------------- the shape of the code

PLUGIN_SOURCES = [
    *ROOT.glob("plugins/*/src/*/plugin.py"),
    *ROOT.glob("examples/*/src/*/plugin.py"),
    ROOT / "mmframework" / "templates" / "new_vehicle" / "src" / "__name__" / "plugin.py.j2",
]


@pytest.mark.parametrize("path", PLUGIN_SOURCES, ids=lambda p: str(p.relative_to(ROOT)))
def test_no_plugin_compares_a_vehicle_name(path: Path) -> None:
    tree = ast.parse(path.read_text(encoding="utf-8").replace("{{ name }}", "name"))
    compared = [
        ast.unparse(node)
        for node in ast.walk(tree)
        if isinstance(node, ast.Compare) and "vehicle" in ast.unparse(node).lower()
    ]
    assert not compared, f"{path.name} filters by vehicle name: {compared}"


def spec_and_host_signatures() -> list[str]:
    """Functions in mmframework/ with a parameter annotated ``VehicleSpec`` and one annotated ``PluginHost``."""
    found = []
    for path in sorted((ROOT / "mmframework").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                args = [*node.args.posonlyargs, *node.args.args, *node.args.kwonlyargs]
                annotations = [ast.unparse(a.annotation) for a in args if a.annotation is not None]
                if any("VehicleSpec" in a for a in annotations) and any("PluginHost" in a for a in annotations):
                    found.append(f"{path.relative_to(ROOT)}:{node.lineno} {node.name}")
    return found


# The target was 10; training, evaluation and the CLI helpers now take a Vehicle, so none is left.
SIGNATURE_LIMIT = 0


def test_few_functions_take_a_spec_and_a_host() -> None:
    found = spec_and_host_signatures()
    assert len(found) <= SIGNATURE_LIMIT, "take a catalogue Vehicle instead:\n" + "\n".join(found)


def test_the_registration_helper_registers_spec_and_leaves(tmp_path: Path) -> None:
    package = tmp_path / "helped"
    package.mkdir()
    (package / "vehicle.yaml").write_text(PROBE_SPEC.read_text(encoding="utf-8"), encoding="utf-8")
    (package / "leaves.py").write_text(
        textwrap.dedent(
            """
            def register(register):
                register("probe.ping", object)
            """
        ),
        encoding="utf-8",
    )
    (package / "__init__.py").write_text(
        textwrap.dedent(
            """
            from mmframework.registration import vehicle_plugin

            mmf_register_vehicles, mmf_register_behaviours = vehicle_plugin(
                "helped", package="helped", behaviours="helped.leaves:register"
            )
            """
        ),
        encoding="utf-8",
    )
    host = make_host(tmp_path, entry_points=False)
    assert host.vehicles().items["helped"] == package / "vehicle.yaml"
    assert host.behaviours().owners["probe.ping"] == "helped"
