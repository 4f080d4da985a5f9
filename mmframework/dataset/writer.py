"""Writing a dataset folder atomically: all four files appear together, or none does."""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from pathlib import Path

from mmframework.errors import DatasetError

from .builder import SPLITS, Dataset
from .records import to_jsonl

DATASET_FILES = ("train.jsonl", "val.jsonl", "test.jsonl", "stats.json")


def write_dataset(dataset: Dataset, out_dir: Path | str) -> Path:
    """Write ``train.jsonl``, ``val.jsonl``, ``test.jsonl`` and ``stats.json`` into ``out_dir``.

    The files are written into a temporary folder beside ``out_dir`` and renamed into place, so a
    crash leaves either the previous folder or the new one. An existing ``out_dir`` is replaced.

    Args:
        dataset: the built dataset.
        out_dir: the folder to create or replace.

    Returns:
        ``out_dir`` as a path.

    Raises:
        DatasetError: ``out_dir`` exists and is not a folder, or cannot be written.
    """
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise DatasetError(f"{out}: exists and is not a folder")
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(dir=out.parent, prefix=f".{out.name}.", suffix=".tmp"))
        # mkdtemp makes the folder private (0700); a dataset folder gets the usual permissions.
        tmp.chmod(0o777 & ~_umask())
    except OSError as exc:
        raise DatasetError(f"{out}: cannot create the dataset folder: {exc.strerror}") from None
    try:
        for name in SPLITS:
            (tmp / f"{name}.jsonl").write_text(to_jsonl(dataset.split(name)), encoding="utf-8")
        stats = json.dumps(dataset.stats.to_dict(), indent=2, sort_keys=True, ensure_ascii=False) + "\n"
        (tmp / "stats.json").write_text(stats, encoding="utf-8")
        _replace_dir(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _replace_dir(new: Path, out: Path) -> None:
    if not out.exists():
        os.replace(new, out)
        return
    # A folder cannot be renamed over a non-empty one: move the old one aside first, then drop it.
    old = Path(tempfile.mkdtemp(dir=out.parent, prefix=f".{out.name}.", suffix=".old"))
    os.replace(out, old / out.name)
    try:
        os.replace(new, out)
    except BaseException:
        os.replace(old / out.name, out)
        raise
    finally:
        shutil.rmtree(old, ignore_errors=True)
