"""Batching of an epoch: random batches, or with ``group_by_length`` batches of similar prompt length."""

from __future__ import annotations

import random

from mmframework.planner.training_loop import LENGTH_POOL_BATCHES, epoch_batches


def _padding(batches: list[list[int]], lengths: list[int]) -> float:
    padded = sum(len(b) * max(lengths[i] for i in b) for b in batches)
    return 1 - sum(lengths[i] for b in batches for i in b) / padded


def test_grouped_batches_keep_every_example_and_pad_far_less() -> None:
    rng = random.Random(3)
    lengths = [rng.randint(140, 380) for _ in range(2000)]
    order = list(range(len(lengths)))
    rng.shuffle(order)
    plain = epoch_batches(order, 8)
    grouped = epoch_batches(order, 8, lengths)
    assert sorted(i for b in grouped for i in b) == sorted(order)  # a permutation: nothing lost or repeated
    assert [len(b) for b in grouped] == [len(b) for b in plain]
    assert _padding(grouped, lengths) < 0.05 < 0.2 < _padding(plain, lengths)


def test_grouping_stays_within_pools_of_the_shuffled_order() -> None:
    lengths = list(range(1000))
    order = list(range(1000))
    random.Random(0).shuffle(order)
    pool = 4 * LENGTH_POOL_BATCHES
    grouped = [i for b in epoch_batches(order, 4, lengths) for i in b]
    for start in range(0, len(order), pool):
        # Each pool holds the same examples as that stretch of the shuffled order, longest first.
        assert grouped[start : start + pool] == sorted(order[start : start + pool], reverse=True)
