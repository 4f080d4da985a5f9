"""Build the training phrasings a vehicle's spec names (``data.phrasings``) from its writers' folders.

Seeded by nothing: the filter is mechanical (``mmframework.dataset.phrasings``). Writes ``data/phrasings.yaml``
beside the spec and prints the kept count per request group and every dropped phrasing with its reason.

    .venv/bin/python benchmarks/build_phrasings.py [VEHICLE ...]    # default: rami_poc zeno_ros
"""

from __future__ import annotations

import sys
from collections import Counter

from mmframework.dataset.phrasings import build_phrasings, write_phrasings
from mmframework.plugins import make_host


def main(vehicles: list[str]) -> None:
    host = make_host()
    for vehicle in vehicles or ["rami_poc", "zeno_ros"]:
        spec = host.load_vehicle(vehicle)
        built = build_phrasings(spec)
        path = write_phrasings(spec, built)
        reasons = Counter(d.reason.split(" '")[0].split(" of ")[0] for d in built.dropped)
        print(f"{vehicle}: kept {built.count} phrasings in {path}; dropped {len(built.dropped)} ({dict(reasons)})")
        for group, texts in built.kept.items():
            print(f"  {group}: {len(texts)}")
        for d in built.dropped:
            print(f"  dropped {d.label}: {d.command!r}: {d.reason}")


if __name__ == "__main__":
    main(sys.argv[1:])
