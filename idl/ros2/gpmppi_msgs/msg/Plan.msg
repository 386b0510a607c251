# The planner's predicted optimal trajectory, what it was steering to, and a few of the cycle's
# sampled rollouts (evenly spread over the samples), so a picture shows how wide it searched.
uint32 CAPACITY=512
uint32 ROLLOUT_CAPACITY=2048  # poses of the sampled rollouts shown
uint32 DIRECT=0
uint32 SM=1
uint32 RM=2
# The cost terms, in the order of term_costs and lethal_share (core/mppi/kernels.hpp, Term).
uint32 GOAL=0
uint32 DISTANCE=1
uint32 COLLISION=2
uint32 INSCRIBED=3
uint32 PROXIMITY=4
uint32 CONTROL=5
uint32 MOVERS=6
uint32 TERMS=7
builtin_interfaces/Time stamp
builtin_interfaces/Time source_stamp  # of the Odometry it planned from
uint32 mode
uint32 count       # <= CAPACITY
float32 mean_speed # mean |v| of the nominal control sequence (mu_u) [m/s]
float32 target_x   # [m]
float32 target_y
Pose2f[512] poses
uint32 rollout_count  # rollout_count * rollout_steps <= ROLLOUT_CAPACITY
uint32 rollout_steps  # poses per rollout: every k-th step of the horizon, the last included
Pose2f[2048] rollouts # rollout r's pose s at [r * rollout_steps + s]
float32[7] term_costs    # the plan's cost per term over the horizon, driven as a rollout
float32[7] lethal_share  # per term, the share of the cycle's rollouts it made pay the crash cost
