"""Runs the TBM-1 Zeno script through the real manager on the rule model (tests/manager/rule_model.py).

``python session_driver.py SESSION_DIR local|ros|chat``: the same manager, prompts, confidence and re-plans
either way; ``ros`` runs the tasks on the live vehicle through ``ROS_MASTER_URI`` (a ``LinkExecutor``), ``local``
on the in-process world, and ``chat`` runs the terminal chat over ROS with the operator's lines on stdin. A
separate process, so rospy's node lives and dies with it.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
SCRIPT = ROOT / "plugins" / "zeno_ros" / "src" / "zeno_ros" / "scripts" / "tbm1_live.yaml"
sys.path.insert(0, str(ROOT / "tests" / "manager"))

from rule_model import Rule, RuleModel  # noqa: E402

from mmframework.manager.script import load_script, run_script  # noqa: E402
from mmframework.manager.session import open_manager  # noqa: E402
from mmframework.planning import ModelPlanner  # noqa: E402
from mmframework.plugins import make_host  # noqa: E402

RULES = [
    Rule("received", "go to received goal"),
    Rule("gate", "cross gate"),
    # The failure context (read from the vehicle's /rosout lines over ROS) says area A had no buoys.
    Rule("map the buoy area", "map buoy area B", context="0 of 3 buoys found"),
    Rule("map the buoy area", "map buoy area A"),
    Rule("moves", "make move B"),
    Rule("pipeline", "skip"),
    Rule("north-east", "NE quadrant survey"),
]


def main(session: Path, mode: str) -> int:
    host = make_host()
    spec = host.load_vehicle("zeno_ros")
    runner = None
    if mode in ("ros", "chat"):
        from mmframework.cli.live import open_link_executor

        runner = open_link_executor(host, "zeno_ros", None)
    planner = ModelPlanner(host.vehicle_for(spec), RuleModel(RULES))
    manager = open_manager(host, "zeno_ros", session_dir=session, planner=planner, runner=runner)
    try:
        if mode == "chat":
            from mmframework.manager.chat import run_chat

            run_chat(manager, write=lambda line: print(line, flush=True))
            return 0
        report = run_script(manager, load_script(SCRIPT))
    finally:
        manager.close()
        if runner is not None:
            runner.link.close()
    (session / "report.json").write_text(json.dumps(report.to_dict(), indent=2, sort_keys=True))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(Path(sys.argv[1]), sys.argv[2]))
