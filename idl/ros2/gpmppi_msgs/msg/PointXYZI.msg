# One LiDAR return in the sensor frame [m]; intensity in [0, 1].
float32 x
float32 y
float32 z
float32 intensity
