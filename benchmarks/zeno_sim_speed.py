"""How fast the Zeno simulator runs RAMI TBM-1 mission sequences, in simulated seconds per wall second.

Each repetition builds a fresh world and dispatches the sequences through the generic executor and the
real behaviour trees, as ``mmf send`` does (py_trees overhead included). Run:

    .venv/bin/python benchmarks/zeno_sim_speed.py [--repeat 5] [--target 200]

Exits with code 1 when the speed-up is below ``--target``.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

from zeno_ros.world import ZenoWorld

from mmframework.bt.executor import Executor
from mmframework.memory import MissionMemory
from mmframework.plugins import make_host

# Thesis 6.6: waypoint, gate, map the buoy area (plan A fails, plan B succeeds), moves for each buoy; then
# the third-set order, where the moves come first and search themselves (plan A fails, plan B succeeds).
SEQUENCES = (
    ["go to received goal", "cross gate", "map buoy area A", "map buoy area B", "make move A", "make move B"],
    ["go to received goal", "cross gate", "make move A", "make move B"],
)


def run_once() -> tuple[float, float, list[str]]:
    """One repetition: (simulated seconds, wall seconds, 'tag: STATUS' for every mission)."""
    host = make_host()
    spec = host.load_vehicle("zeno_ros")
    operations = [*spec.operations, *host.vehicle_for(spec).extra_operations()]
    run_spec = spec.model_copy(update={"operations": operations})
    simulated = wall = 0.0
    outcomes: list[str] = []
    for sequence in SEQUENCES:
        world = host.vehicle_for(spec).make_world(None, 0)
        assert isinstance(world, ZenoWorld)  # the plugin's own world: its mission expansion and simulator
        executor = Executor(host.vehicle_for(run_spec), world=world, memory=MissionMemory(run_spec))
        started = time.perf_counter()
        for tag in world.expand(sequence):
            result = executor.run_task(tag, should_stop=world.stop_requested)
            outcomes.append(f"{tag}: {result.status}")
        wall += time.perf_counter() - started
        simulated += world.sim.time
    return simulated, wall, outcomes


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark and print the figure."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="repetitions (default 5)")
    parser.add_argument("--target", type=float, default=200.0, help="minimum speed-up (default 200)")
    args = parser.parse_args(argv)
    run_once()  # warm-up: imports, py_trees, file caches
    factors: list[float] = []
    simulated = 0.0
    outcomes: list[str] = []
    for _ in range(args.repeat):
        simulated, wall, outcomes = run_once()
        factors.append(simulated / wall)
    print("missions: " + "; ".join(outcomes))
    print(f"simulated time per repetition: {simulated:.1f} s over {len(outcomes)} missions")
    median = statistics.median(factors)
    print(f"speed: {median:.0f}x real time (median of {args.repeat}; min {min(factors):.0f}x, max {max(factors):.0f}x)")
    if median < args.target:
        print(f"below the {args.target:.0f}x target", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
