"""Files a spec names may only lie inside the spec's folder or its plugin package.

Otherwise a spec could pull any readable file (``/etc/passwd``, ``../../../etc/hostname``) into a
prompt template and from there into every line of ``train.jsonl``.
"""

from __future__ import annotations

from pathlib import Path

from mmframework.errors import SpecError


def allowed_roots(spec_dir: Path) -> list[Path]:
    """The spec's folder and, when it lies inside a Python package, that package's top folder."""
    spec_dir = spec_dir.resolve()
    roots = [spec_dir]
    top = None
    folder = spec_dir
    while (folder / "__init__.py").is_file():
        top = folder
        if folder.parent == folder:
            break
        folder = folder.parent
    if top is not None and top != spec_dir:
        roots.append(top)
    return roots


def contained_file(spec_dir: Path, named: str, *, field: str) -> Path:
    """The file ``named`` (relative to the spec) resolves to, when it lies under an allowed root.

    Raises:
        SpecError: for an absolute path or one that resolves (symlinks followed) outside the roots.
    """
    if Path(named).is_absolute():
        raise SpecError(
            f"absolute path {_short(named)!r} refused",
            field=field,
            hint="name a file relative to the spec, inside its folder or plugin package",
        )
    try:
        resolved = (spec_dir / named).resolve()
    except (OSError, RuntimeError) as exc:  # a symlink loop
        raise SpecError(f"cannot resolve {_short(named)!r}: {exc}", field=field) from None
    roots = allowed_roots(spec_dir)
    if not any(resolved.is_relative_to(root) for root in roots):
        raise SpecError(
            f"{_short(named)!r} resolves outside {roots[-1]}",
            field=field,
            hint="files a spec names must lie in its folder or its plugin package",
        )
    return resolved


def _short(text: str, limit: int = 200) -> str:
    return text if len(text) <= limit else text[:limit] + "..."
