"""A vehicle whose mission executive is an actionlib SimpleActionServer, written here as its makers would.

``python action_vehicle.py LINK_FILE JOURNAL [--ns NAMESPACE] [--step-s S] [--release FILE]`` serves the
action the link file names (``examples/ros_links/actionlib_auv``: ``auv_msgs/Mission``; the classes come from
its ``.action`` file, as the vehicle's own catkin build would make them, with the same md5). For each goal it:

- aborts it (outcome FAILED) when its goal_id stamp is older than the link's ``deadline_s`` as it begins;
- preempts it without running when a cancel came while it waited (SimpleActionServer's preempt request);
- otherwise runs its steps (one feedback each, ``/rosout`` lines as ``/auv_executive``), honours a cancel
  between steps unless the goal is ``hold`` (a station hold that is not preemptible and lasts until the file
  ``--release`` names exists: the busy vehicle, for as long as a trial needs), and ends DONE (``inspect``
  ends FAILED: its camera is fogged), with the contacts found so far.

Every goal's beginning and end go to JOURNAL (JSON lines: wall time, goal id, name, event), the judge of the
at-most-once trials: a goal that ``began`` after the manager reported it failed or unknown breaks the rule.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

import actionlib
import rospy

from mmframework.link.ros1.messages import message_class
from mmframework.link.spec import ActionLinkFile, load_link

STEPS = {"survey": 6, "inspect": 3, "hold": 10, "home": 4}
CONTACTS = {"survey": ["wreck", "buoy"]}
"""What a mission finds; a result reports every contact found so far (the link sets memory to the last report)."""


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("link", type=Path)
    parser.add_argument("journal", type=Path)
    parser.add_argument("--ns", help="serve under this action name instead of the link's")
    parser.add_argument("--step-s", type=float, default=0.2)
    parser.add_argument("--release", type=Path, help="a hold lasts until this file exists (at most 60 s)")
    args = parser.parse_args()
    link = load_link(args.link)
    assert isinstance(link.file, ActionLinkFile)
    action = link.file.action
    kind = action.type
    action_cls = message_class(f"{kind}Action", link.message_dirs)
    result_cls = message_class(f"{kind}Result", link.message_dirs)
    feedback_cls = message_class(f"{kind}Feedback", link.message_dirs)
    journal = args.journal.open("a", encoding="utf-8")
    found: list[str] = []
    rospy.init_node("auv_executive")

    def note(goal_id: str, name: str, event: str, **more: Any) -> None:
        journal.write(json.dumps({"t": time.time(), "goal": goal_id, "name": name, "event": event, **more}) + "\n")
        journal.flush()

    def execute(goal: Any) -> None:
        handle = server.current_goal.get_goal_id()
        goal_id, name = handle.id, goal.name
        if server.is_preempt_requested():
            note(goal_id, name, "preempted before it began")
            server.set_preempted(
                result_cls(outcome="FAILED", detail="cancelled before it began", contacts=found), "cancelled"
            )
            return
        age = (rospy.Time.now() - handle.stamp).to_sec()
        if action.deadline_s is not None and age > action.deadline_s:
            detail = f"refused: goal sent {age:.1f} s ago, older than the deadline of {action.deadline_s:.1f} s"
            note(goal_id, name, "refused", age=age)
            server.set_aborted(result_cls(outcome="FAILED", detail=detail, contacts=found), detail)
            return
        note(goal_id, name, "began")
        rospy.loginfo("Mission %s started.", name)
        steps = STEPS.get(name, 2)
        if name == "hold" and args.release is not None:
            steps = int(60 / args.step_s)
        for step in range(steps):
            if name == "hold" and args.release is not None and args.release.exists():
                break
            if server.is_preempt_requested() and name != "hold":
                note(goal_id, name, "preempted")
                rospy.logwarn("Mission %s cancelled by the operator.", name)
                server.set_preempted(
                    result_cls(outcome="FAILED", detail="cancelled while it ran", contacts=found), "cancelled"
                )
                return
            server.publish_feedback(feedback_cls(message=f"{name}: step {step + 1} of {steps}", progress=step / steps))
            time.sleep(args.step_s)
        if name == "inspect":
            note(goal_id, name, "failed")
            rospy.logerr("Mission inspect failed: hull camera fogged.")
            server.set_aborted(result_cls(outcome="FAILED", detail="hull camera fogged", contacts=found), "failed")
            return
        note(goal_id, name, "done")
        rospy.loginfo("Mission %s completed.", name)
        found.extend(c for c in CONTACTS.get(name, []) if c not in found)
        server.set_succeeded(result_cls(outcome="DONE", detail="", contacts=found), "done")

    server = actionlib.SimpleActionServer(args.ns or action.name, action_cls, execute_cb=execute, auto_start=False)
    server.start()
    print(f"serving {args.ns or action.name}", flush=True)
    rospy.spin()


if __name__ == "__main__":
    main()
