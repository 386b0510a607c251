# Position [m] and unit quaternion (x, y, z, w) in the world frame.
float32 x
float32 y
float32 z
float32 qx
float32 qy
float32 qz
float32 qw
