# The recommended subgoal (world frame [m]) and every candidate with its cost.
uint32 CAPACITY=64
uint32 NO_FRONTIER=0
uint32 FRONTIER=1
uint32 GOAL_VISIBLE=2
# no subgoal (x, y not valid), and why:
uint32 NO_GOAL=3         # no goal has come yet
uint32 BAD_INPUT=4       # the cloud's pose or count, or the goal, is not usable
uint32 TOO_FEW_POINTS=5  # fewer than two returns within r_oc to learn from
uint32 FIT_FAILED=6      # the SGP stayed singular with its jitter raised
builtin_interfaces/Time stamp
builtin_interfaces/Time source_stamp
uint32 status
uint32 selected         # index into candidates when status == FRONTIER
uint32 candidate_count  # <= CAPACITY
float32 x
float32 y
SubgoalCandidate[64] candidates
