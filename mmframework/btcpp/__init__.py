"""BehaviorTree.CPP interoperability: a vehicle's trees as BT.CPP v4 XML (the import lives in ``spec.btcpp``).

``export_btcpp(spec, host, operations)`` writes the file ``mmf tree VEHICLE --format btcpp`` prints;
``mmframework.testing.btcpp`` replays py_trees runs of it on the real BT.CPP (docs/btcpp.md).
"""

from __future__ import annotations

from .errors import ExportError
from .export import TaskTree, export_btcpp, reachable_subtrees, task_trees
from .ports import LeafModel, Port, leaf_model

__all__ = [
    "ExportError",
    "LeafModel",
    "Port",
    "TaskTree",
    "export_btcpp",
    "leaf_model",
    "reachable_subtrees",
    "task_trees",
]
