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


DEFAULT_CACHE = Path.home() / ".cache" / "mmframework" / "adapters"
"""Where `mmf train` puts the vehicles' default models when MMF_CACHE_DIR is not set."""


@pytest.fixture(scope="session")
def model_cache(tmp_path_factory: pytest.TempPathFactory) -> object:
    """``model_cache(vehicle)``: a cache folder holding a trained model of the vehicle's current spec.

    The default cache when it has one (a developer's trained default model, only read), else a small model
    (1 epoch, 6 examples per batch) trained once per session into a temporary cache.
    """
    from mmframework.cli import main
    from mmframework.plugins import make_host
    from mmframework.store import find_adapter

    trained: dict[str, Path] = {}

    def find(vehicle: str) -> Path:
        if vehicle in trained:
            return trained[vehicle]
        spec = make_host().load_vehicle(vehicle)
        if find_adapter(spec, DEFAULT_CACHE) is not None:
            trained[vehicle] = DEFAULT_CACHE
            return DEFAULT_CACHE
        cache = tmp_path_factory.mktemp(f"{vehicle}-cache")
        before = os.environ.get("MMF_CACHE_DIR")
        os.environ["MMF_CACHE_DIR"] = str(cache)
        try:
            assert main(["train", vehicle, "--epochs", "1", "--examples-per-batch", "6"]) == 0
        finally:
            if before is None:
                os.environ.pop("MMF_CACHE_DIR", None)
            else:
                os.environ["MMF_CACHE_DIR"] = before
        trained[vehicle] = cache
        return cache

    return find
