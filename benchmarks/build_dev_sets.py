"""Build the development sets a vehicle's spec names (``data.dev_sets``) from the writers' text files.

Seeded and reproducible: each set with sources is rebuilt and written beside the spec, in spec order, and a
set never repeats a command of an earlier one. RAMI: ``data/dev/{in_domain,out_of_domain}.jsonl`` from
``data/dev/{formal,indirect,ood}/``. Zeno: ``data/dev/hard_dev_ood.jsonl`` from ``data/dev/ood/``
(``hard_dev.jsonl`` has no sources and is kept as written). Prints the kept and dropped counts; the tests of
both plugins fail when a file differs from a rebuild.

    .venv/bin/python benchmarks/build_dev_sets.py [VEHICLE ...]    # default: rami_poc zeno_ros
"""

from __future__ import annotations

import sys
from collections import Counter

from mmframework.dataset.devsets import DevSet, write_spec_dev_sets
from mmframework.plugins import make_host


def summary(name: str, built: DevSet) -> str:
    """One line: cases per expected plan, and the dropped commands."""
    plans = Counter(", ".join(case["expected"]) for case in built.cases)
    dropped = "; ".join(built.dropped) or "none"
    return f"{name}: {len(built.cases)} cases over {len(plans)} plans, dropped {len(built.dropped)} ({dropped})"


def main(vehicles: list[str]) -> None:
    host = make_host()
    for vehicle in vehicles or ["rami_poc", "zeno_ros"]:
        for name, built in write_spec_dev_sets(host.load_vehicle(vehicle)).items():
            print(summary(f"{vehicle} {name}", built))


if __name__ == "__main__":
    main(sys.argv[1:])
