"""The ROS 1 link: the manager side (``manager_link``), the vehicle side (``vehicle_side``), message classes.

rospy and genpy are imported inside these modules only; ``mmf --help`` never loads them.
"""
