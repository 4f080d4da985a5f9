"""Publishes one start message for a tag, as a manager would, then leaves (a vehicle made busy by someone else).

``python publish_start.py LINK_FILE TAG MISSION_ID``: waits for the vehicle's subscription, publishes, waits a
moment for delivery and exits cleanly, so its node unregisters and no manager is refused because of it.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import rospy

from mmframework.link.ros1.messages import message_class
from mmframework.link.spec import TopicLinkFile, load_link

if __name__ == "__main__":
    link = load_link(Path(sys.argv[1]))
    assert isinstance(link.file, TopicLinkFile) and link.file.start.id_field is not None
    start = link.file.start
    cls = message_class(start.type, link.message_dirs)
    rospy.init_node("busy_maker", anonymous=True)
    pub = rospy.Publisher(start.topic, cls, queue_size=10)
    deadline = time.monotonic() + 20
    while pub.get_num_connections() == 0 and time.monotonic() < deadline:
        time.sleep(0.02)
    msg = cls(**{**link.fields_of(sys.argv[2]), start.id_field: int(sys.argv[3])})
    msg.header.stamp = rospy.Time.now()
    pub.publish(msg)
    time.sleep(0.3)
    pub.unregister()
