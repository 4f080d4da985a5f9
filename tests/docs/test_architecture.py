"""The dependency direction of docs/architecture.md, checked on the real imports with ``ast``.

Every top-level unit of ``mmframework`` (a subpackage or a module) has a layer; a unit may import only units of
lower layers, whether at module level or lazily inside a function. Imports under ``if TYPE_CHECKING:`` are
annotations only and are not counted there. The online pipeline (bt, manager) and the offline one (dataset,
training, evaluation) never import each other, not even for annotations. The framework never imports a plugin.
"""

from __future__ import annotations

import ast
import re
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "mmframework"
ARCHITECTURE_MD = ROOT / "docs" / "architecture.md"

# The layers of docs/architecture.md ("Dependency direction"), lowest first.
LAYERS: list[set[str]] = [
    {"errors"},
    {"text"},
    {"resources", "fileio", "manager_events", "__init__"},
    {"templating", "spec", "logs", "scene"},
    {"memory", "world"},
    {"prompts", "planner", "hookspecs"},
    {"catalogue", "registration"},
    {"plugins"},
    {"confidence", "store"},
    {"bt", "dataset", "trained", "planning"},
    {"manager", "link", "training", "btcpp"},
    {"evaluation"},
    {"suggest", "docgen", "scaffold", "builtins", "testing", "web"},
    {"cli"},
    {"__main__"},
]
# Imports against the direction that the architecture page names, each with its reason.
# None: the checks that need templates, memory, prompts or plugins live in `catalogue`, which the host calls.
EXCEPTIONS: dict[tuple[str, str], str] = {}
PLUGINS = ("rami_poc", "zeno_ros", "hull_inspector")
# The two pipelines of docs/architecture.md ("One core, two pipelines"): neither imports the other, even for
# annotations; both stand on the core below them.
ONLINE = {"bt", "link", "manager"}
OFFLINE = {"dataset", "training", "evaluation"}


def layer_of(unit: str) -> int:
    for i, layer in enumerate(LAYERS):
        if unit in layer:
            return i
    msg = f"mmframework.{unit} has no layer: add it to docs/architecture.md and to LAYERS in this test"
    raise AssertionError(msg)


def unit_of(path: Path) -> str:
    return path.relative_to(PACKAGE).with_suffix("").parts[0]


def _type_checking_block(node: ast.AST) -> bool:
    return isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test)


def imported_modules(path: Path, *, annotations: bool = False) -> Iterator[str]:
    """Absolute names of the modules a file imports, outside ``if TYPE_CHECKING:`` blocks unless ``annotations``."""
    package = ["mmframework", *path.relative_to(PACKAGE).parent.parts]
    if path.name == "__init__.py":
        package = ["mmframework", *path.relative_to(PACKAGE).parent.parts]

    def walk(node: ast.AST) -> Iterator[ast.AST]:
        for child in ast.iter_child_nodes(node):
            if _type_checking_block(child) and not annotations:
                continue
            yield child
            yield from walk(child)

    for node in walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            yield from (a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - (node.level - 1)]
                yield ".".join([*base, node.module] if node.module else base)
            elif node.module == "mmframework":
                yield from (f"mmframework.{a.name}" for a in node.names)
            elif node.module:
                yield node.module


def edges(*, annotations: bool = False) -> set[tuple[str, str, str]]:
    """(importing unit, imported unit, file) for every framework-internal import across units."""
    found = set()
    for path in PACKAGE.rglob("*.py"):
        source = unit_of(path)
        for module in imported_modules(path, annotations=annotations):
            parts = module.split(".")
            if parts[0] != "mmframework" or len(parts) < 2:
                continue
            target = parts[1]
            if not (PACKAGE / target).is_dir() and not (PACKAGE / f"{target}.py").is_file():
                continue  # `from mmframework import hookimpl`: a name of the package itself
            if target != source:
                found.add((source, target, str(path.relative_to(ROOT))))
    return found


def test_every_unit_has_a_layer() -> None:
    units = {p.stem for p in PACKAGE.glob("*.py")} | {
        p.name for p in PACKAGE.iterdir() if (p / "__init__.py").is_file()
    }
    for unit in units:
        layer_of(unit)


def test_imports_point_down_the_layers() -> None:
    upward = sorted(
        f"{file}: {source} (layer {layer_of(source)}) imports {target} (layer {layer_of(target)})"
        for source, target, file in edges()
        if layer_of(target) >= layer_of(source) and (source, target) not in EXCEPTIONS
    )
    assert not upward, "imports against the documented direction:\n" + "\n".join(upward)


def test_exceptions_are_real_and_documented() -> None:
    pairs = {(s, t) for s, t, _ in edges()}
    text = ARCHITECTURE_MD.read_text(encoding="utf-8")
    for source, target in EXCEPTIONS:
        assert (source, target) in pairs, f"{source} no longer imports {target}: drop the exception"
        assert re.search(rf"`{source}`[^\n]*`{target}`", text), f"architecture.md does not mention {source} -> {target}"


@pytest.mark.parametrize("layer", range(len(LAYERS)))
def test_the_page_lists_every_layer(layer: int) -> None:
    text = ARCHITECTURE_MD.read_text(encoding="utf-8")
    rows = [line for line in text.splitlines() if line.startswith(f"| {layer} |")]
    assert rows, f"architecture.md has no row for layer {layer}"
    listed = set(re.findall(r"`([a-z_]+)`", rows[0]))
    assert listed == LAYERS[layer], f"layer {layer}: page lists {sorted(listed)}, the test {sorted(LAYERS[layer])}"


def test_the_framework_never_imports_a_plugin() -> None:
    for path in PACKAGE.rglob("*.py"):
        for module in imported_modules(path):
            assert module.split(".")[0] not in PLUGINS, f"{path} imports the plugin {module}"


def test_online_never_imports_offline_nor_offline_online() -> None:
    crossing = sorted(
        f"{file}: {source} imports {target}"
        for source, target, file in edges(annotations=True)
        if (source in ONLINE and target in OFFLINE) or (source in OFFLINE and target in ONLINE)
    )
    assert not crossing, "the online and offline pipelines reach into each other:\n" + "\n".join(crossing)


def test_the_pipelines_are_the_ones_the_page_names() -> None:
    text = ARCHITECTURE_MD.read_text(encoding="utf-8")
    for name, units in (("online", ONLINE), ("offline", OFFLINE)):
        rows = [line for line in text.splitlines() if line.startswith(f"| {name} |")]
        assert rows, f"architecture.md has no row for the {name} pipeline"
        assert set(re.findall(r"`([a-z_]+)`", rows[0])) == units, f"{name}: page and test disagree"
