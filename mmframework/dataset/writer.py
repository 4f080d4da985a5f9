"""Writing a dataset folder atomically: all four files appear together, or none does."""

from __future__ import annotations

import json
from pathlib import Path

from mmframework.errors import DatasetError
from mmframework.fileio import write_owned_folder

from .builder import SPLITS, Dataset
from .records import to_jsonl

DATASET_FILES = ("train.jsonl", "val.jsonl", "test.jsonl", "stats.json")
OWNER = "build-dataset"


def write_dataset(dataset: Dataset, out_dir: Path | str) -> Path:
    """Write ``train.jsonl``, ``val.jsonl``, ``test.jsonl`` and ``stats.json`` into ``out_dir``.

    The files are written into a temporary folder beside ``out_dir`` and renamed into place, so a
    crash leaves either the previous folder or the new one. Only a missing or empty folder, or one an
    earlier ``write_dataset`` wrote (its ``.mmf-manifest.json`` lists every file in it), is replaced.

    Args:
        dataset: the built dataset.
        out_dir: the folder to create or replace.

    Returns:
        ``out_dir`` as a path.

    Raises:
        DatasetError: ``out_dir`` is not a folder this function wrote, or cannot be written.
    """
    out = Path(out_dir)

    def write(folder: Path) -> None:
        for name in SPLITS:
            (folder / f"{name}.jsonl").write_text(to_jsonl(dataset.split(name)), encoding="utf-8")
        stats = json.dumps(dataset.stats.to_dict(), indent=2, sort_keys=True, ensure_ascii=False) + "\n"
        (folder / "stats.json").write_text(stats, encoding="utf-8")

    write_owned_folder(out, OWNER, write, error=DatasetError)
    return out
