"""Zeno's out-of-domain development set: the blind writer's requests in dev/ood, built into a test file.

``hard_dev_ood.jsonl``, beside ``hard_dev.jsonl`` (whose 339 cases stay as they are), holds six kinds of
requests Zeno must refuse (expected ``skip``), each in one of the skip plan's session states; the filter
also drops any equal to a hard_dev command. ``dev/README.md`` says who wrote them and how they were
filtered. Rebuild with ``.venv/bin/python benchmarks/build_dev_sets.py``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING

from mmframework.dataset.devsets import DevSet, DevSource, build_dev_sets, folder_sources, write_cases

if TYPE_CHECKING:
    from mmframework.spec.models import VehicleSpec

PACKAGE_DIR = Path(__file__).parent
DEV_DIR = PACKAGE_DIR / "dev"
HARD_DEV_FILE = PACKAGE_DIR / "hard_dev.jsonl"
OUT_OF_DOMAIN_FILE = PACKAGE_DIR / "hard_dev_ood.jsonl"
OOD_KINDS = ("chitchat", "acknowledgements", "other_robots", "unsupported_tasks", "near_misses", "gibberish")
OOD_REQUEST = "out_of_domain"
SEED = 26  # the issue that asked for the set


def build(spec: VehicleSpec) -> DevSet:
    """The out-of-domain set, filtered against the spec and the hard development set's commands."""
    hard = [json.loads(line)["command"] for line in HARD_DEV_FILE.read_text(encoding="utf-8").splitlines() if line]
    # hard_dev is built already: as an earlier set its commands only take part in the filter.
    earlier = DevSource(OOD_REQUEST, "hard_dev", tuple(hard))
    ood = folder_sources(DEV_DIR / "ood", request=OOD_REQUEST, names=OOD_KINDS)
    _, built = build_dev_sets(spec, [[earlier], ood], seed=SEED)
    return built


def write(spec: VehicleSpec) -> DevSet:
    """Build the set and write its file."""
    built = build(spec)
    write_cases(OUT_OF_DOMAIN_FILE, built.cases)
    return built
