# The SGP occupancy surface over the (azimuth, elevation) test grid, azimuth-major.
uint32 CAPACITY=2048
uint32 FRONTIER_CAPACITY=64
builtin_interfaces/Time stamp
builtin_interfaces/Time source_stamp
uint32 azimuth_count
uint32 elevation_count  # azimuth_count * elevation_count <= CAPACITY
float32 azimuth_min     # [rad]
float32 azimuth_step
float32 elevation_min
float32 elevation_step
float32 variance_threshold  # V_th
uint32 frontier_count
float32[2048] mean
float32[2048] variance
Frontier[64] frontiers
