# A mover the costmap tracks from successive scans, in the world frame.
uint32 id
float32 x       # centre [m]
float32 y
float32 vx      # velocity [m/s]
float32 vy
float32 radius  # [m]
