"""Mission memory on the py_trees blackboard: field ``yellow_buoys`` is key ``/memory/yellow_buoys``.

The executor publishes the memory before a task and collects it after every tick, validating each change
through ``MissionMemory.update``; leaves read and write the keys through their own namespaced clients
(``memory_client``), so they never hold the ``MissionMemory`` object itself.
"""

from __future__ import annotations

import copy
from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

import py_trees
from py_trees.common import Access

from .context import MEMORY_NAMESPACE

if TYPE_CHECKING:
    from mmframework.memory import MissionMemory

_PREFIX = MEMORY_NAMESPACE + py_trees.blackboard.Blackboard.separator


def memory_key(field: str) -> str:
    """The absolute blackboard key of a memory field."""
    return _PREFIX + field


def memory_client(
    behaviour: py_trees.behaviour.Behaviour, *, read: Iterable[str] = (), write: Iterable[str] = ()
) -> py_trees.blackboard.Client:
    """Attach a client in the memory namespace to ``behaviour`` and register its keys.

    Args:
        behaviour: the leaf that owns the client (py_trees lists it in ``behaviour.blackboards``).
        read: memory fields the leaf reads.
        write: memory fields the leaf writes (write access also allows reading).

    Returns:
        The client; ``client.yellow_buoys`` reads ``/memory/yellow_buoys``.
    """
    client = behaviour.attach_blackboard_client(name=behaviour.name, namespace=MEMORY_NAMESPACE)
    writes = set(write)
    for key in writes:
        client.register_key(key=key, access=Access.WRITE)
    for key in set(read) - writes:
        client.register_key(key=key, access=Access.READ)
    return client


class MemoryBlackboard:
    """The executor's side of the memory on the blackboard.

    Args:
        memory: the mission memory mirrored on the blackboard; collected changes are written back to it.
        name: blackboard client name (shown in py_trees' blackboard displays).
    """

    def __init__(self, memory: MissionMemory, *, name: str = "mmf.executor") -> None:
        self.memory = memory
        self.fields = [f.name for f in memory.spec.memory]
        self.client = py_trees.blackboard.Client(name=name, namespace=MEMORY_NAMESPACE)
        for field in self.fields:
            self.client.register_key(key=field, access=Access.WRITE)
        self._published: dict[str, Any] = {}

    def publish(self) -> None:
        """Write every memory field to the blackboard, dropping stray keys left under the namespace."""
        storage = py_trees.blackboard.Blackboard.storage
        for key in [k for k in storage if k.startswith(_PREFIX) and k[len(_PREFIX) :] not in self.fields]:
            del storage[key]
        values = self.memory.as_dict()
        for field, value in values.items():
            # A copy on the board: a leaf that appends to a list must not change the memory behind our back.
            self.client.set(field, copy.deepcopy(value), overwrite=True)
        self._published = values

    def collect(self, *, source: str) -> dict[str, tuple[Any, Any]]:
        """Validate what the leaves changed and write it into the memory.

        Args:
            source: what wrote the values, for error messages ("task 'survey'").

        Returns:
            Field to ``(old, new)`` for each field that changed since the last publish or collect.

        Raises:
            MmfError: a value that does not fit its field, or a key under the namespace that is no field.
        """
        storage = py_trees.blackboard.Blackboard.storage
        current = {k[len(_PREFIX) :]: v for k, v in storage.items() if k.startswith(_PREFIX)}
        # Spec fields first, in spec order, so events read the same whatever order the leaves wrote in.
        order = [f for f in self.fields if f in current] + [f for f in current if f not in self.fields]
        changed = {f: current[f] for f in order if f not in self._published or current[f] != self._published[f]}
        if not changed:
            return {}
        before = dict(self._published)
        # MissionMemory.update names unknown fields and bad values and leaves the memory unchanged on error.
        self.memory.update({f: copy.deepcopy(v) for f, v in changed.items()}, source=source)
        self._published.update({f: copy.deepcopy(v) for f, v in changed.items()})
        return {f: (before.get(f), copy.deepcopy(v)) for f, v in changed.items()}

    def close(self) -> None:
        """Unregister the client; the values stay on the blackboard for inspection."""
        self.client.unregister(clear=False)


__all__ = ["MemoryBlackboard", "memory_client", "memory_key"]
