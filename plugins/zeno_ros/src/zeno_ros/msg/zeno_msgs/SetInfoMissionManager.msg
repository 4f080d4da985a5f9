# Set Info Mission Manager (SIMM, thesis 6.2): what the BT manager needs to start a mission.
std_msgs/Header header
# The mission's name tag, e.g. "go to NW goal" (reported back on /mission_status).
string name
# Fresh per start: the manager matches the vehicle's statuses to the mission with it.
uint32 mission_id
# 1 go to waypoint, 2 pass through the gate, 3 survey, 4 stop, 5 find buoy, 6 make move, 7 map area.
uint8 mission_tag
float64 latitude
float64 longitude
float64 depth
# Degrees clockwise from north (with use_yaw).
float64 yaw
float64 radius
bool use_yaw
bool use_spiral
string color
