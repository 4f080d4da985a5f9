"""The manager's footprint on a vehicle computer: start-up, plan latency, peak memory, idle CPU.

    .venv/bin/python benchmarks/vehicle_footprint.py VEHICLE [--requests 30] [--threads 2] [--idle 10]

Uses the vehicle's trained model (``mmf train VEHICLE`` first; ``MMF_CACHE_DIR`` is honoured). Prints:

- launch to ready of ``mmf run VEHICLE`` (the chat's first line: the model, the novelty index and the
  world loaded), and its first command answered; of ``mmf serve VEHICLE --port 0`` (the console's page
  served); ``mmf plan VEHICLE COMMAND --confidence`` as a whole process; ``mmf --help``;
- plan (the prompt and the model's plan alone), and plan with confidence, novelty and the manager's
  decision (the manager's ``ModelPlanner`` and decision policy, the vehicle's classic test commands),
  median and p95 over ``--requests``;
- peak RSS of the in-process run and of the ``mmf run`` process after a scored command;
- the CPU share of one core that ``mmf run`` and ``mmf serve`` use while idle between commands.

Run it alone on the cores (the lead's figures in docs/benchmarks.md say so): other processes slow every
figure here. Whole-process figures are medians of ``--launches`` launches.
"""

from __future__ import annotations

import argparse
import os
import queue
import resource
import statistics
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request
from pathlib import Path
from typing import IO

ROOT = Path(__file__).resolve().parents[1]
MMF = [sys.executable, "-m", "mmframework"]
CLOCK_TICKS = os.sysconf("SC_CLK_TCK")


def percentile(values: list[float], share: float) -> float:
    """Nearest-rank percentile."""
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, max(0, round(share * len(ordered) + 0.5) - 1))]


def cpu_seconds(pid: int) -> float:
    """User plus system CPU time of a process and all its threads so far."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / CLOCK_TICKS


def peak_rss_mb(pid: int) -> float:
    """The process's peak resident memory (VmHWM) in MB."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) / 1024
    return float("nan")


def idle_share(pid: int, seconds: float) -> float:
    """Percent of one core the process used over ``seconds`` of waiting."""
    before = cpu_seconds(pid)
    time.sleep(seconds)
    return 100.0 * (cpu_seconds(pid) - before) / seconds


class Lines:
    """The stdout lines of a child process, read on a thread so a wait can time out."""

    def __init__(self, stream: IO[str]) -> None:
        self.queue: queue.Queue[str | None] = queue.Queue()
        threading.Thread(target=self._pump, args=(stream,), daemon=True).start()

    def _pump(self, stream: IO[str]) -> None:
        for line in stream:
            self.queue.put(line.rstrip("\n"))
        self.queue.put(None)

    def wait_for(self, test: str, timeout: float, answer: IO[str] | None = None) -> str:
        """The first line containing ``test``; RuntimeError when the process ends or ``timeout`` passes.

        With ``answer``, each question of the manager (a line starting ``? ``) is answered "yes" there.
        """
        deadline = time.monotonic() + timeout
        while True:
            line = self.queue.get(timeout=max(0.01, deadline - time.monotonic()))
            if line is None:
                raise RuntimeError(f"process ended before printing {test!r}")
            if answer is not None and line.startswith("? "):
                answer.write("yes\n")
                answer.flush()
            elif line.startswith(test) if test == "= " else test in line:
                return line


def measure_run(vehicle: str, command: str, idle: float, workdir: Path) -> dict[str, float]:
    """``mmf run VEHICLE`` as a chat: launch to its first line, one command, idle CPU before and after it."""
    workdir.mkdir(parents=True)
    started = time.perf_counter()
    proc = subprocess.Popen(
        [*MMF, "run", vehicle, "--session-dir", str(workdir / "session")],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
        cwd=workdir,
    )
    assert proc.stdin is not None and proc.stdout is not None
    lines = Lines(proc.stdout)
    try:
        lines.wait_for("mmf chat:", 300)
        ready = time.perf_counter() - started
        idle_before = idle_share(proc.pid, idle)
        sent = time.perf_counter()
        proc.stdin.write(command + "\n")
        proc.stdin.flush()
        lines.wait_for("= ", 600, answer=proc.stdin)
        first = time.perf_counter() - sent
        idle_after = idle_share(proc.pid, idle)
        rss = peak_rss_mb(proc.pid)
        proc.stdin.write("/quit\n")
        proc.stdin.flush()
        proc.wait(60)
    finally:
        proc.kill()
    return {"ready": ready, "first": first, "idle_before": idle_before, "idle_after": idle_after, "rss": rss}


def measure_serve(vehicle: str, idle: float, workdir: Path) -> dict[str, float]:
    """``mmf serve VEHICLE --port 0``: launch to its page served, then idle CPU with no browser."""
    workdir.mkdir(parents=True)
    started = time.perf_counter()
    proc = subprocess.Popen(
        [*MMF, "serve", vehicle, "--port", "0", "--session-dir", str(workdir / "served")],
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
        cwd=workdir,
    )
    assert proc.stdout is not None
    lines = Lines(proc.stdout)
    try:
        url = lines.wait_for("http://", 300).strip()
        while True:
            try:
                with urllib.request.urlopen(url, timeout=5) as response:
                    if response.status == 200:
                        break
            except OSError:
                time.sleep(0.01)
        ready = time.perf_counter() - started
        share = idle_share(proc.pid, idle)
        rss = peak_rss_mb(proc.pid)
    finally:
        proc.terminate()
        try:
            proc.wait(30)
        except subprocess.TimeoutExpired:
            proc.kill()
    return {"ready": ready, "idle": share, "rss": rss}


