# Planar robot state in the world frame: pose [m, rad] and body velocities [m/s, rad/s].
builtin_interfaces/Time stamp
float32 x
float32 y
float32 yaw
float32 linear_velocity
float32 angular_velocity
