"""Sends one goal of a tag to the link's action server from a short-lived client (a vehicle busy for someone else).

``python send_goal.py LINK_FILE TAG``: waits for the server, sends the goal, waits a moment for it to be taken
and exits; the goal runs on without its client, and no manager is refused because of it.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import actionlib
import rospy

from mmframework.link.ros1.messages import message_class
from mmframework.link.spec import ActionLinkFile, load_link

if __name__ == "__main__":
    link = load_link(Path(sys.argv[1]))
    assert isinstance(link.file, ActionLinkFile)
    action = link.file.action
    rospy.init_node("busy_client", anonymous=True)
    client = actionlib.SimpleActionClient(action.name, message_class(f"{action.type}Action", link.message_dirs))
    assert client.wait_for_server(rospy.Duration(20))
    goal_cls = message_class(f"{action.type}Goal", link.message_dirs)
    client.send_goal(goal_cls(**link.fields_of(sys.argv[2])))
    time.sleep(0.5)
