"""`mmf tree VEHICLE [TAG]`: show a vehicle's behavior trees as ASCII, and write them as graphviz dot."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path
from typing import Annotated

import typer

from mmframework.errors import MmfError

from .app import app, echo, host


@app.command("tree")
def tree_command(
    vehicle: Annotated[str, typer.Argument(help="Vehicle name or spec path.")],
    tag: Annotated[str | None, typer.Argument(help="Operation tag or subtree name; all subtrees when omitted.")] = None,
    dot: Annotated[Path | None, typer.Option("--dot", help="Also write the tree(s) as graphviz dot (and PNG).")] = None,
) -> None:
    """Print behavior trees: [-] sequence, [o] selector, /_/ parallel, -^- decorator, --> leaf."""
    from mmframework.bt.builder import build_tree
    from mmframework.bt.context import LeafContext
    from mmframework.bt.render import render_ascii, render_dot

    if dot is not None:
        from mmframework.fileio import check_output

        check_output(dot, "dot file")
    h = host()
    spec = h.load_vehicle(vehicle)
    operations = [*spec.operations, *h.extra_operations(spec)]
    users: dict[str, list[str]] = {}
    for op in operations:
        if op.subtree is not None:
            users.setdefault(op.subtree, []).append(op.tag)
    if tag is None:
        names = list(spec.behavior_trees)
    elif tag in spec.behavior_trees:
        names = [tag]
    else:
        chosen = next((o for o in operations if o.tag == tag), None)
        if chosen is None:
            known = ", ".join([*(o.tag for o in operations), *spec.behavior_trees])
            raise MmfError(f"{tag!r} is neither an operation tag nor a subtree of {spec.vehicle.name} (known: {known})")
        if chosen.subtree is None:
            raise MmfError(f"operation {tag!r} has no subtree (subtree: null); the manager handles it itself")
        names = [chosen.subtree]
    if not names:
        echo(f"{spec.vehicle.name} declares no behavior trees")
        return
    # Building checks every leaf against the registered behaviours; no world is needed to build.
    context = LeafContext(memory_defaults={f.name: f.default for f in spec.memory})
    registry = h.behaviours()
    for i, name in enumerate(names):
        build_tree(spec, name, registry, context)
        tags = users.get(name)
        if i:
            echo()
        echo(f"# {name}" + (f" (runs: {', '.join(tags)})" if tags else " (no operation runs it directly)"))
        echo(render_ascii(spec, name).rstrip("\n"))
    if dot is not None:
        _write_dot(dot, render_dot(spec, names))


def _write_dot(path: Path, text: str) -> None:
    from mmframework.fileio import write_text_atomic

    write_text_atomic(path, text)
    binary = shutil.which("dot")
    if binary is None:
        echo(f"wrote {path} (graphviz 'dot' not found: no PNG; install graphviz to render it)")
        return
    png = path.with_suffix(".png")
    done = subprocess.run([binary, "-Tpng", str(path), "-o", str(png)], capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise MmfError(f"dot failed on {path}: {done.stderr.strip() or f'exit code {done.returncode}'}")
    echo(f"wrote {path} and {png}")
