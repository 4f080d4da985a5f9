"""An imaginary glider with a plain string mission interface, written here as its makers would (issue 40).

``python glider_vehicle.py [--step-s S]``: mission names (``std_msgs/String``) arrive on
``/glider/start_mission``; each runs its steps and reports ``"<mission>:RUNNING"``, then ``"<mission>:SUCCESS"``
or ``"<mission>:FAILURE"`` (``goto_*`` missions fail: no GPS fix) on ``/glider/mission_status``. The name
``abort`` ends the running mission, which reports FAILURE. It knows nothing of mmframework.
"""

from __future__ import annotations

import argparse
import queue
import threading
import time

import rospy
from std_msgs.msg import String

STEPS = {"survey_box": 6, "goto_wp1": 3, "return_home": 4}


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--step-s", type=float, default=0.2)
    args = parser.parse_args()
    missions: queue.Queue[str] = queue.Queue()
    abort = threading.Event()
    rospy.init_node("glider")
    status = rospy.Publisher("/glider/mission_status", String, queue_size=100)

    def on_start(msg: String) -> None:
        if msg.data == "abort":
            abort.set()
        else:
            missions.put(msg.data)

    rospy.Subscriber("/glider/start_mission", String, on_start, queue_size=100)
    print("glider ready", flush=True)
    while not rospy.is_shutdown():
        try:
            name = missions.get(timeout=0.1)
        except queue.Empty:
            continue
        abort.clear()
        status.publish(String(f"{name}:RUNNING"))
        outcome = "SUCCESS"
        for _ in range(STEPS.get(name, 2)):
            if abort.is_set():
                outcome = "FAILURE"
                break
            time.sleep(args.step_s)
        if name.startswith("goto_"):
            outcome = "FAILURE"
        status.publish(String(f"{name}:{outcome}"))


if __name__ == "__main__":
    main()
