"""`mmf serve zeno_ros --ros` as the command assembles it (``served_console``), on the rule model.

``python live_console_driver.py SESSION_DIR``: prints the console's URL, then serves until SIGINT. The manager
plans on the rule model of tests/link/session_driver.py (the default Zeno model takes ~16 min to train); the
link, the live map, the link watch and the console are the command's own. A separate process, so rospy's node
lives and dies with it.
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[0] / "manager"))
sys.path.insert(0, str(HERE.parents[0] / "link"))

from rule_model import RuleModel  # noqa: E402
from session_driver import RULES  # noqa: E402

from mmframework.cli.serve import served_console  # noqa: E402
from mmframework.cli.session import SessionRequest  # noqa: E402
from mmframework.planning import ModelPlanner  # noqa: E402
from mmframework.plugins import make_host  # noqa: E402


def main(session: Path) -> int:
    host = make_host()
    planner = ModelPlanner(host.vehicle_for(host.load_vehicle("zeno_ros")), RuleModel(RULES))
    with served_console(host, SessionRequest("zeno_ros", session_dir=session, ros=True), planner=planner) as console:
        print(console.url, flush=True)
        try:
            console.run()
        except KeyboardInterrupt:
            return 130
    return 0


if __name__ == "__main__":
    raise SystemExit(main(Path(sys.argv[1])))
