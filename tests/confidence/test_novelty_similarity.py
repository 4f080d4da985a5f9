"""The novelty similarity: the nearest training command's cosine, computed with torch's product, not numpy's."""

from __future__ import annotations

from typing import Any, ClassVar

import pytest

np = pytest.importorskip("numpy")

from mmframework.confidence.novelty import NoveltyIndex, embed_commands  # noqa: E402

TRAINING = ["cross the gate", "surface now", "find the yellow buoy", "open the valve"]
NEW = ["go through the gate", "come up to the surface", "what is the weather like"]


class _ProductRecorder(np.ndarray):  # type: ignore[type-arg]
    """Vectors that record every numpy ufunc applied to them (``@`` is ``np.matmul``)."""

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
    # numpy's OpenBLAS leaves a worker thread spinning after a product, which took a core from the planner's
    # products (benchmarks/vehicle_footprint.py: a decision 105 -> 60 ms on RAMI without it).
    vectors = NoveltyIndex.build(TRAINING).vectors.view(_ProductRecorder)
    _ProductRecorder.calls.clear()
    similarities = NoveltyIndex(vectors).similarity(NEW)
    assert "matmul" not in _ProductRecorder.calls and "dot" not in _ProductRecorder.calls
    assert len(similarities) == len(NEW)
