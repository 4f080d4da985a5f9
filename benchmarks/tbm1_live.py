"""The TBM-1 Zeno session on the default model, in-process and over live ROS 1 (issue: live ROS 1 target).

Starts its own roscore on a free loopback port and `mmf vehicle zeno_ros --ros --speed 0`, then runs
`mmf run zeno_ros --script plugins/zeno_ros/src/zeno_ros/scripts/tbm1_live.yaml` twice: in-process and with
`--ros`. Prints, for each run, the tasks it served (tag and final status, from the session log) and whether
the live run served every task the in-process run served. Needs the default Zeno model in the cache
(`mmf train zeno_ros`); it trains nothing.

    .venv/bin/python benchmarks/tbm1_live.py
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

from ros_processes import start_roscore, start_vehicle, stop

from mmframework.manager.session_log import read_session_log

SCRIPT = (
    Path(__file__).resolve().parents[1] / "plugins" / "zeno_ros" / "src" / "zeno_ros" / "scripts" / "tbm1_live.yaml"
)
MMF = [sys.executable, "-m", "mmframework"]


def _served(folder: Path, extra: list[str]) -> list[tuple[str, str]]:
    """Run the script into ``folder`` and return its task results as (tag, status)."""
    args = [*MMF, "run", "zeno_ros", "--script", str(SCRIPT), "--session-dir", str(folder), *extra]
    started = time.monotonic()
    ran = subprocess.run(args, capture_output=True, text=True, timeout=900)
    if ran.returncode != 0:
        raise SystemExit(f"mmf run {' '.join(extra)} failed:\n{ran.stdout[-3000:]}\n{ran.stderr[-3000:]}")
    results = [
        (e["tag"], e["status"]) for e in read_session_log(folder / "session.jsonl") if e["kind"] == "task_result"
    ]
    print(f"{'live (--ros)' if extra else 'in-process'}: {len(results)} tasks in {time.monotonic() - started:.0f} s")
    for tag, status in results:
        print(f"  {status:<8} {tag}")
    return results


def main() -> None:
    home = Path(tempfile.mkdtemp(prefix="mmf-tbm1-"))
    local = _served(home / "local", [])
    core = start_roscore(home)
    vehicle: subprocess.Popen[bytes] | None = None
    try:
        vehicle = start_vehicle([*MMF, "vehicle", "zeno_ros", "--ros", "--speed", "0"], home / "vehicle.log")
        live = _served(home / "ros", ["--ros"])
    finally:
        if vehicle is not None:
            stop(vehicle)
        stop(core)
    served = [r for r in local if r[1] == "SUCCESS"]
    missing = [r for r in served if r not in live]
    print(f"live run serves {len(served) - len(missing)} of the {len(served)} tasks the in-process run serves")
    print("same task results in the same order" if live == local else f"differences: local {local} / live {live}")


if __name__ == "__main__":
    main()
