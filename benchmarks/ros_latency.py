"""Send-to-start latency of the live ROS 1 link on loopback (thesis bridge: 140 ms mean; target median <= 20 ms).

Starts its own roscore on a free port and `mmf vehicle zeno_ros --ros --speed 0` as separate processes, then
sends N goal missions through the manager's link in this process and prints the median, mean and 95th
percentile of the time from publishing the SIMM message to receiving the vehicle's RUNNING status. It also
measures how long a mission takes to fail after the vehicle side is killed (the declared link_lost_s is 3 s).

    .venv/bin/python benchmarks/ros_latency.py [--missions 50]
"""

from __future__ import annotations

import argparse
import os
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import xmlrpc.client
from pathlib import Path


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _spawn(args: list[str], log: Path) -> subprocess.Popen[bytes]:
    with log.open("w") as out:
        return subprocess.Popen(args, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)


def _stop(proc: subprocess.Popen[bytes], sig: int = signal.SIGINT) -> None:
    if proc.poll() is None:
        os.killpg(proc.pid, sig)
        try:
            proc.wait(15)
        except subprocess.TimeoutExpired:  # a loaded machine: the group goes with SIGKILL
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(60)


def _wait_for(predicate: object, what: str, timeout: float = 60) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            if predicate():  # type: ignore[operator]
                return
        except OSError:
            pass
        time.sleep(0.2)
    raise SystemExit(f"{what} did not start")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--missions", type=int, default=50)
    args = parser.parse_args()
    home = Path(tempfile.mkdtemp(prefix="mmf-ros-bench-"))
    uri = f"http://127.0.0.1:{_free_port()}"
    os.environ.update({"ROS_MASTER_URI": uri, "ROS_HOME": str(home), "ROS_IP": "127.0.0.1"})
    core = _spawn(["roscore", "-p", uri.rsplit(":", 1)[1]], home / "roscore.log")
    vehicle: subprocess.Popen[bytes] | None = None
    try:

        def master_up() -> bool:
            with xmlrpc.client.ServerProxy(uri) as proxy:
                proxy.getPid("/bench")
            return True

        _wait_for(master_up, "roscore")
        vehicle_args = [sys.executable, "-m", "mmframework", "vehicle", "zeno_ros", "--ros", "--speed", "0"]
        vehicle = _spawn(vehicle_args, home / "vehicle.log")
        _wait_for(lambda: "serving on" in (home / "vehicle.log").read_text(), "the vehicle side")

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

        slow = _spawn([*vehicle_args[:-1], "1"], home / "vehicle-slow.log")
        _stop(vehicle)
        vehicle = slow
        _wait_for(lambda: "serving on" in (home / "vehicle-slow.log").read_text(), "the restarted vehicle side")
        time.sleep(0.5)
        start = executor.link.start("NW quadrant survey", executor.link_spec.fields_of("NW quadrant survey"))
        time.sleep(1.0)
        _stop(vehicle, signal.SIGKILL)
        killed = time.monotonic()
        outcome = executor.link.wait(start, lambda: False)
        print(f"vehicle killed mid-mission: {outcome.state} after {time.monotonic() - killed:.2f} s ({outcome.reason})")
        executor.link.close()
    finally:
        if vehicle is not None:
            _stop(vehicle)
        _stop(core)


if __name__ == "__main__":
    main()
