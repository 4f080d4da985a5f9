"""Links to a live vehicle: the transport-neutral protocol the manager uses, and its ROS 1 implementations.

``protocol`` names what the manager needs from any link (start a mission by tag, wait for its outcome, read
its events and objects, stop it); ``spec`` is the YAML that declares a vehicle's mission interface and
``check`` what `mmf validate` checks of it beyond the file; ``tracker`` is the wait every transport shares,
which never calls a mission failed while it may still run; ``status`` reads a status message as the link
file says; ``executor`` runs the manager's tasks over a link. Transports live in sub-packages (``ros1``:
topics and actionlib) and import their libraries lazily, so nothing here loads rospy.
"""
