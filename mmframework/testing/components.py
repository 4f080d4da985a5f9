"""Tests that need a component outside Python (ROS, a browser, graphviz, fixture files): skip, or fail in CI.

A developer without the component gets a skip that says how to install it; under ``CI=true`` the same test
fails, since CI must run everything (``make setup`` installs the components where it can).
"""

from __future__ import annotations

import os
from typing import NoReturn

import pytest


def missing_component(reason: str, *, install: str) -> NoReturn:
    """Skip the test, naming ``reason`` and how to ``install`` what is missing; under ``CI=true`` fail instead."""
    if os.environ.get("CI") == "true":
        pytest.fail(f"{reason}; CI=true needs it ({install})")
    pytest.skip(f"{reason} ({install})")
