"""The novelty similarity: the nearest training command's cosine, computed with torch's product, not numpy's."""

from __future__ import annotations

from pathlib import Path
from typing import Any, ClassVar

import numpy as np
import pytest

from mmframework.confidence.novelty import NoveltyIndex, embed_commands

TRAINING = ["cross the gate", "surface now", "find the yellow buoy", "open the valve"]
NEW = ["go through the gate", "come up to the surface", "what is the weather like"]


class _ProductRecorder(np.ndarray):
    """Vectors that record the numpy ufuncs applied to them: ``@`` is ``np.matmul`` (``np.dot`` is no ufunc)."""

    calls: ClassVar[list[str]] = []

    def __array_ufunc__(self, ufunc: Any, method: str, *inputs: Any, **kwargs: Any) -> Any:
        _ProductRecorder.calls.append(ufunc.__name__)
        plain = [x.view(np.ndarray) if isinstance(x, _ProductRecorder) else x for x in inputs]
        return getattr(ufunc, method)(*plain, **kwargs)


def test_similarity_is_the_cosine_of_the_nearest_training_command() -> None:
    index = NoveltyIndex.build(TRAINING)
    queries = embed_commands(NEW).astype(np.float64)
    expected = (queries @ index.vectors.astype(np.float64).T).max(axis=1)
    found = index.similarity(NEW)
    assert found == pytest.approx(expected.tolist(), abs=1e-6)
    assert index.similarity(TRAINING) == pytest.approx([1.0] * len(TRAINING), abs=1e-6)
    # the nearest is a real neighbour: the gate command is nearer the gate than the weather question is
    assert found[0] > found[2]


def test_similarity_runs_no_numpy_product_on_the_stored_vectors() -> None:
    # OpenBLAS's spinning workers would take a core from the planner's torch threads (cli.keep_cores_for_torch).
    vectors = NoveltyIndex.build(TRAINING).vectors.view(_ProductRecorder)
    _ProductRecorder.calls.clear()
    similarities = NoveltyIndex(vectors).similarity(NEW)
    assert "matmul" not in _ProductRecorder.calls
    assert len(similarities) == len(NEW)


def test_the_stored_index_gives_the_similarities_of_the_one_just_built(tmp_path: Path) -> None:
    # The manager reads the float16 vectors memory-mapped (the second load): widened, they give the same neighbours.
    built = NoveltyIndex.build(TRAINING)
    built.save(tmp_path)
    NoveltyIndex.load(tmp_path)  # reads the archive and writes the file the next load maps
    mapped = NoveltyIndex.load(tmp_path)
    assert mapped is not None and isinstance(mapped.vectors, np.memmap)
    assert mapped.similarity(NEW) == pytest.approx(built.similarity(NEW), abs=2e-3)
