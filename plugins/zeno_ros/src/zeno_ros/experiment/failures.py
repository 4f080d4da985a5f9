"""The failure contexts the Zeno trees really produce, recorded by running the missions in the simulator.

``vehicle.yaml`` keeps the event sentences of its failure prompts as text, so that building the dataset needs
no simulation and its hash stays stable; ``tests/test_slm_failures.py`` replays every recorded case here and
fails when a behaviour's wording, the tree or the simulator changes them. ``python -m
zeno_ros.experiment.failures`` prints the cases as YAML to paste into the spec.
"""

from __future__ import annotations

import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from mmframework.plugins import PluginHost


@dataclass(frozen=True)
class RecordedFailure:
    """One failing mission after a history of commands, as the manager saw it.

    Attributes:
        before: the commands run first, each a tag list (one manager command each).
        command: the tags of the command whose first mission fails.
        task: the mission that failed.
        events: the failure context's event sentences.
        remaining: the missions still queued behind it.
        memory: the mission memory when the failure prompt was built.
    """

    before: tuple[tuple[str, ...], ...]
    command: tuple[str, ...]
    task: str
    events: tuple[str, ...]
    remaining: tuple[str, ...]
    memory: dict[str, Any]


# The situations of the thesis's sessions in which plan A fails: RAMI order (after the goal and the gate),
# set 3 orders (first thing, after the goal only, after the gate only).
SITUATIONS: tuple[tuple[tuple[tuple[str, ...], ...], tuple[str, ...]], ...] = (
    ((("go to received goal",), ("cross gate",)), ("map buoy area A",)),
    ((), ("map buoy area A",)),
    ((("go to received goal",),), ("map buoy area A",)),
    ((("go to received goal",), ("cross gate",)), ("make move A",)),
    ((), ("make move A",)),
    ((("go to received goal",),), ("make move A",)),
)


def record_failure(
    host: PluginHost, before: Sequence[Sequence[str]], command: Sequence[str], *, seed: int = 0
) -> RecordedFailure:
    """Run ``before`` then ``command`` through the real manager and world; return the first failure context.

    Raises:
        AssertionError: a command of ``before`` did not succeed, or ``command`` did not fail.
    """
    from mmframework.manager.session import open_manager
    from mmframework.manager_events import ManagerEvent

    from .tag_planner import TagPlanner

    spec = host.load_vehicle("zeno_ros")
    failures: list[tuple[ManagerEvent, dict[str, Any]]] = []
    with tempfile.TemporaryDirectory() as tmp:
        manager = open_manager(
            host, "zeno_ros", session_dir=Path(tmp), planner=TagPlanner(spec, host), seed=seed, score=False
        )

        def seen(event: ManagerEvent) -> None:
            if event.kind == "failure":
                failures.append((event, manager.memory.as_dict()))

        manager.on_event = seen
        with manager:
            for tags in before:
                outcome = manager.handle(", ".join(tags))
                if outcome.status != "done":
                    msg = f"{', '.join(tags)!r} did not succeed: {outcome.status}"
                    raise AssertionError(msg)
            manager.handle(", ".join(command))
    if not failures:
        msg = f"{', '.join(command)!r} did not fail after {before!r}"
        raise AssertionError(msg)
    event, memory = failures[0]
    return RecordedFailure(
        before=tuple(tuple(t) for t in before),
        command=tuple(command),
        task=str(event.data["task"]),
        events=tuple(event.data["events"]),
        remaining=tuple(event.data["remaining"]),
        memory=memory,
    )


def main() -> None:
    """Print every situation's failure context as YAML (a ``failure:`` block and its memory)."""
    import yaml

    from mmframework.plugins import make_host

    host = make_host()
    for before, command in SITUATIONS:
        case = record_failure(host, before, command)
        block = {
            "memory": [case.memory],
            "failure": {
                "task": case.task,
                "previous_response": list(command),
                "events": list(case.events),
                "remaining": list(case.remaining),
            },
        }
        print(f"# after {[', '.join(b) for b in before]}, {', '.join(command)} fails")
        print(yaml.safe_dump(block, sort_keys=False, width=200, allow_unicode=True))


if __name__ == "__main__":
    main()
