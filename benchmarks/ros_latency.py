"""Send-to-start latency of the live ROS 1 link on loopback (thesis bridge: 140 ms mean; target median <= 20 ms).

Starts its own roscore on a free port and `mmf vehicle zeno_ros --ros --speed 0` as separate processes, then
sends N goal missions through the manager's link in this process and prints the median, mean and 95th
percentile of the time from publishing the SIMM message to receiving the vehicle's RUNNING status. It also
measures how long a mission takes to fail after the vehicle side is killed (the declared link_lost_s is 3 s).

    .venv/bin/python benchmarks/ros_latency.py [--missions 50]
"""

from __future__ import annotations

import argparse
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from ros_processes import spawn, start_roscore, start_vehicle, stop, wait_for


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--missions", type=int, default=50)
    args = parser.parse_args()
    home = Path(tempfile.mkdtemp(prefix="mmf-ros-bench-"))
    core = start_roscore(home)
    vehicle: subprocess.Popen[bytes] | None = None
    try:
        vehicle_args = [sys.executable, "-m", "mmframework", "vehicle", "zeno_ros", "--ros", "--speed", "0"]
        vehicle = start_vehicle(vehicle_args, home / "vehicle.log")

        from mmframework.cli.live import open_link_executor
        from mmframework.plugins import make_host

        executor = open_link_executor(make_host(), "zeno_ros", None)
        tags = ["go to NW goal", "go to SE goal"]
        for k in range(args.missions):
            result = executor.run_task(tags[k % 2])
            assert result.status == "SUCCESS", result.reason
        ms = sorted(v * 1000 for v in executor.latencies)
        p95 = ms[min(len(ms) - 1, round(0.95 * (len(ms) - 1)))]
        print(f"send-to-start latency over {len(ms)} missions on loopback:")
        print(f"  median {statistics.median(ms):.2f} ms, mean {statistics.mean(ms):.2f} ms, p95 {p95:.2f} ms")
        print(f"  min {ms[0]:.2f} ms, max {ms[-1]:.2f} ms (thesis bridge: 140 ms mean)")

        slow = spawn([*vehicle_args[:-1], "1"], home / "vehicle-slow.log")
        stop(vehicle)
        vehicle = slow
        wait_for(lambda: "serving on" in (home / "vehicle-slow.log").read_text(), "the restarted vehicle side")
        time.sleep(0.5)
        start = executor.link.start("NW quadrant survey", executor.link_spec.fields_of("NW quadrant survey"))
        time.sleep(1.0)
        stop(vehicle, signal.SIGKILL)
        killed = time.monotonic()
        outcome = executor.link.wait(start, lambda: False)
        print(f"vehicle killed mid-mission: {outcome.state} after {time.monotonic() - killed:.2f} s ({outcome.reason})")
        executor.link.close()
    finally:
        if vehicle is not None:
            stop(vehicle)
        stop(core)


if __name__ == "__main__":
    main()
