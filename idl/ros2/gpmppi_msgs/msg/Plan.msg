# The planner's predicted optimal trajectory and what it was steering to.
uint32 CAPACITY=512
uint32 DIRECT=0
uint32 SM=1
uint32 RM=2
builtin_interfaces/Time stamp
builtin_interfaces/Time source_stamp  # of the Odometry it planned from
uint32 mode
uint32 count       # <= CAPACITY
float32 mean_speed # mean |v| of the nominal control sequence (mu_u) [m/s]
float32 target_x   # [m]
float32 target_y
Pose2f[512] poses
