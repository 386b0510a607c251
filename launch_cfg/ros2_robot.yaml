# GP-MPPI RM driving a ROS 2 robot (docs/ros2.md): the robot's PointCloud2, Odometry and goal pose
# come in through ros2_bridge; cmd_vel (geometry_msgs/Twist) goes out from the planner; the costmap
# and plan go back out as OccupancyGrid and Path for RViz. Remap the robot's topic names below.
mode: realtime
processes:
  - name: nav
    components:
      - type: ros2_bridge
        params: {frame_id: odom, sensor_x: 0, sensor_y: 0, sensor_z: 0.385, sensor_yaw: 0}
        remap: {points: /velodyne_points, odom: /odom, goal: /goal_pose}
      - type: costmap
        params: {resolution: 0.05, size_cells: 200}
      - type: perception
        params: {inducing_points: 400, mode: fixed}
      - type: planner
        params: {controller: gp_mppi_rm}
