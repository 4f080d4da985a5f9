"""Build the bundled vehicles' development sets from the blind writers' text files (seeded, reproducible).

RAMI: plugins/rami_poc/src/rami_poc/dev/{in_domain,out_of_domain}.jsonl from dev/{formal,indirect,ood}/.
Zeno: plugins/zeno_ros/src/zeno_ros/hard_dev_ood.jsonl from dev/ood/ (hard_dev.jsonl is left as it is).
Prints the kept and dropped counts; the tests of both plugins fail when a file differs from a rebuild.

    .venv/bin/python benchmarks/build_dev_sets.py
"""

from __future__ import annotations

from collections import Counter

import rami_poc.devsets
import zeno_ros.devsets

from mmframework.dataset.devsets import DevSet
from mmframework.plugins import make_host


def summary(name: str, built: DevSet) -> str:
    """One line: cases per expected plan, and the dropped commands."""
    plans = Counter(", ".join(case["expected"]) for case in built.cases)
    dropped = "; ".join(built.dropped) or "none"
    return f"{name}: {len(built.cases)} cases over {len(plans)} plans, dropped {len(built.dropped)} ({dropped})"


def main() -> None:
    host = make_host()
    rami_in, rami_ood = rami_poc.devsets.write(host.load_vehicle("rami_poc"))
    zeno_ood = zeno_ros.devsets.write(host.load_vehicle("zeno_ros"))
    print(summary("rami in-domain", rami_in))
    print(summary("rami out-of-domain", rami_ood))
    print(summary("zeno out-of-domain", zeno_ood))


if __name__ == "__main__":
    main()
