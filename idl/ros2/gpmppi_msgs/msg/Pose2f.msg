# Planar pose in the world frame: position [m], heading [rad].
float32 x
float32 y
float32 yaw
