# The corpus vehicle's start message.
std_msgs/Header header
string name
uint32 id
uint8 kind
float64 depth
