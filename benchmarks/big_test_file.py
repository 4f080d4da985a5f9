"""Large test files through `mmf evaluate`: a 10^6-line file is refused up front, one at the limit runs with progress.

Builds the files from the vehicle's development set (its short cases repeated: identical commands, as a
generated set would have), runs `mmf evaluate` on each in a child process and prints, for each:

- how long until its first output on stderr (a progress bar or the refusal), and until it ended;
- its exit code and the refusal or the last progress line;
- its peak RSS (the child's own rusage, from ``os.wait4``).

    MMF_CACHE_DIR=DIR .venv/bin/python benchmarks/big_test_file.py rami_poc [--huge 1000000] [--accepted N]

``--accepted 0`` skips the evaluated run (the refusal alone takes about a second). The evaluated run plans
every line (``--no-confidence``); at the limit of 100,000 lines that takes long on a CPU.
"""

from __future__ import annotations

import argparse
import json
import os
import selectors
import subprocess
import sys
import tempfile
import time
from itertools import cycle, islice
from pathlib import Path

from mmframework.dataset.devsets import dev_set_file
from mmframework.fileio import MAX_TEST_LINES
from mmframework.plugins import make_host

SHORT_LINE = 60
"""Bytes of the longest case a big file repeats: 10^6 of them stay under the 64 MiB input cap, as the issue's
46 MB file did, so that the line count is what refuses it."""


def build_file(vehicle: str, lines: int, path: Path, source: Path | None = None) -> Path:
    """``lines`` short cases (command and expected plan) of ``source`` (default the vehicle's first development
    set), repeated."""
    if source is None:
        spec = make_host().load_vehicle(vehicle)
        source = dev_set_file(spec, next(iter(spec.data.dev_sets)))
    cases = [json.loads(line) for line in source.read_text(encoding="utf-8").splitlines() if line]
    compact = [json.dumps({"command": c["command"], "expected": c["expected"]}, separators=(",", ":")) for c in cases]
    short = [line for line in compact if len(line) <= SHORT_LINE] or compact
    with path.open("w", encoding="utf-8") as out:
        for line in islice(cycle(short), lines):
            out.write(line + "\n")
    return path


def run_evaluate(vehicle: str, test_file: Path, out: Path) -> dict[str, object]:
    """One `mmf evaluate` child: first stderr output, end, exit code, last stderr line, peak RSS."""
    args = [sys.executable, "-m", "mmframework", "evaluate", vehicle, "--test-file", str(test_file)]
    started = time.perf_counter()
    child = subprocess.Popen(
        [*args, "--no-confidence", "--out", str(out)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE
    )
    assert child.stderr is not None
    selector = selectors.DefaultSelector()
    selector.register(child.stderr, selectors.EVENT_READ)
    first: float | None = None
    seen = b""
    while True:
        if not selector.select(timeout=1.0):
            if child.poll() is not None:
                break
            continue
        chunk = os.read(child.stderr.fileno(), 65536)
        if not chunk:
            break
        if first is None:
            first = time.perf_counter() - started
        seen = (seen + chunk)[-4000:]
    _, status, usage = os.wait4(child.pid, 0)  # this child's own rusage
    child.returncode = os.waitstatus_to_exitcode(status)
    ended = time.perf_counter() - started
    last = [p for p in seen.decode("utf-8", "replace").replace("\r", "\n").splitlines() if p.strip()]
    return {
        "lines": sum(1 for _ in test_file.open("rb")),
        "bytes": test_file.stat().st_size,
        "first_output_s": first,
        "ended_s": ended,
        "exit": child.returncode,
        "last": last[-1] if last else "",
        "peak_rss_mb": round(usage.ru_maxrss / 1024),
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("vehicle")
    parser.add_argument("--huge", type=int, default=1_000_000, help="lines of the file to be refused")
    parser.add_argument("--accepted", type=int, default=MAX_TEST_LINES, help="lines of the evaluated file (0: none)")
    parser.add_argument("--cases", type=Path, help="JSONL cases to repeat (default: the first development set)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        runs = [("refused", args.huge)] + ([("evaluated", args.accepted)] if args.accepted else [])
        for label, lines in runs:
            path = build_file(args.vehicle, lines, folder / f"{label}.jsonl", args.cases)
            result = run_evaluate(args.vehicle, path, folder / f"{label}-report")
            print(f"{label}: {result}", flush=True)
            path.unlink()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
