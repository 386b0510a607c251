# One GP frontier turned into a subgoal: world position [m], azimuth in the robot frame [rad], cost J_gp.
float32 x
float32 y
float32 azimuth
float32 cost
