string[] names
uint32 count
