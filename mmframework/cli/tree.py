"""`mmf tree VEHICLE [TAG]`: show a vehicle's behavior trees as ASCII or BT.CPP v4 XML, and write them as dot."""

from __future__ import annotations

import shutil
import subprocess
from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer

from mmframework.errors import MmfError

from .app import app, echo, host


class TreeFormat(StrEnum):
    """How `mmf tree` shows the trees."""

    ascii = "ascii"
    btcpp = "btcpp"


@app.command("tree")
def tree_command(
    vehicle: Annotated[str, typer.Argument(help="Vehicle name or spec path.")],
    tag: Annotated[str | None, typer.Argument(help="Operation tag or subtree name; all subtrees when omitted.")] = None,
    dot: Annotated[Path | None, typer.Option("--dot", help="Also write the tree(s) as graphviz dot (and PNG).")] = None,
    output_format: Annotated[
        TreeFormat,
        typer.Option(
            "--format",
            help="ascii, or btcpp: BehaviorTree.CPP v4 XML, a tree per task tag and subtree with its TreeNodesModel "
            "(docs/btcpp.md).",
        ),
    ] = TreeFormat.ascii,
    output: Annotated[
        Path | None, typer.Option("--output", "-o", help="Write the ascii or XML text to this file instead.")
    ] = None,
) -> None:
    """Print behavior trees: [-] sequence, [o] selector, /_/ parallel, -^- decorator, --> leaf."""
    from mmframework.bt.builder import build_tree
    from mmframework.bt.context import LeafContext
    from mmframework.bt.render import render_ascii, render_dot
    from mmframework.fileio import check_output

    for path, what in ((dot, "dot file"), (output, "output file")):
        if path is not None:
            check_output(path, what)
    h = host()
    entry = h.vehicle(vehicle)
    spec = entry.spec
    operations = entry.operations()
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
    blocks: list[str] = []
    for name in names:
        build_tree(spec, name, registry, context)
        tags = users.get(name)
        head = f"# {name}" + (f" (runs: {', '.join(tags)})" if tags else " (no operation runs it directly)")
        blocks.append(f"{head}\n{render_ascii(spec, name)}")
    if output_format is TreeFormat.btcpp:
        from mmframework.btcpp import export_btcpp

        text = export_btcpp(spec, registry, operations, only=tag)
    else:
        text = "\n".join(blocks)
    if output is None:
        echo(text.rstrip("\n"))
    else:
        from mmframework.fileio import write_text_atomic

        write_text_atomic(output, text)
        echo(f"wrote {output}")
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
