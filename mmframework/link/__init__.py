"""Links to a live vehicle: the transport-neutral protocol the manager uses, and its ROS 1 implementation.

``protocol`` names what the manager needs from any link (start a mission by tag, wait for its final status,
read its events and objects, stop it); ``spec`` is the YAML that declares a vehicle's mission interface;
``executor`` runs the manager's tasks over a link. Transports live in sub-packages (``ros1``) and import
their libraries lazily, so nothing here loads rospy.
"""
