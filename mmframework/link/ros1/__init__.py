"""The ROS 1 link: topics (``manager_link``), actionlib (``action_link``), the vehicle side (``vehicle_side``).

``definitions`` reads message and action definitions with genmsg, ``messages`` generates their classes with
genpy, ``graph`` finds (and cleans up) other managers on the master, ``env`` checks that ROS and a master are
there. rospy, genpy and actionlib are imported inside these modules only; ``mmf --help`` never loads them.
"""
