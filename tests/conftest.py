"""Fixtures shared by the whole suite."""

from __future__ import annotations

import os
import signal
from pathlib import Path

import pytest


def pytest_configure(config: pytest.Config) -> None:
    """Give SIGINT back its handler when pytest was started with it ignored.

    A shell without job control starts background jobs with SIGINT ignored, and an ignored signal stays
    ignored across exec: the tests that press Ctrl-C on an mmf process would see it do nothing. A handler
    (unlike SIG_IGN) is reset to the default in the children, so installing Python's own brings Ctrl-C back.
    """
    if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)


@pytest.fixture(scope="session")
def rami_cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A cache with a small, really trained RAMI model (1 epoch, 6 examples per batch), trained once per session.

    The manager's end-to-end test and the web console's browser tests share it.

    ``MMF_TEST_RAMI_CACHE`` names a cache folder to train into and reuse across runs (training is skipped when
    the model there is current), for developers rerunning these tests.
    """
    from mmframework.cli import main

    reused = os.environ.get("MMF_TEST_RAMI_CACHE")
    cache = Path(reused) if reused else tmp_path_factory.mktemp("rami-cache")
    before = os.environ.get("MMF_CACHE_DIR")
    os.environ["MMF_CACHE_DIR"] = str(cache)
    try:
        assert main(["train", "rami_poc", "--epochs", "1", "--examples-per-batch", "6"]) == 0
    finally:
        if before is None:
            os.environ.pop("MMF_CACHE_DIR", None)
        else:
            os.environ["MMF_CACHE_DIR"] = before
    return cache
