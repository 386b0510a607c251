# GP-MPPI RM driving a ROS 2 robot (docs/ros2.md): the robot's PointCloud2, Odometry and goal pose
# come in through ros2_bridge; the planner's commands go through the command mux (teleop on
# /cmd_vel_teleop over the planner, a latched e-stop on /e_stop) to /cmd_vel; the costmap, plan and
# guidance go back out as OccupancyGrid, Path and MarkerArray for RViz. Remap the robot's topic
# names below.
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
        remap: {cmd_vel: /cmd_vel_nav}
      - type: cmd_mux
        remap: {navigation: /cmd_vel_nav, teleop: /cmd_vel_teleop, estop: /e_stop, cmd_vel: /cmd_vel}
