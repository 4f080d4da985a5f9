"""Publishes one mmf_msgs/MissionStatus for a mission id no manager sent (a test of the manager's filter)."""

from __future__ import annotations

import sys
import time

import rospy

from mmframework.link.ros1.messages import message_class

if __name__ == "__main__":
    cls = message_class("mmf_msgs/MissionStatus")
    rospy.init_node("stray_status", anonymous=True)
    pub = rospy.Publisher("/mission_status", cls, queue_size=10)
    deadline = time.monotonic() + 10
    while pub.get_num_connections() == 0 and time.monotonic() < deadline:
        time.sleep(0.05)
    pub.publish(cls(mission_tag="go to NW goal", mission_id=int(sys.argv[1]), status="SUCCESS"))
    time.sleep(0.5)
