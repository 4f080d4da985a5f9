"""A slow way to the vehicle: holds the messages of some topics for a while, then passes them on unchanged.

``python slow_relay.py LINK_FILE --pair FROM TO TYPE DELAY [--pair ...]`` subscribes to each FROM topic and
republishes every message, unchanged (its stamps are still the sender's), on TO after DELAY seconds; the
link file's ``messages`` folder resolves the types. It stands for a vehicle side whose start messages arrive
late (a congested acoustic or radio link, an overloaded vehicle computer): the starts (or an action's goal and
cancel topics) go through it slowly, the vehicle's answers come back at once (a pair with DELAY 0).
"""

from __future__ import annotations

import argparse
import heapq
import itertools
import threading
import time
from pathlib import Path
from typing import Any

import rospy

from mmframework.link.ros1.messages import message_class
from mmframework.link.spec import load_link

if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("link", type=Path)
    parser.add_argument("--pair", nargs=4, action="append", metavar=("FROM", "TO", "TYPE", "DELAY"), required=True)
    args = parser.parse_args()
    dirs = load_link(args.link).message_dirs
    held: list[tuple[float, int, Any, Any]] = []
    order = itertools.count()
    lock = threading.Lock()
    rospy.init_node("slow_relay", anonymous=True)

    def holder(out: Any, delay: float) -> Any:
        def hold(msg: Any) -> None:
            with lock:
                heapq.heappush(held, (time.monotonic() + delay, next(order), out, msg))

        return hold

    for source, target, type_name, delay in args.pair:
        cls = message_class(type_name, dirs)
        out = rospy.Publisher(target, cls, queue_size=100)
        rospy.Subscriber(source, cls, holder(out, float(delay)), queue_size=100)
    print("relaying", flush=True)
    while not rospy.is_shutdown():
        due = []
        with lock:
            while held and held[0][0] <= time.monotonic():
                due.append(heapq.heappop(held)[2:])
        for out, msg in due:
            out.publish(msg)
        time.sleep(0.005)
