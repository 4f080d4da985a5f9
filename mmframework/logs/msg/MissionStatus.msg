# Mission progress reported by the mission manager, one message per state change.
std_msgs/Header header
# Mission tag as given to the manager, e.g. "make move black A".
string mission_tag
uint32 mission_id
# SUCCESS, FAILURE, ABORTED, RUNNING, ...
string status
string reason
# Colours of the buoys found so far, e.g. ["red", "white"].
string[] buoys_found
