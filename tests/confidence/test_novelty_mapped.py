"""The stored novelty index is memory-mapped on the next start, with the archive's very values."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

np = pytest.importorskip("numpy")

from mmframework.confidence.novelty import MAPPED_FILE, NOVELTY_FILE, NoveltyIndex  # noqa: E402


def _index(seed: int) -> NoveltyIndex:
    rng = np.random.default_rng(seed)
    vectors = rng.normal(size=(50, 384)).astype(np.float32)
    return NoveltyIndex(vectors / np.linalg.norm(vectors, axis=1, keepdims=True))


def test_the_second_load_maps_the_vectors_the_first_one_read(tmp_path: Path) -> None:
    _index(0).save(tmp_path)
    first = NoveltyIndex.load(tmp_path)
    assert first is not None and not isinstance(first.vectors, np.memmap)
    assert (tmp_path / MAPPED_FILE).is_file()
    second = NoveltyIndex.load(tmp_path)
    assert second is not None and isinstance(second.vectors, np.memmap)
    assert np.array_equal(second.vectors, first.vectors) and second.vectors.dtype == np.float16
    queries = _index(1).vectors[:5]
    assert np.array_equal(queries @ second.vectors.T.astype(np.float32), queries @ first.vectors.T.astype(np.float32))


def test_a_rebuilt_archive_wins_over_an_older_mapped_file(tmp_path: Path) -> None:
    _index(0).save(tmp_path)
    assert NoveltyIndex.load(tmp_path) is not None  # writes the mapped file
    _index(2).save(tmp_path)
    mapped = tmp_path / MAPPED_FILE
    stamp = (tmp_path / NOVELTY_FILE).stat().st_mtime
    os.utime(mapped, (stamp - 10, stamp - 10))
    reloaded = NoveltyIndex.load(tmp_path)
    assert reloaded is not None and not isinstance(reloaded.vectors, np.memmap)
    assert np.array_equal(reloaded.vectors, _index(2).vectors.astype(np.float16))


def test_a_broken_mapped_file_falls_back_to_the_archive(tmp_path: Path) -> None:
    _index(0).save(tmp_path)
    (tmp_path / MAPPED_FILE).write_bytes(b"not an array")
    loaded = NoveltyIndex.load(tmp_path)
    assert loaded is not None and np.array_equal(loaded.vectors, _index(0).vectors.astype(np.float16))


def test_a_folder_where_the_mapped_file_cannot_be_written_still_loads(tmp_path: Path) -> None:
    _index(0).save(tmp_path)
    (tmp_path / MAPPED_FILE).mkdir()  # unwritable as a file, even for root
    loaded = NoveltyIndex.load(tmp_path)
    assert loaded is not None and np.array_equal(loaded.vectors, _index(0).vectors.astype(np.float16))
    assert (tmp_path / MAPPED_FILE).is_dir()
