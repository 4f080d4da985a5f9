# The mission objects a vehicle knows so far (e.g. the buoys found), sent when they change.
std_msgs/Header header
# Tag and id of the mission that was running when they changed (empty and 0 between missions).
string mission_tag
uint32 mission_id
# One entry per object, the same index in every array.
string[] ids
string[] kinds
float64[] north
float64[] east
# Convenience for memory fields: the distinct kinds in first-found order (e.g. buoy colours).
string[] colors
