"""Processes of the live-ROS benchmarks: a roscore of their own on a free port, vehicle sides, stopping them.

Shared by ``ros_latency.py`` and ``tbm1_live.py`` (the tests have ``tests/link/ros_graph.py``).
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import time
import xmlrpc.client
from collections.abc import Callable
from pathlib import Path


def free_port() -> int:
    """A TCP port nothing listens on now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def spawn(args: list[str], log: Path) -> subprocess.Popen[bytes]:
    """``args`` in a session of its own (so its group can be stopped), output to ``log``."""
    with log.open("w") as out:
        return subprocess.Popen(args, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)


def stop(proc: subprocess.Popen[bytes], sig: int = signal.SIGINT) -> None:
    """Stop the process group with ``sig``; SIGKILL when it does not end in 15 s (a loaded machine)."""
    if proc.poll() is None:
        os.killpg(proc.pid, sig)
        try:
            proc.wait(15)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(60)


def wait_for(predicate: Callable[[], bool], what: str, timeout: float = 60) -> None:
    """Poll ``predicate`` (an OSError counts as not yet) until it holds; exit naming ``what`` after ``timeout``."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            if predicate():
                return
        except OSError:
            pass
        time.sleep(0.2)
    raise SystemExit(f"{what} did not start")


def start_roscore(home: Path) -> subprocess.Popen[bytes]:
    """A roscore on a free port, this process's ROS environment pointed at it; returns once it answers."""
    uri = f"http://127.0.0.1:{free_port()}"
    os.environ.update({"ROS_MASTER_URI": uri, "ROS_HOME": str(home), "ROS_IP": "127.0.0.1"})
    core = spawn(["roscore", "-p", uri.rsplit(":", 1)[1]], home / "roscore.log")

    def master_up() -> bool:
        with xmlrpc.client.ServerProxy(uri) as proxy:
            proxy.getPid("/bench")
        return True

    try:
        wait_for(master_up, "roscore")
    except BaseException:
        stop(core)
        raise
    return core


def start_vehicle(args: list[str], log: Path) -> subprocess.Popen[bytes]:
    """A vehicle side (``mmf vehicle ... --ros``); returns once it serves."""
    vehicle = spawn(args, log)
    wait_for(lambda: "serving on" in log.read_text(), f"the vehicle side ({log.name})")
    return vehicle
