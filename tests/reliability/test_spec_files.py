"""The files a spec reads: only regular files of bounded size, and templates inside the spec's folder or package."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from mmframework.errors import SpecError
from mmframework.spec import load_spec
from mmframework.spec.paths import allowed_roots, contained_file
from mmframework.spec.yaml_guard import MAX_SPEC_BYTES, read_spec_text

BASE = Path(__file__).resolve().parents[1] / "spec" / "valid_base.yaml"


def _spec_with_template(tmp_path: Path, named: str) -> Path:
    tmp_path.mkdir(exist_ok=True)
    spec = tmp_path / "vehicle.yaml"
    spec.write_text(BASE.read_text() + f"prompts:\n  templates:\n    classic: {named!r}\n", encoding="utf-8")
    return spec


@pytest.mark.parametrize("named", ["/etc/passwd", "../../../../etc/hostname", "sub/../../outside.j2"])
def test_template_paths_outside_the_spec_folder_are_refused(tmp_path: Path, named: str) -> None:
    spec = _spec_with_template(tmp_path / "vehicle", named)
    with pytest.raises(SpecError, match=r"vehicle\.yaml:\d+: prompts\.templates\.classic: .*(absolute path|outside)"):
        load_spec(spec)


def test_a_symlink_out_of_the_folder_is_refused(tmp_path: Path) -> None:
    folder = tmp_path / "vehicle"
    folder.mkdir()
    (tmp_path / "secret.txt").write_text("password")
    (folder / "classic.j2").symlink_to(tmp_path / "secret.txt")
    with pytest.raises(SpecError, match="resolves outside"):
        load_spec(_spec_with_template(folder, "classic.j2"))


def test_a_template_in_a_subfolder_is_accepted(tmp_path: Path) -> None:
    (tmp_path / "prompts").mkdir()
    (tmp_path / "prompts" / "classic.j2").write_text("{{ command }}")
    spec = load_spec(_spec_with_template(tmp_path, "prompts/classic.j2"))
    assert spec.prompts.templates.override("classic") == (tmp_path / "prompts" / "classic.j2").resolve()


def test_the_plugin_package_is_an_allowed_root(tmp_path: Path) -> None:
    package = tmp_path / "src" / "pkg"
    (package / "specs").mkdir(parents=True)
    for folder in (package, package / "specs"):
        (folder / "__init__.py").write_text("")
    (package / "templates").mkdir()
    (package / "templates" / "classic.j2").write_text("x")
    assert allowed_roots(package / "specs") == [(package / "specs").resolve(), package.resolve()]
    assert (
        contained_file(package / "specs", "../templates/classic.j2", field="f")
        == (package / "templates" / "classic.j2").resolve()
    )
    with pytest.raises(SpecError, match="outside"):
        contained_file(package / "specs", "../../../x.j2", field="f")


@pytest.mark.parametrize("kind", ["fifo", "device", "folder", "loop", "broken"])
def test_a_spec_that_is_not_a_regular_file_is_one_clear_error(tmp_path: Path, kind: str) -> None:
    path = tmp_path / "vehicle.yaml"
    expected = {
        "fifo": "not a regular file: a FIFO",
        "device": "not a regular file: a character device",
        "folder": "not a regular file: a folder",
        "loop": "cannot read file",
        "broken": "broken symlink",
    }[kind]
    if kind == "fifo":
        os.mkfifo(path)
    elif kind == "device":
        path.symlink_to("/dev/zero")
    elif kind == "folder":
        path.mkdir()
    elif kind == "loop":
        path.symlink_to(path)
    else:
        path.symlink_to(tmp_path / "missing.yaml")
    with pytest.raises(SpecError, match=expected):
        load_spec(path)


def test_a_huge_spec_is_refused_before_parsing(tmp_path: Path) -> None:
    path = tmp_path / "vehicle.yaml"
    with path.open("wb") as handle:
        handle.truncate(MAX_SPEC_BYTES + 1)
    with pytest.raises(SpecError, match="file too large"):
        load_spec(path)


def test_non_utf8_names_the_line(tmp_path: Path) -> None:
    path = tmp_path / "vehicle.yaml"
    path.write_bytes(b"vehicle:\n  name: \xff\n")
    with pytest.raises(SpecError, match=r"vehicle\.yaml:2: not UTF-8"):
        read_spec_text(path, "vehicle.yaml")
