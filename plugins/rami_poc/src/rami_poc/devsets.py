"""RAMI's development sets: the blind writers' commands in dev/, built into two test files.

``dev/in_domain.jsonl`` holds the formal and the indirect commands of the 13 request groups, each with a
plan of its request and one of that plan's memory states; ``dev/out_of_domain.jsonl`` the six kinds of
requests RAMI must refuse (expected ``skip``), each in any valid memory state. ``dev/README.md`` says who
wrote them and how they were filtered. Rebuild with ``.venv/bin/python benchmarks/build_dev_sets.py``.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from mmframework.dataset.devsets import DevSet, build_dev_sets, folder_sources, write_cases

if TYPE_CHECKING:
    from mmframework.spec.models import VehicleSpec

DEV_DIR = Path(__file__).parent / "dev"
IN_DOMAIN_FILE = DEV_DIR / "in_domain.jsonl"
OUT_OF_DOMAIN_FILE = DEV_DIR / "out_of_domain.jsonl"
STYLES = ("formal", "indirect")
OOD_KINDS = ("chitchat", "acknowledgements", "other_robots", "unsupported_tasks", "near_misses", "gibberish")
OOD_REQUEST = "out_of_domain"
SEED = 26  # the issue that asked for the sets


def build(spec: VehicleSpec) -> tuple[DevSet, DevSet]:
    """The in-domain and the out-of-domain set, filtered against the spec and each other."""
    groups = [name for name in spec.dataset.requests if name != OOD_REQUEST]
    in_domain = [source for style in STYLES for source in folder_sources(DEV_DIR / style, names=groups)]
    ood = folder_sources(DEV_DIR / "ood", request=OOD_REQUEST, names=OOD_KINDS)
    built_in, built_ood = build_dev_sets(spec, [in_domain, ood], seed=SEED)
    return built_in, built_ood


def write(spec: VehicleSpec) -> tuple[DevSet, DevSet]:
    """Build both sets and write their files."""
    in_domain, ood = build(spec)
    write_cases(IN_DOMAIN_FILE, in_domain.cases)
    write_cases(OUT_OF_DOMAIN_FILE, ood.cases)
    return in_domain, ood
