# A LiDAR scan: points in the sensor frame, the sensor pose in the world frame at capture.
uint32 CAPACITY=65536
builtin_interfaces/Time stamp
uint32 seq
uint32 count  # valid entries of points, <= CAPACITY
Pose3f sensor_pose
PointXYZI[65536] points
