# The simulator alone on Maze #1 in real time (30 Hz odometry, 10 Hz VLP-16 scans): drive it by
# publishing geometry_msgs/Twist on rt/cmd_vel, watch it with `gpmppi topic hz /gpmppi/points`.
mode: realtime
processes:
  - name: sim
    components:
      - type: sim
        params: {world: worlds/maze1.yaml, start: [-5, -8, 60deg], goal: [4, 4, 45deg]}
