"""A 2D kinematic simulator of the Zeno AUV (thesis 6.1, 6.3): one small module per job.

``geodesy`` converts latitude/longitude to a local NED frame, ``vehicle`` integrates the kinematics,
``guidance`` turns goals and surveys into waypoints, ``follower`` drives the relative error to the next
waypoint to zero, ``perception`` recognises buoys, ``scenario`` loads the world YAML and ``simulator``
ties them together with a fixed time step.
"""
