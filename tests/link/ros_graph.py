"""Test helpers for the live ROS 1 tests: a private roscore and processes started and stopped by PID."""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import xmlrpc.client
from pathlib import Path

import pytest

from mmframework.testing.components import missing_component

MMF = [sys.executable, "-m", "mmframework"]


def ros_missing() -> str | None:
    """Why ROS 1 cannot be used here, or None."""
    if shutil.which("roscore") is None:
        return "roscore not installed (make setup-ros)"
    try:
        import actionlib  # noqa: F401
        import genmsg  # noqa: F401
        import rospy  # noqa: F401
    except ImportError as exc:
        return f"ROS 1 not importable ({exc}); make setup-ros"
    return None


def require_ros() -> None:
    """Skip without ROS; under CI=true a missing ROS fails instead."""
    reason = ros_missing()
    if reason is None:
        return
    missing_component(reason, install="make setup-ros installs it")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def stop_process(proc: subprocess.Popen[str], sig: int = signal.SIGINT, timeout: float = 10.0) -> None:
    """Stop ``proc`` and the children it started (its own process group, created at start)."""
    if proc.poll() is None:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, sig)
        try:
            proc.wait(timeout)
        except subprocess.TimeoutExpired:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(120)  # a loaded machine reaps slowly; SIGKILL cannot be ignored


class RosGraph:
    """A roscore on a free loopback port, with ROS_HOME in a temporary folder, and the processes run on it."""

    def __init__(self, home: Path) -> None:
        self.home = home
        self.port = free_port()
        self.env = {
            **os.environ,
            "ROS_MASTER_URI": f"http://127.0.0.1:{self.port}",
            "ROS_HOME": str(home),
            "ROS_IP": "127.0.0.1",
            "ROS_LOG_DIR": str(home / "log"),
        }
        self.started: list[subprocess.Popen[str]] = []

    def spawn(self, args: list[str], log: str) -> subprocess.Popen[str]:
        """Start ``args`` in its own process group, output to ``home/log``."""
        out = open(self.home / log, "w")  # noqa: SIM115 - closed with the process
        proc = subprocess.Popen(
            args, env=self.env, stdout=out, stderr=subprocess.STDOUT, text=True, start_new_session=True
        )
        out.close()
        self.started.append(proc)
        return proc

    def start_master(self, attempts: int = 3) -> None:
        """Start roscore and wait until the master answers.

        On a loaded machine (training beside the tests) roscore's own launcher may give up on its master
        after about 10 s ("could not contact master") and exit: it is started again, up to ``attempts`` times.
        """
        for _ in range(attempts):
            core = self.spawn(["roscore", "-p", str(self.port)], "roscore.log")
            deadline = time.monotonic() + 90
            while time.monotonic() < deadline and core.poll() is None:
                try:
                    with xmlrpc.client.ServerProxy(self.env["ROS_MASTER_URI"]) as proxy:
                        proxy.getPid("/probe")
                    return
                except OSError:
                    time.sleep(0.2)
            stop_process(core)
        pytest.fail(f"roscore did not start: {(self.home / 'roscore.log').read_text()}")

    def start_vehicle(self, *extra: str, name: str = "vehicle") -> subprocess.Popen[str]:
        """``mmf vehicle zeno_ros --ros``; returns once it serves."""
        log = f"{name}.log"
        proc = self.spawn([*MMF, "vehicle", "zeno_ros", "--ros", *extra], log)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if "serving on" in (self.home / log).read_text():
                time.sleep(0.3)  # its subscribers register with the master
                return proc
            if proc.poll() is not None:
                break
            time.sleep(0.1)
        pytest.fail(f"vehicle side did not start: {(self.home / log).read_text()}")

    def mmf(self, *args: str, timeout: float = 120) -> subprocess.CompletedProcess[str]:
        """Run an mmf command on this graph (a separate process)."""
        return subprocess.run([*MMF, *args], env=self.env, capture_output=True, text=True, timeout=timeout)

    def stop_all(self) -> None:
        """Stop every process started here, the master last; one that will not stop does not spare the rest."""
        failed: list[str] = []
        for proc in reversed(self.started):
            try:
                stop_process(proc)
            except subprocess.TimeoutExpired as exc:
                failed.append(str(exc))
        self.started.clear()
        if failed:
            raise AssertionError(f"processes that did not stop: {failed}")
