uint32 id
string name
string state
string reason
