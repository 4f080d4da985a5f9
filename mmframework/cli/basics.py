"""Commands about plugins and specs: plugins, validate, schema, new-vehicle."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from mmframework.errors import MmfError

from .app import app, echo, host

if TYPE_CHECKING:
    from mmframework.catalogue import Vehicle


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
    link: Annotated[
        Path | None, typer.Option(help="Also check this link file [default: ros_link.yaml beside the spec, if any].")
    ] = None,
) -> None:
    """Validate a vehicle spec: types, unknown keys, cross-references and templates; and its link file, if any.

    A link file (ros_link.yaml) is checked against its message or action definitions (fields and their types)
    and against the spec (every operation has a row in its table, every memory field it fills exists).
    """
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
        vehicle = h.vehicle(name)
        spec = vehicle.spec
        echo(
            f"{vehicle.path}: ok ({spec.vehicle.name}: {len(spec.operations)} operations, "
            f"{len(spec.behavior_trees)} subtrees, {len(spec.memory)} memory fields, "
            f"{len(spec.dataset.plans)} dataset plans)"
        )
        _validate_link(vehicle, link)


def _validate_link(vehicle: Vehicle, given: Path | None) -> None:
    """The link beside the spec (or ``given``), checked against its messages and the spec."""
    from mmframework.link.check import check_link
    from mmframework.link.spec import LINK_FILE, link_path_for, load_link

    assert vehicle.path is not None  # a host's vehicle: loaded from its spec file
    spec = vehicle.spec
    if given is None and not (vehicle.path.parent / LINK_FILE).is_file():
        return
    path = link_path_for(vehicle.path, given)
    link = load_link(path)
    operations = list(vehicle.tags())
    report = check_link(link, operations, [m.name for m in spec.memory], spec.manager.skip_tag)
    echo(f"{path}: ok ({report.summary})")
    for note in report.notes:
        typer.echo(f"note: {note}", err=True)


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
    ros_link: Annotated[
        bool,
        typer.Option(
            "--ros-link",
            help="A vehicle with its own ROS mission interface, YAML only: spec, link file, tags table, msg/ and a "
            "pyproject that ships them, no Python.",
        ),
    ] = False,
) -> None:
    """Scaffold a ready vehicle package: spec, behaviour leaf, pyproject and a passing test (or, with --ros-link,
    a YAML-only vehicle reached over ROS)."""
    from mmframework.scaffold import scaffold_vehicle

    h = host()
    taken = {*h.vehicles().items, *h.plugin_names()}
    target = scaffold_vehicle(
        name, directory, force=force, taken=taken, ros_link=ros_link, overwrite_edits=force_overwrite_edits
    )
    echo(f"created {target}")
    if ros_link:
        folder = target / "src" / name
        echo(f"next: edit {folder / 'ros_link.yaml'} and tags.yaml, then mmf validate {folder / 'vehicle.yaml'}")
    else:
        echo(f"next: mmf --plugins-dir {directory} validate {name}")