def whole_process(args: list[str], workdir: Path) -> float:
    """Wall seconds of one ``mmf`` process from launch to exit."""
    started = time.perf_counter()
    subprocess.run([*MMF, *args], cwd=workdir, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - started


def measure_latency(vehicle: str, requests: int) -> dict[str, tuple[float, float]]:
    """Median and p95 in ms of the manager's plan, and of the plan with confidence, novelty and decision."""
    from mmframework.confidence.decision import decide, policy_for
    from mmframework.confidence.novelty import stored_novelty_index
    from mmframework.dataset import build_dataset
    from mmframework.memory import MissionMemory
    from mmframework.planning import ModelPlanner, PlanRequest
    from mmframework.plugins import make_host
    from mmframework.store import find_adapter, load_planner

    host = make_host()
    loaded = host.vehicle(vehicle)
    spec = loaded.spec
    folder = find_adapter(spec)
    if folder is None:
        raise SystemExit(f"no trained model of {vehicle}: run `mmf train {vehicle}`")
    model = load_planner(loaded, adapter=folder)
    planner = ModelPlanner(loaded, model, novelty=stored_novelty_index(folder, vehicle))
    plan_alone = ModelPlanner(loaded, model)  # the model's plan, without the novelty signal
    policy = policy_for(spec, folder)
    records = [r for r in build_dataset(loaded).test if r.prompt_type == "classic"]
    chosen = [records[i % len(records)] for i in range(requests)]

    def one(record: object, score: bool, salt: str) -> float:
        memory = MissionMemory(spec, dict(record.memory))  # type: ignore[attr-defined]
        command = record.command + salt  # type: ignore[attr-defined]
        started = time.perf_counter()
        outcome = (planner if score else plan_alone).plan(memory, PlanRequest(command), score=score)
        if score:
            decide(
                outcome.tags,
                outcome.unknown_tags,
                policy,
                oc=outcome.oc,
                src=outcome.src,
                similarity=outcome.similarity,
            )
        return 1000 * (time.perf_counter() - started)

    for record in chosen[:3]:  # warm-up: first calls page the weights in and set up the kernels
        one(record, True, " warm")
    rows = {}
    for label, score, salt in (("plan", False, ""), ("plan + confidence, novelty, decision", True, " now")):
        # a salt per mode: each command's similarity is new to the planner's cache, as a new request's is
        times = [one(r, score, salt) for r in chosen]
        rows[label] = (statistics.median(times), percentile(times, 0.95))
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("vehicle", help="vehicle name")
    parser.add_argument("--requests", type=int, default=30, help="timed requests per latency figure (>= 30)")
    parser.add_argument("--threads", type=int, default=2, help="torch threads of the in-process latency figures")
    parser.add_argument("--idle", type=float, default=10.0, help="seconds of each idle CPU measurement")
    parser.add_argument("--launches", type=int, default=3, help="launches per whole-process figure")
    parser.add_argument("--command", default="surface", help="the command sent to `mmf run`")
    args = parser.parse_args()

    import torch

    torch.set_num_threads(args.threads)
    with tempfile.TemporaryDirectory(prefix="mmf-footprint-") as tmp:
        work = Path(tmp)
        runs = [measure_run(args.vehicle, args.command, args.idle, work / f"run{i}") for i in range(args.launches)]
        serves = [measure_serve(args.vehicle, args.idle, work / f"serve{i}") for i in range(args.launches)]
        plan_args = ["plan", args.vehicle, args.command, "--confidence"]
        plans = [whole_process(plan_args, work) for _ in range(args.launches)]
        helps = [whole_process(["--help"], work) for _ in range(args.launches)]
    latency = measure_latency(args.vehicle, args.requests)
    in_process_rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024

    def med(rows: list[dict[str, float]], key: str) -> float:
        return statistics.median(r[key] for r in rows)

    print(f"vehicle {args.vehicle}, {os.cpu_count()} cores, {args.threads} torch threads in process")
    print(f"launch to ready, mmf run (chat's first line)      {med(runs, 'ready'):7.2f} s")
    print(f"  first command answered ({args.command!r}, scored)  {med(runs, 'first'):7.2f} s")
    print(f"launch to ready, mmf serve (page served)          {med(serves, 'ready'):7.2f} s")
    print(f"mmf plan VEHICLE {args.command!r} --confidence, whole process {statistics.median(plans):7.2f} s")
    print(f"mmf --help, whole process                         {statistics.median(helps):7.2f} s")
    for label, (median, p95) in latency.items():
        print(f"{label:<40} median {median:6.1f} ms  p95 {p95:6.1f} ms  ({args.requests} requests)")
    print(f"peak RSS, mmf run after a scored command          {med(runs, 'rss'):7.0f} MB")
    print(f"peak RSS, mmf serve                               {med(serves, 'rss'):7.0f} MB")
    print(f"peak RSS, in-process latency run                  {in_process_rss:7.0f} MB")
    before, after = med(runs, "idle_before"), med(runs, "idle_after")
    print(f"idle CPU, mmf run before / after a command        {before:5.2f} / {after:.2f} % of a core")
    print(f"idle CPU, mmf serve (no browser)                  {med(serves, 'idle'):5.2f} % of a core")
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    raise SystemExit(main())
