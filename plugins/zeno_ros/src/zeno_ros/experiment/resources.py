"""CPU and memory of this process, sampled in a thread while a session runs (thesis table 6).

The manager, the planner and the simulator share the process, so the figures cover all three (the thesis
measured the manager node, with the simulator in another process). CPU is the process's user + system time
over each sampling interval, in percent of one core; memory is the resident set size from
``/proc/self/status`` (``resource.getrusage`` peak where /proc is missing).
"""

from __future__ import annotations

import os
import resource
import statistics
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType

STATUS = Path("/proc/self/status")


def rss_mb() -> float:
    """Resident set size now, in MB (the peak so far where /proc is not available)."""
    try:
        for line in STATUS.read_text(encoding="ascii").splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return peak_rss_mb()


def peak_rss_mb() -> float:
    """The process's peak resident set size so far, in MB."""
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak / (1024.0 * 1024.0) if sys.platform == "darwin" else peak / 1024.0


def cpu_seconds() -> float:
    """User plus system CPU time of the process (every thread), in seconds."""
    times = os.times()
    return times.user + times.system


@dataclass(frozen=True)
class ResourceUsage:
    """What one session used.

    Attributes:
        seconds: wall time sampled.
        cpu_mean: mean CPU over the session, percent of one core.
        cpu_peak: highest CPU of one sampling interval.
        rss_mean: mean resident set size, MB.
        rss_peak: highest resident set size sampled, MB.
        samples: number of samples.
    """

    seconds: float
    cpu_mean: float
    cpu_peak: float
    rss_mean: float
    rss_peak: float
    samples: int

    def to_dict(self) -> dict[str, float | int]:
        """JSON form."""
        return {
            "seconds": round(self.seconds, 3),
            "cpu_mean": round(self.cpu_mean, 2),
            "cpu_peak": round(self.cpu_peak, 2),
            "rss_mean": round(self.rss_mean, 2),
            "rss_peak": round(self.rss_peak, 2),
            "samples": self.samples,
        }


class ResourceSampler:
    """Samples CPU and RSS every ``interval`` seconds between ``__enter__`` and ``__exit__``.

    Args:
        interval: seconds between samples.
    """

    def __init__(self, interval: float = 0.2) -> None:
        if interval <= 0:
            msg = f"interval must be positive, got {interval}"
            raise ValueError(msg)
        self.interval = interval
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._cpu: list[float] = []
        self._rss: list[float] = []
        self._started = 0.0
        self._cpu_started = 0.0
        self.usage: ResourceUsage | None = None

    def __enter__(self) -> ResourceSampler:
        self._started = time.perf_counter()
        self._cpu_started = cpu_seconds()
        self._rss.append(rss_mb())
        self._thread = threading.Thread(target=self._run, name="resource-sampler", daemon=True)
        self._thread.start()
        return self

    def _run(self) -> None:
        last_wall, last_cpu = time.perf_counter(), cpu_seconds()
        while not self._stop.wait(self.interval):
            wall, cpu = time.perf_counter(), cpu_seconds()
            if wall > last_wall:
                self._cpu.append(100.0 * (cpu - last_cpu) / (wall - last_wall))
            self._rss.append(rss_mb())
            last_wall, last_cpu = wall, cpu

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join()
        seconds = time.perf_counter() - self._started
        self._rss.append(rss_mb())
        mean_cpu = 100.0 * (cpu_seconds() - self._cpu_started) / seconds if seconds > 0 else 0.0
        self.usage = ResourceUsage(
            seconds=seconds,
            cpu_mean=mean_cpu,
            cpu_peak=max(self._cpu, default=mean_cpu),
            rss_mean=statistics.fmean(self._rss),
            rss_peak=max(self._rss),
            samples=len(self._rss),
        )
