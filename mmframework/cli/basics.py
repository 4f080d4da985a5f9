"""Commands about plugins and specs: plugins, validate, schema, new-vehicle."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from mmframework.errors import MmfError

from .app import app, echo, host


@app.command("plugins")
def plugins_command() -> None:
    """List loaded plugins: name, version, vehicles and hooks implemented."""
    h = host()
    vehicles = h.vehicles()
    echo(f"{'plugin':<16} {'version':<9} {'vehicles':<20} hooks")
    for name in h.plugin_names():
        own = [v for v, owner in vehicles.owners.items() if owner == name]
        echo(f"{name:<16} {h.version_of(name):<9} {', '.join(own) or '-':<20} {', '.join(h.hooks_of(name))}")
    for failure in h.failures:
        echo(f"{failure.name:<16} {'FAILED':<9} {'-':<20} {failure.error}")


@app.command("validate")
def validate_command(
    target: Annotated[str, typer.Argument(help="A spec YAML file, or a registered vehicle or plugin name.")],
) -> None:
    """Validate a vehicle spec: types, unknown keys, cross-references and templates."""
    h = host()
    names = [target]
    if Path(target).is_symlink() and not Path(target).exists():
        from mmframework.fileio import input_problem

        raise MmfError(f"{target}: {input_problem(Path(target), 'spec file')}")  # a loop or a dangling link
    if not Path(target).exists() and target not in h.vehicles().items:
        owned = [v for v, owner in h.vehicles().owners.items() if owner == target]
        if not owned:
            known = ", ".join(sorted(h.vehicles().items)) or "none"
            raise MmfError(f"{target!r} is neither a spec file nor a vehicle or plugin (vehicles: {known})")
        names = owned
    for name in names:
        spec = h.load_vehicle(name)
        echo(
            f"{h.spec_path(name)}: ok ({spec.vehicle.name}: {len(spec.operations)} operations, "
            f"{len(spec.behavior_trees)} subtrees, {len(spec.memory)} memory fields, "
            f"{len(spec.dataset.plans)} dataset plans)"
        )


@app.command("schema")
def schema_command(
    out: Annotated[Path, typer.Option(help="Where to write the JSON schema.")] = Path("schemas/vehicle.schema.json"),
    check: Annotated[bool, typer.Option("--check", help="Fail if the file is stale instead of writing.")] = False,
) -> None:
    """Write the JSON schema of the vehicle spec and, beside it, of its dataset files (editors check YAML with them)."""
    from mmframework.fileio import check_output, read_input_text
    from mmframework.spec.schema import DATASET_FILE_SCHEMA, dataset_file_schema_text, schema_text

    if not check:
        check_output(out, "schema")  # before naming a file beside it: `--out ""` has no folder to be beside
    elif not out.name:
        raise MmfError(f"{str(out)!r}: not a file name")
    texts = {out: schema_text(), out.with_name(DATASET_FILE_SCHEMA): dataset_file_schema_text()}
    if check:
        for path, text in texts.items():
            current = read_input_text(path, "schema file") if path.exists() else ""
            if current != text:
                raise MmfError(f"{path} is stale: run `make schemas`")
        echo(", ".join(f"{path}" for path in texts) + ": up to date")
        return
    from mmframework.fileio import write_text_atomic

    for path in texts:
        check_output(path, "schema")
    for path, text in texts.items():
        write_text_atomic(path, text)
    echo("wrote " + ", ".join(str(path) for path in texts))


@app.command("new-vehicle")
def new_vehicle_command(
    name: Annotated[str, typer.Argument(help="Vehicle name (lowercase letters, digits, _).")],
    directory: Annotated[Path, typer.Option("--dir", help="Parent folder of the new plugin.")] = Path("."),
    force: Annotated[
        bool,
        typer.Option(
            help="Replace a folder an earlier new-vehicle wrote (one holding other files, or files you edited, is "
            "refused)."
        ),
    ] = False,
    force_overwrite_edits: Annotated[
        bool,
        typer.Option(
            "--force-overwrite-edits", help="As --force, and also replace the files you edited since new-vehicle."
        ),
    ] = False,
) -> None:
    """Scaffold a ready vehicle plugin package: spec, behaviour leaf, pyproject and a passing test."""
    from mmframework.scaffold import scaffold_vehicle

    h = host()
    taken = {*h.vehicles().items, *h.plugin_names()}
    target = scaffold_vehicle(name, directory, force=force, taken=taken, overwrite_edits=force_overwrite_edits)
    echo(f"created {target}")
    echo(f"next: mmf --plugins-dir {directory} validate {name}")
