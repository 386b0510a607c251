# How an episode of the simulator ended, published once at its end (latched): what scoring reads.
uint32 REACHED=1
uint32 COLLIDED=2  # the robot's fault: it drove into an obstacle or toward a mover
uint32 STUCK=3
uint32 TIMED_OUT=4
uint32 STALLED=5
uint32 STOPPED=6
uint32 STRUCK=7   # a mover ran into the robot standing still or moving away
builtin_interfaces/Time stamp
uint32 outcome
float32 time
float32 distance
uint32 commands
uint32 refused
