"""Records every mission status on the link's status topic as JSON lines: wall time, id, tag, state, reason.

``python status_recorder.py LINK_FILE OUT.jsonl``: an observer beside the manager and the vehicle side, so a
test sees what the vehicle did (a mission that ran after the manager reported it failed) without trusting
either. Runs until SIGINT.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path
from typing import Any

import rospy

from mmframework.link.ros1.messages import message_class
from mmframework.link.spec import TopicLinkFile, load_link

if __name__ == "__main__":
    link = load_link(Path(sys.argv[1]))
    assert isinstance(link.file, TopicLinkFile)
    status = link.file.status
    out = Path(sys.argv[2]).open("a", encoding="utf-8")  # noqa: SIM115 - open for the node's life

    def record(msg: Any) -> None:
        row = {
            "t": time.time(),
            "id": int(getattr(msg, status.id_field)) if status.id_field else None,
            "tag": str(getattr(msg, status.tag_field)) if status.tag_field else None,
            "state": str(getattr(msg, status.state_field)) if status.state_field else None,
            "reason": str(getattr(msg, status.reason_field)) if status.reason_field else "",
        }
        out.write(json.dumps(row) + "\n")
        out.flush()

    rospy.init_node("status_recorder", anonymous=True)
    rospy.Subscriber(status.topic, message_class(status.type, link.message_dirs), record, queue_size=1000)
    print("recording", flush=True)
    rospy.spin()
