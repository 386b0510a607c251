# The navigation goal in the world frame [m, rad]; id changes with every new goal.
builtin_interfaces/Time stamp
uint32 id
float32 x
float32 y
float32 yaw
