"""Shared helpers for the bag-layer tests."""

from __future__ import annotations

from pathlib import Path

import pytest

# CI runs from a clone with shared/ beside the repository root.
FIXTURE_BAGS = Path(__file__).resolve().parents[2].parent / "shared" / "fixtures" / "bags"


@pytest.fixture
def fixture_bags() -> Path:
    """The folder of real ROS bags recorded by other projects; skip when absent."""
    if not FIXTURE_BAGS.is_dir():
        pytest.skip(reason=f"fixture bags not found at {FIXTURE_BAGS}")
    return FIXTURE_BAGS
