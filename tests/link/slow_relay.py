"""A slow way to the vehicle: holds every start-topic message for DELAY seconds, then passes it on.

``python slow_relay.py LINK_FILE TO_TOPIC DELAY``: subscribes to the link's start topic and republishes each
message, unchanged (its header stamp is still the manager's send time), on TO_TOPIC, where a vehicle side
listens. The vehicle's statuses and heartbeat go back directly. It stands for a vehicle side whose start
messages arrive late: a congested radio link, an overloaded vehicle computer.
"""

from __future__ import annotations

import heapq
import itertools
import sys
import threading
import time
from pathlib import Path
from typing import Any

import rospy

from mmframework.link.ros1.messages import message_class
from mmframework.link.spec import TopicLinkFile, load_link

if __name__ == "__main__":
    link = load_link(Path(sys.argv[1]))
    assert isinstance(link.file, TopicLinkFile)
    to_topic, delay = sys.argv[2], float(sys.argv[3])
    cls = message_class(link.file.start.type, link.message_dirs)
    held: list[tuple[float, int, Any]] = []
    order = itertools.count()
    lock = threading.Lock()

    def hold(msg: Any) -> None:
        with lock:
            heapq.heappush(held, (time.monotonic() + delay, next(order), msg))

    rospy.init_node("slow_relay", anonymous=True)
    out = rospy.Publisher(to_topic, cls, queue_size=100)
    rospy.Subscriber(link.file.start.topic, cls, hold, queue_size=100)
    print("relaying", flush=True)
    while not rospy.is_shutdown():
        due = []
        with lock:
            while held and held[0][0] <= time.monotonic():
                due.append(heapq.heappop(held)[2])
        for msg in due:
            out.publish(msg)
        time.sleep(0.005)
