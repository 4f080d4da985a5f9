"""One manager per vehicle: who else publishes the vehicle's start topic, and whether that node still lives.

A manager killed with SIGKILL never unregisters from the master, so its node keeps publishing the start topic
in the master's books. Only a node that answers its own XML-RPC ``getPid`` drives the vehicle; a silent one is
unregistered here (what ``rosnode cleanup`` does) and the caller logs that it was.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from mmframework.link.errors import LinkError

from .env import probe_pid

PROBE_TIMEOUT_S = 1.0
"""How long a registered node has to answer getPid (loopback answers in about a millisecond)."""


@dataclass(frozen=True)
class OtherNode:
    """A node registered as a publisher of the start topic."""

    name: str
    api: str | None
    alive: bool
    why: str


def _answers(api: str) -> tuple[bool, str]:
    answered, reason = probe_pid(api, PROBE_TIMEOUT_S)
    if answered is None:
        return False, f"its node did not answer at {api} ({reason})"
    return answered, f"it answers at {api}"


def publishers_of(master: Any, topic: str) -> list[OtherNode]:
    """The nodes the master lists as publishing ``topic``, each probed."""
    from rosgraph.masterapi import MasterException

    publishers, _, _ = master.getSystemState()
    found: list[OtherNode] = []
    for name in next((nodes for t, nodes in publishers if t == topic), []):
        try:
            api = str(master.lookupNode(name))
        except MasterException:
            found.append(OtherNode(name, None, False, "the master has no address for it"))
            continue
        alive, why = _answers(api)
        found.append(OtherNode(name, api, alive, why))
    return found


def unregister(node: OtherNode) -> None:
    """Remove ``node``'s publications and subscriptions from the master (as ``rosnode cleanup``)."""
    import rosgraph

    master = rosgraph.Master(node.name)
    publishers, subscribers, _ = master.getSystemState()
    api = node.api or ""
    for topic, nodes in publishers:
        if node.name in nodes:
            master.unregisterPublisher(topic, api)
    for topic, nodes in subscribers:
        if node.name in nodes:
            master.unregisterSubscriber(topic, api)


def subscribers_of(topic: str) -> list[str]:
    """The nodes the master lists as subscribing to ``topic``."""
    import rosgraph

    _, subscribers, _ = rosgraph.Master("/mmf_probe").getSystemState()
    return list(next((nodes for t, nodes in subscribers if t == topic), []))


def claim_vehicle(topic: str, uri: str) -> list[str]:
    """Make sure no live manager publishes ``topic``; dead ones are unregistered. Returns a note per cleanup.

    Raises:
        LinkError: a live node publishes ``topic`` (another manager drives this vehicle).
    """
    import rosgraph

    notes = []
    for node in publishers_of(rosgraph.Master("/mmf_probe"), topic):
        if node.alive:
            msg = (
                f"another manager already drives this vehicle: {node.name} publishes {topic} on "
                f"ROS_MASTER_URI={uri} and {node.why}; stop it first (one manager per vehicle)"
            )
            raise LinkError(msg)
        unregister(node)
        notes.append(
            f"cleaned up {node.name}: the master listed it as publishing {topic}, but {node.why}, so it is dead "
            "(as `rosnode cleanup` would)"
        )
    return notes
