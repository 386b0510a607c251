# The recommended subgoal (world frame [m]) and every candidate with its cost.
uint32 CAPACITY=64
uint32 NO_FRONTIER=0
uint32 FRONTIER=1
uint32 GOAL_VISIBLE=2
builtin_interfaces/Time stamp
builtin_interfaces/Time source_stamp
uint32 status
uint32 selected         # index into candidates when status == FRONTIER
uint32 candidate_count  # <= CAPACITY
float32 x
float32 y
SubgoalCandidate[64] candidates
